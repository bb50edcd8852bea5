#include <fourveo/mesh/validate.h>

#include "tet_faces.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace fourveo {

void flipTet(TetMesh4 &mesh, std::size_t t) {
    std::swap(mesh.tets[t][2], mesh.tets[t][3]);
}

namespace {

constexpr Index kNone = std::numeric_limits<Index>::max();

inline std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
    // splitmix64-style mixing of one more word into the hash.
    h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ull;
    return h ^ (h >> 29);
}

// Open-addressing table from a cell hash to the first kept vertex filed under it. Different cells
// with equal hashes share a chain; every candidate is checked by distance, so that is harmless.
class CellTable {
public:
    explicit CellTable(std::size_t expected) {
        std::size_t cap = 16;
        while (cap < 2 * expected)
            cap <<= 1;
        keys_.assign(cap, 0);
        heads_.assign(cap, kNone);
        mask_ = cap - 1;
    }
    Index find(std::uint64_t key) const {
        for (std::size_t i = key & mask_;; i = (i + 1) & mask_) {
            if (heads_[i] == kNone)
                return kNone;
            if (keys_[i] == key)
                return heads_[i];
        }
    }
    /// Files v under key; returns the previous head (the chain continues there).
    Index insert(std::uint64_t key, Index v) {
        for (std::size_t i = key & mask_;; i = (i + 1) & mask_) {
            if (heads_[i] == kNone) {
                keys_[i] = key;
                heads_[i] = v;
                return kNone;
            }
            if (keys_[i] == key) {
                const Index previous = heads_[i];
                heads_[i] = v;
                return previous;
            }
        }
    }

private:
    std::vector<std::uint64_t> keys_;
    std::vector<Index> heads_;
    std::size_t mask_ = 0;
};

// The edge of the cells findWelds first tries: about the spacing of the vertices (a 3-dimensional
// boundary of n vertices in a box of extent E: E / ∛n), so that a cell holds about one vertex and
// a vertex is rarely near a wall — one cell is looked in, not the 16 of cells 2·tolerance wide.
double spacingCellSize(const std::vector<Vec4> &positions, double tolerance) {
    Vec4 lo = Vec4::Constant(std::numeric_limits<double>::max()), hi = -lo;
    for (const Vec4 &p : positions) {
        if (p.allFinite()) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    }
    const double extent = (hi - lo).maxCoeff();
    const double spacing =
        extent / std::cbrt(static_cast<double>(std::max<std::size_t>(positions.size(), 1)));
    return std::isfinite(spacing) ? std::max(2.0 * tolerance, spacing) : 2.0 * tolerance;
}

// Maps every vertex to the kept vertex it merges into (kept vertices map to themselves, and the
// kept one is always the lowest-numbered of its cluster). Returns the number of kept vertices, or
// kNone when more than `budget` candidates were compared: the cells were too coarse for how the
// vertices crowd (a dense cluster beside a far outlier), and the caller retries with finer ones.
// Cells are at least 2·tolerance wide, so that a vertex within tolerance of p lies in p's cell or
// in the next one along an axis where p is within tolerance of a cell wall.
std::size_t findWelds(const std::vector<Vec4> &positions, double tolerance, double cellSize,
                      std::size_t budget, std::vector<Index> &target) {
    const std::size_t n = positions.size();
    target.assign(n, kNone);
    CellTable table(n);
    std::vector<Index> next(n, kNone);
    std::size_t kept = 0;
    std::size_t compared = 0;
    const bool exact = !(tolerance > 0.0);
    const double inv = exact ? 0.0 : 1.0 / std::max(cellSize, 2.0 * tolerance);
    // The tolerance in cell units, a little widened so that rounding in p·inv never hides a
    // neighbour cell; looking in one cell too many costs a probe, never a wrong weld.
    const double reach = tolerance * inv * (1.0 + 1e-6) + 1e-12;
    const double tol2 = tolerance * tolerance;
    constexpr double kLimit = 4.0e18;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec4 &p = positions[i];
        if (!p.allFinite()) {
            target[i] = static_cast<Index>(i);
            ++kept;
            continue;
        }
        std::int64_t cell[4];
        // Along each axis, the cells to look in: p's own and, when p is within reach of a wall,
        // the one beyond it (never both walls: a cell is at least 2·tolerance wide).
        std::int64_t neighbour[4] = {0, 0, 0, 0};
        std::uint64_t ownKey = 0;
        if (exact) {
            for (int a = 0; a < 4; ++a) {
                const double c = p[a] == 0.0 ? 0.0 : p[a]; // −0 and +0 are the same point
                std::uint64_t bits;
                std::memcpy(&bits, &c, sizeof bits);
                ownKey = mix(ownKey, bits);
            }
        } else {
            for (int a = 0; a < 4; ++a) {
                const double scaled = std::clamp(p[a] * inv, -kLimit, kLimit);
                const double f = std::floor(scaled);
                cell[a] = static_cast<std::int64_t>(f);
                const double fraction = scaled - f;
                neighbour[a] = fraction <= reach ? -1 : (1.0 - fraction <= reach ? 1 : 0);
                ownKey = mix(ownKey, static_cast<std::uint64_t>(cell[a]));
            }
        }
        int probeMask = 0; // the axes with a neighbour cell, as bits
        for (int a = 0; a < 4; ++a)
            probeMask |= neighbour[a] != 0 ? 1 << a : 0;
        Index match = kNone;
        // Every subset of those axes: p's cell (the empty subset) and the neighbours.
        for (int probe = probeMask;; probe = (probe - 1) & probeMask) {
            std::uint64_t key = ownKey;
            if (probe != 0) {
                key = 0;
                for (int a = 0; a < 4; ++a)
                    key = mix(key, static_cast<std::uint64_t>(
                                       cell[a] + ((probe >> a) & 1 ? neighbour[a] : 0)));
            }
            for (Index j = table.find(key); j != kNone; j = next[j]) {
                const bool near =
                    exact ? positions[j] == p : (positions[j] - p).squaredNorm() <= tol2;
                if (near && j < match)
                    match = j;
                ++compared;
            }
            if (probe == 0)
                break;
        }
        if (compared > budget)
            return kNone;
        if (match != kNone) {
            target[i] = match;
        } else {
            target[i] = static_cast<Index>(i);
            next[i] = table.insert(ownKey, static_cast<Index>(i));
            ++kept;
        }
    }
    return kept;
}

template <typename T>
void compactByVertex(std::vector<T> &values, const std::vector<Index> &target) {
    if (values.empty())
        return;
    std::size_t out = 0;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (target[i] == i)
            values[out++] = values[i];
    values.resize(out);
}

// Rewrites the polylines through `map` (old vertex → new vertex, kNone to drop it): neighbours
// that became one vertex collapse, and a polyline left with fewer than two vertices is dropped.
template <typename Map>
void rebuildPolylines(TetMesh4 &mesh, Map &&map) {
    if (mesh.polylineOffsets.empty())
        return;
    std::vector<Index> offsets{0};
    std::vector<Index> vertices;
    for (std::size_t p = 0; p + 1 < mesh.polylineOffsets.size(); ++p) {
        const std::size_t start = vertices.size();
        for (Index i = mesh.polylineOffsets[p]; i < mesh.polylineOffsets[p + 1]; ++i) {
            if (i >= mesh.polylineVertices.size())
                break;
            const Index v = map(mesh.polylineVertices[i]);
            if (v != kNone && (vertices.size() == start || vertices.back() != v))
                vertices.push_back(v);
        }
        if (vertices.size() - start < 2)
            vertices.resize(start);
        else
            offsets.push_back(static_cast<Index>(vertices.size()));
    }
    mesh.polylineVertices = std::move(vertices);
    mesh.polylineOffsets = offsets.size() > 1 ? std::move(offsets) : std::vector<Index>{};
}

// Rewrites the cells through `map` (old tetrahedron → new, kNone to drop it); a cell left empty
// is dropped (a 4DO cell needs at least one tetrahedron).
template <typename Map>
void rebuildCells(TetMesh4 &mesh, Map &&map) {
    if (mesh.cellOffsets.empty())
        return;
    std::vector<Index> offsets{0};
    std::vector<Index> members;
    for (std::size_t c = 0; c + 1 < mesh.cellOffsets.size(); ++c) {
        const std::size_t start = members.size();
        for (Index i = mesh.cellOffsets[c]; i < mesh.cellOffsets[c + 1]; ++i) {
            if (i >= mesh.cellTets.size())
                break;
            const Index t = map(mesh.cellTets[i]);
            if (t != kNone)
                members.push_back(t);
        }
        if (members.size() > start)
            offsets.push_back(static_cast<Index>(members.size()));
    }
    mesh.cellTets = std::move(members);
    mesh.cellOffsets = offsets.size() > 1 ? std::move(offsets) : std::vector<Index>{};
}

std::size_t weld(TetMesh4 &mesh, double tolerance) {
    std::vector<Index> target;
    // Coarse cells first; cells of 2·tolerance (at most 16 looked in per vertex, and few vertices
    // more than tolerance apart fit in one) when they crowd. Either gives the same welds.
    const std::size_t n = mesh.positions.size();
    std::size_t kept = tolerance > 0.0 ? findWelds(mesh.positions, tolerance,
                                                   spacingCellSize(mesh.positions, tolerance),
                                                   8 * n + 4096, target)
                                       : kNone;
    if (kept == kNone)
        kept = findWelds(mesh.positions, tolerance, 0.0, std::numeric_limits<std::size_t>::max(),
                         target);
    const std::size_t welded = mesh.positions.size() - kept;
    if (welded == 0)
        return 0;
    // New numbering of kept vertices; merged ones take their target's number.
    std::vector<Index> renumber(mesh.positions.size());
    Index nextIndex = 0;
    for (std::size_t i = 0; i < renumber.size(); ++i)
        renumber[i] = target[i] == i ? nextIndex++ : renumber[target[i]];
    compactByVertex(mesh.positions, target);
    compactByVertex(mesh.normals, target);
    compactByVertex(mesh.texcoords, target);
    compactByVertex(mesh.colors, target);
    const std::size_t oldCount = renumber.size();
    auto remap = [&](Index v) { return v < oldCount ? renumber[v] : v; };
    for (Tet &t : mesh.tets)
        for (Index &v : t)
            v = remap(v);
    rebuildPolylines(mesh, remap);
    return welded;
}

// Removes the tetrahedra with remove[t] != 0; per-tetrahedron arrays and cells follow.
std::size_t removeTets(TetMesh4 &mesh, const std::vector<std::uint8_t> &remove) {
    const std::size_t nt = mesh.tets.size();
    std::vector<Index> renumber(nt, kNone);
    std::size_t out = 0;
    for (std::size_t t = 0; t < nt; ++t) {
        if (remove[t])
            continue;
        renumber[t] = static_cast<Index>(out);
        mesh.tets[out] = mesh.tets[t];
        if (mesh.tetColors.size() == nt)
            mesh.tetColors[out] = mesh.tetColors[t];
        if (mesh.tetMaterial.size() == nt)
            mesh.tetMaterial[out] = mesh.tetMaterial[t];
        ++out;
    }
    const std::size_t dropped = nt - out;
    if (dropped == 0)
        return 0;
    mesh.tets.resize(out);
    if (mesh.tetColors.size() == nt)
        mesh.tetColors.resize(out);
    if (mesh.tetMaterial.size() == nt)
        mesh.tetMaterial.resize(out);
    rebuildCells(mesh, [&](Index t) { return t < nt ? renumber[t] : kNone; });
    return dropped;
}

bool hasRepeatedVertex(const Tet &k) {
    return k[0] == k[1] || k[0] == k[2] || k[0] == k[3] || k[1] == k[2] || k[1] == k[3] ||
           k[2] == k[3];
}

// Makes every connected component (across faces shared by exactly two tetrahedra) consistently
// oriented by breadth-first propagation, then flips components whose 4-volume is negative.
void orient(TetMesh4 &mesh, RepairReport &report) {
    const std::size_t nv = mesh.positions.size();
    const std::size_t nt = mesh.tets.size();
    std::vector<std::uint8_t> skip(nt, 0);
    for (std::size_t t = 0; t < nt; ++t) {
        const Tet &k = mesh.tets[t];
        skip[t] = (k[0] >= nv || k[1] >= nv || k[2] >= nv || k[3] >= nv || hasRepeatedVertex(k));
    }
    const detail::FaceMatch faces = detail::matchFaces(mesh, skip, true);

    // Adjacency: neighbour in bits 1.., and in bit 0 whether the two must end up with different
    // flips (they see the shared face with equal parity, i.e. disagree now).
    std::vector<Index> offsets(nt + 1, 0);
    for (const auto &pair : faces.pairs) {
        ++offsets[detail::faceUseTet(pair[0]) + 1];
        ++offsets[detail::faceUseTet(pair[1]) + 1];
    }
    for (std::size_t t = 0; t < nt; ++t)
        offsets[t + 1] += offsets[t];
    std::vector<std::uint32_t> links(offsets[nt]);
    {
        std::vector<Index> cursor(offsets.begin(), offsets.end() - 1);
        for (const auto &pair : faces.pairs) {
            const std::uint32_t a = detail::faceUseTet(pair[0]), b = detail::faceUseTet(pair[1]);
            const std::uint32_t differ =
                detail::faceUseParity(pair[0]) == detail::faceUseParity(pair[1]) ? 1u : 0u;
            links[cursor[a]++] = (b << 1) | differ;
            links[cursor[b]++] = (a << 1) | differ;
        }
    }

    constexpr std::uint8_t kUnseen = 2;
    std::vector<std::uint8_t> flip(nt, kUnseen);
    std::vector<Index> component;
    std::vector<Index> queue;
    for (std::size_t seed = 0; seed < nt; ++seed) {
        if (skip[seed] || flip[seed] != kUnseen)
            continue;
        component.clear();
        flip[seed] = 0;
        component.push_back(static_cast<Index>(seed));
        bool consistent = true;
        for (std::size_t head = 0; head < component.size(); ++head) {
            const Index t = component[head];
            for (Index i = offsets[t]; i < offsets[t + 1]; ++i) {
                const Index u = links[i] >> 1;
                const std::uint8_t want = flip[t] ^ static_cast<std::uint8_t>(links[i] & 1u);
                if (flip[u] == kUnseen) {
                    flip[u] = want;
                    component.push_back(u);
                } else if (flip[u] != want) {
                    consistent = false;
                }
            }
        }
        if (!consistent) {
            // Non-orientable (or tangled by non-manifold faces): leave it as it was.
            ++report.unorientableComponents;
            for (Index t : component)
                flip[t] = 0;
            continue;
        }
        double volume = 0.0;
        for (Index t : component)
            volume += flip[t] ? -mesh.signedVolumeTerm(t) : mesh.signedVolumeTerm(t);
        if (volume < 0.0)
            for (Index t : component)
                flip[t] ^= 1;
        for (Index t : component) {
            if (flip[t]) {
                flipTet(mesh, t);
                ++report.flippedTets;
            }
        }
    }
}

} // namespace

RepairReport repairMesh(TetMesh4 &mesh, const RepairOptions &options) {
    RepairReport report;
    if (options.weldVertices)
        report.weldedVertices = weld(mesh, options.weldTolerance);
    if (options.dropDegenerate) {
        std::vector<std::uint8_t> state =
            detail::classifyTets(mesh, options.degenerateTolerance, nullptr);
        report.droppedTets = removeTets(mesh, state);
    }
    if (options.orient)
        orient(mesh, report);
    // Cell and polyline entries that refer past the arrays cannot be repaired: drop them.
    const std::size_t nv = mesh.positions.size(), nt = mesh.tets.size();
    if (std::any_of(mesh.cellTets.begin(), mesh.cellTets.end(), [&](Index t) { return t >= nt; }))
        rebuildCells(mesh, [&](Index t) { return t < nt ? t : kNone; });
    if (std::any_of(mesh.polylineVertices.begin(), mesh.polylineVertices.end(),
                    [&](Index v) { return v >= nv; }))
        rebuildPolylines(mesh, [&](Index v) { return v < nv ? v : kNone; });
    return report;
}

} // namespace fourveo
