#pragma once
// Private layout of a PreparedMesh (see fourveo/mesh/prepared_mesh.h).
//
// Order: tetrahedra are sorted along the 4D Hilbert curve of their centroids; vertices and edges
// are numbered by first appearance in that tetrahedron order. Consecutive runs of kChunkTets
// tetrahedra form chunks. Because of the first-appearance numbering, the vertices and edges that
// first appear in a chunk are one contiguous range of ids: the chunk "owns" them. Everything else
// a chunk uses (vertices and edges first seen in an earlier chunk) is listed as "foreign".
// Inside a chunk, a tetrahedron refers to its vertices and edges by 16-bit local indices: owned
// ones first (id − begin), then the foreign ones in list order.
//
// Topology and geometry: the tables that follow from the tetrahedra alone (edges, local tables,
// foreign lists, the vertex order) are SharedArrays, so that a mesh with the same tetrahedra and
// other positions (a skinned pose, PreparedMesh::withPositions) shares them instead of rebuilding
// them; what depends on the positions (the reordered positions, the boxes, the sliver flags, the
// crease cosines) is each mesh's own.
#include <fourveo/mesh/tetmesh4.h>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace fourveo {

namespace detail {
struct ProjectionData;
void destroy(ProjectionData *data);
struct ScratchDeleter {
    void operator()(ProjectionData *p) const { destroy(p); }
};
} // namespace detail

/// A read-only array that copies share (a std::shared_ptr to one vector): the topology tables of
/// a prepared mesh, which withPositions hands on to every pose of it. Only the code that prepares
/// a mesh writes into it (edit()), before anything shares it.
template <typename T>
class SharedArray {
public:
    const T &operator[](std::size_t i) const { return (*m_values)[i]; }
    const T *data() const { return m_values->data(); }
    std::size_t size() const { return m_values->size(); }
    bool empty() const { return m_values->empty(); }
    auto begin() const { return m_values->cbegin(); }
    auto end() const { return m_values->cend(); }
    const std::vector<T> &values() const { return *m_values; }
    /// While preparing only: the vector to fill.
    std::vector<T> &edit() { return *m_values; }

private:
    std::shared_ptr<std::vector<T>> m_values = std::make_shared<std::vector<T>>();
};

/// Edge slots of a tetrahedron: slot s joins local vertices kEdgeSlot[s][0] < kEdgeSlot[s][1].
inline constexpr std::array<std::array<int, 2>, 6> kEdgeSlot = {
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// Tetrahedra per chunk: the unit of work and of the local vertex and edge tables. Large chunks
/// share more vertices and edges (fewer foreign ones); culling is finer, per block.
inline constexpr std::size_t kChunkTets = 1024;
/// Tetrahedra per block: each block has its own box, so a slice classifies only the blocks that
/// can meet the hyperplane.
inline constexpr std::size_t kBlockTets = 32;
static_assert(kChunkTets % kBlockTets == 0 && kChunkTets <= 4096, "local indices are 16-bit");

/// Below this ratio |cross4(e1, e2, e3)| / (longest edge)³ (0.71 for a regular tetrahedron) a
/// tetrahedron counts as a sliver.
inline constexpr double kSliverQuality = 1e-3;

/// A 4D bounding box: the exact smallest and largest coordinates of its points.
struct Box4 {
    std::array<double, 4> lo{};
    std::array<double, 4> hi{};
};

struct MeshChunk {
    Box4 box; ///< of every vertex the chunk uses
    Index tetBegin = 0, tetEnd = 0;
    Index vertexBegin = 0, vertexEnd = 0;               ///< owned vertices (global ids)
    Index edgeBegin = 0, edgeEnd = 0;                   ///< owned edges (global ids)
    Index foreignVertexBegin = 0, foreignVertexEnd = 0; ///< into foreignVertices
    Index foreignEdgeBegin = 0, foreignEdgeEnd = 0;     ///< into foreignEdges
    Index localEdgeBegin = 0; ///< into localEdgeEnds: this chunk's local edges, in local order

    Index ownedVertexCount() const { return vertexEnd - vertexBegin; }
    Index ownedEdgeCount() const { return edgeEnd - edgeBegin; }
    Index localVertexCount() const {
        return ownedVertexCount() + (foreignVertexEnd - foreignVertexBegin);
    }
    Index localEdgeCount() const { return ownedEdgeCount() + (foreignEdgeEnd - foreignEdgeBegin); }
};

struct PreparedMeshData {
    TetMesh4 mesh; ///< reordered
    /// The vertex of the input mesh that mesh() vertex v is (new → old): how withPositions puts
    /// the positions of a pose, given in the input's order, into mesh()'s.
    SharedArray<Index> sourceVertex;

    SharedArray<std::array<Index, 2>> edges; ///< endpoints of every unique edge (smaller id first)
    /// Smallest cosine between the outward unit normals of any two tetrahedra around the edge
    /// (1 when fewer than two non-degenerate tetrahedra use it): the edge is smooth for crease
    /// angle α when edgeMinCos ≥ cos α. Only read for meshes with vertex normals (smooth slice
    /// normals); empty for a pose made by withPositions, which has none.
    std::vector<float> edgeMinCos;

    Box4 bounds; ///< of every vertex used by a tetrahedron
    std::vector<MeshChunk> chunks;
    /// Block b holds tetrahedra [b·kBlockTets, (b + 1)·kBlockTets). Empty for a pose
    /// (withPositions): a box per block costs a pass over every tetrahedron each frame, more than
    /// the classifying it saves, so the slicer classifies every tetrahedron of the chunks whose
    /// box meets the hyperplane (the same cut tetrahedra: a box only ever rules out uncut ones).
    std::vector<Box4> blocks;
    /// Per block: 1 when it holds a sliver (3-volume below kSliverQuality·(longest edge)³), whose
    /// cross-sections can have zero area anywhere, so the slicer tests all of them. Empty with
    /// `blocks`: the slicer then tests the blocks it cuts itself (blockHasSliver below).
    std::vector<std::uint8_t> blockHasSliver;
    SharedArray<std::array<std::uint16_t, 4>> localTetVertices; ///< per tetrahedron, chunk-local
    SharedArray<std::array<std::uint16_t, 6>> localTetEdges;    ///< per tetrahedron, chunk-local
    /// The two local vertices of every chunk-local edge (chunk.localEdgeBegin + local edge).
    SharedArray<std::array<std::uint16_t, 2>> localEdgeEnds;
    SharedArray<Index> foreignVertices;  ///< global vertex ids
    SharedArray<Index> foreignEdges;     ///< global edge ids
    SharedArray<Index> foreignEdgeOwner; ///< the chunk that owns foreignEdges[i]
    Index maxLocalVertices = 0;
    Index maxLocalEdges = 0;
    /// Tetrahedra dropped while preparing because they referred past the vertex array.
    std::size_t droppedTets = 0;

    /// Global vertex id of a chunk-local vertex index.
    Index globalVertex(const MeshChunk &c, Index local) const {
        const Index owned = c.ownedVertexCount();
        return local < owned ? c.vertexBegin + local
                             : foreignVertices[c.foreignVertexBegin + local - owned];
    }
    /// Global edge id of a chunk-local edge index.
    Index globalEdge(const MeshChunk &c, Index local) const {
        const Index owned = c.ownedEdgeCount();
        return local < owned ? c.edgeBegin + local
                             : foreignEdges[c.foreignEdgeBegin + local - owned];
    }
    std::size_t chunkOfTet(std::size_t t) const { return t / kChunkTets; }

    /// Cell faces and feature edges, built on the first projection.
    mutable std::once_flag projectionOnce;
    mutable std::unique_ptr<detail::ProjectionData, detail::ScratchDeleter> projection;
};

namespace detail {
/// Builds everything above from a mesh (prepared_mesh.cpp).
void buildPreparedMesh(TetMesh4 input, PreparedMeshData &out);
/// Whether tetrahedron t of `mesh` is a sliver (see kSliverQuality; blockHasSliver is the OR
/// over a block's tetrahedra).
bool isSliver(const TetMesh4 &mesh, std::size_t t);
/// `out` as `topology` with other positions (in the order of the mesh `topology` was prepared
/// from; there are as many as sourceVertex holds, all finite): the topology shared, the rest
/// computed afresh, and the normals dropped (prepared_mesh.cpp).
void reposePreparedMesh(const PreparedMeshData &topology, const Vec4 *positions,
                        PreparedMeshData &out);
} // namespace detail

} // namespace fourveo
