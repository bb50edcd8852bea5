#pragma once
// Private: the reusable buffers of one slice (kept in the PreparedMesh between calls).
#include <fourveo/mesh/tetmesh4.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace fourveo::detail {

/// One thread's buffers: tables for the chunk it is cutting, and everything it produced so far
/// in this slice (its "arena"), in chunk-relative form until the final copy.
struct SliceWorkspace {
    // Chunk-local tables, sized for the largest chunk.
    std::vector<double> w;        ///< view w per local vertex
    std::vector<std::uint8_t> up; ///< 1 when view w ≥ W (the tie rule)
    std::vector<double> xyz;      ///< view x, y, z per local vertex
    std::vector<std::uint32_t> edgeStamp;
    std::vector<std::uint32_t> edgeCode;   ///< output vertex code of a cut local edge
    std::vector<std::uint32_t> normalCode; ///< normal code of a cut local edge
    std::vector<std::array<double, 3>> edgePos;
    std::uint32_t stamp = 0;
    std::vector<std::uint32_t> cut; ///< local tetrahedron << 4 | case, for the cut ones

    // Arena.
    std::vector<Vec3> positions, texcoords, smoothNormals, flatNormals;
    std::vector<std::array<std::uint32_t, 3>> triangles, triangleNormals;
    std::vector<std::array<Index, 2>> onPlane; ///< (owned rank, mesh vertex) of cuts at a vertex

    void clearArena() {
        positions.clear();
        texcoords.clear();
        smoothNormals.clear();
        flatNormals.clear();
        triangles.clear();
        triangleNormals.clear();
        onPlane.clear();
    }
};

/// What one chunk produced: ranges in its workspace's arena, and its place in the output.
struct ChunkSliceResult {
    std::uint32_t workspace = 0;
    std::uint32_t position0 = 0, positionCount = 0;
    std::uint32_t triangle0 = 0, triangleCount = 0;
    std::uint32_t smooth0 = 0, smoothCount = 0;
    std::uint32_t flat0 = 0, flatCount = 0;
    std::uint32_t onPlane0 = 0, onPlaneCount = 0;
    std::uint32_t dropped = 0; ///< zero-area triangles left out
    Index triangleBase = 0;    ///< first output triangle
};

struct SliceScratch {
    /// Per owned cut edge: its rank among the outputs of its chunk (written by the owner).
    std::unique_ptr<std::uint32_t[]> edgeRank;
    std::unique_ptr<std::uint32_t[]> smoothRank; ///< the same for smooth normals
    std::size_t edgeCapacity = 0;
    std::vector<Index> vertexBase;         ///< per chunk: first output vertex (active chunks only)
    std::vector<Index> normalBase;         ///< per chunk: first output normal (active chunks only)
    std::vector<Index> active;             ///< chunks whose box meets the hyperplane, in order
    std::vector<ChunkSliceResult> results; ///< per active chunk
    std::vector<SliceWorkspace> workspaces;
};

} // namespace fourveo::detail
