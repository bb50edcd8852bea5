#pragma once
// Procedural 4D shapes (paper section 2.2: hypercube, hypersphere, hypercrystal) and the regular
// convex polytopes with simplicial or octahedral cells.
//
// Every generator returns a closed, outward TetMesh4 (docs/conventions.md winding) centred on the
// origin, tetrahedralised conformingly (a 2-face shared by two cells is split the same way on both
// sides), with the polytope's edges as feature polylines and each polytope cell's tetrahedra as a
// cell. Invalid arguments (non-finite or non-positive sizes, counts out of range) throw
// std::invalid_argument with a message naming the function and the argument.
#include <fourveo/mesh/tetmesh4.h>

namespace fourveo::shapes {

/// The tesseract [−size/2, size/2]⁴: 8 cubic cells of 6 tetrahedra each (48 tetrahedra,
/// 16 vertices), 32 two-vertex feature edges.
TetMesh4 makeHypercube(double size = 2.0);

/// Largest `segments` makeHypersphere accepts (48·64³ ≈ 12.6M tetrahedra).
constexpr int kMaxHypersphereSegments = 64;

/// A tessellated 3-sphere of the given radius: each cubic cell of a tesseract is split into
/// segments³ sub-cubes (equi-angular spacing) of 6 tetrahedra, and every vertex is pushed
/// radially onto the sphere, so the mesh is inscribed and its 4-volume approaches π²r⁴/2 from
/// below. 48·segments³ tetrahedra (segments = 28 gives about 1.05M). Unit radial vertex normals.
/// Feature polylines are the sub-cube grid lines (great-circle arcs of segments + 1 vertices);
/// cells are the sub-cubes. segments ∈ [1, kMaxHypersphereSegments].
TetMesh4 makeHypersphere(double radius = 1.0, int segments = 8);

/// The paper's hypercrystal: a regular dodecahedron with the given edge in xyz, extruded along w
/// over [−height/2, height/2]. Cells: 2 dodecahedra and 12 pentagonal prisms; 80 feature edges;
/// 4-volume (15 + 7√5)/4 · edge³ · height.
TetMesh4 makeHypercrystal(double edge = 1.0, double height = 1.0);

/// The regular 5-cell (4-simplex) with the given circumradius: 5 tetrahedral cells, 10 edges.
TetMesh4 makePentachoron(double circumradius = 1.0);

/// The 16-cell with vertices ±r·e_i: 16 tetrahedral cells, 24 edges, 4-volume (2/3)·r⁴.
TetMesh4 makeHexadecachoron(double circumradius = 1.0);

/// The 24-cell with vertices all permutations of (±1, ±1, 0, 0)·scale: 24 octahedral cells,
/// 96 edges, 4-volume 8·scale⁴.
TetMesh4 makeIcositetrachoron(double scale = 1.0);

/// Largest number of tesseracts makeHypercubeGrid builds (48 tetrahedra each: about 12.6M).
constexpr long long kMaxHypercubeGridCount = 1 << 18;

/// nx·ny·nz·nw separate tesseracts of edge `size`, centred spacing apart on a grid centred on
/// the origin (spacing ≥ size, so they do not overlap). Counts ≥ 1, product ≤
/// kMaxHypercubeGridCount. Useful for benchmarks.
TetMesh4 makeHypercubeGrid(int nx, int ny, int nz, int nw, double size = 1.0, double spacing = 2.0);

} // namespace fourveo::shapes
