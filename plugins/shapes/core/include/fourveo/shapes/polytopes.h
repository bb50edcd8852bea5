#pragma once
// The flat-celled polytopes of issue 6: duoprisms, the 120-cell and the 600-cell (the hypercube
// grid is makeHypercubeGrid in shapes.h).
//
// Like every generator of shapes.h, each returns a closed, outward TetMesh4 (docs/conventions.md
// winding) centred on the origin, tetrahedralised conformingly (a 2-face shared by two cells is
// split the same way on both sides), with the polytope's edges as two-vertex feature polylines and
// each polytope cell's tetrahedra as one mesh cell. Invalid arguments throw std::invalid_argument
// with a message naming the function and the argument.
#include <fourveo/mesh/tetmesh4.h>

namespace fourveo::shapes {

/// Largest polygon side count makeDuoprism accepts (a 128-gon is within 0.04% of its circle's
/// area; beyond that the duocylinder is the better shape).
constexpr int kMaxDuoprismSides = 128;

/// The p,q-duoprism: the product of a regular p-gon of circumradius `radiusP` in the xy plane and
/// a regular q-gon of circumradius `radiusQ` in the zw plane, vertex (i, j) at
/// (rP·cos 2πi/p, rP·sin 2πi/p, rQ·cos 2πj/q, rQ·sin 2πj/q) with index i·q + j.
/// p·q vertices, 2·p·q edges, p·q squares + p q-gons + q p-gons, and p + q cells: p q-gonal prisms
/// and q p-gonal prisms (6pq − 6p − 6q tetrahedra). 4-volume A(p, rP)·A(q, rQ) with
/// A(n, r) = (n/2)·r²·sin(2π/n). p, q ∈ [3, kMaxDuoprismSides]; the 4,4-duoprism is a tesseract.
TetMesh4 makeDuoprism(int p = 3, int q = 4, double radiusP = 1.0, double radiusQ = 1.0);

/// The 600-cell with the standard vertices scaled to `circumradius` R: the 8 permutations of
/// (±1, 0, 0, 0), the 16 of (±1/2, ±1/2, ±1/2, ±1/2) and the 96 even permutations of
/// (±φ, ±1, ±1/φ, 0)/2, times R. Edge R/φ; 120 vertices, 720 edges, 1200 triangles and 600
/// tetrahedral cells (one tetrahedron each). 4-volume 25(2 + √5)/4 · edge⁴.
TetMesh4 make600Cell(double circumradius = 1.0);

/// The 120-cell with the standard 600 vertices scaled to `circumradius` R (the standard list,
/// circumradius √8, is the permutations of (0, 0, ±2, ±2), (±1, ±1, ±1, ±√5), (±φ⁻², ±φ, ±φ, ±φ)
/// and (±φ⁻¹, ±φ⁻¹, ±φ⁻¹, ±φ²) and the even permutations of (0, ±φ⁻², ±1, ±φ²),
/// (0, ±φ⁻¹, ±φ, ±√5) and (±φ⁻¹, ±1, ±φ, ±2), times R/√8). Edge R/(φ²√2); 600 vertices, 1200
/// edges, 720 pentagons and 120 dodecahedral cells of 27 tetrahedra. 4-volume
/// 15(105 + 47√5)/4 · edge⁴.
TetMesh4 make120Cell(double circumradius = 1.0);

} // namespace fourveo::shapes
