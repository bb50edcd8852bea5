#pragma once
// Tetrahedralising a convex 4-polytope given by its vertices, polygonal 2-faces and 3-cells.
// Shared by every generator of a flat-celled convex polytope (simplex, 16-cell, 24-cell, prisms,
// and later the 120-cell, the 600-cell and duoprisms).
#include <fourveo/mesh/tetmesh4.h>

#include <vector>

namespace fourveo::shapes::detail {

struct ConvexPolytope {
    std::vector<Vec4> vertices;
    /// Planar convex polygons as vertex loops (either direction).
    std::vector<std::vector<Index>> faces;
    /// Each cell as the indices of its faces.
    std::vector<std::vector<Index>> cells;

    /// Adds the face `loop` unless a face with the same vertices exists; returns its index.
    Index addFace(const std::vector<Index> &loop);
    /// Adds a cell bounded by `faceLoops` (each added through addFace).
    void addCell(const std::vector<std::vector<Index>> &faceLoops);
};

/// Orders the vertices of a planar convex polygon into a loop around their centroid.
std::vector<Index> orderedLoop(const std::vector<Vec4> &vertices, std::vector<Index> polygon);

/// The triangles of a simplicial polyhedron among `cellVertices`: every triple of vertices whose
/// three pairwise distances equal `edge` (to a relative 1e-9). Right for tetrahedra, octahedra
/// and icosahedra, whose edge-length triangles are exactly their faces.
std::vector<std::vector<Index>> equilateralTriangles(const std::vector<Vec4> &vertices,
                                                     const std::vector<Index> &cellVertices,
                                                     double edge);

/// The boundary as a closed, outward TetMesh4 without added vertices. Each face is fanned from
/// its lowest-index vertex, so both cells on a face split it the same way (conforming); each cell
/// is coned from its lowest-index vertex to the face triangles not containing it (a pulling
/// triangulation, valid for convex cells). Tetrahedra are wound outward relative to the vertex
/// centroid, which lies inside a convex polytope. Feature polylines are the face edges, each once;
/// mesh cells are the polytope's cells.
TetMesh4 tetrahedraliseConvexPolytope(const ConvexPolytope &polytope);

} // namespace fourveo::shapes::detail
