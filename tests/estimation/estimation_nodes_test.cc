// The estimator node kinds through the node interface, with a minimal BuildContext: outputs
// declared, state packed in the run-state block, errors reported at the scene location.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/plugin/node.h"

namespace sp::controllers {
void register_estimation_nodes(engine::NodeRegistry& reg);
}

namespace sp::estimation {
namespace {

constexpr double kPi = std::numbers::pi;

class FakeBuild : public engine::BuildContext {
 public:
  engine::SignalSlot output(const std::string& node, const std::string& out, int size, bool phase,
                            const spec::Span& span) override {
    return table.add(node + "." + out, size, phase, span);
  }
  engine::InputId input(const std::string& signal, int size, const spec::Span&) override {
    requested.push_back(signal);
    return static_cast<int>(requested.size()) - 1;
  }
  void error(const spec::Span& span, const std::string& message) override {
    errors.push_back(span.file + ":" + std::to_string(span.line) + ": " + message);
  }
  const spec::Scene& scene() const override { return scene_; }
  std::string resolve_path(const std::string& p, const spec::Span&) const override { return p; }

  engine::SignalTable table;
  std::vector<std::string> requested, errors;
  spec::Scene scene_;
};

spec::Value number(double v) { return spec::Value{.kind = spec::Value::Kind::Expr, .expr = spec::Expr::constant(v)}; }
spec::Value signal(const std::string& s) { return spec::Value{.kind = spec::Value::Kind::Signal, .str = s}; }

engine::NodeRegistry& registry() {
  static engine::NodeRegistry reg;
  static bool once = (controllers::register_estimation_nodes(reg), true);
  (void)once;
  return reg;
}

TEST(EstimationNodes, CopPhaseTracksAnInputSignal) {
  FakeBuild b;
  int in = b.table.add("robot.cop", 1).offset;
  spec::Node n{spec::Node::Category::Estimator, "cop_phase", "cop", {{"signal", signal("robot.cop")}, {"omega", number(2 * kPi)}}, {}};
  auto node = (*registry().find("cop_phase"))(n, b);
  ASSERT_TRUE(node) << (b.errors.empty() ? "" : b.errors[0]);
  std::vector<engine::SignalSlot> inputs = {*b.table.find("robot.cop")};
  std::vector<double> sig(b.table.total_size()), state(node->state_size());
  node->init(state, sig);
  const double dt = 0.0005;
  for (double t = 0; t < 15; t += dt) {
    sig[in] = 0.05 * std::sin(2 * kPi * (t + dt));
    engine::StepContext ctx{t, dt, sig, state, &inputs};
    ASSERT_TRUE(node->step(ctx).ok);
  }
  double phase = sig[b.table.find("cop.phase")->offset];
  EXPECT_LT(std::abs(std::remainder(phase - 2 * kPi * 15, 2 * kPi)), 0.1);
  EXPECT_NEAR(sig[b.table.find("cop.rate")->offset], 2 * kPi, 0.2);
  EXPECT_NEAR(sig[b.table.find("cop.amplitude")->offset], 0.05, 0.01);
  EXPECT_TRUE(b.table.find("cop.phase")->phase);
}

TEST(EstimationNodes, HeelStrikePhaseIsUnwrappedAcrossCycles) {
  FakeBuild b;
  int in = b.table.add("user.r_hs", 1).offset;
  spec::Node n{spec::Node::Category::Estimator, "heel_strike_phase", "hs", {{"event", signal("user.r_hs")}}, {}};
  auto node = (*registry().find("heel_strike_phase"))(n, b);
  ASSERT_TRUE(node);
  std::vector<engine::SignalSlot> inputs = {*b.table.find("user.r_hs")};
  std::vector<double> sig(b.table.total_size()), state(node->state_size());
  node->init(state, sig);
  const double dt = 0.01;
  double prev = -1;
  for (int i = 0; i < 500; ++i) {   // an event every 0.8 s
    sig[in] = (i + 1) % 80 == 0 ? 1.0 : 0.0;
    engine::StepContext ctx{i * dt, dt, sig, state, &inputs};
    node->step(ctx);
    double phase = sig[b.table.find("hs.phase")->offset];
    if (i > 170) EXPECT_GT(phase, prev) << "at step " << i;
    prev = phase;
  }
  EXPECT_NEAR(sig[b.table.find("hs.omega")->offset], 2 * kPi / 0.8, 1e-9);
}

TEST(EstimationNodes, StylePhaseEmReportsAMissingModelAtTheScene) {
  FakeBuild b;
  spec::Span span{"walk.sps", 7, 3, 7, 40};
  spec::Value model = signal("walk");
  model.span = span;
  spec::Node n{spec::Node::Category::Estimator, "style_phase_em", "user_motion",
               {{"model", model}, {"observe", signal("user.joints.angle")}}, span};
  auto node = (*registry().find("style_phase_em"))(n, b);
  EXPECT_FALSE(node);
  ASSERT_FALSE(b.errors.empty());
  EXPECT_NE(b.errors[0].find("walk.sps:7"), std::string::npos) << b.errors[0];
  EXPECT_NE(b.errors[0].find("walk"), std::string::npos);
}

}  // namespace
}  // namespace sp::estimation
