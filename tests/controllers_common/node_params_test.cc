// The shared node-parameter reader (controllers/common/node_params.h): values, defaults, and
// every error's text and location in both wordings (the estimators' keyed one and the plain
// one of the walking and pattern nodes).
#include <gtest/gtest.h>

#include <cmath>

#include "controllers/common/node_params.h"

namespace sp::controllers {
namespace {

using Kind = spec::Value::Kind;

class FakeBuild : public engine::BuildContext {
 public:
  engine::SignalSlot output(const std::string&, const std::string&, int, bool, const spec::Span&) override {
    return {};
  }
  engine::InputId input(const std::string&, int, const spec::Span&) override { return -1; }
  void error(const spec::Span& span, const std::string& message) override {
    errors.push_back(span.file + ":" + std::to_string(span.line) + ": " + message);
  }
  const spec::Scene& scene() const override { return scene_; }
  std::string resolve_path(const std::string& p, const spec::Span&) const override { return p; }

  std::vector<std::string> errors;
  spec::Scene scene_;
};

const spec::Span kNode{"s.sps", 3, 1, 3, 20};
spec::Span at(int line) { return {"s.sps", line, 5, line, 9}; }

spec::Value number(double v, int line) {
  return {.kind = Kind::Expr, .expr = spec::Expr::constant(v), .span = at(line)};
}
spec::Value varying(int line) {
  spec::Value v{.kind = Kind::Expr, .span = at(line)};
  v.expr.op = spec::Expr::Op::Time;
  return v;
}
spec::Value vec(std::vector<double> x, int line) { return {.kind = Kind::Vector, .numbers = std::move(x), .span = at(line)}; }
spec::Value str(Kind k, std::string s, int line) { return {.kind = k, .str = std::move(s), .span = at(line)}; }
spec::Value flag(bool b, int line) { return {.kind = Kind::Bool, .flag = b, .span = at(line)}; }

spec::Node node(std::map<std::string, spec::Value> params) {
  return spec::Node{spec::Node::Category::Controller, "walker", "w", std::move(params), kNode};
}

TEST(NodeParams, ReadsValuesAndDefaults) {
  FakeBuild b;
  spec::Value m{.kind = Kind::Matrix, .numbers = {1, 0, 0, 4}, .rows = 2, .cols = 2, .span = at(9)};
  spec::Value list{.kind = Kind::SignalList, .list = {"a.y"}, .span = at(10)};
  spec::Node n = node({{"k", number(2.5, 4)}, {"one", vec({7}, 5)}, {"v", vec({1, 2}, 6)}, {"s", str(Kind::Signal, "a.phase", 7)},
                       {"f", flag(true, 8)}, {"Q", m}, {"l", list}});
  NodeParams p(n, b);
  EXPECT_EQ(p.number("k", 0), 2.5);
  EXPECT_EQ(p.number("absent", 9), 9);
  EXPECT_EQ(p.number("one", 0), 7);
  EXPECT_EQ(p.numbers("v"), (std::vector<double>{1, 2}));
  EXPECT_EQ(p.numbers("k"), (std::vector<double>{2.5}));
  EXPECT_EQ(p.numbers("absent", {3}), (std::vector<double>{3}));
  EXPECT_EQ(p.numbers("Q"), (std::vector<double>{1, 0, 0, 4}));
  EXPECT_EQ(p.text("s"), "a.phase");
  EXPECT_EQ(p.text("l"), "a.y");
  EXPECT_EQ(p.text("absent", "x"), "x");
  EXPECT_EQ(p.required_text("s"), "a.phase");
  EXPECT_EQ(p.signal("s"), "a.phase");
  EXPECT_EQ(p.string("s"), "a.phase");
  EXPECT_EQ(p.string("absent"), "");
  EXPECT_TRUE(p.flag("f", false));
  EXPECT_FALSE(p.flag("absent", false));
  EXPECT_EQ(p.diagonal2("Q"), (std::array<double, 2>{1, 4}));
  EXPECT_EQ(p.diagonal2("v"), (std::array<double, 2>{1, 2}));
  EXPECT_FALSE(p.diagonal2("absent"));
  EXPECT_EQ(&p.span("k"), &n.param("k")->span);
  EXPECT_EQ(&p.span("absent"), &n.span);
  EXPECT_TRUE(p.ok());
  EXPECT_TRUE(b.errors.empty());
}

TEST(NodeParams, PlainWordingNamesTheKeyInTheMessage) {
  FakeBuild b;
  spec::Node n = node({{"t", varying(4)}, {"v", vec({1, 2}, 5)}, {"s", str(Kind::String, "x", 6)},
                       {"e", str(Kind::String, "", 7)}, {"b", flag(true, 8)}});
  NodeParams p(n, b);
  EXPECT_EQ(p.number("t", 1), 1);
  EXPECT_EQ(p.number("v", 2), 2);
  EXPECT_EQ(p.numbers("s", {3}), (std::vector<double>{3}));
  EXPECT_EQ(p.text("b", "d"), "d");
  EXPECT_FALSE(p.ok());
  EXPECT_EQ(b.errors, (std::vector<std::string>{
                          "s.sps:4: walker 'w': 't' must be a constant number",
                          "s.sps:5: walker 'w': 'v' must be a constant number",
                          "s.sps:6: walker 'w': 's' must be a list of constant numbers",
                          "s.sps:8: walker 'w': 'b' must be a name or a string",
                      }));
  p.error("s", "free text");
  EXPECT_EQ(b.errors.back(), "s.sps:6: walker 'w': free text");
}

TEST(NodeParams, RequiredTextIsReportedAtTheParameterOnlyWhenNothingFailedBefore) {
  FakeBuild b;
  spec::Node n = node({{"e", str(Kind::String, "", 7)}, {"b", flag(true, 8)}});
  NodeParams p(n, b);
  EXPECT_EQ(p.required_text("e"), "");
  EXPECT_EQ(b.errors, (std::vector<std::string>{"s.sps:7: walker 'w': parameter 'e' is required"}));
  EXPECT_EQ(p.required_text("absent"), "");   // an error was reported before: no second one
  EXPECT_EQ(b.errors.size(), 1u);
  FakeBuild b2;
  NodeParams q(n, b2);
  EXPECT_EQ(q.required_text("absent"), "");
  EXPECT_EQ(q.required_text("b"), "");
  EXPECT_EQ(b2.errors, (std::vector<std::string>{"s.sps:3: walker 'w': parameter 'absent' is required",
                                                 "s.sps:8: walker 'w': 'b' must be a name or a string"}));
}

TEST(NodeParams, SignalIsMissingAtTheNodeInEitherWording) {
  for (auto w : {NodeParams::Wording::Plain, NodeParams::Wording::Keyed}) {
    FakeBuild b;
    spec::Node n = node({{"e", str(Kind::Signal, "", 7)}});
    NodeParams p(n, b, w);
    EXPECT_EQ(p.signal("e"), "");
    EXPECT_EQ(p.signal("absent"), "");
    EXPECT_FALSE(p.ok());
    EXPECT_EQ(b.errors, (std::vector<std::string>{"s.sps:3: walker 'w': missing parameter 'e'",
                                                  "s.sps:3: walker 'w': missing parameter 'absent'"}));
  }
}

TEST(NodeParams, KeyedWordingPutsTheKeyFirstAndTakesNoVectorForANumber) {
  FakeBuild b;
  spec::Node n = node({{"t", varying(4)}, {"one", vec({7}, 5)}, {"inf", number(INFINITY, 6)},
                       {"f", number(1, 7)}, {"Q", vec({1, 2, 3}, 8)}});
  n.params["nospan"] = flag(true, 0);
  n.params["nospan"].span = {};
  NodeParams p(n, b, NodeParams::Wording::Keyed);
  EXPECT_EQ(p.number("t", 1), 1);
  EXPECT_EQ(p.number("one", 2), 2);
  EXPECT_EQ(p.number("inf", 3), 3);
  EXPECT_TRUE(p.flag("f", true));
  EXPECT_FALSE(p.diagonal2("Q"));
  EXPECT_EQ(p.number("nospan", 4), 4);
  p.error("rate", "rate must be > 0");
  EXPECT_FALSE(p.ok());
  EXPECT_EQ(b.errors, (std::vector<std::string>{
                          "s.sps:4: walker 'w': t: must be a constant number",
                          "s.sps:5: walker 'w': one: expected a number",
                          "s.sps:6: walker 'w': inf: must be a constant number",
                          "s.sps:7: walker 'w': f: expected true or false",
                          "s.sps:8: walker 'w': Q: expected diag(q_phi, q_omega) or a 2-vector",
                          "s.sps:3: walker 'w': nospan: expected a number",
                          "s.sps:3: walker 'w': rate: rate must be > 0",
                      }));
}

TEST(NodeParams, FailedMarksTheReader) {
  FakeBuild b;
  spec::Node n = node({});
  NodeParams p(n, b);
  p.failed();
  EXPECT_FALSE(p.ok());
  EXPECT_TRUE(b.errors.empty());
}

}  // namespace
}  // namespace sp::controllers
