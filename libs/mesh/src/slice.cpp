// The slicer: the cross-section of a prepared mesh by the hyperplane view w = W (paper section 3).
//
// Work is done per chunk, over the chunks whose transformed bounding box meets the hyperplane:
//  1. cut: transform the chunk's vertices, classify its tetrahedra (tie rule: w ≥ W is above),
//     list its cut edges once each, compute one point per cut edge, and emit the polygon of every
//     cut tetrahedron's case (kSliceCases, already oriented) as triangles. A cut edge gets one
//     output vertex, made by the chunk that owns the edge; the owner records the vertex's rank
//     among its outputs in edgeRank[edge]. Everything goes to the thread's arena in
//     chunk-relative form.
//     A cut at a vertex on the hyperplane (w = W, or within the rounding of the transform) is
//     keyed by the mesh vertex instead, so the slice is welded there too: every chunk that cuts
//     at the vertex claims it (an atomic maximum over chunk order), and
//  1.5 (only when there were such cuts) the first chunk that claimed it makes the output vertex.
//  2. copy: after prefix sums over the chunks (in chunk order), every chunk's arena part is copied
//     to its place in the output; references to outputs of other chunks are resolved as
//     vertexBase[owner] + edgeRank[edge] (or the vertex's winner and rank).
// The output therefore depends only on the chunk order, never on the threads.
#include <fourveo/mesh/slice.h>

#include "parallel.h"
#include "prepared_mesh_data.h"
#include "slice_cases.h"
#include "slice_scratch.h"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <new>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fourveo {

namespace detail {

namespace {

/// Slicing buffers kept between slices, shared by every mesh: a slice borrows one for its
/// duration and gives it back. Their contents never carry over (stamps and capacities make any
/// buffer fit any mesh), so what is kept is only warm, already-grown memory. Buffers kept per
/// mesh made two export jobs slicing the same instanced mesh allocate and zero fresh ones for
/// one of them every time. The pool holds as many buffers as slices ever ran at once; in front
/// of it each thread keeps its last one (ThreadScratch), so repeated slicing takes no lock.
class ScratchPool {
public:
    std::unique_ptr<SliceScratch> take() {
        {
            std::lock_guard lock(m_mutex);
            if (!m_free.empty()) {
                std::unique_ptr<SliceScratch> scratch = std::move(m_free.back());
                m_free.pop_back();
                return scratch;
            }
        }
        return std::make_unique<SliceScratch>();
    }
    void give(std::unique_ptr<SliceScratch> scratch) noexcept {
        std::lock_guard lock(m_mutex);
        try {
            m_free.push_back(std::move(scratch));
        } catch (const std::bad_alloc &) {
            // Out of memory: the buffers are freed instead of kept.
        }
    }

private:
    std::mutex m_mutex;
    std::vector<std::unique_ptr<SliceScratch>> m_free;
};

ScratchPool &scratchPool() {
    static ScratchPool *pool = new ScratchPool; // never destroyed: a slice may outlive main()
    return *pool;
}

/// Each thread keeps the buffers of its last slice, so a thread slicing again and again (an
/// export job) takes no lock; what a thread holds goes back to the pool when it ends (the
/// viewport's helper threads live for one frame).
struct ThreadScratch {
    std::unique_ptr<SliceScratch> scratch;
    ~ThreadScratch() {
        if (scratch)
            scratchPool().give(std::move(scratch));
    }
};
thread_local ThreadScratch t_scratch;

/// A scratch borrowed for one slice (the thread's own, else one from the pool), returned even
/// when the slice throws.
class BorrowedScratch {
public:
    BorrowedScratch()
        : m_scratch(t_scratch.scratch ? std::move(t_scratch.scratch) : scratchPool().take()) {}
    ~BorrowedScratch() {
        if (!t_scratch.scratch)
            t_scratch.scratch = std::move(m_scratch);
        else
            scratchPool().give(std::move(m_scratch));
    }
    BorrowedScratch(const BorrowedScratch &) = delete;
    BorrowedScratch &operator=(const BorrowedScratch &) = delete;
    SliceScratch &operator*() { return *m_scratch; }

private:
    std::unique_ptr<SliceScratch> m_scratch;
};

// Codes of a chunk's cut edges: two tag bits and an index.
constexpr std::uint32_t kTagShift = 30;
constexpr std::uint32_t kLowMask = (1u << kTagShift) - 1;
constexpr std::uint32_t kTagMask = ~kLowMask;
// Vertex codes: an owned edge's rank, a foreign edge's slot, or an atVertex list index.
constexpr std::uint32_t kOwned = 0u << kTagShift;
constexpr std::uint32_t kForeign = 1u << kTagShift;
constexpr std::uint32_t kAtVertex = 2u << kTagShift;
// Normal codes: smooth (owned edge, foreign edge, at a vertex) or flat.
constexpr std::uint32_t kSmoothOwned = 0u << kTagShift;
constexpr std::uint32_t kSmoothForeign = 1u << kTagShift;
constexpr std::uint32_t kSmoothAtVertex = 2u << kTagShift;
constexpr std::uint32_t kFlat = 3u << kTagShift;
/// Cut points closer than this (as a fraction of their edge) to an endpoint make their polygon
/// one to test for zero area. Away from the endpoints, the polygon of a tetrahedron that is not
/// a sliver (kSliverQuality), under a transform that is not badly conditioned
/// (kTestAllConditionNumber), has an area some nine orders of magnitude above rounding.
constexpr double kNearVertex = 1e-3;
/// Snap tolerance for vertices on the hyperplane, relative to the largest view |w| the mesh can
/// reach: far above the rounding of the transform (~1e-16), far below any modelled feature.
constexpr double kSnapRelative = 1e-12;
/// Transforms whose linear part has a larger condition number may turn any tetrahedron into a
/// sliver: then every polygon is tested.
constexpr double kTestAllConditionNumber = 1e3;
/// Below this many tetrahedra in the chunks to cut, waking the pool costs more than it saves.
constexpr std::size_t kParallelMinTets = 8192;

/// objectToView applied to points, as one fixed sequence of operations per coordinate:
/// (((L0·x + L1·y) + L2·z) + L3·w) + t. Every chunk transforms a vertex with this same code, so
/// all of them agree on its view position to the last bit.
struct PointTransform {
    alignas(16) double columns[4][4]; ///< column j of the linear part
    alignas(16) double translation[4];

    explicit PointTransform(const Mat5 &m) {
        for (int j = 0; j < 4; ++j) {
            for (int i = 0; i < 4; ++i)
                columns[j][i] = m(i, j);
            translation[j] = m(j, 4);
        }
    }

    void apply(const Vec4 &p, double *out) const {
#if defined(__SSE2__)
        for (int half = 0; half < 4; half += 2) {
            __m128d r = _mm_mul_pd(_mm_load_pd(columns[0] + half), _mm_set1_pd(p[0]));
            r = _mm_add_pd(r, _mm_mul_pd(_mm_load_pd(columns[1] + half), _mm_set1_pd(p[1])));
            r = _mm_add_pd(r, _mm_mul_pd(_mm_load_pd(columns[2] + half), _mm_set1_pd(p[2])));
            r = _mm_add_pd(r, _mm_mul_pd(_mm_load_pd(columns[3] + half), _mm_set1_pd(p[3])));
            _mm_storeu_pd(out + half, _mm_add_pd(r, _mm_load_pd(translation + half)));
        }
#else
        for (int i = 0; i < 4; ++i)
            out[i] = columns[0][i] * p[0] + columns[1][i] * p[1] + columns[2][i] * p[2] +
                     columns[3][i] * p[3] + translation[i];
#endif
    }
};

/// How the slicer tests boxes against the hyperplane view w = W.
struct BoxTest {
    Vec4 row = Vec4::Zero();    ///< the view-w row of the linear part
    Vec4 absRow = Vec4::Zero(); ///< |row|
    double t = 0;               ///< the view-w translation
    double W = 0;
    /// When view w is exactly ±(one object axis) (row ±e_axis, t = 0, as for the default
    /// camera), boxes are tested exactly; −1 otherwise.
    int axis = -1;
    bool negate = false;

    /// Whether a box can hold a tetrahedron with a vertex below W and one at or above it.
    bool meets(const Box4 &box) const {
        if (axis >= 0) {
            const double lo = negate ? -box.hi[axis] : box.lo[axis];
            const double hi = negate ? -box.lo[axis] : box.hi[axis];
            return lo < W && hi >= W;
        }
        // Under the affine map the view w of a box is centre·row + t ± |row|·halfExtent; a margin
        // covers all rounding, so a box with a cut tetrahedron is never skipped.
        double centre = t, radius = 0, magnitude = std::abs(t) + std::abs(W);
        for (int a = 0; a < 4; ++a) {
            const double c = 0.5 * (box.lo[a] + box.hi[a]), h = 0.5 * (box.hi[a] - box.lo[a]);
            centre += row[a] * c;
            radius += absRow[a] * h;
            magnitude += absRow[a] * std::abs(c);
        }
        const double margin = 1e-9 * (magnitude + radius) + 1e-300;
        return centre - radius - margin < W && centre + radius + margin >= W;
    }
};

struct SliceParams {
    explicit SliceParams(const Mat5 &m)
        : transform(m) {}
    PointTransform transform;
    Mat4 L = Mat4::Identity(); ///< linear part of objectToView
    Vec4 T = Vec4::Zero();     ///< translation
    BoxTest boxTest;
    Eigen::Matrix<double, 3, 4> N; ///< first three rows of the inverse transpose (normals)
    double W = 0;
    int mirror = 0; ///< 1 when det L < 0
    bool texcoords = false;
    bool normals = false;
    bool vertexNormals = false; ///< smooth normals possible (the mesh has vertex normals)
    float smoothCos = 1.0f;
    std::uint32_t stamp = 0;        ///< this slice, for vertex claims
    std::uint32_t testAllAreas = 0; ///< 1: test every polygon for zero area
    /// Vertices with |view w − W| at most this count as on the hyperplane for welding: cuts of
    /// their edges are placed at them. It covers the rounding of the view transform, so a vertex
    /// that lies on the hyperplane in exact arithmetic (a 45° turn, say) is treated as the exact
    /// tie it is, and the slice stays welded there. The sides (the tie rule) are not changed.
    double snapTolerance = 0;
};

inline bool normalise(Point3 &n) {
    const double len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (!(len2 > 0) || !std::isfinite(len2))
        return false;
    const double inv = 1.0 / std::sqrt(len2);
    n = {n[0] * inv, n[1] * inv, n[2] * inv};
    return true;
}

/// The view-space unit normal of a 4D normal with w dropped; a normal along w only (the surface
/// touches the hyperplane there) falls back to `fallback`, then to +z.
Point3 viewNormal(const SliceParams &P, const Vec4 &n, const Vec4 &fallback) {
    const Vec3 v = P.N * n;
    Point3 unit = {v[0], v[1], v[2]};
    if (normalise(unit))
        return unit;
    const Vec3 f = P.N * fallback;
    unit = {f[0], f[1], f[2]};
    if (normalise(unit))
        return unit;
    return {0, 0, 1};
}

inline std::uint64_t claimValue(std::uint32_t stamp, Index chunk) {
    return (std::uint64_t(stamp) << 32) | (0xffffffffu - chunk);
}

inline Index claimWinner(std::uint64_t claim) {
    return 0xffffffffu - Index(claim & 0xffffffffu);
}

void prepareWorkspace(SliceWorkspace &ws, const PreparedMeshData &d) {
    const std::size_t nv = d.maxLocalVertices, ne = d.maxLocalEdges;
    if (ws.view.size() < nv) {
        ws.view.resize(nv);
        ws.up.resize(nv);
        ws.onPlane.resize(nv);
        ws.vertexStamp.assign(nv, 0);
        ws.vertexSlot.resize(nv);
        // The stamps restart, so the edge stamps of earlier slices must not look current.
        std::fill(ws.edgeStamp.begin(), ws.edgeStamp.end(), 0);
        ws.stamp = 0;
    }
    if (ws.edgeStamp.size() < ne) {
        ws.edgeStamp.assign(ne, 0);
        ws.edgeSlot.resize(ne);
        ws.cutEdges.resize(ne);
        ws.cutPos.resize(ne);
        ws.cutNearVertex.resize(ne);
        ws.vertexOf.resize(ne);
        ws.normalOf.resize(ne);
        std::fill(ws.vertexStamp.begin(), ws.vertexStamp.end(), 0);
        ws.stamp = 0;
    }
    if (ws.cutTets.size() < kChunkTets) {
        ws.cutTets.resize(kChunkTets);
        ws.corners.resize(kChunkTets);
    }
    ws.clearArena();
}

/// Pass 1 for one chunk.
/// (Compiled once per combination of normals and texture coordinates, so the common
/// positions-only slice carries no attribute code.)
template <bool kNormals, bool kTexcoords>
void cutChunkWith(const PreparedMeshData &d, const SliceParams &P, SliceScratch &s,
                  Index chunkIndex, SliceWorkspace &ws, ChunkSliceResult &r) {
    const MeshChunk &ch = d.chunks[chunkIndex];
    const Vec4 *positions = d.mesh.positions.data();
    const Index ownedV = ch.ownedVertexCount();
    const Index localV = ch.localVertexCount();
    const Index ownedE = ch.ownedEdgeCount();
    const double W = P.W;

    r = ChunkSliceResult{};
    r.position0 = static_cast<std::uint32_t>(ws.positions.size());
    r.code0 = static_cast<std::uint32_t>(ws.codes.size());
    r.triangle0 = static_cast<std::uint32_t>(ws.triangles.size());
    r.smooth0 = static_cast<std::uint32_t>(ws.smoothNormals.size());
    r.flat0 = static_cast<std::uint32_t>(ws.flatNormals.size());
    r.atVertex0 = static_cast<std::uint32_t>(ws.atVertex.size());

    // View positions of the local vertices (owned ones contiguous, foreign ones gathered). Every
    // chunk computes a vertex with this same expression, so all agree on its side and position.
    Vec4 *view = ws.view.data();
    std::uint8_t *up = ws.up.data();
    std::uint8_t *onPlane = ws.onPlane.data();
    const double snap = P.snapTolerance;
    const PointTransform &X = P.transform;
    const Vec4 *owned = positions + ch.vertexBegin;
    for (Index l = 0; l < ownedV; ++l) {
        X.apply(owned[l], view[l].data());
        up[l] = view[l][3] >= W;
        onPlane[l] = std::abs(view[l][3] - W) <= snap;
    }
    const Index *foreign = d.foreignVertices.data() + ch.foreignVertexBegin;
    for (Index l = ownedV; l < localV; ++l) {
        X.apply(positions[foreign[l - ownedV]], view[l].data());
        up[l] = view[l][3] >= W;
        onPlane[l] = std::abs(view[l][3] - W) <= snap;
    }

    // Classify the tetrahedra of the blocks whose box meets the hyperplane.
    const auto *ltv = d.localTetVertices.data();
    std::uint32_t *cut = ws.cutTets.data();
    std::uint32_t cutCount = 0;
    // A pose (withPositions) has no block boxes: every block is classified, and each cut
    // tetrahedron tested for a sliver itself (below).
    const bool blockBoxes = !d.blocks.empty();
    for (Index b0 = ch.tetBegin; b0 < ch.tetEnd; b0 += kBlockTets) {
        if (blockBoxes && !P.boxTest.meets(d.blocks[b0 / kBlockTets]))
            continue;
        const Index b1 = std::min<Index>(ch.tetEnd, b0 + kBlockTets);
        const std::uint32_t sliver = blockBoxes && d.blockHasSliver[b0 / kBlockTets] ? 16u : 0u;
        for (Index t = b0; t < b1; ++t) {
            const auto &v = ltv[t];
            const unsigned mask = up[v[0]] | (up[v[1]] << 1) | (up[v[2]] << 2) | (up[v[3]] << 3);
            cut[cutCount] = ((t - ch.tetBegin) << 5) | sliver | mask;
            cutCount += (mask - 1u) < 14u; // 1..14: the tetrahedron meets the hyperplane
        }
    }
    // The sliver test of a pose, per cut tetrahedron: a block flag would cost the test of every
    // tetrahedron of the block, and only a sliver's own polygons can have zero area away from
    // its vertices (near them every polygon is tested anyway, see kNearVertex), so the triangles
    // kept are the ones the prepared flags would keep.
    if (!blockBoxes)
        for (std::uint32_t c = 0; c < cutCount; ++c)
            if (isSliver(d.mesh, ch.tetBegin + (cut[c] >> 5)))
                cut[c] |= 16u;
    if (cutCount == 0)
        return;

    // A: the cut edges, each once, in order of first appearance; corners as cut-list indices.
    if (++ws.stamp == 0) {
        std::fill(ws.edgeStamp.begin(), ws.edgeStamp.end(), 0);
        std::fill(ws.vertexStamp.begin(), ws.vertexStamp.end(), 0);
        ws.stamp = 1;
    }
    const std::uint32_t stamp = ws.stamp;
    std::uint32_t *edgeStamp = ws.edgeStamp.data();
    std::uint16_t *edgeSlot = ws.edgeSlot.data();
    std::uint16_t *cutEdges = ws.cutEdges.data();
    auto *corners = ws.corners.data();
    const auto *lte = d.localTetEdges.data();
    const auto &table = kSliceCases[P.mirror];
    std::uint32_t n = 0;
    auto corner = [&](std::uint16_t e) {
        const bool fresh = edgeStamp[e] != stamp;
        cutEdges[n] = e;
        const std::uint16_t index = fresh ? static_cast<std::uint16_t>(n) : edgeSlot[e];
        edgeSlot[e] = index;
        edgeStamp[e] = stamp;
        n += fresh;
        return index;
    };
    for (std::uint32_t c = 0; c < cutCount; ++c) {
        const SliceCase &sc = table[cut[c] & 15u];
        const auto &le = lte[ch.tetBegin + (cut[c] >> 5)];
        auto &k4 = corners[c];
        k4[0] = corner(le[sc.corners[0]]);
        k4[1] = corner(le[sc.corners[1]]);
        k4[2] = corner(le[sc.corners[2]]);
        // A triangle repeats its last corner: its second triangle (0, 2, 2) has no area.
        k4[3] = sc.cornerCount == 4 ? corner(le[sc.corners[3]]) : k4[2];
    }

    // B: one point per cut edge; the owned ones are this chunk's output vertices.
    Point3 *pos = ws.cutPos.data();
    std::uint32_t *codes = ws.codes.reserveMore(n);
    Point3 *outPos = ws.positions.reserveMore(n);
    Point3 *outTex = kTexcoords ? ws.texcoords.reserveMore(n) : nullptr;
    std::uint32_t *normalCodes = kNormals ? ws.normalCodes.reserveMore(n) : nullptr;
    Point3 *outSmooth = kNormals ? ws.smoothNormals.reserveMore(n) : nullptr;
    std::uint32_t *edgeRank = s.edgeRank.get();
    std::uint32_t *smoothRank = s.smoothRank.get();
    const Vec4 *meshNormals = d.mesh.normals.data();
    const Vec3 *meshTex = d.mesh.texcoords.data();
    const float *minCos = d.edgeMinCos.data();
    const auto *edgeEnds = d.localEdgeEnds.data() + ch.localEdgeBegin;
    std::uint32_t ownedCount = 0, smoothCount = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint16_t e = cutEdges[i];
        const auto &ends = edgeEnds[e];
        const std::uint16_t a = up[ends[0]] ? ends[1] : ends[0]; // below
        const std::uint16_t b = up[ends[0]] ? ends[0] : ends[1]; // above
        const Vec4 &va = view[a], &vb = view[b];
        const bool isOwned = e < ownedE;
        const Index foreignSlot = ch.foreignEdgeBegin + e - ownedE;
        // The global edge: for the owner's rank, and for the crease test of normals.
        const Index ge = isOwned ? ch.edgeBegin + e : (kNormals ? d.foreignEdges[foreignSlot] : 0);
        const bool smooth = kNormals && P.vertexNormals && minCos[ge] >= P.smoothCos;
        Point3 &p = pos[i];
        std::uint8_t &nearVertex = ws.cutNearVertex[i];
        nearVertex = 1;
        if (onPlane[a] | onPlane[b]) {
            // A cut at a vertex on the hyperplane (exactly, or within rounding: see snapTolerance)
            // is that vertex itself, bit for bit, whichever edge it came by.
            const std::uint16_t v = onPlane[b] ? b : a;
            const Vec4 &vv = view[v];
            p = {vv[0], vv[1], vv[2]};
            std::uint32_t slot = ws.vertexSlot[v];
            if (ws.vertexStamp[v] != stamp) {
                ws.vertexStamp[v] = stamp;
                slot = ws.vertexSlot[v] =
                    static_cast<std::uint32_t>(ws.atVertex.size() - r.atVertex0);
                AtVertex &at = *ws.atVertex.reserveMore(1);
                ws.atVertex.commit(1);
                at.vertex = d.globalVertex(ch, v);
                at.won = 0;
                at.position = p;
                // Claim the vertex: the largest claim is this slice's smallest chunk.
                std::atomic<std::uint64_t> &claim = s.vertexClaim[at.vertex];
                const std::uint64_t mine = claimValue(P.stamp, chunkIndex);
                std::uint64_t seen = claim.load(std::memory_order_relaxed);
                while (seen < mine &&
                       !claim.compare_exchange_weak(seen, mine, std::memory_order_relaxed)) {
                }
            }
            codes[i] = kAtVertex | slot;
            if constexpr (kNormals)
                normalCodes[i] = smooth ? (kSmoothAtVertex | slot) : kFlat;
            continue;
        }
        const double f = (W - va[3]) / (vb[3] - va[3]);
        p = {va[0] + f * (vb[0] - va[0]), va[1] + f * (vb[1] - va[1]), va[2] + f * (vb[2] - va[2])};
        nearVertex = !(f > kNearVertex && f < 1 - kNearVertex);
        if (!isOwned) {
            codes[i] = kForeign | foreignSlot;
            if constexpr (kNormals)
                normalCodes[i] = smooth ? (kSmoothForeign | foreignSlot) : kFlat;
            continue;
        }
        const std::uint32_t rank = ownedCount++;
        outPos[rank] = p;
        edgeRank[ge] = rank;
        codes[i] = kOwned | rank;
        if (kTexcoords || smooth) {
            const Index ga = d.globalVertex(ch, a), gb = d.globalVertex(ch, b);
            if constexpr (kTexcoords) {
                const Vec3 &ta = meshTex[ga], &tb = meshTex[gb];
                outTex[rank] = {ta[0] + f * (tb[0] - ta[0]), ta[1] + f * (tb[1] - ta[1]),
                                ta[2] + f * (tb[2] - ta[2])};
            }
            if (smooth) {
                const Vec4 &na = meshNormals[ga], &nb = meshNormals[gb];
                const std::uint32_t srank = smoothCount++;
                outSmooth[srank] = viewNormal(P, na + f * (nb - na), f < 0.5 ? na : nb);
                smoothRank[ge] = srank;
                normalCodes[i] = kSmoothOwned | srank;
            }
        }
        if (kNormals && !smooth)
            normalCodes[i] = kFlat;
    }
    ws.codes.commit(n);
    ws.positions.commit(ownedCount);
    if constexpr (kTexcoords)
        ws.texcoords.commit(ownedCount);
    if constexpr (kNormals) {
        ws.normalCodes.commit(n);
        ws.smoothNormals.commit(smoothCount);
    }

    // C: the triangles, 0-1-2 and for a quadrilateral 0-2-3; zero-area ones are dropped (which
    // also drops those with a repeated corner: two cuts at one vertex have the same position).
    std::array<std::uint16_t, 3> *tris = ws.triangles.reserveMore(2 * cutCount);
    std::uint32_t *triFlat = kNormals ? ws.triangleFlat.reserveMore(2 * cutCount) : nullptr;
    Point3 *flat = kNormals ? ws.flatNormals.reserveMore(cutCount) : nullptr;
    std::uint32_t triCount = 0, flatCount = 0, expected = 0;
    auto area = [](const Point3 &p0, const Point3 &p1, const Point3 &p2) {
        const double ux = p1[0] - p0[0], uy = p1[1] - p0[1], uz = p1[2] - p0[2];
        const double vx = p2[0] - p0[0], vy = p2[1] - p0[1], vz = p2[2] - p0[2];
        return Point3{uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    };
    auto isZero = [](const Point3 &n) { return n[0] == 0 && n[1] == 0 && n[2] == 0; };
    const std::uint8_t *nearVertex = ws.cutNearVertex.data();
    if constexpr (!kNormals) {
        for (std::uint32_t c = 0; c < cutCount; ++c) {
            const auto &k4 = corners[c];
            const unsigned count = table[cut[c] & 15u].cornerCount - 2u;
            expected += count;
            // A polygon of a well-shaped tetrahedron, with every corner well inside its edge,
            // has an area far above rounding: no test needed (see kNearVertex).
            if (!(P.testAllAreas | (cut[c] & 16u) | nearVertex[k4[0]] | nearVertex[k4[1]] |
                  nearVertex[k4[2]] | nearVertex[k4[3]])) {
                tris[triCount] = {k4[0], k4[1], k4[2]};
                tris[triCount + 1] = {k4[0], k4[2], k4[3]};
                triCount += count;
                continue;
            }
            // Both triangles, kept when their area is not zero (branch-free).
            const Point3 &p0 = pos[k4[0]], &p2 = pos[k4[2]];
            tris[triCount] = {k4[0], k4[1], k4[2]};
            triCount += !isZero(area(p0, pos[k4[1]], p2));
            tris[triCount] = {k4[0], k4[2], k4[3]};
            triCount += !isZero(area(p0, p2, pos[k4[3]]));
        }
    } else {
        for (std::uint32_t c = 0; c < cutCount; ++c) {
            const SliceCase &sc = table[cut[c] & 15u];
            const auto &k4 = corners[c];
            expected += sc.cornerCount - 2u;
            bool haveFlat = false;
            for (int tri = 0; tri + 2 < sc.cornerCount; ++tri) {
                const std::uint16_t i0 = k4[0], i1 = k4[tri + 1], i2 = k4[tri + 2];
                const Point3 fn = area(pos[i0], pos[i1], pos[i2]);
                if (isZero(fn))
                    continue;
                tris[triCount] = {i0, i1, i2};
                const unsigned mask = (normalCodes[i0] == kFlat ? 1u : 0u) |
                                      (normalCodes[i1] == kFlat ? 2u : 0u) |
                                      (normalCodes[i2] == kFlat ? 4u : 0u);
                if (mask && !haveFlat) {
                    Point3 unit = fn;
                    normalise(unit);
                    flat[flatCount++] = unit;
                    haveFlat = true;
                }
                triFlat[triCount] = mask ? ((flatCount - 1) << 3) | mask : 0u;
                ++triCount;
            }
        }
    }
    const std::uint32_t dropped = expected - triCount;
    ws.triangles.commit(triCount);
    if constexpr (kNormals) {
        ws.triangleFlat.commit(triCount);
        ws.flatNormals.commit(flatCount);
    }
    r.positionCount = ownedCount;
    r.codeCount = n;
    r.triangleCount = triCount;
    r.smoothCount = smoothCount;
    r.flatCount = flatCount;
    r.atVertexCount = static_cast<std::uint32_t>(ws.atVertex.size()) - r.atVertex0;
    r.dropped = dropped;
}

void cutChunk(const PreparedMeshData &d, const SliceParams &P, SliceScratch &s, Index chunkIndex,
              SliceWorkspace &ws, ChunkSliceResult &r) {
    if (P.normals)
        P.texcoords ? cutChunkWith<true, true>(d, P, s, chunkIndex, ws, r)
                    : cutChunkWith<true, false>(d, P, s, chunkIndex, ws, r);
    else
        P.texcoords ? cutChunkWith<false, true>(d, P, s, chunkIndex, ws, r)
                    : cutChunkWith<false, false>(d, P, s, chunkIndex, ws, r);
}

/// Pass 1.5 for one chunk: which of its cuts at vertices it makes (it claimed them first).
void rankAtVertices(const SliceParams &P, SliceScratch &s, Index chunkIndex, ChunkSliceResult &r) {
    AtVertex *at = s.workspaces[r.workspace].atVertex.data() + r.atVertex0;
    std::uint32_t won = 0;
    for (std::uint32_t i = 0; i < r.atVertexCount; ++i) {
        const std::uint64_t claim = s.vertexClaim[at[i].vertex].load(std::memory_order_relaxed);
        at[i].won = claim == claimValue(P.stamp, chunkIndex);
        if (at[i].won)
            s.vertexRank[at[i].vertex] = won++;
    }
    r.wonCount = won;
}

/// Pass 2 for one chunk: copy its arena part to the output, resolving chunk-relative codes.
void copyChunk(const PreparedMeshData &d, const SliceParams &P, SliceScratch &s, Index chunkIndex,
               const ChunkSliceResult &r, SliceWorkspace &local, TriMesh3 &out) {
    const SliceWorkspace &ws = s.workspaces[r.workspace];
    const Index vb = s.vertexBase[chunkIndex];
    const Point3 *pos = ws.positions.data() + r.position0;
    Vec3 *dstPos = out.positions.data() + vb;
    for (std::uint32_t i = 0; i < r.positionCount; ++i)
        dstPos[i] = Vec3(pos[i][0], pos[i][1], pos[i][2]);
    if (P.texcoords) {
        const Point3 *tex = ws.texcoords.data() + r.position0;
        Vec3 *dstTex = out.texcoords.data() + vb;
        for (std::uint32_t i = 0; i < r.positionCount; ++i)
            dstTex[i] = Vec3(tex[i][0], tex[i][1], tex[i][2]);
    }
    const AtVertex *at = ws.atVertex.data() + r.atVertex0;
    if (r.wonCount > 0) {
        Index v = s.atVertexBase[chunkIndex], nrm = s.atNormalBase[chunkIndex];
        for (std::uint32_t i = 0; i < r.atVertexCount; ++i) {
            if (!at[i].won)
                continue;
            const Point3 &p = at[i].position;
            out.positions[v] = Vec3(p[0], p[1], p[2]);
            const Index mv = at[i].vertex;
            if (P.texcoords)
                out.texcoords[v] = d.mesh.texcoords[mv];
            if (P.normals && P.vertexNormals) {
                const Point3 n = viewNormal(P, d.mesh.normals[mv], d.mesh.normals[mv]);
                out.normals[nrm++] = Vec3(n[0], n[1], n[2]);
            }
            ++v;
        }
    }
    const Index *foreignEdges = d.foreignEdges.data();
    const Index *owner = d.foreignEdgeOwner.data();
    const Index *vertexBase = s.vertexBase.data();
    const std::uint32_t *edgeRank = s.edgeRank.get();
    auto atVertexWinner = [&](std::uint32_t slot) {
        return claimWinner(s.vertexClaim[at[slot].vertex].load(std::memory_order_relaxed));
    };
    const std::uint32_t *codes = ws.codes.data() + r.code0;
    Index *vertexOf = local.vertexOf.data();
    for (std::uint32_t i = 0; i < r.codeCount; ++i) {
        const std::uint32_t code = codes[i], low = code & kLowMask;
        switch (code & kTagMask) {
        case kOwned:
            vertexOf[i] = vb + low;
            break;
        case kForeign:
            vertexOf[i] = vertexBase[owner[low]] + edgeRank[foreignEdges[low]];
            break;
        default:
            vertexOf[i] = s.atVertexBase[atVertexWinner(low)] + s.vertexRank[at[low].vertex];
            break;
        }
    }
    const auto *src = ws.triangles.data() + r.triangle0;
    auto *dst = out.triangles.data() + r.triangleBase;
    for (std::uint32_t i = 0; i < r.triangleCount; ++i)
        dst[i] = {vertexOf[src[i][0]], vertexOf[src[i][1]], vertexOf[src[i][2]]};

    if (!P.normals)
        return;
    const Index nb = s.normalBase[chunkIndex];
    const Index fb = nb + r.smoothCount + (P.vertexNormals ? r.wonCount : 0);
    const Point3 *smooth = ws.smoothNormals.data() + r.smooth0;
    for (std::uint32_t i = 0; i < r.smoothCount; ++i)
        out.normals[nb + i] = Vec3(smooth[i][0], smooth[i][1], smooth[i][2]);
    const Point3 *flat = ws.flatNormals.data() + r.flat0;
    for (std::uint32_t i = 0; i < r.flatCount; ++i)
        out.normals[fb + i] = Vec3(flat[i][0], flat[i][1], flat[i][2]);
    const Index *normalBase = s.normalBase.data();
    const std::uint32_t *smoothRank = s.smoothRank.get();
    const std::uint32_t *normalCodes = ws.normalCodes.data() + r.code0;
    Index *normalOf = local.normalOf.data();
    for (std::uint32_t i = 0; i < r.codeCount; ++i) {
        const std::uint32_t code = normalCodes[i], low = code & kLowMask;
        switch (code & kTagMask) {
        case kSmoothOwned:
            normalOf[i] = nb + low;
            break;
        case kSmoothForeign:
            normalOf[i] = normalBase[owner[low]] + smoothRank[foreignEdges[low]];
            break;
        case kSmoothAtVertex:
            normalOf[i] = s.atNormalBase[atVertexWinner(low)] + s.vertexRank[at[low].vertex];
            break;
        default:
            normalOf[i] = 0; // flat: never read
            break;
        }
    }
    const std::uint32_t *triFlat = ws.triangleFlat.data() + r.triangle0;
    auto *ndst = out.triangleNormals.data() + r.triangleBase;
    for (std::uint32_t i = 0; i < r.triangleCount; ++i) {
        const std::uint32_t mask = triFlat[i] & 7u;
        const Index flatIndex = fb + (triFlat[i] >> 3);
        for (int k = 0; k < 3; ++k)
            ndst[i][k] = (mask >> k) & 1u ? flatIndex : normalOf[src[i][k]];
    }
}

/// After zero-area triangles were dropped (where the cross-section degenerates to a point or a
/// segment at vertices on the hyperplane) some vertices and normals may be used by no triangle:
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
    P.L = objectToView.topLeftCorner<4, 4>();
    P.T = objectToView.topRightCorner<4, 1>();
    BoxTest &bt = P.boxTest;
    bt.row = P.L.row(3).transpose();
    bt.absRow = bt.row.cwiseAbs();
    bt.t = P.T[3];
    bt.W = o.w;
    // Exact when view w = ±x_axis: 0·x + … ± 1·x_axis + 0 is computed without rounding.
    for (int a = 0; a < 4 && bt.t == 0; ++a) {
        const bool unit = bt.absRow[a] == 1.0;
        int others = 0;
        for (int b = 0; b < 4; ++b)
            others += b != a && bt.row[b] != 0.0;
        if (unit && others == 0) {
            bt.axis = a;
            bt.negate = bt.row[a] < 0;
        }
    }
    const double det = P.L.determinant();
    P.testAllAreas = 1;
    if (P.L.allFinite() && P.T.allFinite()) { // (a transform that is not finite cuts nothing)
        const Eigen::JacobiSVD<Mat4> svd(P.L);
        const double smallest = svd.singularValues()[3], largest = svd.singularValues()[0];
        P.testAllAreas = !(smallest > 0 && largest <= kTestAllConditionNumber * smallest);
    }
    P.mirror = det < 0 ? 1 : 0;
    // Normals are covectors: they map by the inverse transpose, which keeps them outward even for
    // a mirroring transform.
    const Mat4 N =
        (det != 0 && std::isfinite(det)) ? Mat4(P.L.inverse().transpose()) : Mat4::Identity();
    P.N = N.topRows<3>();
    P.W = o.w;
    double magnitude = std::abs(P.T[3]) + std::abs(o.w);
    for (int a = 0; a < 4; ++a)
        magnitude +=
            std::abs(P.L(3, a)) * std::max(std::abs(d.bounds.lo[a]), std::abs(d.bounds.hi[a]));
    P.snapTolerance = std::isfinite(magnitude) ? kSnapRelative * magnitude : 0.0;
    P.texcoords = o.texcoords && !d.mesh.texcoords.empty();
    P.normals = o.normals;
    P.vertexNormals = !d.mesh.normals.empty();
    P.smoothCos =
        static_cast<float>(std::cos(degToRad(std::clamp(o.creaseAngleDegrees, 0.0, 180.0))));
    if (o.creaseAngleDegrees >= 180.0)
        P.smoothCos = -2.0f; // everything smooth
}

/// The chunks whose transformed box can meet the hyperplane.
void findActiveChunks(const PreparedMeshData &d, const SliceParams &P, SliceScratch &s,
                      std::size_t &activeTets) {
    s.active.clear();
    activeTets = 0;
    for (std::size_t c = 0; c < d.chunks.size(); ++c) {
        const MeshChunk &ch = d.chunks[c];
        if (P.boxTest.meets(ch.box)) {
            s.active.push_back(static_cast<Index>(c));
            activeTets += ch.tetEnd - ch.tetBegin;
        }
    }
}

void runSlice(const PreparedMeshData &d, const Mat5 &objectToView, const SliceOptions &options,
              SliceScratch &s, TriMesh3 &out) {
    SliceParams P(objectToView);
    makeParams(d, objectToView, options, P);
    std::size_t activeTets = 0;
    findActiveChunks(d, P, s, activeTets);

    int participants = resolveThreads(options.threads);
    if (activeTets < kParallelMinTets)
        participants = 1;
    participants = static_cast<int>(std::min<std::size_t>(participants, s.active.size()));
    participants = std::max(participants, 1);

    // Never cleared: only entries written earlier in the same slice are ever read.
    if (s.edgeCapacity < d.edges.size()) {
        s.edgeRank.reset(new std::uint32_t[d.edges.size()]);
        s.smoothRank.reset(new std::uint32_t[d.edges.size()]);
        s.edgeCapacity = d.edges.size();
    }
    if (s.vertexCapacity < d.mesh.vertexCount()) {
        s.vertexClaim.reset(new std::atomic<std::uint64_t>[d.mesh.vertexCount()]); // zeroed
        s.vertexRank.reset(new std::uint32_t[d.mesh.vertexCount()]);
        s.vertexCapacity = d.mesh.vertexCount();
        s.stamp = 0;
    }
    if (++s.stamp == 0) { // after 2³² slices: old claims could look current
        for (std::size_t v = 0; v < s.vertexCapacity; ++v)
            s.vertexClaim[v].store(0, std::memory_order_relaxed);
        s.stamp = 1;
    }
    P.stamp = s.stamp;
    s.vertexBase.resize(d.chunks.size());
    s.normalBase.resize(d.chunks.size());
    s.atVertexBase.resize(d.chunks.size());
    s.atNormalBase.resize(d.chunks.size());
    s.results.resize(s.active.size());
    if (s.copied.size() < s.active.size())
        s.copied = std::vector<std::atomic<std::uint8_t>>(s.active.size());
    for (std::size_t k = 0; k < s.active.size(); ++k)
        s.copied[k].store(0, std::memory_order_relaxed);
    if (s.workspaces.size() < static_cast<std::size_t>(participants))
        s.workspaces.resize(participants);
    for (int i = 0; i < participants; ++i)
        prepareWorkspace(s.workspaces[i], d);

    const std::size_t activeCount = s.active.size();
    std::atomic<std::size_t> nextCut{0}, nextRank{0};
    std::atomic<bool> anyAtVertex{false};
    SpinBarrier barrier;
    runParallel(participants, [&](int index, int count) {
        SliceWorkspace &ws = s.workspaces[index];
        bool atVertex = false;
        ws.mine.clear();
        for (std::size_t k; (k = nextCut.fetch_add(1, std::memory_order_relaxed)) < activeCount;) {
            ws.mine.push_back(static_cast<Index>(k));
            cutChunk(d, P, s, s.active[k], ws, s.results[k]);
            s.results[k].workspace = static_cast<std::uint32_t>(index);
            atVertex |= s.results[k].atVertexCount > 0;
        }
        if (atVertex)
            anyAtVertex.store(true, std::memory_order_relaxed);
        barrier.arriveAndWait(count);
        if (anyAtVertex.load(std::memory_order_relaxed)) {
            for (std::size_t k;
                 (k = nextRank.fetch_add(1, std::memory_order_relaxed)) < activeCount;)
                rankAtVertices(P, s, s.active[k], s.results[k]);
            barrier.arriveAndWait(count);
        }
        if (index == 0) {
            // Per chunk: its edge outputs, then the vertex outputs it won; normals likewise,
            // then its flat normals.
            Index vertices = 0, triangles = 0, normals = 0;
            for (std::size_t k = 0; k < activeCount; ++k) {
                ChunkSliceResult &r = s.results[k];
                const Index c = s.active[k];
                s.vertexBase[c] = vertices;
                s.atVertexBase[c] = vertices + r.positionCount;
                s.normalBase[c] = normals;
                s.atNormalBase[c] = normals + r.smoothCount;
                r.triangleBase = triangles;
                vertices += r.positionCount + r.wonCount;
                triangles += r.triangleCount;
                normals += r.smoothCount + (P.vertexNormals ? r.wonCount : 0) + r.flatCount;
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
        // Each participant first copies what it cut (that part of its arena is still in its
        // cache), then helps with whatever is left (a participant may have been descheduled).
        auto copy = [&](std::size_t k) {
            if (s.copied[k].load(std::memory_order_relaxed) == 0 &&
                s.copied[k].exchange(1, std::memory_order_relaxed) == 0)
                copyChunk(d, P, s, s.active[k], s.results[k], ws, out);
        };
        for (const Index k : ws.mine)
            copy(k);
        for (std::size_t k = 0; k < activeCount; ++k)
            copy((k + static_cast<std::size_t>(index) * activeCount / count) % activeCount);
    });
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
    out.w.clear(); // a slice has no per-vertex view w (TriMesh3::w): it all lies at options.w
    out.topologyKey = 0;
    detail::BorrowedScratch scratch;
    detail::runSlice(d, objectToView, options, *scratch, out);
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
