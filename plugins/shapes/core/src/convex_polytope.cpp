#include "convex_polytope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fourveo::shapes::detail {

namespace {

std::vector<Index> sortedCopy(std::vector<Index> v) {
    std::sort(v.begin(), v.end());
    return v;
}

} // namespace

Index addFace(Polytope4 &polytope, const std::vector<Index> &loop) {
    const std::vector<Index> key = sortedCopy(loop);
    for (std::size_t f = 0; f < polytope.faces.size(); ++f) {
        if (polytope.faces[f].size() == key.size() && sortedCopy(polytope.faces[f]) == key)
            return static_cast<Index>(f);
    }
    polytope.faces.push_back(loop);
    return static_cast<Index>(polytope.faces.size() - 1);
}

void addCell(Polytope4 &polytope, const std::vector<std::vector<Index>> &faceLoops) {
    std::vector<Index> cell;
    cell.reserve(faceLoops.size());
    for (const std::vector<Index> &loop : faceLoops)
        cell.push_back(addFace(polytope, loop));
    polytope.cells.push_back(std::move(cell));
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

TetMesh4 tetrahedralise(const Polytope4 &polytope, const char *generator) {
    TetMesh4 mesh;
    std::string error;
    if (!tetrahedralisePolytope(polytope, generator, mesh, &error))
        throw std::logic_error(error);
    return mesh;
}

} // namespace fourveo::shapes::detail
