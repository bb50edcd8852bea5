#pragma once
// Triangulation of one polygon, which may be concave: an OBJ face, or a face of a 4-polytope
// in its plane (polytope_tetrahedralise.h).
#include <fourveo/math/types.h>

#include <array>
#include <vector>

namespace fourveo {

/// Splits the polygon with these corners (in order, roughly planar) into corners.size() − 2
/// triangles of corner indices, wound like the polygon. Ear clipping in the polygon's best-fit
/// plane; a degenerate or self-intersecting polygon falls back to a fan where clipping stalls.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec3> &corners);

} // namespace fourveo
