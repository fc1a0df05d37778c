// The support polygon (CGAL convex hull) and the signed distance to its boundary.
#include "engine/sensors/support_polygon.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sp::sensors {
namespace {

TEST(SupportPolygon, HullOfTwoFeetIsTheOuterRectangle) {
  // Two 0.24 x 0.09 m soles side by side, 0.2 m apart, plus an interior point.
  std::vector<Point2> pts;
  for (double y0 : {-0.1, 0.1})
    for (double x : {-0.05, 0.19})
      for (double dy : {-0.045, 0.045}) pts.push_back({x, y0 + dy});
  pts.push_back({0.0, 0.0});
  const auto hull = support_polygon(pts);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(polygon_area(hull), 0.24 * 0.29, 1e-12);
  EXPECT_NEAR(signed_distance(hull, {0.0, 0.0}), 0.05, 1e-12);     // nearest: the heel edge
  EXPECT_NEAR(signed_distance(hull, {-0.15, 0.0}), -0.10, 1e-12);  // behind the heels
  EXPECT_NEAR(signed_distance(hull, {0.19, 0.145}), 0.0, 1e-12);   // on a corner
}

TEST(SupportPolygon, DegenerateHulls) {
  EXPECT_EQ(signed_distance({}, {0, 0}), -INFINITY);
  EXPECT_NEAR(signed_distance(support_polygon({{1, 1}}), {1, 2}), -1.0, 1e-12);
  const auto seg = support_polygon({{0, 0}, {1, 0}});
  EXPECT_NEAR(signed_distance(seg, {0.5, 0.0}), 0.0, 1e-12);
  EXPECT_NEAR(signed_distance(seg, {0.5, 0.3}), -0.3, 1e-12);
  EXPECT_EQ(polygon_area(seg), 0.0);
}

}  // namespace
}  // namespace sp::sensors
