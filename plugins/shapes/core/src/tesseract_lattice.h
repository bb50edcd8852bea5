#pragma once
// The boundary of the tesseract [−1, 1]⁴ with each cubic cell cut into s³ sub-cubes, shared by
// the hypercube (s = 1), the hypercube grid and the hypersphere (projected onto the 3-sphere).
#include <fourveo/mesh/tetmesh4.h>

#include <vector>

namespace fourveo::shapes::detail {

/// Builds the subdivided tesseract boundary. `gridCoordinates` has s + 1 strictly increasing
/// entries from −1 to 1: the coordinate of lattice line i along every axis. Each sub-cube becomes
/// six tetrahedra along its main diagonal (Kuhn / Freudenthal), always in the global axis
/// directions, so two cells meeting at a square split it the same way. The tetrahedra are wound
/// outward, each sub-cube is a cell, and every lattice line lying on the boundary becomes a
/// polyline of s + 1 vertices. Vertices are stored in lexicographic lattice order.
TetMesh4 subdividedTesseractBoundary(const std::vector<double> &gridCoordinates);

} // namespace fourveo::shapes::detail
