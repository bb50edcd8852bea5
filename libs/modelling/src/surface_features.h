#pragma once
// What the operators carry from the 3D surface into 4D: its sharp edges, the corners where they
// meet, and the smooth regions that become the sides' cells.
#include <fourveo/modelling/operators.h>

namespace fourveo::modelling::detail {

struct SurfaceFeatures {
    std::vector<Vec3> faceNormals;                ///< unit, outward
    std::vector<std::array<Index, 2>> sharpEdges; ///< dihedral angle above the threshold
    /// Every edge that is not flat (dihedral angle above 1°): the sharp ones, and on a curved
    /// surface its whole net. Where the surface is a cap's rim (a ridge of the 4D solid) these
    /// draw it; the flat diagonals of a planar face are left out.
    std::vector<std::array<Index, 2>> rimEdges;
    std::vector<int> region; ///< per triangle: its smooth region
    int regionCount = 0;
    std::vector<bool> corner; ///< per vertex: three or more sharp edges meet there
};

SurfaceFeatures analyseSurface(const ClosedSurface &surface, double sharpDegrees = 30.0);

} // namespace fourveo::modelling::detail
