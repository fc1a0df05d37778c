// The `pattern` node: y = F(phi) w and ydot = dF/dphi w dphi/dt through the node interface,
// and scene errors for a missing model, a broken file and a missing parameter.
#include "controllers/pattern/pattern_node.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "controllers/pattern/learn.h"
#include "controllers/pattern/model_file.h"
#include "tests/pattern/synthetic.h"

namespace sp::pattern {
namespace {

using ::testing::HasSubstr;

// A minimal compiler side: a signal table, inputs resolved by name, errors collected.
class FakeContext : public engine::BuildContext {
 public:
  explicit FakeContext(spec::Scene s) : scene_(std::move(s)) {}
  engine::SignalSlot output(const std::string& node, const std::string& out, int size, bool phase,
                            const spec::Span& span) override {
    return table.add(node + "." + out, size, phase, span);
  }
  engine::InputId input(const std::string& signal, int size, const spec::Span&) override {
    requests.emplace_back(signal, size);
    return static_cast<engine::InputId>(requests.size()) - 1;
  }
  void error(const spec::Span&, const std::string& m) override { errors.push_back(m); }
  const spec::Scene& scene() const override { return scene_; }
  std::string resolve_path(const std::string& p, const spec::Span&) const override { return p; }
  // Resolves every request; false if one is unknown or of the wrong size.
  bool resolve(std::vector<engine::SignalSlot>* slots) {
    for (const auto& [name, size] : requests) {
      auto s = table.find(name);
      if (!s || (size >= 0 && s->size != size)) return false;
      slots->push_back(*s);
    }
    return true;
  }
  engine::SignalTable table;
  std::vector<std::pair<std::string, int>> requests;
  std::vector<std::string> errors;

 private:
  spec::Scene scene_;
};

spec::Value str(const std::string& s, spec::Value::Kind k = spec::Value::Kind::String) {
  spec::Value v;
  v.kind = k;
  v.str = s;
  return v;
}

std::string model_path() {
  static std::string p = [] {
    std::vector<Sequence> data;
    for (int s = 0; s < 4; ++s)
      data.push_back(testing::make_sequence(400, 70.0 + 3 * s, 0.0, 3, 0.5 + 0.1 * s, 0.1 * s, 0.001, s, "n"));
    LearnOptions o;
    o.restarts = 0;
    o.styles = 2;
    std::string err;
    auto m = learn(data, o, nullptr, &err);
    std::string path = testing::temp_path("sp_pattern_node_test.model");
    save_model(*m, path, &err);
    return path;
  }();
  return p;
}

spec::Scene scene(const std::string& file, bool with_rate) {
  spec::Scene sc;
  spec::Node m;
  m.category = spec::Node::Category::Model;
  m.kind = "pattern_model";
  m.name = "walk";
  m.params["file"] = str(file);
  spec::Node p;
  p.kind = "pattern";
  p.name = "pg_out";
  p.params["model"] = str("walk");
  p.params["phase"] = str("pg.phase", spec::Value::Kind::Signal);
  p.params["style"] = str("pg_style.w", spec::Value::Kind::Signal);
  if (with_rate) p.params["rate"] = str("pg.omega", spec::Value::Kind::Signal);
  sc.nodes = {m, p};
  return sc;
}

TEST(PatternNode, OutputsTheModelAndItsTimeDerivative) {
  FakeContext ctx(scene(model_path(), true));
  auto phase = ctx.table.add("pg.phase", 1, true);
  auto omega = ctx.table.add("pg.omega", 1);
  auto style = ctx.table.add("pg_style.w", 2);
  auto node = make_pattern_node(ctx.scene().nodes[1], ctx);
  ASSERT_TRUE(node) << (ctx.errors.empty() ? "" : ctx.errors[0]);
  EXPECT_EQ(node->stage(), engine::Stage::Controller);
  std::vector<engine::SignalSlot> slots;
  ASSERT_TRUE(ctx.resolve(&slots));
  auto y = *ctx.table.find("pg_out.y"), ydot = *ctx.table.find("pg_out.ydot");
  EXPECT_EQ(y.size, 3);
  std::vector<double> sig(ctx.table.total_size());
  sig[phase.offset] = 8.1;  // unwrapped phase
  sig[omega.offset] = 4.2;
  sig[style.offset] = 0.4;
  sig[style.offset + 1] = -0.2;
  engine::StepContext sc{0.0, 0.001, sig, {}, &slots};
  ASSERT_TRUE(node->step(sc).ok);

  std::string err;
  auto m = load_model(model_path(), &err);
  Eigen::Vector2d w(0.4, -0.2);
  Eigen::VectorXd want = m->eval(8.1, w);
  const double eps = 1e-6;
  Eigen::VectorXd rate = 4.2 * (m->eval(8.1 + eps, w) - m->eval(8.1 - eps, w)) / (2 * eps);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(sig[y.offset + d], want[d], 1e-12);
    EXPECT_NEAR(sig[ydot.offset + d], rate[d], 1e-6 * (1 + rate.norm()));
  }
  sig[phase.offset] = std::nan("");
  auto st = node->step(sc);
  EXPECT_FALSE(st.ok);
  EXPECT_THAT(st.message, HasSubstr("pattern 'pg_out': non-finite output at t = 0"));
}

TEST(PatternNode, WithoutARateYdotIsZero) {
  FakeContext ctx(scene(model_path(), false));
  ctx.table.add("pg.phase", 1, true);
  auto style = ctx.table.add("pg_style.w", 2);
  auto node = make_pattern_node(ctx.scene().nodes[1], ctx);
  ASSERT_TRUE(node);
  std::vector<engine::SignalSlot> slots;
  ASSERT_TRUE(ctx.resolve(&slots));
  std::vector<double> sig(ctx.table.total_size(), 1.0);
  sig[style.offset] = 0.3;
  engine::StepContext sc{0.0, 0.001, sig, {}, &slots};
  ASSERT_TRUE(node->step(sc).ok);
  auto ydot = *ctx.table.find("pg_out.ydot");
  for (int d = 0; d < 3; ++d) EXPECT_EQ(sig[ydot.offset + d], 0.0);
}

TEST(PatternNode, StyleInputIsRequestedWithTheModelsDimension) {
  FakeContext ctx(scene(model_path(), false));
  ctx.table.add("pg.phase", 1, true);
  ctx.table.add("pg_style.w", 5);  // the model has J = 2
  ASSERT_TRUE(make_pattern_node(ctx.scene().nodes[1], ctx));
  std::vector<engine::SignalSlot> slots;
  EXPECT_FALSE(ctx.resolve(&slots));
  EXPECT_EQ(ctx.requests[1], (std::pair<std::string, int>{"pg_style.w", 2}));
}

TEST(PatternNode, SceneErrorsNameTheModelAndTheFile) {
  FakeContext bad_file(scene("/nonexistent/walk.model", false));
  EXPECT_FALSE(make_pattern_node(bad_file.scene().nodes[1], bad_file));
  ASSERT_EQ(bad_file.errors.size(), 1u);
  EXPECT_THAT(bad_file.errors[0], HasSubstr("model 'walk': /nonexistent/walk.model: cannot open"));

  spec::Scene sc = scene(model_path(), false);
  sc.nodes[1].params["model"] = str("run");
  FakeContext no_model(sc);
  EXPECT_FALSE(make_pattern_node(no_model.scene().nodes[1], no_model));
  EXPECT_THAT(no_model.errors.at(0), HasSubstr("no pattern model named 'run'"));

  sc = scene(model_path(), false);
  sc.nodes[1].params.erase("phase");
  FakeContext no_phase(sc);
  EXPECT_FALSE(make_pattern_node(no_phase.scene().nodes[1], no_phase));
  EXPECT_THAT(no_phase.errors.at(0), HasSubstr("pattern 'pg_out': missing parameter 'phase'"));
}

}  // namespace
}  // namespace sp::pattern
