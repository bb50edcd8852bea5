#pragma once
// Private: the reusable buffers of one slice (kept in the PreparedMesh between calls).
#include <fourveo/mesh/tetmesh4.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace fourveo::detail {

/// A growable array of trivially copyable values that never initialises what it hands out:
/// the slicer writes every element it reserves.
template <typename T>
class PodBuffer {
public:
    T *data() { return m_data.get(); }
    const T *data() const { return m_data.get(); }
    std::size_t size() const { return m_size; }
    void clear() { m_size = 0; }
    /// Room for n more elements after size(); returns where they go (size() is unchanged).
    T *reserveMore(std::size_t n) {
        if (m_size + n > m_capacity) {
            const std::size_t capacity = std::max(m_size + n, 2 * m_capacity);
            std::unique_ptr<T[]> grown(new T[capacity]);
            if (m_size)
                std::memcpy(grown.get(), m_data.get(), m_size * sizeof(T));
            m_data = std::move(grown);
            m_capacity = capacity;
        }
        return m_data.get() + m_size;
    }
    void commit(std::size_t n) { m_size += n; }

private:
    std::unique_ptr<T[]> m_data;
    std::size_t m_size = 0, m_capacity = 0;
};

using Point3 = std::array<double, 3>;

/// A cut exactly at a mesh vertex (the tie rule puts a vertex with w = W above): every cut edge
/// ending there gives the vertex itself, so these outputs are keyed by the mesh vertex. Of all
/// chunks that meet the vertex, the first (smallest index) makes its output vertex.
struct AtVertex {
    Index vertex = 0;      ///< mesh vertex
    std::uint32_t won = 0; ///< 1 when this chunk makes the output vertex
    Point3 position{};     ///< its view x, y, z
};

/// One thread's buffers: tables for the chunk it is cutting, and everything it produced so far
/// in this slice (its "arena"), in chunk-relative form until the final copy.
struct SliceWorkspace {
    // Chunk-local tables, sized for the largest chunk.
    std::vector<Vec4> view;                 ///< view position per local vertex
    std::vector<std::uint8_t> up;           ///< 1 when view w ≥ W (the tie rule)
    std::vector<std::uint8_t> onPlane;      ///< 1 when view w is W within snapTolerance
    std::vector<std::uint32_t> edgeStamp;   ///< per local edge: stamp of the chunk that saw it cut
    std::vector<std::uint16_t> edgeSlot;    ///< per local edge: its index in the cut list
    std::vector<std::uint32_t> vertexStamp; ///< per local vertex: stamp of the chunk that cut at it
    std::vector<std::uint32_t> vertexSlot;  ///< per local vertex: its index in the atVertex list
    std::vector<std::uint16_t> cutEdges;    ///< the chunk's cut (local) edges, by first appearance
    std::vector<Point3> cutPos;             ///< their view x, y, z
    std::vector<std::uint8_t> cutNearVertex; ///< 1 when the cut point is at or near an endpoint
    std::vector<std::uint32_t> cutTets; ///< local tetrahedron << 5 | in a sliver block << 4 | case
    std::vector<std::array<std::uint16_t, 4>> corners; ///< per cut tetrahedron: cut-list indices
    std::uint32_t stamp = 0;
    // Pass-2 table: cut-list index → output vertex / normal.
    std::vector<Index> vertexOf, normalOf;

    std::vector<Index> mine; ///< the active chunks (indices into SliceScratch::active) it cut

    // Arena.
    PodBuffer<Point3> positions, texcoords, smoothNormals, flatNormals;
    PodBuffer<std::uint32_t> codes;       ///< per cut edge: owned rank, or kForeign | foreign slot
    PodBuffer<std::uint32_t> normalCodes; ///< per cut edge: smooth owned / smooth foreign / flat
    PodBuffer<std::array<std::uint16_t, 3>> triangles; ///< cut-list indices
    PodBuffer<std::uint32_t> triangleFlat; ///< flat normal index << 3 | corners using it
    PodBuffer<AtVertex> atVertex;

    void clearArena() {
        positions.clear();
        texcoords.clear();
        smoothNormals.clear();
        flatNormals.clear();
        codes.clear();
        normalCodes.clear();
        triangles.clear();
        triangleFlat.clear();
        atVertex.clear();
    }
};

/// What one chunk produced: ranges in its workspace's arena, and its place in the output.
struct ChunkSliceResult {
    std::uint32_t workspace = 0;
    std::uint32_t position0 = 0, positionCount = 0; ///< owned cut edges
    std::uint32_t code0 = 0, codeCount = 0;         ///< all cut edges
    std::uint32_t triangle0 = 0, triangleCount = 0;
    std::uint32_t smooth0 = 0, smoothCount = 0;
    std::uint32_t flat0 = 0, flatCount = 0;
    std::uint32_t atVertex0 = 0, atVertexCount = 0, wonCount = 0;
    std::uint32_t dropped = 0; ///< zero-area triangles left out
    Index triangleBase = 0;    ///< first output triangle
};

struct SliceScratch {
    /// Per owned cut edge: its rank among the outputs of its chunk (written by the owner).
    std::unique_ptr<std::uint32_t[]> edgeRank;
    std::unique_ptr<std::uint32_t[]> smoothRank; ///< the same for smooth normals
    std::size_t edgeCapacity = 0;
    std::vector<Index> vertexBase;   ///< per chunk: first output vertex (active chunks only)
    std::vector<Index> normalBase;   ///< per chunk: first output normal (active chunks only)
    std::vector<Index> atVertexBase; ///< per chunk: first output vertex it makes at a mesh vertex
    std::vector<Index> atNormalBase; ///< per chunk: the same for their smooth normals
    /// Per mesh vertex: which chunk makes the output vertex for cuts at it, as
    /// stamp << 32 | (0xffffffff − chunk), so that the largest value is this slice's first chunk.
    std::unique_ptr<std::atomic<std::uint64_t>[]> vertexClaim;
    std::unique_ptr<std::uint32_t[]> vertexRank; ///< rank among the winner's vertex outputs
    std::size_t vertexCapacity = 0;
    std::uint32_t stamp = 0;               ///< this slice, for vertexClaim
    std::vector<Index> active;             ///< chunks whose box meets the hyperplane, in order
    std::vector<ChunkSliceResult> results; ///< per active chunk
    std::vector<std::atomic<std::uint8_t>> copied; ///< per active chunk: taken for the copy
    std::vector<SliceWorkspace> workspaces;
};

} // namespace fourveo::detail
