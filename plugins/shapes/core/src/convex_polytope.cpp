#include "convex_polytope.h"

#include <fourveo/math/vector4.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <utility>

namespace fourveo::shapes::detail {

namespace {

std::vector<Index> sortedCopy(std::vector<Index> v) {
    std::sort(v.begin(), v.end());
    return v;
}

} // namespace

Index ConvexPolytope::addFace(const std::vector<Index> &loop) {
    const std::vector<Index> key = sortedCopy(loop);
    for (std::size_t f = 0; f < faces.size(); ++f) {
        if (faces[f].size() == key.size() && sortedCopy(faces[f]) == key)
            return static_cast<Index>(f);
    }
    faces.push_back(loop);
    return static_cast<Index>(faces.size() - 1);
}

void ConvexPolytope::addCell(const std::vector<std::vector<Index>> &faceLoops) {
    std::vector<Index> cell;
    cell.reserve(faceLoops.size());
    for (const std::vector<Index> &loop : faceLoops)
        cell.push_back(addFace(loop));
    cells.push_back(std::move(cell));
}

std::vector<Index> orderedLoop(const std::vector<Vec4> &vertices, std::vector<Index> polygon) {
    if (polygon.size() < 3)
        return polygon;
    Vec4 centroid = Vec4::Zero();
    for (Index v : polygon)
        centroid += vertices[v];
    centroid /= static_cast<double>(polygon.size());
    // An orthonormal frame (u, w) of the polygon's plane: u towards the first vertex, w from the
    // vertex furthest off the line through u (no vertex of a convex polygon is the centroid).
    const Vec4 u = (vertices[polygon[0]] - centroid).normalized();
    Vec4 w = Vec4::Zero();
    for (Index v : polygon) {
        const Vec4 d = vertices[v] - centroid;
        const Vec4 off = d - d.dot(u) * u;
        if (off.norm() > w.norm())
            w = off;
    }
    w.normalize();
    auto angle = [&](Index v) {
        const Vec4 d = vertices[v] - centroid;
        return std::atan2(d.dot(w), d.dot(u));
    };
    std::sort(polygon.begin(), polygon.end(),
              [&](Index a, Index b) { return angle(a) < angle(b); });
    return polygon;
}

std::vector<std::vector<Index>> equilateralTriangles(const std::vector<Vec4> &vertices,
                                                     const std::vector<Index> &cellVertices,
                                                     double edge) {
    auto adjacent = [&](Index a, Index b) {
        return std::abs((vertices[a] - vertices[b]).norm() - edge) <= 1e-9 * edge;
    };
    std::vector<std::vector<Index>> triangles;
    const std::size_t n = cellVertices.size();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
            if (!adjacent(cellVertices[i], cellVertices[j]))
                continue;
            for (std::size_t k = j + 1; k < n; ++k) {
                if (adjacent(cellVertices[i], cellVertices[k]) &&
                    adjacent(cellVertices[j], cellVertices[k]))
                    triangles.push_back({cellVertices[i], cellVertices[j], cellVertices[k]});
            }
        }
    }
    return triangles;
}

TetMesh4 tetrahedraliseConvexPolytope(const ConvexPolytope &polytope) {
    const std::size_t vertexCount = polytope.vertices.size();
    for (const std::vector<Index> &face : polytope.faces) {
        if (face.size() < 3)
            throw std::logic_error(
                "tetrahedraliseConvexPolytope: a face has fewer than 3 vertices");
        for (Index v : face) {
            if (v >= vertexCount)
                throw std::logic_error("tetrahedraliseConvexPolytope: face vertex out of range");
        }
    }

    TetMesh4 mesh;
    mesh.positions = polytope.vertices;
    Vec4 centre = Vec4::Zero();
    for (const Vec4 &p : polytope.vertices)
        centre += p;
    centre /= static_cast<double>(std::max<std::size_t>(vertexCount, 1));

    // Fan every face once from its lowest-index vertex; both of its cells reuse these triangles.
    std::vector<std::vector<std::array<Index, 3>>> faceTriangles(polytope.faces.size());
    for (std::size_t f = 0; f < polytope.faces.size(); ++f) {
        std::vector<Index> loop = polytope.faces[f];
        std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
        for (std::size_t i = 1; i + 1 < loop.size(); ++i)
            faceTriangles[f].push_back({loop[0], loop[i], loop[i + 1]});
    }

    for (const std::vector<Index> &cell : polytope.cells) {
        Index apex = std::numeric_limits<Index>::max();
        for (Index f : cell) {
            if (f >= polytope.faces.size())
                throw std::logic_error("tetrahedraliseConvexPolytope: cell face out of range");
            apex = std::min(apex,
                            *std::min_element(polytope.faces[f].begin(), polytope.faces[f].end()));
        }
        std::vector<Index> cellTets;
        for (Index f : cell) {
            const std::vector<Index> &loop = polytope.faces[f];
            if (std::find(loop.begin(), loop.end(), apex) != loop.end())
                continue;
            for (const std::array<Index, 3> &tri : faceTriangles[f]) {
                Tet tet{apex, tri[0], tri[1], tri[2]};
                const Vec4 &v0 = mesh.positions[tet[0]];
                const Vec4 n = cross4(mesh.positions[tet[1]] - v0, mesh.positions[tet[2]] - v0,
                                      mesh.positions[tet[3]] - v0);
                if (n.dot(v0 - centre) < 0.0)
                    std::swap(tet[2], tet[3]);
                cellTets.push_back(static_cast<Index>(mesh.tets.size()));
                mesh.tets.push_back(tet);
            }
        }
        mesh.addCell(cellTets);
    }

    std::set<std::pair<Index, Index>> edges;
    for (const std::vector<Index> &loop : polytope.faces) {
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const Index a = loop[i], b = loop[(i + 1) % loop.size()];
            edges.insert({std::min(a, b), std::max(a, b)});
        }
    }
    for (const auto &[a, b] : edges)
        mesh.addEdge(a, b);
    return mesh;
}

} // namespace fourveo::shapes::detail
