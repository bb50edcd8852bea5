#pragma once
// A point that sees every face of a closed surface from inside (the kernel of a star-shaped
// solid), so the solid can be coned from it into tetrahedra that do not overlap.
#include <fourveo/modelling/operators.h>

namespace fourveo::modelling::detail {

struct KernelPoint {
    Vec3 point = Vec3::Zero();
    /// The smallest distance from `point` to a face's plane, measured inward: > 0 when every
    /// face is seen from inside.
    double margin = 0.0;
};

/// The centroid when it sees every face with a fair margin; otherwise the point that maximises
/// the margin (a linear programme over the faces' inner half-spaces, by the simplex method).
/// `unitNormals` are the faces' outward unit normals.
KernelPoint starCentre(const ClosedSurface &surface, const std::vector<Vec3> &unitNormals);

} // namespace fourveo::modelling::detail
