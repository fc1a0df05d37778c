// `wrap` means the same when the checker folds a constant and when the engine evaluates it.
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/load.h"
#include "engine/expr/expr.h"

namespace sp {
namespace {

TEST(Wrap, FoldedAndEvaluatedAgree) {
  for (double x : {-7.0, -3.2, -1.0, 0.0, 1.0, 3.1, 3.2, 6.5, 100.0}) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "param v = wrap(%.17g)\nexperiment e { duration = 1 s }\n", x);
    dsl::LoadResult r = dsl::load_scene_text(buf, "wrap.sps");
    ASSERT_TRUE(r.ok()) << r.rendered();
    const double folded = std::stod(r.scene->parameters.at("v"));
    const double evaluated = expr::wrap_angle(x);
    EXPECT_NEAR(folded, evaluated, 1e-9) << "x = " << x;
    EXPECT_GE(evaluated, -M_PI);
    EXPECT_LT(evaluated, M_PI);
  }
}

}  // namespace
}  // namespace sp
