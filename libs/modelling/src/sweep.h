#pragma once
// Assembling a 4D boundary from pieces of the 3D surface: triangles swept between two copies
// ("layers") of the surface, and triangles coned to a point. Both keep neighbours conforming:
// a triangle × segment prism is cut into three tetrahedra by the surface's vertex order, so the
// two prisms on either side of an edge cut their shared quad along the same diagonal.
#include "surface_features.h"

#include <fourveo/mesh/tetmesh4.h>

namespace fourveo::modelling::detail {

/// Per surface vertex: its index in the 4D mesh for one layer.
using Layer = std::vector<Index>;

class SolidBuilder {
public:
    explicit SolidBuilder(const ClosedSurface &surface)
        : m_surface(surface) {}

    Index addVertex(const Vec4 &p);
    /// Adds a new cell; the tetrahedra added after it belong to it until the next one. A cap
    /// (a flat cell at one w) does not bend the vertex normals of the sides it meets.
    int addCell(bool cap = false);
    void setCell(int cell) { m_cell = cell; }

    /// Triangle t × the segment from layer `from` to layer `to`. `flip` reverses the winding of
    /// the product orientation (triangle counter-clockwise from outside, then from → to).
    /// Tetrahedra whose corners coincide (a vertex shared by both layers) are left out.
    void sweep(std::size_t t, const Layer &from, const Layer &to, bool flip);
    /// The tetrahedron (apex, a, b, c) for triangle t = (a, b, c) in `layer`; `flip` reverses it.
    void cone(Index apex, std::size_t t, const Layer &layer, bool flip);

    void addEdge(Index a, Index b) { m_mesh.addEdge(a, b); }
    void addPolyline(const std::vector<Index> &vertices) { m_mesh.addPolyline(vertices); }

    /// Adds the cells and the vertex normals (the sides' tetrahedron normals averaged, weighted
    /// by 3-volume; the caps' only where no side meets a vertex), checks the result (closed,
    /// oriented, outward, no degenerate tetrahedra) and moves it to `out`; otherwise returns
    /// false with a message naming `what`.
    bool finish(const std::string &what, TetMesh4 &out, std::string *error);

private:
    void addTet(Index a, Index b, Index c, Index d);

    const ClosedSurface &m_surface;
    TetMesh4 m_mesh;
    std::vector<std::vector<Index>> m_cells;
    std::vector<bool> m_capCell;
    int m_cell = -1;
};

} // namespace fourveo::modelling::detail
