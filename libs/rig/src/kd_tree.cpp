#include "kd_tree.h"

#include <algorithm>
#include <numeric>

namespace fourveo::rig::detail {

namespace {
constexpr std::uint32_t kLeafSize = 8;
}

KdTree4::KdTree4(std::span<const Vec4> points)
    : m_points(points)
    , m_order(points.size()) {
    std::iota(m_order.begin(), m_order.end(), 0u);
    if (!points.empty())
        build(0, static_cast<std::uint32_t>(points.size()));
}

std::int32_t KdTree4::build(std::uint32_t begin, std::uint32_t end) {
    const auto index = static_cast<std::int32_t>(m_nodes.size());
    m_nodes.push_back({begin, end, -1, -1, -1, 0.0});
    if (end - begin <= kLeafSize)
        return index;
    Vec4 lo = Vec4::Constant(std::numeric_limits<double>::infinity());
    Vec4 hi = -lo;
    for (std::uint32_t i = begin; i < end; ++i) {
        lo = lo.cwiseMin(m_points[m_order[i]]);
        hi = hi.cwiseMax(m_points[m_order[i]]);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    if (!(hi[axis] > lo[axis]))
        return index; // all points equal: one leaf
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(
        m_order.begin() + begin, m_order.begin() + mid, m_order.begin() + end,
        [&](std::uint32_t a, std::uint32_t b) { return m_points[a][axis] < m_points[b][axis]; });
    const double split = m_points[m_order[mid]][axis];
    const std::int32_t left = build(begin, mid);
    const std::int32_t right = build(mid, end);
    Node &node = m_nodes[static_cast<std::size_t>(index)];
    node.axis = axis;
    node.split = split;
    node.left = left;
    node.right = right;
    return index;
}

void KdTree4::search(std::int32_t nodeIndex, const Vec4 &q, double &bestD2,
                     std::uint32_t &best) const {
    const Node &node = m_nodes[static_cast<std::size_t>(nodeIndex)];
    if (node.axis < 0) {
        for (std::uint32_t i = node.begin; i < node.end; ++i) {
            const std::uint32_t p = m_order[i];
            const double d2 = (m_points[p] - q).squaredNorm();
            if (d2 < bestD2 || (d2 == bestD2 && p < best)) {
                bestD2 = d2;
                best = p;
            }
        }
        return;
    }
    // Left holds coordinates ≤ split, right ≥ split: the near side first, then the far side
    // when the splitting plane is not farther than the best so far.
    const double delta = q[node.axis] - node.split;
    const std::int32_t nearChild = delta <= 0.0 ? node.left : node.right;
    const std::int32_t farChild = delta <= 0.0 ? node.right : node.left;
    search(nearChild, q, bestD2, best);
    if (delta * delta <= bestD2)
        search(farChild, q, bestD2, best);
}

std::uint32_t KdTree4::nearest(const Vec4 &q) const {
    double bestD2 = std::numeric_limits<double>::infinity();
    std::uint32_t best = std::numeric_limits<std::uint32_t>::max();
    search(0, q, bestD2, best);
    return best;
}

} // namespace fourveo::rig::detail
