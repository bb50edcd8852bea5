#pragma once
// A static kd-tree over 4D points for nearest-neighbour queries (mirroring weights). Built once in
// O(n log n) by median splits on the widest axis; a query visits O(log n) nodes on well spread
// points. Ties in distance go to the lower point index, so queries are deterministic.
#include <fourveo/math/types.h>

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace fourveo::rig::detail {

class KdTree4 {
public:
    explicit KdTree4(std::span<const Vec4> points);
    /// Index of the point nearest to q (the lowest index among equally near ones); the tree must
    /// hold at least one point.
    std::uint32_t nearest(const Vec4 &q) const;

private:
    struct Node {
        std::uint32_t begin = 0, end = 0; ///< range of m_order in this subtree
        std::int32_t left = -1, right = -1;
        int axis = -1; ///< −1 for a leaf
        double split = 0.0;
    };
    std::int32_t build(std::uint32_t begin, std::uint32_t end);
    void search(std::int32_t node, const Vec4 &q, double &bestD2, std::uint32_t &best) const;

    std::span<const Vec4> m_points;
    std::vector<std::uint32_t> m_order;
    std::vector<Node> m_nodes;
};

} // namespace fourveo::rig::detail
