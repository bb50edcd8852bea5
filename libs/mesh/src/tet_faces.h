#pragma once
// Private: matching the triangle faces of a tetrahedral boundary mesh, shared by validation and
// repair. Faces are grouped by their smallest vertex with a counting sort and then sorted inside
// each (small) group, which is linear in practice and avoids any node-based map.
#include <fourveo/mesh/tetmesh4.h>

#include <cstdint>
#include <vector>

namespace fourveo::detail {

/// A face as seen from one tetrahedron: the tetrahedron index in the upper 31 bits and, in bit 0,
/// the parity of its induced boundary orientation relative to the sorted vertex triple. Two
/// tetrahedra that agree on orientation see their shared face with different parities.
using FaceUse = std::uint32_t;
inline std::uint32_t faceUseTet(FaceUse u) {
    return u >> 1;
}
inline std::uint32_t faceUseParity(FaceUse u) {
    return u & 1u;
}

struct FaceMatch {
    std::size_t boundaryFaces = 0;    ///< used by one tetrahedron
    std::size_t nonManifoldFaces = 0; ///< used by three or more
    std::size_t misorientedFaces = 0; ///< pairs with equal parity, unbalanced non-manifold faces
    std::size_t faceCount = 0;        ///< distinct faces
    /// Faces used by exactly two tetrahedra (only filled when asked for).
    std::vector<std::array<FaceUse, 2>> pairs;
};

/// Matches the faces of every tetrahedron whose `skip` entry is 0 (skip may be empty: use all).
/// Tetrahedra must have valid, pairwise distinct indices unless skipped.
FaceMatch matchFaces(const TetMesh4 &mesh, const std::vector<std::uint8_t> &skip, bool wantPairs);

/// Per tetrahedron: 0 usable, 1 invalid indices, 2 degenerate (repeated vertices, or 3-volume
/// below tolerance·longestEdge³). Sums the 4-volume of the usable ones into *volume if given.
std::vector<std::uint8_t> classifyTets(const TetMesh4 &mesh, double tolerance, double *volume);

} // namespace fourveo::detail
