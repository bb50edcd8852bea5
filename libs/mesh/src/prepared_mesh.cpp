#include <fourveo/mesh/prepared_mesh.h>

#include "parallel.h"
#include "prepared_mesh_data.h"
#include "space_filling_curve.h"

#include <fourveo/math/vector4.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fourveo {

namespace detail {

namespace {

constexpr Index kNone = std::numeric_limits<Index>::max();

/// Makes the mesh safe to index: optional arrays of the wrong length are dropped, tetrahedra that
/// refer past the vertex array are removed (cells follow), and malformed cell or polyline lists
/// are dropped. Returns the number of tetrahedra removed.
std::size_t sanitize(TetMesh4 &m) {
    const std::size_t nv = m.positions.size();
    if (m.normals.size() != nv)
        m.normals.clear();
    if (m.texcoords.size() != nv)
        m.texcoords.clear();
    if (m.colors.size() != nv)
        m.colors.clear();
    if (m.tetColors.size() != m.tets.size())
        m.tetColors.clear();
    if (m.tetMaterial.size() != m.tets.size())
        m.tetMaterial.clear();

    auto offsetsValid = [](const std::vector<Index> &offsets, std::size_t itemCount) {
        if (offsets.empty())
            return true;
        if (offsets.front() != 0 || offsets.back() != itemCount)
            return false;
        return std::is_sorted(offsets.begin(), offsets.end());
    };
    if (!offsetsValid(m.cellOffsets, m.cellTets.size())) {
        m.cellOffsets.clear();
        m.cellTets.clear();
    }
    if (!offsetsValid(m.polylineOffsets, m.polylineVertices.size())) {
        m.polylineOffsets.clear();
        m.polylineVertices.clear();
    }

    // Polylines that refer past the vertex array are dropped whole.
    if (!m.polylineOffsets.empty()) {
        std::vector<Index> offsets{0}, vertices;
        for (std::size_t p = 0; p + 1 < m.polylineOffsets.size(); ++p) {
            const auto b = m.polylineVertices.begin() + m.polylineOffsets[p];
            const auto e = m.polylineVertices.begin() + m.polylineOffsets[p + 1];
            if (std::any_of(b, e, [&](Index v) { return v >= nv; }))
                continue;
            vertices.insert(vertices.end(), b, e);
            offsets.push_back(static_cast<Index>(vertices.size()));
        }
        m.polylineOffsets = offsets.size() > 1 ? std::move(offsets) : std::vector<Index>{};
        m.polylineVertices = std::move(vertices);
    }

    std::vector<Index> newIndex(m.tets.size(), kNone);
    std::size_t kept = 0;
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
        const Tet &k = m.tets[t];
        if (k[0] < nv && k[1] < nv && k[2] < nv && k[3] < nv)
            newIndex[t] = static_cast<Index>(kept++);
    }
    const std::size_t dropped = m.tets.size() - kept;
    if (dropped > 0) {
        std::size_t n = 0;
        for (std::size_t t = 0; t < m.tets.size(); ++t) {
            if (newIndex[t] == kNone)
                continue;
            m.tets[n] = m.tets[t];
            if (!m.tetColors.empty())
                m.tetColors[n] = m.tetColors[t];
            if (!m.tetMaterial.empty())
                m.tetMaterial[n] = m.tetMaterial[t];
            ++n;
        }
        m.tets.resize(n);
        if (!m.tetColors.empty())
            m.tetColors.resize(n);
        if (!m.tetMaterial.empty())
            m.tetMaterial.resize(n);
    }
    // Cells: entries past the tetrahedron array are dropped, the rest follow the renumbering.
    if (!m.cellOffsets.empty()) {
        std::vector<Index> offsets{0}, tets;
        for (std::size_t c = 0; c + 1 < m.cellOffsets.size(); ++c) {
            for (Index i = m.cellOffsets[c]; i < m.cellOffsets[c + 1]; ++i) {
                const Index t = m.cellTets[i];
                if (t < newIndex.size() && newIndex[t] != kNone)
                    tets.push_back(newIndex[t]);
            }
            offsets.push_back(static_cast<Index>(tets.size()));
        }
        m.cellOffsets = std::move(offsets);
        m.cellTets = std::move(tets);
    }
    return dropped;
}

/// Tetrahedron order along the Hilbert curve of the centroids, quantised to 16 bits per axis
/// over the bounding box of the vertices.
std::vector<std::uint32_t> curveOrder(const TetMesh4 &m) {
    Vec4 lo = Vec4::Constant(std::numeric_limits<double>::infinity());
    Vec4 hi = -lo;
    for (const Vec4 &p : m.positions) {
        if (!p.allFinite())
            continue;
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    Vec4 scale = Vec4::Zero();
    for (int a = 0; a < 4; ++a) {
        const double extent = hi[a] - lo[a];
        scale[a] = (std::isfinite(extent) && extent > 0) ? 65535.0 / extent : 0.0;
        if (!std::isfinite(lo[a]))
            lo[a] = 0;
    }
    std::vector<std::uint64_t> keys(m.tets.size());
    parallelFor(hardwareThreads(), m.tets.size(), 1 << 16, [&](std::size_t b, std::size_t e) {
        for (std::size_t t = b; t < e; ++t) {
            const Tet &k = m.tets[t];
            const Vec4 c =
                (m.positions[k[0]] + m.positions[k[1]] + m.positions[k[2]] + m.positions[k[3]]) *
                0.25;
            std::array<std::uint32_t, 4> cell{};
            for (int a = 0; a < 4; ++a) {
                const double q = (c[a] - lo[a]) * scale[a];
                cell[a] = q >= 0 && q <= 65535.0 ? static_cast<std::uint32_t>(q)
                                                 : (q > 65535.0 ? 65535u : 0u);
            }
            keys[t] = hilbertKey4(cell);
        }
    });
    return sortByKey(keys);
}

template <typename T>
void permute(std::vector<T> &values, const std::vector<Index> &oldOfNew) {
    if (values.empty())
        return;
    std::vector<T> out;
    out.reserve(oldOfNew.size());
    for (Index old : oldOfNew)
        out.push_back(values[old]);
    values = std::move(out);
}

/// Reorders tetrahedra along the curve and vertices by first appearance in that order
/// (unused vertices last, in their old order); every attribute, cell and polyline follows.
void reorder(TetMesh4 &m) {
    const std::vector<std::uint32_t> tetOrder = curveOrder(m);
    const std::size_t nv = m.positions.size();
    std::vector<Index> newVertex(nv, kNone);
    std::vector<Index> oldVertex;
    oldVertex.reserve(nv);
    std::vector<Tet> tets(m.tets.size());
    for (std::size_t i = 0; i < tetOrder.size(); ++i) {
        const Tet &k = m.tets[tetOrder[i]];
        for (int j = 0; j < 4; ++j) {
            if (newVertex[k[j]] == kNone) {
                newVertex[k[j]] = static_cast<Index>(oldVertex.size());
                oldVertex.push_back(k[j]);
            }
            tets[i][j] = newVertex[k[j]];
        }
    }
    for (std::size_t v = 0; v < nv; ++v) {
        if (newVertex[v] == kNone) {
            newVertex[v] = static_cast<Index>(oldVertex.size());
            oldVertex.push_back(static_cast<Index>(v));
        }
    }
    m.tets = std::move(tets);
    permute(m.positions, oldVertex);
    permute(m.normals, oldVertex);
    permute(m.texcoords, oldVertex);
    permute(m.colors, oldVertex);
    for (Index &v : m.polylineVertices)
        v = newVertex[v];

    const std::vector<Index> oldTet(tetOrder.begin(), tetOrder.end());
    permute(m.tetColors, oldTet);
    permute(m.tetMaterial, oldTet);
    std::vector<Index> newTet(oldTet.size());
    for (std::size_t i = 0; i < oldTet.size(); ++i)
        newTet[oldTet[i]] = static_cast<Index>(i);
    for (Index &t : m.cellTets)
        t = newTet[t];
    for (std::size_t c = 0; c + 1 < m.cellOffsets.size(); ++c)
        std::sort(m.cellTets.begin() + m.cellOffsets[c], m.cellTets.begin() + m.cellOffsets[c + 1]);
}

/// Numbers the unique edges by first appearance (tetrahedron order, then slot order) and
/// returns the 6 edge ids of every tetrahedron.
std::vector<std::array<Index, 6>> numberEdges(const TetMesh4 &m,
                                              std::vector<std::array<Index, 2>> &edges) {
    const std::size_t nv = m.positions.size();
    // Each edge is filed under its smaller vertex; a vertex's list holds its distinct
    // (other vertex, edge id) pairs, with room for one entry per use.
    std::vector<Index> offset(nv + 1, 0);
    for (const Tet &k : m.tets)
        for (const auto &s : kEdgeSlot)
            ++offset[std::min(k[s[0]], k[s[1]]) + 1];
    for (std::size_t v = 0; v < nv; ++v)
        offset[v + 1] += offset[v];
    std::vector<std::array<Index, 2>> lists(offset[nv]);
    std::vector<Index> fill(nv, 0);
    std::vector<std::array<Index, 6>> tetEdges(m.tets.size());
    edges.clear();
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
        const Tet &k = m.tets[t];
        for (int s = 0; s < 6; ++s) {
            const Index a = std::min(k[kEdgeSlot[s][0]], k[kEdgeSlot[s][1]]);
            const Index b = std::max(k[kEdgeSlot[s][0]], k[kEdgeSlot[s][1]]);
            std::array<Index, 2> *list = lists.data() + offset[a];
            Index id = kNone;
            for (Index i = 0; i < fill[a]; ++i) {
                if (list[i][0] == b) {
                    id = list[i][1];
                    break;
                }
            }
            if (id == kNone) {
                id = static_cast<Index>(edges.size());
                edges.push_back({a, b});
                list[fill[a]++] = {b, id};
            }
            tetEdges[t][s] = id;
        }
    }
    return tetEdges;
}

/// For every edge, the smallest cosine between the outward unit normals of two tetrahedra
/// around it (degenerate tetrahedra, with no normal, are ignored).
std::vector<float> edgeMinCosines(const TetMesh4 &m,
                                  const std::vector<std::array<Index, 6>> &tetEdges,
                                  std::size_t edgeCount) {
    const std::size_t nt = m.tets.size();
    std::vector<std::array<float, 4>> unit(nt);
    std::vector<std::uint8_t> valid(nt);
    parallelFor(hardwareThreads(), nt, 1 << 15, [&](std::size_t b, std::size_t e) {
        for (std::size_t t = b; t < e; ++t) {
            const Vec4 n = m.tetNormal(t);
            const double len = n.norm();
            valid[t] = len > 0 && std::isfinite(len);
            for (int a = 0; a < 4; ++a)
                unit[t][a] = valid[t] ? static_cast<float>(n[a] / len) : 0.0f;
        }
    });
    std::vector<Index> offset(edgeCount + 1, 0);
    for (const auto &te : tetEdges)
        for (Index e : te)
            ++offset[e + 1];
    for (std::size_t e = 0; e < edgeCount; ++e)
        offset[e + 1] += offset[e];
    std::vector<Index> around(offset[edgeCount]);
    {
        std::vector<Index> fill(offset.begin(), offset.end() - 1);
        for (std::size_t t = 0; t < nt; ++t)
            for (Index e : tetEdges[t])
                around[fill[e]++] = static_cast<Index>(t);
    }
    std::vector<float> minCos(edgeCount, 1.0f);
    parallelFor(hardwareThreads(), edgeCount, 1 << 15, [&](std::size_t b, std::size_t e) {
        for (std::size_t edge = b; edge < e; ++edge) {
            float lowest = 1.0f;
            for (Index i = offset[edge]; i < offset[edge + 1]; ++i) {
                const Index ti = around[i];
                if (!valid[ti])
                    continue;
                for (Index j = i + 1; j < offset[edge + 1]; ++j) {
                    const Index tj = around[j];
                    if (!valid[tj] || ti == tj)
                        continue;
                    const float c = unit[ti][0] * unit[tj][0] + unit[ti][1] * unit[tj][1] +
                                    unit[ti][2] * unit[tj][2] + unit[ti][3] * unit[tj][3];
                    lowest = std::min(lowest, c);
                }
            }
            minCos[edge] = lowest;
        }
    });
    return minCos;
}

/// Cuts the tetrahedron sequence into chunks and fills the chunk-local tables.
void buildChunks(PreparedMeshData &d, const std::vector<std::array<Index, 6>> &tetEdges) {
    const TetMesh4 &m = d.mesh;
    const std::size_t nt = m.tets.size();
    const std::size_t chunkCount = (nt + kChunkTets - 1) / kChunkTets;
    d.chunks.assign(chunkCount, {});
    d.localTetVertices.resize(nt);
    d.localTetEdges.resize(nt);
    d.foreignVertices.clear();
    d.foreignEdges.clear();
    d.foreignEdgeOwner.clear();

    // Owned ranges: by first-appearance numbering, the ids first used in chunk c are the ones
    // between the largest id used before c and the largest id used up to c.
    Index vertexEnd = 0, edgeEnd = 0;
    for (std::size_t c = 0; c < chunkCount; ++c) {
        MeshChunk &ch = d.chunks[c];
        ch.tetBegin = static_cast<Index>(c * kChunkTets);
        ch.tetEnd = static_cast<Index>(std::min(nt, (c + 1) * kChunkTets));
        ch.vertexBegin = vertexEnd;
        ch.edgeBegin = edgeEnd;
        for (Index t = ch.tetBegin; t < ch.tetEnd; ++t) {
            for (Index v : m.tets[t])
                vertexEnd = std::max(vertexEnd, v + 1);
            for (Index e : tetEdges[t])
                edgeEnd = std::max(edgeEnd, e + 1);
        }
        ch.vertexEnd = vertexEnd;
        ch.edgeEnd = edgeEnd;
    }

    std::vector<Index> vertexStamp(m.positions.size(), kNone), vertexLocal(m.positions.size());
    std::vector<Index> edgeStamp(d.edges.size(), kNone), edgeLocal(d.edges.size());
    d.maxLocalVertices = d.maxLocalEdges = 0;
    for (std::size_t c = 0; c < chunkCount; ++c) {
        MeshChunk &ch = d.chunks[c];
        const Index stamp = static_cast<Index>(c);
        ch.foreignVertexBegin = static_cast<Index>(d.foreignVertices.size());
        ch.foreignEdgeBegin = static_cast<Index>(d.foreignEdges.size());
        const Index ownedV = ch.ownedVertexCount(), ownedE = ch.ownedEdgeCount();
        for (Index t = ch.tetBegin; t < ch.tetEnd; ++t) {
            for (int j = 0; j < 4; ++j) {
                const Index v = m.tets[t][j];
                Index local = v - ch.vertexBegin;
                if (v < ch.vertexBegin) {
                    if (vertexStamp[v] != stamp) {
                        vertexStamp[v] = stamp;
                        vertexLocal[v] = ownedV + static_cast<Index>(d.foreignVertices.size() -
                                                                     ch.foreignVertexBegin);
                        d.foreignVertices.push_back(v);
                    }
                    local = vertexLocal[v];
                }
                d.localTetVertices[t][j] = static_cast<std::uint16_t>(local);
            }
            for (int s = 0; s < 6; ++s) {
                const Index e = tetEdges[t][s];
                Index local = e - ch.edgeBegin;
                if (e < ch.edgeBegin) {
                    if (edgeStamp[e] != stamp) {
                        edgeStamp[e] = stamp;
                        edgeLocal[e] = ownedE + static_cast<Index>(d.foreignEdges.size() -
                                                                   ch.foreignEdgeBegin);
                        d.foreignEdges.push_back(e);
                        // The owner is the chunk whose owned range holds e.
                        const auto it = std::upper_bound(
                            d.chunks.begin(), d.chunks.begin() + static_cast<std::ptrdiff_t>(c), e,
                            [](Index id, const MeshChunk &k) { return id < k.edgeEnd; });
                        d.foreignEdgeOwner.push_back(static_cast<Index>(it - d.chunks.begin()));
                    }
                    local = edgeLocal[e];
                }
                d.localTetEdges[t][s] = static_cast<std::uint16_t>(local);
            }
        }
        ch.foreignVertexEnd = static_cast<Index>(d.foreignVertices.size());
        ch.foreignEdgeEnd = static_cast<Index>(d.foreignEdges.size());
        d.maxLocalVertices = std::max(d.maxLocalVertices, ch.localVertexCount());
        d.maxLocalEdges = std::max(d.maxLocalEdges, ch.localEdgeCount());

        Vec4 lo = Vec4::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (Index l = 0; l < ch.localVertexCount(); ++l) {
            const Vec4 &p = m.positions[d.globalVertex(ch, l)];
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        for (int a = 0; a < 4; ++a) {
            ch.centre[a] = 0.5 * (lo[a] + hi[a]);
            // Rounding of the centre is covered: the half extent reaches both ends.
            ch.halfExtent[a] = std::max(hi[a] - ch.centre[a], ch.centre[a] - lo[a]);
        }
    }
}

} // namespace

void buildPreparedMesh(TetMesh4 input, PreparedMeshData &d) {
    d.droppedTets = sanitize(input);
    reorder(input);
    d.mesh = std::move(input);
    const std::vector<std::array<Index, 6>> tetEdges = numberEdges(d.mesh, d.edges);
    d.edgeMinCos = edgeMinCosines(d.mesh, tetEdges, d.edges.size());
    buildChunks(d, tetEdges);
}

} // namespace detail

PreparedMesh::PreparedMesh()
    : m_data(std::make_unique<PreparedMeshData>()) {}

PreparedMesh::PreparedMesh(TetMesh4 mesh)
    : m_data(std::make_unique<PreparedMeshData>()) {
    detail::buildPreparedMesh(std::move(mesh), *m_data);
}

PreparedMesh::~PreparedMesh() = default;
PreparedMesh::PreparedMesh(PreparedMesh &&) noexcept = default;
PreparedMesh &PreparedMesh::operator=(PreparedMesh &&) noexcept = default;

const TetMesh4 &PreparedMesh::mesh() const {
    return m_data->mesh;
}
std::size_t PreparedMesh::chunkCount() const {
    return m_data->chunks.size();
}
std::size_t PreparedMesh::edgeCount() const {
    return m_data->edges.size();
}

} // namespace fourveo
