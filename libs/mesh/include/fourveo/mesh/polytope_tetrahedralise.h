#pragma once
// Tetrahedralising a 4-polytope given as vertices, polygonal faces and polyhedral cells into a
// closed, outward TetMesh4: the one tetrahedraliser of the 4OFF importer (the content of a 4OFF
// file) and of the generators of flat-celled polytopes (simplex, 16-, 24-, 120- and 600-cell,
// duoprisms, prisms). Faces and cells may be nonconvex, so a file's polytope need not be.
#include <fourveo/mesh/tetmesh4.h>

#include <cstddef>
#include <string>
#include <vector>

namespace fourveo {

struct Polytope4 {
    std::vector<Vec4> vertices;
    /// Planar polygons as vertex loops (either direction).
    std::vector<std::vector<Index>> faces;
    /// Each cell as the indices of its faces.
    std::vector<std::vector<Index>> cells;
    /// Empty, or the source line of each face / cell, for messages.
    std::vector<std::size_t> faceLines;
    std::vector<std::size_t> cellLines;
};

/// Builds the boundary of `polytope`:
/// - each face is triangulated once (fanned from its lowest-index vertex when that vertex sees
///   the whole face, as in every convex face, else ear-clipped in its plane, else fanned from
///   the first corner that sees the whole face), and both cells on a face use those triangles,
///   so the mesh is conforming;
/// - each cell is coned to its face triangles from its lowest-index vertex (a pulling
///   triangulation, no added vertex) when every cone has positive 3-volume, else from its volume
///   centroid or its vertex centroid (an added vertex) when the cell is star-shaped from it;
/// - tetrahedra are oriented by propagation across shared triangles (neighbours induce opposite
///   orientations), then each connected component is flipped if its 4-volume is negative.
/// Feature polylines are the unique face edges (two-vertex polylines, sorted); mesh cells are the
/// polytope's cells in order; the polytope's vertices keep their indices, added centres follow.
/// Returns false with "name:line: ..." naming the face or cell at fault (or "name: ..." without
/// line numbers) when a face is not planar or cannot be triangulated, a face does not belong to
/// exactly two cells, a cell is not closed, not flat or not star-shaped from any point tried, or
/// the boundary cannot be oriented consistently; `out` is then unchanged.
bool tetrahedralisePolytope(const Polytope4 &polytope, const std::string &name, TetMesh4 &out,
                            std::string *error);

} // namespace fourveo
