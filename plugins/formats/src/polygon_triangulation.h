#pragma once
// Triangulation of one OBJ polygon, which may be concave.
#include <fourveo/math/types.h>

#include <array>
#include <vector>

namespace fourveo::formats {

/// Splits the polygon with these corners (in order, roughly planar) into corners.size() − 2
/// triangles of corner indices, wound like the polygon. Ear clipping in the polygon's best-fit
/// plane; a degenerate or self-intersecting polygon falls back to a fan where clipping stalls.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec3> &corners);

} // namespace fourveo::formats
