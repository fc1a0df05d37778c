#include "engine/sensors/support_polygon.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace sp::sensors {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

double distance_to_segment(const Point2& a, const Point2& b, const Point2& p) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  double s = len2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  return std::hypot(p[0] - a[0] - s * dx, p[1] - a[1] - s * dy);
}

}  // namespace

void support_polygon(const std::vector<Point2>& points, std::vector<Point2>& hull) {
  // Per thread, reused: the sensors call this every step.
  thread_local std::vector<Kernel::Point_2> in, out;
  in.clear();
  out.clear();
  for (const auto& p : points) in.emplace_back(p[0], p[1]);
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  hull.clear();
  for (const auto& p : out) hull.push_back({p.x(), p.y()});
}

std::vector<Point2> support_polygon(const std::vector<Point2>& points) {
  std::vector<Point2> hull;
  support_polygon(points, hull);
  return hull;
}

double polygon_area(const std::vector<Point2>& hull) {
  double twice = 0.0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Point2& a = hull[i];
    const Point2& b = hull[(i + 1) % hull.size()];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * twice;
}

double signed_distance(const std::vector<Point2>& hull, const Point2& p) {
  const size_t n = hull.size();
  if (n == 0) return -std::numeric_limits<double>::infinity();
  if (n == 1) return -std::hypot(p[0] - hull[0][0], p[1] - hull[0][1]);
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = n >= 3;
  for (size_t i = 0; i < n; ++i) {
    const Point2& a = hull[i];
    const Point2& b = hull[(i + 1) % n];
    nearest = std::min(nearest, distance_to_segment(a, b, p));
    // Counter-clockwise: inside means left of (or on) every edge.
    const double cross = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    if (cross < 0) inside = false;
  }
  return inside ? nearest : -nearest;
}

}  // namespace sp::sensors
