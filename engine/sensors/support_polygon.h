// The support polygon: convex hull (CGAL) of the ground-contact points in contact,
// projected on the ground plane, and a point's signed distance to its boundary.
#pragma once

#include <array>
#include <vector>

namespace sp::sensors {

using Point2 = std::array<double, 2>;

/// Convex hull of `points`, counter-clockwise, without repeated or collinear vertices.
std::vector<Point2> support_polygon(const std::vector<Point2>& points);
/// The same into `hull` (its storage reused; no allocation once the buffers have grown).
void support_polygon(const std::vector<Point2>& points, std::vector<Point2>& hull);

/// Area of a counter-clockwise polygon (0 for fewer than three vertices) [m^2].
double polygon_area(const std::vector<Point2>& hull);

/// Signed distance from p to the polygon's boundary: positive inside, negative outside.
/// A hull of one or two vertices (a point or a segment) has no inside: the result is minus
/// the distance to it. An empty hull gives -infinity.
double signed_distance(const std::vector<Point2>& hull, const Point2& p);

}  // namespace sp::sensors
