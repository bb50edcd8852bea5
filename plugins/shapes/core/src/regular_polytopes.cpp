// The regular 5-cell, 16-cell and 24-cell, built as vertex sets plus the vertex sets of their
// cells; the faces follow from the edge length because every cell is a tetrahedron or an
// octahedron.
#include "arguments.h"
#include "convex_polytope.h"

#include <fourveo/shapes/shapes.h>

#include <cmath>

namespace fourveo::shapes {

namespace {

// A polytope whose cells are simplicial polyhedra with edge length `edge`, each given by its
// vertex indices.
TetMesh4 simplicialCellPolytope(std::vector<Vec4> vertices,
                                const std::vector<std::vector<Index>> &cellVertexSets, double edge,
                                const char *generator) {
    Polytope4 polytope;
    polytope.vertices = std::move(vertices);
    for (const std::vector<Index> &cell : cellVertexSets)
        detail::addCell(polytope, detail::equilateralTriangles(polytope.vertices, cell, edge));
    return detail::tetrahedralise(polytope, generator);
}

} // namespace

TetMesh4 makePentachoron(double circumradius) {
    detail::requirePositive("makePentachoron", "circumradius", circumradius);
    // e1..e4 and c·(1, 1, 1, 1) with c = (1 − √5)/4 are pairwise √2 apart; centre them and scale
    // to the circumradius.
    const double c = (1.0 - std::sqrt(5.0)) / 4.0;
    std::vector<Vec4> vertices{Vec4::Unit(0), Vec4::Unit(1), Vec4::Unit(2), Vec4::Unit(3),
                               Vec4::Constant(c)};
    Vec4 centroid = Vec4::Zero();
    for (const Vec4 &v : vertices)
        centroid += v / 5.0;
    const double scale = circumradius / (vertices[0] - centroid).norm();
    for (Vec4 &v : vertices)
        v = (v - centroid) * scale;

    std::vector<std::vector<Index>> cells;
    for (Index omitted = 0; omitted < 5; ++omitted) {
        std::vector<Index> cell;
        for (Index v = 0; v < 5; ++v) {
            if (v != omitted)
                cell.push_back(v);
        }
        cells.push_back(cell);
    }
    return simplicialCellPolytope(std::move(vertices), cells, std::sqrt(2.0) * scale,
                                  "makePentachoron");
}

TetMesh4 makeHexadecachoron(double circumradius) {
    detail::requirePositive("makeHexadecachoron", "circumradius", circumradius);
    // Vertex 2i is +r·e_i, 2i + 1 is −r·e_i; a cell picks one sign per axis.
    std::vector<Vec4> vertices;
    for (int axis = 0; axis < 4; ++axis) {
        vertices.push_back(circumradius * Vec4::Unit(axis));
        vertices.push_back(-circumradius * Vec4::Unit(axis));
    }
    std::vector<std::vector<Index>> cells;
    for (Index signs = 0; signs < 16; ++signs) {
        std::vector<Index> cell;
        for (Index axis = 0; axis < 4; ++axis)
            cell.push_back(2 * axis + ((signs >> axis) & 1));
        cells.push_back(cell);
    }
    return simplicialCellPolytope(std::move(vertices), cells, std::sqrt(2.0) * circumradius,
                                  "makeHexadecachoron");
}

TetMesh4 makeIcositetrachoron(double scale) {
    detail::requirePositive("makeIcositetrachoron", "scale", scale);
    // Integer vertices: all permutations of (±1, ±1, 0, 0).
    std::vector<Vec4> lattice;
    for (int i = 0; i < 4; ++i) {
        for (int j = i + 1; j < 4; ++j) {
            for (int si : {-1, 1}) {
                for (int sj : {-1, 1}) {
                    Vec4 v = Vec4::Zero();
                    v[i] = si;
                    v[j] = sj;
                    lattice.push_back(v);
                }
            }
        }
    }
    // The 24 octahedral cells lie on the hyperplanes n·x = 1 for n = ±e_i (8) and
    // n = (±1, ±1, ±1, ±1)/2 (16); a cell is the 6 vertices on its hyperplane (exact in integers).
    std::vector<Vec4> normals;
    for (int axis = 0; axis < 4; ++axis) {
        normals.push_back(Vec4::Unit(axis));
        normals.push_back(-Vec4::Unit(axis));
    }
    for (int signs = 0; signs < 16; ++signs) {
        Vec4 n;
        for (int axis = 0; axis < 4; ++axis)
            n[axis] = ((signs >> axis) & 1) ? -0.5 : 0.5;
        normals.push_back(n);
    }
    std::vector<std::vector<Index>> cells;
    for (const Vec4 &n : normals) {
        std::vector<Index> cell;
        for (std::size_t v = 0; v < lattice.size(); ++v) {
            if (n.dot(lattice[v]) == 1.0)
                cell.push_back(static_cast<Index>(v));
        }
        cells.push_back(cell);
    }
    for (Vec4 &v : lattice)
        v *= scale;
    return simplicialCellPolytope(std::move(lattice), cells, std::sqrt(2.0) * scale,
                                  "makeIcositetrachoron");
}

} // namespace fourveo::shapes
