#include <fourveo/mesh/prepared_bounds.h>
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
/// refer past the vertex array or to a vertex with a non-finite coordinate are removed (cells
/// follow), and malformed cell or polyline lists are dropped. Returns the number of tetrahedra
/// removed.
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

    std::vector<std::uint8_t> finite(nv);
    for (std::size_t v = 0; v < nv; ++v)
        finite[v] = m.positions[v].allFinite();
    std::vector<Index> newIndex(m.tets.size(), kNone);
    std::size_t kept = 0;
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
        const Tet &k = m.tets[t];
        // Out-of-range indices, or a vertex that is not a finite point: no tetrahedron.
        if (k[0] < nv && k[1] < nv && k[2] < nv && k[3] < nv && finite[k[0]] && finite[k[1]] &&
            finite[k[2]] && finite[k[3]])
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
        scale[a] =
            (std::isfinite(extent) && extent > 0) ? double((1u << kHilbertBits) - 1) / extent : 0.0;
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
                const double top = double((1u << kHilbertBits) - 1);
                cell[a] = q >= 0 && q <= top ? static_cast<std::uint32_t>(q)
                                             : (q > top ? (1u << kHilbertBits) - 1 : 0u);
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
/// Returns the old id of every new vertex.
std::vector<Index> reorder(TetMesh4 &m) {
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
    return oldVertex;
}

/// Numbers the unique edges by first appearance (tetrahedron order, then slot order), returns
/// the 6 edge ids of every tetrahedron, and finds for every edge the smallest cosine between the
/// outward unit normals of two tetrahedra around it (degenerate tetrahedra, without a normal,
/// are ignored).
///
/// Vertex by vertex: the edges whose smaller endpoint is vertex a are found among the
/// tetrahedra around a, with a stamp per other endpoint (no search, no hash), and the
/// tetrahedra around each such edge are exactly the ones met on the way. Ids are then
/// renumbered by first use.
std::vector<std::array<Index, 6>> buildEdges(const TetMesh4 &m,
                                             std::vector<std::array<Index, 2>> &edges,
                                             std::vector<float> &minCos) {
    const std::size_t nv = m.positions.size(), nt = m.tets.size();
    // Tetrahedra around each vertex, in tetrahedron order (a repeated vertex counts once).
    std::vector<Index> offset(nv + 1, 0);
    auto distinct = [](const Tet &k, int j) {
        for (int i = 0; i < j; ++i)
            if (k[i] == k[j])
                return false;
        return true;
    };
    for (const Tet &k : m.tets)
        for (int j = 0; j < 4; ++j)
            offset[k[j] + 1] += distinct(k, j);
    for (std::size_t v = 0; v < nv; ++v)
        offset[v + 1] += offset[v];
    std::vector<Index> around(offset[nv]);
    {
        std::vector<Index> fill(offset.begin(), offset.end() - 1);
        for (std::size_t t = 0; t < nt; ++t)
            for (int j = 0; j < 4; ++j)
                if (distinct(m.tets[t], j))
                    around[fill[m.tets[t][j]]++] = static_cast<Index>(t);
    }
    std::vector<std::array<float, 4>> unit(nt);
    parallelFor(hardwareThreads(), nt, 1 << 15, [&](std::size_t b, std::size_t e) {
        for (std::size_t t = b; t < e; ++t) {
            const Vec4 n = m.tetNormal(t);
            const double len = n.norm();
            const bool ok = len > 0 && std::isfinite(len);
            for (int a = 0; a < 4; ++a)
                unit[t][a] = ok ? static_cast<float>(n[a] / len) : 0.0f;
        }
    });

    std::vector<std::array<Index, 6>> tetEdges(nt);
    std::vector<std::uint64_t> firstUse; // 6·tet + slot
    std::vector<float> cosines;
    std::vector<Index> stamp(nv, kNone), local(nv);
    std::vector<std::vector<Index>> tetsOf; // per edge of the current vertex
    for (std::size_t a = 0; a < nv; ++a) {
        std::size_t count = 0;
        for (Index i = offset[a]; i < offset[a + 1]; ++i) {
            const Index t = around[i];
            const Tet &k = m.tets[t];
            for (int s = 0; s < 6; ++s) {
                const Index p = k[kEdgeSlot[s][0]], q = k[kEdgeSlot[s][1]];
                if (std::min(p, q) != a)
                    continue;
                const Index b = std::max(p, q);
                if (stamp[b] != a) {
                    stamp[b] = static_cast<Index>(a);
                    local[b] = static_cast<Index>(count++);
                    if (tetsOf.size() < count)
                        tetsOf.resize(count);
                    tetsOf[local[b]].clear();
                    edges.push_back({static_cast<Index>(a), b});
                    firstUse.push_back(6 * std::uint64_t(t) + s);
                }
                const Index e = static_cast<Index>(edges.size() - count + local[b]);
                tetEdges[t][s] = e;
                auto &list = tetsOf[local[b]];
                if (list.empty() || list.back() != t)
                    list.push_back(t);
            }
        }
        for (std::size_t l = 0; l < count; ++l) {
            const auto &list = tetsOf[l];
            float lowest = 1.0f;
            for (std::size_t i = 0; i < list.size(); ++i) {
                const auto &ni = unit[list[i]];
                for (std::size_t j = i + 1; j < list.size(); ++j) {
                    const auto &nj = unit[list[j]];
                    const float c = ni[0] * nj[0] + ni[1] * nj[1] + ni[2] * nj[2] + ni[3] * nj[3];
                    const bool degenerate =
                        (ni[0] == 0 && ni[1] == 0 && ni[2] == 0 && ni[3] == 0) ||
                        (nj[0] == 0 && nj[1] == 0 && nj[2] == 0 && nj[3] == 0);
                    if (!degenerate)
                        lowest = std::min(lowest, c);
                }
            }
            cosines.push_back(lowest);
        }
    }

    // Renumber by first use.
    const std::size_t ne = edges.size();
    std::vector<Index> newId(ne);
    Index next = 0;
    for (std::size_t t = 0; t < nt; ++t)
        for (int s = 0; s < 6; ++s) {
            const Index e = tetEdges[t][s];
            if (firstUse[e] == 6 * std::uint64_t(t) + s)
                newId[e] = next++;
        }
    std::vector<std::array<Index, 2>> ordered(ne);
    minCos.assign(ne, 1.0f);
    for (std::size_t e = 0; e < ne; ++e) {
        ordered[newId[e]] = edges[e];
        minCos[newId[e]] = cosines[e];
    }
    edges = std::move(ordered);
    for (auto &te : tetEdges)
        for (Index &e : te)
            e = newId[e];
    return tetEdges;
}

/// Accumulates a 4D bounding box.
struct BoxBuilder {
    Vec4 lo = Vec4::Constant(std::numeric_limits<double>::infinity());
    Vec4 hi = Vec4::Constant(-std::numeric_limits<double>::infinity());
    void add(const Vec4 &p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    Box4 box() const {
        Box4 b;
        for (int i = 0; i < 4; ++i) {
            b.lo[i] = lo[i];
            b.hi[i] = hi[i];
        }
        return b;
    }
};

/// Cuts the tetrahedron sequence into chunks and fills the chunk-local tables.
void buildChunks(PreparedMeshData &d, const std::vector<std::array<Index, 6>> &tetEdges) {
    const TetMesh4 &m = d.mesh;
    const std::size_t nt = m.tets.size();
    const std::size_t chunkCount = (nt + kChunkTets - 1) / kChunkTets;
    d.chunks.assign(chunkCount, {});
    auto &localTetVertices = d.localTetVertices.edit();
    auto &localTetEdges = d.localTetEdges.edit();
    auto &foreignVertices = d.foreignVertices.edit();
    auto &foreignEdges = d.foreignEdges.edit();
    auto &foreignEdgeOwner = d.foreignEdgeOwner.edit();
    auto &localEdgeEnds = d.localEdgeEnds.edit();
    localTetVertices.resize(nt);
    localTetEdges.resize(nt);
    foreignVertices.clear();
    foreignEdges.clear();
    foreignEdgeOwner.clear();
    localEdgeEnds.clear();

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
        ch.foreignVertexBegin = static_cast<Index>(foreignVertices.size());
        ch.foreignEdgeBegin = static_cast<Index>(foreignEdges.size());
        ch.localEdgeBegin = static_cast<Index>(localEdgeEnds.size());
        const Index ownedV = ch.ownedVertexCount(), ownedE = ch.ownedEdgeCount();
        for (Index t = ch.tetBegin; t < ch.tetEnd; ++t) {
            for (int j = 0; j < 4; ++j) {
                const Index v = m.tets[t][j];
                Index local = v - ch.vertexBegin;
                if (v < ch.vertexBegin) {
                    if (vertexStamp[v] != stamp) {
                        vertexStamp[v] = stamp;
                        vertexLocal[v] = ownedV + static_cast<Index>(foreignVertices.size() -
                                                                     ch.foreignVertexBegin);
                        foreignVertices.push_back(v);
                    }
                    local = vertexLocal[v];
                }
                localTetVertices[t][j] = static_cast<std::uint16_t>(local);
            }
            for (int s = 0; s < 6; ++s) {
                const Index e = tetEdges[t][s];
                Index local = e - ch.edgeBegin;
                if (e < ch.edgeBegin) {
                    if (edgeStamp[e] != stamp) {
                        edgeStamp[e] = stamp;
                        edgeLocal[e] =
                            ownedE + static_cast<Index>(foreignEdges.size() - ch.foreignEdgeBegin);
                        foreignEdges.push_back(e);
                        // The owner is the chunk whose owned range holds e.
                        const auto it = std::upper_bound(
                            d.chunks.begin(), d.chunks.begin() + static_cast<std::ptrdiff_t>(c), e,
                            [](Index id, const MeshChunk &k) { return id < k.edgeEnd; });
                        foreignEdgeOwner.push_back(static_cast<Index>(it - d.chunks.begin()));
                    }
                    local = edgeLocal[e];
                }
                localTetEdges[t][s] = static_cast<std::uint16_t>(local);
                if (ch.localEdgeBegin + local >= localEdgeEnds.size())
                    localEdgeEnds.resize(ch.localEdgeBegin + local + 1);
                localEdgeEnds[ch.localEdgeBegin + local] = {localTetVertices[t][kEdgeSlot[s][0]],
                                                            localTetVertices[t][kEdgeSlot[s][1]]};
            }
        }
        ch.foreignVertexEnd = static_cast<Index>(foreignVertices.size());
        ch.foreignEdgeEnd = static_cast<Index>(foreignEdges.size());
        d.maxLocalVertices = std::max(d.maxLocalVertices, ch.localVertexCount());
        d.maxLocalEdges = std::max(d.maxLocalEdges, ch.localEdgeCount());
    }

    d.blocks.resize((nt + kBlockTets - 1) / kBlockTets);
    d.blockHasSliver.resize(d.blocks.size());
}

} // namespace

bool isSliver(const TetMesh4 &m, std::size_t t) {
    const Tet &k = m.tets[t];
    double longest = 0;
    for (const auto &slot : kEdgeSlot)
        longest = std::max(longest, (m.positions[k[slot[1]]] - m.positions[k[slot[0]]]).norm());
    const double volume = m.tetNormal(t).norm();
    return !(volume >= kSliverQuality * longest * longest * longest) || longest == 0;
}

namespace {

bool blockHasSliver(const TetMesh4 &m, std::size_t b) {
    const std::size_t end = std::min(m.tets.size(), (b + 1) * kBlockTets);
    bool sliver = false;
    for (std::size_t t = b * kBlockTets; t < end; ++t)
        sliver |= isSliver(m, t);
    return sliver;
}

/// Everything that depends on the positions and not only on the tetrahedra: the box of every
/// chunk, the bounds and, when `blocks` is sized, the box and sliver flag of every block.
/// Chunk by chunk on every core (each writes only its own entries); the bounds are the union of
/// the chunk boxes (every vertex a tetrahedron uses is a local vertex of its chunk), so the
/// result is the same on any number of threads.
void computeBoxes(PreparedMeshData &d) {
    const TetMesh4 &m = d.mesh;
    const std::size_t nt = m.tets.size();
    parallelFor(hardwareThreads(), d.chunks.size(), 16, [&](std::size_t begin, std::size_t end) {
        for (std::size_t c = begin; c < end; ++c) {
            MeshChunk &ch = d.chunks[c];
            BoxBuilder box;
            for (Index v = ch.vertexBegin; v < ch.vertexEnd; ++v)
                box.add(m.positions[v]);
            for (Index f = ch.foreignVertexBegin; f < ch.foreignVertexEnd; ++f)
                box.add(m.positions[d.foreignVertices[f]]);
            ch.box = box.box();
            if (d.blocks.empty())
                continue;
            for (std::size_t b = ch.tetBegin / kBlockTets; b * kBlockTets < ch.tetEnd; ++b) {
                BoxBuilder block;
                for (std::size_t t = b * kBlockTets; t < std::min(nt, (b + 1) * kBlockTets); ++t)
                    for (Index v : m.tets[t])
                        block.add(m.positions[v]);
                d.blocks[b] = block.box();
                d.blockHasSliver[b] = blockHasSliver(m, b);
            }
        }
    });
    BoxBuilder all;
    for (const MeshChunk &ch : d.chunks) {
        all.lo = all.lo.cwiseMin(Vec4(ch.box.lo[0], ch.box.lo[1], ch.box.lo[2], ch.box.lo[3]));
        all.hi = all.hi.cwiseMax(Vec4(ch.box.hi[0], ch.box.hi[1], ch.box.hi[2], ch.box.hi[3]));
    }
    d.bounds = nt ? all.box() : Box4{};
}

} // namespace

void buildPreparedMesh(TetMesh4 input, PreparedMeshData &d) {
    d.droppedTets = sanitize(input);
    d.sourceVertex.edit() = reorder(input);
    d.mesh = std::move(input);
    d.edges.edit().clear();
    const std::vector<std::array<Index, 6>> tetEdges =
        buildEdges(d.mesh, d.edges.edit(), d.edgeMinCos);
    buildChunks(d, tetEdges);
    computeBoxes(d);
}

void reposePreparedMesh(const PreparedMeshData &t, const Vec4 *positions, PreparedMeshData &d) {
    // The tetrahedra and every attribute but the normals (which belong to the old positions)
    // are the same; positions go to mesh()'s order.
    const TetMesh4 &m = t.mesh;
    d.mesh.tets = m.tets;
    d.mesh.tetColors = m.tetColors;
    d.mesh.tetMaterial = m.tetMaterial;
    d.mesh.materials = m.materials;
    d.mesh.materialLibraries = m.materialLibraries;
    d.mesh.texcoords = m.texcoords;
    d.mesh.colors = m.colors;
    d.mesh.cellOffsets = m.cellOffsets;
    d.mesh.cellTets = m.cellTets;
    d.mesh.polylineOffsets = m.polylineOffsets;
    d.mesh.polylineVertices = m.polylineVertices;
    d.mesh.normals.clear();
    const std::size_t nv = t.sourceVertex.size();
    d.mesh.positions.resize(nv);
    const Index *source = t.sourceVertex.data();
    parallelFor(hardwareThreads(), nv, 1 << 14, [&](std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v)
            d.mesh.positions[v] = positions[source[v]];
    });
    d.sourceVertex = t.sourceVertex;
    d.edges = t.edges;
    d.edgeMinCos.clear(); // read only with vertex normals, which a pose has none of
    d.chunks = t.chunks;
    d.blocks.clear(); // see PreparedMeshData::blocks
    d.blockHasSliver.clear();
    d.localTetVertices = t.localTetVertices;
    d.localTetEdges = t.localTetEdges;
    d.localEdgeEnds = t.localEdgeEnds;
    d.foreignVertices = t.foreignVertices;
    d.foreignEdges = t.foreignEdges;
    d.foreignEdgeOwner = t.foreignEdgeOwner;
    d.maxLocalVertices = t.maxLocalVertices;
    d.maxLocalEdges = t.maxLocalEdges;
    d.droppedTets = t.droppedTets;
    computeBoxes(d);
}

} // namespace detail

PreparedMesh::PreparedMesh()
    : m_data(std::make_unique<PreparedMeshData>()) {}

PreparedMesh::PreparedMesh(TetMesh4 mesh)
    : m_data(std::make_unique<PreparedMeshData>()) {
    detail::buildPreparedMesh(std::move(mesh), *m_data);
}

PreparedMesh PreparedMesh::withPositions(std::span<const Vec4> positions) const {
    const PreparedMeshData &d = *m_data;
    PreparedMesh out;
    if (positions.size() != d.sourceVertex.size())
        return out; // not a pose of this mesh: nothing to slice
    const bool finite = std::all_of(positions.begin(), positions.end(),
                                    [](const Vec4 &p) { return p.allFinite(); });
    if (finite) {
        detail::reposePreparedMesh(d, positions.data(), *out.m_data);
        return out;
    }
    // A vertex that is no point drops the tetrahedra around it, which changes the topology:
    // that pose is prepared from scratch (from mesh(), whose tetrahedra are already in order).
    TetMesh4 mesh = d.mesh;
    mesh.normals.clear();
    for (std::size_t v = 0; v < positions.size(); ++v)
        mesh.positions[v] = positions[d.sourceVertex[v]];
    PreparedMesh fresh(std::move(mesh));
    // Its vertex order is told against mesh(); against the input mesh for later poses.
    for (Index &v : fresh.m_data->sourceVertex.edit())
        v = d.sourceVertex[v];
    return fresh;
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
std::size_t PreparedMesh::droppedTetCount() const {
    return m_data->droppedTets;
}

void preparedBounds(const PreparedMesh &mesh, Vec4 &lo, Vec4 &hi) {
    const Box4 &box = mesh.data().bounds;
    for (int a = 0; a < 4; ++a) {
        lo[a] = box.lo[std::size_t(a)];
        hi[a] = box.hi[std::size_t(a)];
    }
}

} // namespace fourveo
