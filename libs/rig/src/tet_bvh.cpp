#include "tet_bvh.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace fourveo::rig::detail {

namespace {

constexpr std::uint32_t kLeafSize = 4;
constexpr double kEnds = 1e-9;         // segment parameters this close to an end do not count
constexpr double kBarycentric = 1e-12; // a hit on a tetrahedron's border counts

// Slab test of the segment a + s·d, s in [0, 1], against the box [lo, hi].
bool segmentMeetsBox(const Vec4 &a, const Vec4 &d, const Vec4 &lo, const Vec4 &hi) {
    double s0 = 0.0, s1 = 1.0;
    for (int k = 0; k < 4; ++k) {
        if (std::abs(d[k]) < 1e-300) {
            if (a[k] < lo[k] || a[k] > hi[k])
                return false;
            continue;
        }
        double t0 = (lo[k] - a[k]) / d[k];
        double t1 = (hi[k] - a[k]) / d[k];
        if (t0 > t1)
            std::swap(t0, t1);
        s0 = std::max(s0, t0);
        s1 = std::min(s1, t1);
        if (s0 > s1)
            return false;
    }
    return true;
}

// Solves a + s·d = v0 + α e1 + β e2 + γ e3 for the segment parameter s and the barycentric
// coordinates; true for a hit inside the tetrahedron and strictly inside the segment.
bool segmentHitsTet(const Vec4 &a, const Vec4 &d, const Vec4 &v0, const Vec4 &v1, const Vec4 &v2,
                    const Vec4 &v3) {
    Mat4 m;
    m.col(0) = v1 - v0;
    m.col(1) = v2 - v0;
    m.col(2) = v3 - v0;
    m.col(3) = -d;
    const Eigen::PartialPivLU<Mat4> lu(m);
    const double det = lu.determinant();
    const double scale = m.col(0).norm() * m.col(1).norm() * m.col(2).norm() * d.norm();
    if (!(std::abs(det) > 1e-14 * scale))
        return false; // parallel to the tetrahedron's hyperplane (or degenerate): no crossing
    const Vec4 x = lu.solve(a - v0);
    const double s = x[3];
    if (!(s > kEnds && s < 1.0 - kEnds))
        return false;
    return x[0] >= -kBarycentric && x[1] >= -kBarycentric && x[2] >= -kBarycentric &&
           x[0] + x[1] + x[2] <= 1.0 + kBarycentric;
}

} // namespace

TetBvh::TetBvh(const TetMesh4 &mesh)
    : m_mesh(mesh)
    , m_order(mesh.tetCount()) {
    std::iota(m_order.begin(), m_order.end(), 0u);
    std::vector<Vec4> centroids(mesh.tetCount());
    for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
        Vec4 c = Vec4::Zero();
        for (Index v : mesh.tets[t])
            c += mesh.positions[v];
        centroids[t] = 0.25 * c;
    }
    if (!m_order.empty())
        build(0, static_cast<std::uint32_t>(m_order.size()), centroids);
}

std::int32_t TetBvh::build(std::uint32_t begin, std::uint32_t end, std::vector<Vec4> &centroids) {
    const auto index = static_cast<std::int32_t>(m_nodes.size());
    Node node;
    node.lo = Vec4::Constant(std::numeric_limits<double>::infinity());
    node.hi = -node.lo;
    Vec4 clo = node.lo, chi = node.hi;
    for (std::uint32_t i = begin; i < end; ++i) {
        for (Index v : m_mesh.tets[m_order[i]]) {
            node.lo = node.lo.cwiseMin(m_mesh.positions[v]);
            node.hi = node.hi.cwiseMax(m_mesh.positions[v]);
        }
        clo = clo.cwiseMin(centroids[m_order[i]]);
        chi = chi.cwiseMax(centroids[m_order[i]]);
    }
    node.begin = begin;
    node.end = end;
    m_nodes.push_back(node);
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    if (end - begin <= kLeafSize || !(chi[axis] > clo[axis]))
        return index;
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(
        m_order.begin() + begin, m_order.begin() + mid, m_order.begin() + end,
        [&](std::uint32_t x, std::uint32_t y) { return centroids[x][axis] < centroids[y][axis]; });
    const std::int32_t left = build(begin, mid, centroids);
    const std::int32_t right = build(mid, end, centroids);
    m_nodes[static_cast<std::size_t>(index)].left = left;
    m_nodes[static_cast<std::size_t>(index)].right = right;
    return index;
}

bool TetBvh::segmentHits(const Vec4 &a, const Vec4 &b, Index skipVertex) const {
    if (m_nodes.empty())
        return false;
    const Vec4 d = b - a;
    std::int32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node &node = m_nodes[static_cast<std::size_t>(stack[--top])];
        if (!segmentMeetsBox(a, d, node.lo, node.hi))
            continue;
        if (node.left < 0) {
            for (std::uint32_t i = node.begin; i < node.end; ++i) {
                const Tet &t = m_mesh.tets[m_order[i]];
                if (t[0] == skipVertex || t[1] == skipVertex || t[2] == skipVertex ||
                    t[3] == skipVertex)
                    continue;
                if (segmentHitsTet(a, d, m_mesh.positions[t[0]], m_mesh.positions[t[1]],
                                   m_mesh.positions[t[2]], m_mesh.positions[t[3]]))
                    return true;
            }
            continue;
        }
        stack[top++] = node.left;
        stack[top++] = node.right;
    }
    return false;
}

} // namespace fourveo::rig::detail
