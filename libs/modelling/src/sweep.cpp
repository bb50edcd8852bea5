#include "sweep.h"

#include "text.h"

#include <fourveo/mesh/validate.h>

#include <algorithm>
#include <utility>

namespace fourveo::modelling::detail {

Index SolidBuilder::addVertex(const Vec4 &p) {
    m_mesh.positions.push_back(p);
    return Index(m_mesh.positions.size() - 1);
}

int SolidBuilder::addCell(bool cap) {
    m_cells.emplace_back();
    m_capCell.push_back(cap);
    m_cell = int(m_cells.size()) - 1;
    return m_cell;
}

void SolidBuilder::addTet(Index a, Index b, Index c, Index d) {
    if (a == b || a == c || a == d || b == c || b == d || c == d)
        return; // a collapsed corner: this part of the prism has no volume
    if (m_cell >= 0)
        m_cells[m_cell].push_back(Index(m_mesh.tets.size()));
    m_mesh.tets.push_back({a, b, c, d});
}

void SolidBuilder::sweep(std::size_t t, const Layer &from, const Layer &to, bool flip) {
    // Sort the corners by surface index: p < q < r. Sorting by an odd permutation reverses the
    // triangle's orientation, which the winding then undoes.
    std::array<Index, 3> v = m_surface.triangles[t];
    bool odd = false;
    for (int pass = 0; pass < 2; ++pass)
        for (int i = 0; i + 1 < 3 - pass; ++i)
            if (v[i] > v[i + 1]) {
                std::swap(v[i], v[i + 1]);
                odd = !odd;
            }
    const Index p0 = from[v[0]], q0 = from[v[1]], r0 = from[v[2]];
    const Index p1 = to[v[0]], q1 = to[v[1]], r1 = to[v[2]];
    // The staircase split: each quad (edge × segment) is cut from the lower-numbered corner's
    // `from` copy to the higher-numbered corner's `to` copy, whatever triangle it belongs to.
    // In the product orientation (p, q, r counter-clockwise, then from → to) the three
    // tetrahedra below are positive.
    const std::array<std::array<Index, 4>, 3> tets{
        {{p0, q0, r0, r1}, {p0, q0, r1, q1}, {p0, p1, q1, r1}}};
    for (const auto &k : tets) {
        if (odd != flip)
            addTet(k[0], k[1], k[3], k[2]);
        else
            addTet(k[0], k[1], k[2], k[3]);
    }
}

void SolidBuilder::cone(Index apex, std::size_t t, const Layer &layer, bool flip) {
    const auto &tri = m_surface.triangles[t];
    if (flip)
        addTet(apex, layer[tri[0]], layer[tri[2]], layer[tri[1]]);
    else
        addTet(apex, layer[tri[0]], layer[tri[1]], layer[tri[2]]);
}

bool SolidBuilder::finish(const std::string &what, TetMesh4 &out, std::string *error) {
    for (const auto &cell : m_cells)
        if (!cell.empty())
            m_mesh.addCell(cell);
    // Vertex normals, so slices of a smooth input shade smoothly (the slicer keeps creases flat).
    const std::size_t n = m_mesh.positions.size();
    std::vector<Vec4> side(n, Vec4::Zero()), cap(n, Vec4::Zero());
    for (std::size_t c = 0; c < m_cells.size(); ++c)
        for (Index t : m_cells[c]) {
            const Vec4 normal = m_mesh.tetNormal(t);
            for (Index v : m_mesh.tets[t])
                (m_capCell[c] ? cap : side)[v] += normal;
        }
    m_mesh.normals.resize(n);
    for (std::size_t v = 0; v < n; ++v) {
        const Vec4 &sum = side[v].squaredNorm() > 0.0 ? side[v] : cap[v];
        m_mesh.normals[v] = sum.squaredNorm() > 0.0 ? sum.normalized() : Vec4(0, 0, 0, 1);
    }
    // Guard: never hand out a mesh that is not a valid solid.
    const MeshReport report = validateMesh(m_mesh);
    if (!report.valid()) {
        std::string why;
        if (!report.closed)
            why = std::to_string(report.boundaryFaces + report.nonManifoldFaces) +
                  " faces are not shared by exactly two tetrahedra";
        else if (!report.oriented)
            why = std::to_string(report.misorientedFaces) + " faces are misoriented";
        else if (report.degenerateTets)
            why = std::to_string(report.degenerateTets) + " tetrahedra are flat";
        else
            why = "its 4-volume is " + number(report.volume);
        return fail(error, what + " did not give a valid solid (" + why +
                               "); the input may intersect itself or be too thin");
    }
    out = std::move(m_mesh);
    return true;
}

} // namespace fourveo::modelling::detail
