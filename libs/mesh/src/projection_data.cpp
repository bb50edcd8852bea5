// Cells, cell faces and feature edges for projections.
#include "projection_data.h"

#include "parallel.h"

#include <fourveo/math/vector4.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <tuple>

namespace fourveo::detail {

void destroy(ProjectionData *data) {
    delete data;
}

namespace {

constexpr Index kNone = std::numeric_limits<Index>::max();

/// Face f of a tetrahedron (opposite vertex f), wound as its boundary.
constexpr std::array<std::array<int, 3>, 4> kFaceCorners = {
    {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};

/// Face uses (4·tet + face) grouped by their three vertices: group g is
/// uses[offsets[g] .. offsets[g + 1]), sorted, and groups come in order of their first use.
struct FaceGroups {
    std::vector<Index> uses;
    std::vector<Index> offsets;
    std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    const Index *begin(std::size_t g) const { return uses.data() + offsets[g]; }
    const Index *end(std::size_t g) const { return uses.data() + offsets[g + 1]; }
    std::size_t count(std::size_t g) const { return offsets[g + 1] - offsets[g]; }
};

/// Faces are filed under their smallest vertex and sorted inside that (small) bucket.
FaceGroups matchFaces(const TetMesh4 &m) {
    const std::size_t nv = m.positions.size();
    std::vector<Index> offset(nv + 1, 0);
    // The face's three vertices in ascending order, by a min/max network (the middle one is
    // what the smallest and largest leave of the three, by xor, repeated vertices included):
    // this runs twice for every face of every tetrahedron.
    auto sorted = [&](Index use) {
        const Tet &k = m.tets[use / 4];
        const auto &corners = kFaceCorners[use % 4];
        const Index x = k[corners[0]], y = k[corners[1]], z = k[corners[2]];
        const Index lo = std::min({x, y, z}), hi = std::max({x, y, z});
        return std::array<Index, 3>{lo, x ^ y ^ z ^ lo ^ hi, hi};
    };
    const Index uses = static_cast<Index>(4 * m.tets.size());
    // Counting and filling the buckets run in parallel: the order inside a bucket does not
    // matter, as each bucket is sorted by (mid, high, use) below.
    const int threads = hardwareThreads();
    constexpr std::size_t kGrain = 1 << 16;
    parallelFor(threads, uses, kGrain, [&](std::size_t b, std::size_t e) {
        for (std::size_t u = b; u < e; ++u) {
            const Tet &k = m.tets[u / 4];
            const auto &corners = kFaceCorners[u % 4];
            const Index lo = std::min({k[corners[0]], k[corners[1]], k[corners[2]]});
            std::atomic_ref<Index>(offset[lo + 1]).fetch_add(1, std::memory_order_relaxed);
        }
    });
    for (std::size_t v = 0; v < nv; ++v)
        offset[v + 1] += offset[v];
    struct Entry {
        Index mid, high, use;
    };
    std::vector<Entry> entries(uses);
    {
        std::vector<Index> fill(offset.begin(), offset.end() - 1);
        parallelFor(threads, uses, kGrain, [&](std::size_t b, std::size_t e) {
            for (std::size_t u = b; u < e; ++u) {
                const auto f = sorted(static_cast<Index>(u));
                const Index slot =
                    std::atomic_ref<Index>(fill[f[0]]).fetch_add(1, std::memory_order_relaxed);
                entries[slot] = {f[1], f[2], static_cast<Index>(u)};
            }
        });
    }
    // Groups in bucket order first: (first use, start in entries). The buckets are sorted in
    // parallel, in fixed ranges of vertices whose lists are then joined in order, so the result
    // is the same for any number of threads.
    constexpr std::size_t kRanges = 64;
    const std::size_t perRange = (nv + kRanges - 1) / kRanges;
    std::vector<std::vector<std::array<Index, 2>>> foundIn(kRanges);
    parallelFor(hardwareThreads(), kRanges, 1, [&](std::size_t rangeBegin, std::size_t rangeEnd) {
        for (std::size_t r = rangeBegin; r < rangeEnd; ++r) {
            auto &list = foundIn[r];
            for (std::size_t v = r * perRange; v < std::min(nv, (r + 1) * perRange); ++v) {
                auto b = entries.begin() + offset[v], e = entries.begin() + offset[v + 1];
                std::sort(b, e, [](const Entry &x, const Entry &y) {
                    return std::tie(x.mid, x.high, x.use) < std::tie(y.mid, y.high, y.use);
                });
                for (auto i = b; i != e; ++i)
                    if (i == b || i->mid != (i - 1)->mid || i->high != (i - 1)->high)
                        list.push_back({i->use, static_cast<Index>(i - entries.begin())});
            }
        }
    });
    std::size_t groupCount = 0;
    for (const auto &list : foundIn)
        groupCount += list.size();
    std::vector<std::array<Index, 2>> found;
    found.reserve(groupCount + 1);
    for (auto &list : foundIn) {
        found.insert(found.end(), list.begin(), list.end());
        std::vector<std::array<Index, 2>>().swap(list);
    }
    found.push_back({kNone, uses}); // sentinel: end of the last group
    // Groups in order of their first use: a group's first use is its smallest, so walking the
    // uses in order and taking each group at its first use orders them without a sort (a sort
    // of millions of groups by an indirect key took most of this function's time).
    std::vector<Index> groupAt(uses, kNone);
    for (std::size_t g = 0; g + 1 < found.size(); ++g)
        groupAt[found[g][0]] = static_cast<Index>(g);
    FaceGroups groups;
    groups.uses.reserve(uses);
    groups.offsets.reserve(found.size());
    groups.offsets.push_back(0);
    for (Index u = 0; u < uses; ++u) {
        const Index g = groupAt[u];
        if (g == kNone)
            continue;
        for (Index i = found[g][1]; i < found[g + 1][1]; ++i)
            groups.uses.push_back(entries[i].use);
        groups.offsets.push_back(static_cast<Index>(groups.uses.size()));
    }
    return groups;
}

/// Cells: the mesh's own; tetrahedra in none are grouped with face neighbours in the same
/// 3-flat (parallel outward normals) by flood fill.
void assignCells(const TetMesh4 &m, const FaceGroups &groups, ProjectionData &p) {
    p.tetCell = m.cellOfTet();
    std::int32_t next = static_cast<std::int32_t>(m.cellCount());
    const std::size_t nt = m.tets.size();
    if (std::none_of(p.tetCell.begin(), p.tetCell.end(), [](std::int32_t c) { return c < 0; })) {
        p.cellCount = static_cast<std::size_t>(next);
        return;
    }
    std::vector<Index> neighbour(4 * nt, kNone);
    for (std::size_t g = 0; g < groups.size(); ++g) {
        if (groups.count(g) == 2) { // non-manifold faces never join cells
            const Index *u = groups.begin(g);
            neighbour[u[0]] = u[1];
            neighbour[u[1]] = u[0];
        }
    }
    std::vector<Vec4> unit(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const Vec4 n = m.tetNormal(t);
        const double len = n.norm();
        unit[t] = len > 0 && std::isfinite(len) ? Vec4(n / len) : Vec4::Zero();
    }
    constexpr double kParallel = 1.0 - 1e-9;
    std::vector<Index> stack;
    for (std::size_t seed = 0; seed < nt; ++seed) {
        if (p.tetCell[seed] >= 0)
            continue;
        const std::int32_t cell = next++;
        p.tetCell[seed] = cell;
        ++p.derivedCellCount;
        stack.assign(1, static_cast<Index>(seed));
        while (!stack.empty()) {
            const Index t = stack.back();
            stack.pop_back();
            if (unit[t].isZero())
                continue; // a degenerate tetrahedron is a cell of its own
            for (int f = 0; f < 4; ++f) {
                const Index u = neighbour[4 * t + f];
                if (u == kNone)
                    continue;
                const Index o = u / 4;
                if (p.tetCell[o] >= 0 || unit[t].dot(unit[o]) < kParallel)
                    continue;
                p.tetCell[o] = cell;
                stack.push_back(o);
            }
        }
    }
    p.cellCount = static_cast<std::size_t>(next);
}

/// Whether triangles (a, b, c) and (a, b, d) lie in one 2-plane of 4-space.
bool coplanar(const Vec4 &a, const Vec4 &b, const Vec4 &c, const Vec4 &d) {
    const Vec4 u = b - a;
    const double uu = u.squaredNorm();
    if (!(uu > 0))
        return true;
    Vec4 v = c - a;
    v -= (v.dot(u) / uu) * u;
    Vec4 r = d - a;
    const double scale = std::max(r.norm(), std::sqrt(uu));
    r -= (r.dot(u) / uu) * u;
    const double vv = v.squaredNorm();
    if (vv > 0)
        r -= (r.dot(v) / vv) * v;
    return r.norm() <= 1e-9 * scale;
}

} // namespace

const ProjectionData &projectionData(const PreparedMeshData &d) {
    std::call_once(d.projectionOnce, [&d] {
        auto p = std::unique_ptr<ProjectionData, ScratchDeleter>(new ProjectionData);
        static std::atomic<std::uint64_t> lastId{0};
        p->id = ++lastId;
        const TetMesh4 &m = d.mesh;
        const auto groups = matchFaces(m);
        assignCells(m, groups, *p);

        // Cell faces, as face uses in mesh order.
        std::vector<Index> faceUses;
        for (std::size_t g = 0; g < groups.size(); ++g) {
            const Index first = *groups.begin(g);
            const std::int32_t c = p->tetCell[first / 4];
            const bool between = std::any_of(groups.begin(g), groups.end(g),
                                             [&](Index u) { return p->tetCell[u / 4] != c; });
            if (groups.count(g) == 1 || between)
                faceUses.push_back(first);
        }

        std::vector<Index> local(m.positions.size(), kNone);
        auto vertex = [&](Index v) {
            if (local[v] == kNone) {
                local[v] = static_cast<Index>(p->vertices.size());
                p->vertices.push_back(v);
            }
            return local[v];
        };
        p->faces.reserve(faceUses.size());
        for (Index u : faceUses) {
            const Tet &k = m.tets[u / 4];
            const auto &fc = kFaceCorners[u % 4];
            p->faces.push_back({vertex(k[fc[0]]), vertex(k[fc[1]]), vertex(k[fc[2]])});
        }

        if (m.polylineCount() > 0) {
            for (std::size_t l = 0; l + 1 < m.polylineOffsets.size(); ++l)
                for (Index i = m.polylineOffsets[l]; i + 1 < m.polylineOffsets[l + 1]; ++i) {
                    const Index a = m.polylineVertices[i], b = m.polylineVertices[i + 1];
                    if (a != b)
                        p->edges.push_back({vertex(a), vertex(b)});
                }
        } else {
            // Feature edges from the cell faces: an edge whose cell-face triangles do not all
            // lie in one plane. Edges are identified by the prepared mesh's edge ids.
            p->derivedEdges = true;
            // (edge id, face index) for the three edges of every cell face, sorted by edge and
            // then face: a counting sort by edge id (the ids are dense), filled in face order.
            std::vector<Index> faceEdges(3 * faceUses.size());
            for (std::size_t f = 0; f < faceUses.size(); ++f) {
                const Index t = faceUses[f] / 4;
                const MeshChunk &ch = d.chunks[d.chunkOfTet(t)];
                const auto &fc = kFaceCorners[faceUses[f] % 4];
                for (int i = 0; i < 3; ++i) {
                    const int a = fc[i], b = fc[(i + 1) % 3];
                    int slot = 0;
                    while (!((kEdgeSlot[slot][0] == std::min(a, b)) &&
                             kEdgeSlot[slot][1] == std::max(a, b)))
                        ++slot;
                    faceEdges[3 * f + std::size_t(i)] = d.globalEdge(ch, d.localTetEdges[t][slot]);
                }
            }
            std::vector<Index> edgeStart(d.edges.size() + 1, 0);
            for (const Index e : faceEdges)
                ++edgeStart[e + 1];
            for (std::size_t e = 0; e < d.edges.size(); ++e)
                edgeStart[e + 1] += edgeStart[e];
            std::vector<std::array<Index, 2>> around(faceEdges.size());
            {
                std::vector<Index> fill(edgeStart.begin(), edgeStart.end() - 1);
                for (std::size_t k = 0; k < faceEdges.size(); ++k)
                    around[fill[faceEdges[k]]++] = {faceEdges[k], static_cast<Index>(k / 3)};
            }
            const auto &faces = p->faces;
            const auto &verts = p->vertices;
            for (std::size_t i = 0; i < around.size();) {
                std::size_t j = i;
                while (j < around.size() && around[j][0] == around[i][0])
                    ++j;
                const auto &edge = d.edges[around[i][0]];
                const Index la = local[edge[0]], lb = local[edge[1]];
                auto third = [&](Index f) {
                    for (Index v : faces[f])
                        if (v != la && v != lb)
                            return v;
                    return la;
                };
                const Vec4 &a = m.positions[edge[0]], &b = m.positions[edge[1]];
                const Vec4 &c = m.positions[verts[third(around[i][1])]];
                bool feature = false;
                for (std::size_t k = i + 1; k < j && !feature; ++k)
                    feature = !coplanar(a, b, c, m.positions[verts[third(around[k][1])]]);
                if (feature)
                    p->edges.push_back({la, lb});
                i = j;
            }
        }
        d.projection = std::move(p);
    });
    return *d.projection;
}

} // namespace fourveo::detail
