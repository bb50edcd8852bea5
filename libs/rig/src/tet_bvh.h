#pragma once
// A bounding volume hierarchy over a mesh's tetrahedra for segment queries in 4D: does a segment
// cross the boundary? Axis-aligned 4D boxes, split at the median centroid of the widest axis,
// leaves of up to 4 tetrahedra. Queries are const and run from several threads at once.
#include <fourveo/mesh/tetmesh4.h>

#include <cstdint>
#include <vector>

namespace fourveo::rig::detail {

class TetBvh {
public:
    explicit TetBvh(const TetMesh4 &mesh);
    /// True when the segment a → b crosses a tetrahedron strictly inside its length (parameter
    /// in (1e-9, 1 − 1e-9)), skipping the tetrahedra that have `skipVertex` as a corner.
    bool segmentHits(const Vec4 &a, const Vec4 &b, Index skipVertex) const;

private:
    struct Node {
        Vec4 lo, hi;
        std::uint32_t begin = 0, end = 0; ///< range of m_order (leaves)
        std::int32_t left = -1, right = -1;
    };
    std::int32_t build(std::uint32_t begin, std::uint32_t end, std::vector<Vec4> &centroids);

    const TetMesh4 &m_mesh;
    std::vector<std::uint32_t> m_order;
    std::vector<Node> m_nodes;
};

} // namespace fourveo::rig::detail
