#pragma once
// What the operators carry from the 3D surface into 4D: its sharp edges, the corners where they
// meet, and the smooth regions that become the sides' cells.
#include <fourveo/modelling/operators.h>

namespace fourveo::modelling::detail {

struct SurfaceFeatures {
    std::vector<Vec3> faceNormals;                ///< unit, outward
    std::vector<std::array<Index, 2>> sharpEdges; ///< dihedral angle above the threshold
    std::vector<int> region;                      ///< per triangle: its smooth region
    int regionCount = 0;
    std::vector<bool> corner; ///< per vertex: three or more sharp edges meet there
};

SurfaceFeatures analyseSurface(const ClosedSurface &surface, double sharpDegrees = 30.0);

} // namespace fourveo::modelling::detail
