// The slicer: the cross-section of a prepared mesh by the hyperplane view w = W (paper section 3).
//
// Work is done per chunk, in two passes over the chunks whose transformed bounding box meets the
// hyperplane:
//  1. cut: transform the chunk's vertices, classify its tetrahedra (tie rule w ≥ W is above), and
//     for every cut one emit the polygon of its case (kSliceCases, already oriented). A cut edge
//     gets one output vertex, made by the chunk that owns the edge; the owner records the vertex's
//     rank among its outputs in edgeRank[edge]. Everything goes to the thread's arena in
//     chunk-relative form.
//  2. copy: after prefix sums over the chunks (in chunk order), every chunk's arena part is copied
//     to its place in the output; references to edges owned by other chunks are resolved as
//     vertexBase[owner] + edgeRank[edge].
// The output therefore depends only on the chunk order, never on the threads.
#include <fourveo/mesh/slice.h>

#include "parallel.h"
#include "prepared_mesh_data.h"
#include "slice_cases.h"
#include "slice_scratch.h"

#include <Eigen/LU>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace fourveo {

namespace detail {

void destroy(SliceScratch *scratch) {
    delete scratch;
}

namespace {

constexpr std::uint32_t kForeign = 0x80000000u; // vertex code: a foreign edge
constexpr std::uint32_t kTagShift = 30;         // normal code tags
constexpr std::uint32_t kSmoothOwned = 0u << kTagShift;
constexpr std::uint32_t kSmoothForeign = 1u << kTagShift;
constexpr std::uint32_t kFlat = 2u << kTagShift;
constexpr std::uint32_t kLowMask = (1u << kTagShift) - 1;
/// Below this many tetrahedra in the chunks to cut, waking the pool costs more than it saves.
constexpr std::size_t kParallelMinTets = 8192;

struct SliceParams {
    double L[4][4]; ///< linear part of objectToView
    double T[4];    ///< translation
    double N[3][4]; ///< first three rows of the inverse transpose (normals)
    double W = 0;
    int mirror = 0; ///< 1 when det L < 0
    bool texcoords = false;
    bool normals = false;
    bool vertexNormals = false; ///< smooth normals possible (the mesh has vertex normals)
    float smoothCos = 1.0f;
};

inline Vec3 normalised(double x, double y, double z, bool &ok) {
    const double len2 = x * x + y * y + z * z;
    ok = len2 > 0 && std::isfinite(len2);
    if (!ok)
        return Vec3::Zero();
    const double inv = 1.0 / std::sqrt(len2);
    return Vec3(x * inv, y * inv, z * inv);
}

void prepareWorkspace(SliceWorkspace &ws, const PreparedMeshData &d) {
    const std::size_t nv = d.maxLocalVertices, ne = d.maxLocalEdges;
    if (ws.w.size() < nv) {
        ws.w.resize(nv);
        ws.up.resize(nv);
        ws.xyz.resize(3 * nv);
    }
    if (ws.edgeStamp.size() < ne) {
        ws.edgeStamp.assign(ne, 0);
        ws.edgeCode.resize(ne);
        ws.normalCode.resize(ne);
        ws.edgePos.resize(ne);
        ws.stamp = 0;
    }
    if (ws.cut.size() < kChunkTets)
        ws.cut.resize(kChunkTets);
    ws.clearArena();
}

/// Pass 1 for one chunk.
void cutChunk(const PreparedMeshData &d, const SliceParams &P, SliceScratch &s, Index chunkIndex,
              SliceWorkspace &ws, ChunkSliceResult &r) {
    const MeshChunk &ch = d.chunks[chunkIndex];
    const Vec4 *positions = d.mesh.positions.data();
    const Index ownedV = ch.ownedVertexCount();
    const Index localV = ch.localVertexCount();
    const Index ownedE = ch.ownedEdgeCount();
    const double W = P.W;
    const double r30 = P.L[3][0], r31 = P.L[3][1], r32 = P.L[3][2], r33 = P.L[3][3], t3 = P.T[3];
    double *w = ws.w.data();
    std::uint8_t *up = ws.up.data();

    // View w of every local vertex (owned ones are contiguous, foreign ones gathered). Every
    // chunk computes a vertex's w with this same expression, so all agree on its side.
    auto viewW = [&](const Vec4 &p) {
        return r30 * p[0] + r31 * p[1] + r32 * p[2] + r33 * p[3] + t3;
    };
    const Vec4 *owned = positions + ch.vertexBegin;
    for (Index l = 0; l < ownedV; ++l)
        w[l] = viewW(owned[l]);
    const Index *foreign = d.foreignVertices.data() + ch.foreignVertexBegin;
    for (Index l = ownedV; l < localV; ++l)
        w[l] = viewW(positions[foreign[l - ownedV]]);
    for (Index l = 0; l < localV; ++l)
        up[l] = w[l] >= W;

    // Classify.
    const auto *ltv = d.localTetVertices.data();
    std::uint32_t *cut = ws.cut.data();
    std::uint32_t cutCount = 0;
    for (Index t = ch.tetBegin; t < ch.tetEnd; ++t) {
        const auto &v = ltv[t];
        const unsigned mask = up[v[0]] | (up[v[1]] << 1) | (up[v[2]] << 2) | (up[v[3]] << 3);
        cut[cutCount] = ((t - ch.tetBegin) << 4) | mask;
        cutCount += (mask - 1u) < 14u; // 1..14: the tetrahedron meets the hyperplane
    }

    r.position0 = static_cast<std::uint32_t>(ws.positions.size());
    r.triangle0 = static_cast<std::uint32_t>(ws.triangles.size());
    r.smooth0 = static_cast<std::uint32_t>(ws.smoothNormals.size());
    r.flat0 = static_cast<std::uint32_t>(ws.flatNormals.size());
    r.onPlane0 = static_cast<std::uint32_t>(ws.onPlane.size());
    r.dropped = 0;
    if (cutCount == 0) {
        r.positionCount = r.triangleCount = r.smoothCount = r.flatCount = r.onPlaneCount = 0;
        return;
    }

    // View x, y, z of the local vertices.
    double *xyz = ws.xyz.data();
    auto viewXyz = [&](const Vec4 &p, double *o) {
        for (int i = 0; i < 3; ++i)
            o[i] =
                P.L[i][0] * p[0] + P.L[i][1] * p[1] + P.L[i][2] * p[2] + P.L[i][3] * p[3] + P.T[i];
    };
    for (Index l = 0; l < ownedV; ++l)
        viewXyz(owned[l], xyz + 3 * l);
    for (Index l = ownedV; l < localV; ++l)
        viewXyz(positions[foreign[l - ownedV]], xyz + 3 * l);

    if (++ws.stamp == 0) {
        std::fill(ws.edgeStamp.begin(), ws.edgeStamp.end(), 0);
        ws.stamp = 1;
    }
    const std::uint32_t stamp = ws.stamp;
    std::uint32_t *edgeStamp = ws.edgeStamp.data();
    std::uint32_t *edgeCode = ws.edgeCode.data();
    std::uint32_t *normalCode = ws.normalCode.data();
    auto *edgePos = ws.edgePos.data();
    std::uint32_t *edgeRank = s.edgeRank.get();
    std::uint32_t *smoothRank = s.smoothRank.get();
    const auto *lte = d.localTetEdges.data();
    const auto &table = kSliceCases[P.mirror];
    const Vec4 *meshNormals = d.mesh.normals.data();
    const Vec3 *meshTex = d.mesh.texcoords.data();
    const float *minCos = d.edgeMinCos.data();
    const std::uint32_t positionBase = r.position0, smoothBase = r.smooth0, flatBase = r.flat0;

    for (std::uint32_t c = 0; c < cutCount; ++c) {
        const Index t = ch.tetBegin + (cut[c] >> 4);
        const SliceCase &sc = table[cut[c] & 15u];
        const auto &lv = ltv[t];
        const auto &le = lte[t];
        std::uint32_t codes[4], ncodes[4];
        const double *corner[4];
        int pendingFallback[4];
        int pendingCount = 0;
        bool anyFlat = !P.vertexNormals;
        for (int k = 0; k < sc.cornerCount; ++k) {
            const int slot = sc.corners[k];
            const Index e = le[slot];
            if (edgeStamp[e] != stamp) {
                edgeStamp[e] = stamp;
                Index a = lv[kEdgeSlot[slot][0]], b = lv[kEdgeSlot[slot][1]];
                if (up[a])
                    std::swap(a, b); // a below, b above
                const double *xa = xyz + 3 * a, *xb = xyz + 3 * b;
                double *p = edgePos[e].data();
                // A cut exactly at vertex b is vertex b itself (bit for bit), so cuts of
                // different edges at one vertex coincide exactly and can be welded.
                const bool atVertex = w[b] == W;
                const double f = atVertex ? 1.0 : (W - w[a]) / (w[b] - w[a]);
                if (atVertex) {
                    p[0] = xb[0];
                    p[1] = xb[1];
                    p[2] = xb[2];
                } else {
                    p[0] = xa[0] + f * (xb[0] - xa[0]);
                    p[1] = xa[1] + f * (xb[1] - xa[1]);
                    p[2] = xa[2] + f * (xb[2] - xa[2]);
                }
                const bool isOwned = e < ownedE;
                const Index ge =
                    isOwned ? ch.edgeBegin + e : d.foreignEdges[ch.foreignEdgeBegin + e - ownedE];
                Index ga = 0, gb = 0;
                if (isOwned && (P.texcoords || P.normals || atVertex)) {
                    ga = d.globalVertex(ch, a);
                    gb = d.globalVertex(ch, b);
                }
                if (isOwned) {
                    const std::uint32_t rank =
                        static_cast<std::uint32_t>(ws.positions.size()) - positionBase;
                    ws.positions.emplace_back(p[0], p[1], p[2]);
                    edgeRank[ge] = rank;
                    edgeCode[e] = rank;
                    if (P.texcoords) {
                        const Vec3 &ta = meshTex[ga], &tb = meshTex[gb];
                        ws.texcoords.push_back(atVertex ? tb : Vec3(ta + f * (tb - ta)));
                    }
                    if (atVertex)
                        ws.onPlane.push_back({rank, gb});
                } else {
                    edgeCode[e] = kForeign | (ch.foreignEdgeBegin + e - ownedE);
                }
                if (P.normals) {
                    const bool smooth = P.vertexNormals && minCos[ge] >= P.smoothCos;
                    if (!smooth) {
                        normalCode[e] = kFlat;
                    } else if (!isOwned) {
                        normalCode[e] = kSmoothForeign | (ch.foreignEdgeBegin + e - ownedE);
                    } else {
                        const Vec4 &na = meshNormals[ga], &nb = meshNormals[gb];
                        const Vec4 n = atVertex ? nb : Vec4(na + f * (nb - na));
                        bool ok = false;
                        const Vec3 nv = normalised(P.N[0][0] * n[0] + P.N[0][1] * n[1] +
                                                       P.N[0][2] * n[2] + P.N[0][3] * n[3],
                                                   P.N[1][0] * n[0] + P.N[1][1] * n[1] +
                                                       P.N[1][2] * n[2] + P.N[1][3] * n[3],
                                                   P.N[2][0] * n[0] + P.N[2][1] * n[1] +
                                                       P.N[2][2] * n[2] + P.N[2][3] * n[3],
                                                   ok);
                        const std::uint32_t rank =
                            static_cast<std::uint32_t>(ws.smoothNormals.size()) - smoothBase;
                        ws.smoothNormals.push_back(nv);
                        smoothRank[ge] = rank;
                        normalCode[e] = kSmoothOwned | rank;
                        if (!ok) // normal along w only: takes this polygon's flat normal below
                            pendingFallback[pendingCount++] = static_cast<int>(smoothBase + rank);
                    }
                }
            }
            codes[k] = edgeCode[e];
            corner[k] = edgePos[e].data();
            if (P.normals) {
                ncodes[k] = normalCode[e];
                anyFlat |= ncodes[k] == kFlat;
            }
        }

        // Triangles 0-1-2 and, for a quadrilateral, 0-2-3; zero-area ones are dropped.
        std::uint32_t flatCode = 0;
        bool haveFlat = false;
        for (int tri = 0; tri + 2 < sc.cornerCount; ++tri) {
            const double *p0 = corner[0], *p1 = corner[tri + 1], *p2 = corner[tri + 2];
            const double ux = p1[0] - p0[0], uy = p1[1] - p0[1], uz = p1[2] - p0[2];
            const double vx = p2[0] - p0[0], vy = p2[1] - p0[1], vz = p2[2] - p0[2];
            const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            if (nx == 0 && ny == 0 && nz == 0) {
                ++r.dropped;
                continue;
            }
            ws.triangles.push_back({codes[0], codes[tri + 1], codes[tri + 2]});
            if (!P.normals)
                continue;
            if ((anyFlat || pendingCount > 0) && !haveFlat) {
                bool ok = false;
                const Vec3 fn = normalised(nx, ny, nz, ok);
                haveFlat = true;
                flatCode = kFlat | (static_cast<std::uint32_t>(ws.flatNormals.size()) - flatBase);
                ws.flatNormals.push_back(fn);
                for (int i = 0; i < pendingCount; ++i)
                    ws.smoothNormals[pendingFallback[i]] = fn;
                pendingCount = 0;
            }
            auto pick = [&](std::uint32_t code) { return code == kFlat ? flatCode : code; };
            ws.triangleNormals.push_back(
                {pick(ncodes[0]), pick(ncodes[tri + 1]), pick(ncodes[tri + 2])});
        }
        // A degenerate smooth normal whose polygon was dropped whole: any unit vector will do,
        // no triangle of this polygon uses it (others sharing the edge may).
        for (int i = 0; i < pendingCount; ++i)
            ws.smoothNormals[pendingFallback[i]] = Vec3::UnitZ();
    }
    r.positionCount = static_cast<std::uint32_t>(ws.positions.size()) - r.position0;
    r.triangleCount = static_cast<std::uint32_t>(ws.triangles.size()) - r.triangle0;
    r.smoothCount = static_cast<std::uint32_t>(ws.smoothNormals.size()) - r.smooth0;
    r.flatCount = static_cast<std::uint32_t>(ws.flatNormals.size()) - r.flat0;
    r.onPlaneCount = static_cast<std::uint32_t>(ws.onPlane.size()) - r.onPlane0;
}

/// Pass 2 for one chunk: copy its arena part to the output, resolving chunk-relative codes.
void copyChunk(const PreparedMeshData &d, const SliceParams &P, const SliceScratch &s,
               Index chunkIndex, const ChunkSliceResult &r, TriMesh3 &out) {
    const SliceWorkspace &ws = s.workspaces[r.workspace];
    const Index vb = s.vertexBase[chunkIndex];
    std::copy_n(ws.positions.begin() + r.position0, r.positionCount, out.positions.begin() + vb);
    if (P.texcoords)
        std::copy_n(ws.texcoords.begin() + r.position0, r.positionCount,
                    out.texcoords.begin() + vb);
    const Index *foreignEdges = d.foreignEdges.data();
    const Index *owner = d.foreignEdgeOwner.data();
    const Index *vertexBase = s.vertexBase.data();
    const std::uint32_t *edgeRank = s.edgeRank.get();
    auto vertex = [&](std::uint32_t code) -> Index {
        if (code & kForeign) {
            const std::uint32_t f = code & ~kForeign;
            return vertexBase[owner[f]] + edgeRank[foreignEdges[f]];
        }
        return vb + code;
    };
    const auto *src = ws.triangles.data() + r.triangle0;
    auto *dst = out.triangles.data() + r.triangleBase;
    for (std::uint32_t i = 0; i < r.triangleCount; ++i)
        dst[i] = {vertex(src[i][0]), vertex(src[i][1]), vertex(src[i][2])};

    if (!P.normals)
        return;
    const Index nb = s.normalBase[chunkIndex];
    const Index fb = nb + r.smoothCount;
    std::copy_n(ws.smoothNormals.begin() + r.smooth0, r.smoothCount, out.normals.begin() + nb);
    std::copy_n(ws.flatNormals.begin() + r.flat0, r.flatCount, out.normals.begin() + fb);
    const Index *normalBase = s.normalBase.data();
    const std::uint32_t *smoothRank = s.smoothRank.get();
    auto normal = [&](std::uint32_t code) -> Index {
        const std::uint32_t low = code & kLowMask;
        switch (code & ~kLowMask) {
        case kSmoothOwned:
            return nb + low;
        case kSmoothForeign:
            return normalBase[owner[low]] + smoothRank[foreignEdges[low]];
        default:
            return fb + low;
        }
    };
    const auto *nsrc = ws.triangleNormals.data() + r.triangle0;
    auto *ndst = out.triangleNormals.data() + r.triangleBase;
    for (std::uint32_t i = 0; i < r.triangleCount; ++i)
        ndst[i] = {normal(nsrc[i][0]), normal(nsrc[i][1]), normal(nsrc[i][2])};
}

/// Cuts exactly at a mesh vertex: every cut edge ending there produced its own (identical)
/// output vertex. Merge them into the first, so the slice is welded there too, and renumber.
/// Only runs when some vertex lies exactly on the hyperplane.
void weldAtVertices(const SliceScratch &s, TriMesh3 &out) {
    std::vector<std::array<Index, 2>> at; // (mesh vertex, output vertex)
    for (std::size_t k = 0; k < s.active.size(); ++k) {
        const ChunkSliceResult &r = s.results[k];
        const SliceWorkspace &ws = s.workspaces[r.workspace];
        const Index vb = s.vertexBase[s.active[k]];
        for (std::uint32_t i = 0; i < r.onPlaneCount; ++i) {
            const auto &op = ws.onPlane[r.onPlane0 + i];
            at.push_back({op[1], vb + op[0]});
        }
    }
    if (at.empty())
        return;
    std::sort(at.begin(), at.end());
    std::vector<Index> target(out.positions.size());
    for (std::size_t i = 0; i < target.size(); ++i)
        target[i] = static_cast<Index>(i);
    for (std::size_t i = 1; i < at.size(); ++i)
        if (at[i][0] == at[i - 1][0])
            target[at[i][1]] = target[at[i - 1][1]];
    // Renumber the survivors in order; merged vertices always point to an earlier survivor.
    std::vector<Index> newIndex(out.positions.size());
    Index n = 0;
    for (std::size_t i = 0; i < target.size(); ++i) {
        if (target[i] == i) {
            newIndex[i] = n;
            out.positions[n] = out.positions[i];
            if (!out.texcoords.empty())
                out.texcoords[n] = out.texcoords[i];
            ++n;
        } else {
            newIndex[i] = newIndex[target[i]];
        }
    }
    out.positions.resize(n);
    if (!out.texcoords.empty())
        out.texcoords.resize(n);
    for (auto &t : out.triangles)
        for (Index &v : t)
            v = newIndex[v];
}

/// After zero-area triangles were dropped (a point or a segment of the cross-section, where
/// vertices lie on the hyperplane) some vertices and normals may be used by no triangle any more:
/// remove them, keeping the order of the others.
void dropUnreferenced(TriMesh3 &out) {
    auto compact = [](std::size_t count, auto &&forEachIndex, auto &&move) {
        std::vector<Index> newIndex(count, 0);
        forEachIndex([&](Index &i) { newIndex[i] = 1; });
        Index n = 0;
        for (std::size_t i = 0; i < count; ++i) {
            if (!newIndex[i])
                continue;
            newIndex[i] = n;
            move(i, n);
            ++n;
        }
        if (n != count)
            forEachIndex([&](Index &i) { i = newIndex[i]; });
        return n;
    };
    const bool tex = !out.texcoords.empty();
    const Index vertices = compact(
        out.positions.size(),
        [&](auto &&f) {
            for (auto &t : out.triangles)
                for (Index &v : t)
                    f(v);
        },
        [&](std::size_t from, Index to) {
            out.positions[to] = out.positions[from];
            if (tex)
                out.texcoords[to] = out.texcoords[from];
        });
    out.positions.resize(vertices);
    if (tex)
        out.texcoords.resize(vertices);
    if (out.normals.empty())
        return;
    const Index normals = compact(
        out.normals.size(),
        [&](auto &&f) {
            for (auto &t : out.triangleNormals)
                for (Index &v : t)
                    f(v);
        },
        [&](std::size_t from, Index to) { out.normals[to] = out.normals[from]; });
    out.normals.resize(normals);
}

void makeParams(const PreparedMeshData &d, const Mat5 &objectToView, const SliceOptions &o,
                SliceParams &P) {
    const Mat4 L = objectToView.topLeftCorner<4, 4>();
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j)
            P.L[i][j] = L(i, j);
        P.T[i] = objectToView(i, 4);
    }
    const double det = L.determinant();
    P.mirror = det < 0 ? 1 : 0;
    // Normals are covectors: they map by the inverse transpose, which keeps them outward even for
    // a mirroring transform.
    const Mat4 N =
        (det != 0 && std::isfinite(det)) ? Mat4(L.inverse().transpose()) : Mat4::Identity();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 4; ++j)
            P.N[i][j] = N(i, j);
    P.W = o.w;
    P.texcoords = o.texcoords && !d.mesh.texcoords.empty();
    P.normals = o.normals;
    P.vertexNormals = !d.mesh.normals.empty();
    P.smoothCos =
        static_cast<float>(std::cos(degToRad(std::clamp(o.creaseAngleDegrees, 0.0, 180.0))));
    if (o.creaseAngleDegrees >= 180.0)
        P.smoothCos = -2.0f; // everything smooth
}

/// The chunks whose transformed box can meet the hyperplane. Under the affine map the view w of
/// a box is centre·row + t ± |row|·halfExtent; a small margin covers rounding, so a chunk with a
/// cut tetrahedron is never skipped.
void findActiveChunks(const PreparedMeshData &d, const SliceParams &P, SliceScratch &s,
                      std::size_t &activeTets) {
    s.active.clear();
    activeTets = 0;
    const double *row = P.L[3];
    const double absRow[4] = {std::abs(row[0]), std::abs(row[1]), std::abs(row[2]),
                              std::abs(row[3])};
    for (std::size_t c = 0; c < d.chunks.size(); ++c) {
        const MeshChunk &ch = d.chunks[c];
        double centre = P.T[3], radius = 0, magnitude = std::abs(P.T[3]) + std::abs(P.W);
        for (int a = 0; a < 4; ++a) {
            centre += row[a] * ch.centre[a];
            radius += absRow[a] * ch.halfExtent[a];
            magnitude += absRow[a] * std::abs(ch.centre[a]);
        }
        const double margin = 1e-9 * (magnitude + radius) + 1e-300;
        if (centre - radius - margin < P.W && centre + radius + margin >= P.W) {
            s.active.push_back(static_cast<Index>(c));
            activeTets += ch.tetEnd - ch.tetBegin;
        }
    }
}

void runSlice(const PreparedMeshData &d, const Mat5 &objectToView, const SliceOptions &options,
              SliceScratch &s, TriMesh3 &out) {
    SliceParams P;
    makeParams(d, objectToView, options, P);
    std::size_t activeTets = 0;
    findActiveChunks(d, P, s, activeTets);

    int participants = resolveThreads(options.threads);
    if (activeTets < kParallelMinTets)
        participants = 1;
    participants = static_cast<int>(std::min<std::size_t>(participants, s.active.size()));
    participants = std::max(participants, 1);

    if (s.edgeCapacity < d.edges.size()) {
        // Never cleared: only entries written earlier in the same slice are ever read.
        s.edgeRank.reset(new std::uint32_t[d.edges.size()]);
        s.smoothRank.reset(new std::uint32_t[d.edges.size()]);
        s.edgeCapacity = d.edges.size();
    }
    s.vertexBase.resize(d.chunks.size());
    s.normalBase.resize(d.chunks.size());
    s.results.resize(s.active.size());
    if (s.workspaces.size() < static_cast<std::size_t>(participants))
        s.workspaces.resize(participants);
    for (int i = 0; i < participants; ++i)
        prepareWorkspace(s.workspaces[i], d);

    const std::size_t activeCount = s.active.size();
    std::atomic<std::size_t> nextCut{0}, nextCopy{0};
    SpinBarrier barrier;
    runParallel(participants, [&](int index, int count) {
        SliceWorkspace &ws = s.workspaces[index];
        for (std::size_t k; (k = nextCut.fetch_add(1, std::memory_order_relaxed)) < activeCount;) {
            cutChunk(d, P, s, s.active[k], ws, s.results[k]);
            s.results[k].workspace = static_cast<std::uint32_t>(index);
        }
        barrier.arriveAndWait(count);
        if (index == 0) {
            Index vertices = 0, triangles = 0, normals = 0;
            for (std::size_t k = 0; k < activeCount; ++k) {
                ChunkSliceResult &r = s.results[k];
                s.vertexBase[s.active[k]] = vertices;
                s.normalBase[s.active[k]] = normals;
                r.triangleBase = triangles;
                vertices += r.positionCount;
                triangles += r.triangleCount;
                normals += r.smoothCount + r.flatCount;
            }
            // resize() instead of clear() + resize(): only growth writes new elements.
            out.positions.resize(vertices);
            out.triangles.resize(triangles);
            if (P.texcoords)
                out.texcoords.resize(vertices);
            else
                out.texcoords.clear();
            if (P.normals) {
                out.normals.resize(normals);
                out.triangleNormals.resize(triangles);
            } else {
                out.normals.clear();
                out.triangleNormals.clear();
            }
            out.segments.clear();
            out.triangleGroup.clear();
        }
        barrier.arriveAndWait(count);
        for (std::size_t k; (k = nextCopy.fetch_add(1, std::memory_order_relaxed)) < activeCount;)
            copyChunk(d, P, s, s.active[k], s.results[k], out);
    });
    weldAtVertices(s, out);
    for (std::size_t k = 0; k < activeCount; ++k) {
        if (s.results[k].dropped > 0) {
            dropUnreferenced(out);
            break;
        }
    }
}

} // namespace

} // namespace detail

void slice(const PreparedMesh &mesh, const Mat5 &objectToView, const SliceOptions &options,
           TriMesh3 &out) {
    const PreparedMeshData &d = mesh.data();
    std::unique_lock lock(d.scratchMutex, std::try_to_lock);
    if (lock.owns_lock()) {
        if (!d.scratch)
            d.scratch.reset(new detail::SliceScratch);
        detail::runSlice(d, objectToView, options, *d.scratch, out);
        return;
    }
    detail::SliceScratch own; // another thread is slicing this mesh right now
    detail::runSlice(d, objectToView, options, own, out);
}

TriMesh3 slice(const PreparedMesh &mesh, const Mat5 &objectToView, const SliceOptions &options) {
    TriMesh3 out;
    slice(mesh, objectToView, options, out);
    return out;
}

TriMesh3 slice(const TetMesh4 &mesh, const Mat5 &objectToView, const SliceOptions &options) {
    return slice(PreparedMesh(mesh), objectToView, options);
}

} // namespace fourveo
