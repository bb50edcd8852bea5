#pragma once
// Building a convex 4-polytope from its vertices, polygonal 2-faces and 3-cells, for every
// generator of a flat-celled convex polytope (simplex, 16-cell, 24-cell, the 120-cell, the
// 600-cell, duoprisms, prisms); libs/mesh's tetrahedralisePolytope turns it into tetrahedra.
#include <fourveo/mesh/polytope_tetrahedralise.h>

#include <vector>

namespace fourveo::shapes::detail {

/// Adds the face `loop` to `polytope` unless a face with the same vertices exists; returns its
/// index.
Index addFace(Polytope4 &polytope, const std::vector<Index> &loop);
/// Adds a cell bounded by `faceLoops` (each added through addFace).
void addCell(Polytope4 &polytope, const std::vector<std::vector<Index>> &faceLoops);

/// Orders the vertices of a planar convex polygon into a loop around their centroid.
std::vector<Index> orderedLoop(const std::vector<Vec4> &vertices, std::vector<Index> polygon);

/// The triangles of a simplicial polyhedron among `cellVertices`: every triple of vertices whose
/// three pairwise distances equal `edge` (to a relative 1e-9). Right for tetrahedra, octahedra
/// and icosahedra, whose edge-length triangles are exactly their faces.
std::vector<std::vector<Index>> equilateralTriangles(const std::vector<Vec4> &vertices,
                                                     const std::vector<Index> &cellVertices,
                                                     double edge);

/// tetrahedralisePolytope of a polytope that `generator` built. For a convex polytope it fans each
/// face and cones each cell from its lowest-index vertex, so no vertex is added. The input is
/// right by construction, so a refusal is a bug: it is thrown as std::logic_error
/// ("generator: ..."), which the plugin's generator wrapper reports like a bad argument.
TetMesh4 tetrahedralise(const Polytope4 &polytope, const char *generator);

} // namespace fourveo::shapes::detail
