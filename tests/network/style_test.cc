// Style adaptation (Eq. 7): exponential convergence to a held input, the weighted mean of
// several inputs, diagonal gains, the dimension taken from the pattern model, and errors.
#include <cmath>

#include "tests/network/harness.h"

namespace sp::network::testing {
namespace {

spec::Style style(const std::string& name, int dim, std::vector<spec::StyleInput> in) {
  spec::Style s;
  s.name = name;
  s.dim = dim;
  s.inputs = std::move(in);
  return s;
}

TEST(Style, ConvergesExponentiallyToAHeldInput) {
  Harness h;
  auto s = style("st", 3, {{"user.style", {num(20.0)}, {}}});
  s.initial = {1, 2, 3};
  h.scene.network.styles.push_back(s);
  ASSERT_TRUE(h.build({{"user.style", 3}})) << h.errors();
  auto in = *h.ctx->table.find("user.style");
  const double target[3] = {-1, 0.5, 4};
  for (int j = 0; j < 3; ++j) h.signals[in.offset + j] = target[j];
  ASSERT_TRUE(h.run(200, 0.5e-3).ok);   // 0.1 s
  auto w = *h.ctx->table.find("st.w");
  const double init[3] = {1, 2, 3};
  for (int j = 0; j < 3; ++j) {
    double want = target[j] + (init[j] - target[j]) * std::exp(-20.0 * 0.1);
    EXPECT_NEAR(h.signals[w.offset + j], want, 1e-9) << j;
  }
}

TEST(Style, SeveralInputsWithDiagonalGainsSettleAtTheWeightedMean) {
  Harness h;
  h.scene.network.styles.push_back(
      style("st", 2, {{"a.style", {num(1.0), num(3.0)}, {}}, {"b.style", {num(3.0)}, {}}}));
  ASSERT_TRUE(h.build({{"a.style", 2}, {"b.style", 2}})) << h.errors();
  auto a = *h.ctx->table.find("a.style"), b = *h.ctx->table.find("b.style");
  h.signals[a.offset] = 4;
  h.signals[a.offset + 1] = 4;
  h.signals[b.offset] = 0;
  h.signals[b.offset + 1] = 0;
  ASSERT_TRUE(h.run(40000, 0.5e-3).ok);   // 20 s >> 1/(K1 + K2)
  auto w = *h.ctx->table.find("st.w");
  EXPECT_NEAR(h.signals[w.offset], (1.0 * 4 + 3.0 * 0) / 4.0, 1e-9);       // gains 1 and 3
  EXPECT_NEAR(h.signals[w.offset + 1], (3.0 * 4 + 3.0 * 0) / 6.0, 1e-9);   // gains 3 and 3
}

TEST(Style, DimensionComesFromThePatternModelAndInputsAreChecked) {
  Harness h;
  spec::Style s = style("st", 0, {{"user.style", {num(5.0)}, {}}});
  s.model = "walk";
  h.scene.network.styles.push_back(s);
  NetworkOptions opt;
  opt.style_dim = [](const std::string& m) { return m == "walk" ? 6 : 0; };
  opt.style_mean = [](const std::string&) { return std::vector<double>(6, 0.25); };
  ASSERT_TRUE(h.build({{"user.style", 6}}, opt)) << h.errors();
  auto w = *h.ctx->table.find("st.w");
  EXPECT_EQ(w.size, 6);
  EXPECT_DOUBLE_EQ(h.signals[w.offset + 5], 0.25);   // the model's mean style
  Harness bad;
  bad.scene.network.styles.push_back(s);
  EXPECT_FALSE(bad.build({{"user.style", 4}}, opt));
  EXPECT_NE(bad.errors().find("has 4 elements, expected 6"), std::string::npos) << bad.errors();
}

TEST(Style, WrongNumberOfGainsIsAnErrorAtTheInput) {
  Harness h;
  spec::StyleInput in{"user.style", {num(1), num(2)}, {"scene.sps", 7, 3, 7, 20}};
  h.scene.network.styles.push_back(style("st", 3, {in}));
  EXPECT_FALSE(h.build({{"user.style", 3}}));
  EXPECT_NE(h.errors().find("scene.sps:7:3: style 'st': input 'user.style' has 2 gains; expected 1 (scalar) or 3"),
            std::string::npos)
      << h.errors();
}

}  // namespace
}  // namespace sp::network::testing
