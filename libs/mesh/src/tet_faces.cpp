#include "tet_faces.h"

#include <algorithm>
#include <array>
#include <thread>

namespace fourveo::detail {

namespace {

// One face inside the group of its smallest vertex: the other two vertices and its use.
struct FaceEntry {
    std::uint64_t key; // (b << 32) | c
    FaceUse use;
};

// The induced boundary orientation of an oriented 3-simplex [k0 k1 k2 k3]: the face opposite
// vertex i is the remaining vertices in order with sign (−1)^i.
constexpr std::array<std::array<int, 3>, 4> kFaceVerts = {
    {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};
constexpr std::array<std::uint32_t, 4> kFaceSign = {0, 1, 0, 1};

// Sorts a triple in place and returns the parity of the permutation applied.
inline std::uint32_t sort3(std::uint32_t &a, std::uint32_t &b, std::uint32_t &c) {
    std::uint32_t parity = 0;
    if (a > b) {
        std::swap(a, b);
        parity ^= 1;
    }
    if (b > c) {
        std::swap(b, c);
        parity ^= 1;
    }
    if (a > b) {
        std::swap(a, b);
        parity ^= 1;
    }
    return parity;
}

// Matches the faces whose smallest vertex lies in [first, last), using the star of each vertex
// (the tetrahedra in which it is one of the three smallest vertices).
void matchRange(const TetMesh4 &mesh, const std::vector<std::uint32_t> &offsets,
                const std::vector<std::uint32_t> &star, std::size_t first, std::size_t last,
                bool wantPairs, FaceMatch &result) {
    std::vector<FaceEntry> entries;
    entries.reserve(64);
    // A star entry gives 4/3 faces on average and a closed surface pairs them: reserving 2/3 of
    // the entries spares the pairs' regrowth, which cost as much as the matching on a large mesh.
    if (wantPairs)
        result.pairs.reserve(result.pairs.size() + (offsets[last] - offsets[first]) * 2 / 3 + 16);
    for (std::size_t v = first; v < last; ++v) {
        entries.clear();
        for (std::uint32_t i = offsets[v]; i < offsets[v + 1]; ++i) {
            const std::uint32_t t = star[i];
            const Tet &k = mesh.tets[t];
            for (int f = 0; f < 4; ++f) {
                std::uint32_t a = k[kFaceVerts[f][0]], b = k[kFaceVerts[f][1]],
                              c = k[kFaceVerts[f][2]];
                const std::uint32_t parity = sort3(a, b, c) ^ kFaceSign[f];
                if (a == v)
                    entries.push_back(
                        {(static_cast<std::uint64_t>(b) << 32) | c, (t << 1) | parity});
            }
        }
        std::sort(entries.begin(), entries.end(), [](const FaceEntry &x, const FaceEntry &y) {
            return x.key != y.key ? x.key < y.key : x.use < y.use;
        });
        for (std::size_t run = 0; run < entries.size();) {
            std::size_t end = run + 1;
            std::size_t odd = faceUseParity(entries[run].use);
            while (end < entries.size() && entries[end].key == entries[run].key) {
                odd += faceUseParity(entries[end].use);
                ++end;
            }
            const std::size_t n = end - run;
            ++result.faceCount;
            if (n == 1) {
                ++result.boundaryFaces;
            } else {
                // Consistent neighbours cancel: as many uses of one parity as of the other.
                if (2 * odd != n)
                    ++result.misorientedFaces;
                if (n == 2) {
                    if (wantPairs)
                        result.pairs.push_back({entries[run].use, entries[run + 1].use});
                } else {
                    ++result.nonManifoldFaces;
                }
            }
            run = end;
        }
    }
}

} // namespace

FaceMatch matchFaces(const TetMesh4 &mesh, const std::vector<std::uint8_t> &skip, bool wantPairs) {
    const std::size_t nv = mesh.positions.size();
    const std::size_t nt = mesh.tets.size();
    auto used = [&](std::size_t t) { return skip.empty() || skip[t] == 0; };

    // Every face of a tetrahedron has one of its three smallest vertices as its smallest vertex:
    // list each tetrahedron in the stars of those three (a counting sort, no per-face storage).
    std::vector<std::uint32_t> offsets(nv + 1, 0);
    auto forLowerThree = [&](const Tet &k, auto &&fn) {
        const Index top = std::max(std::max(k[0], k[1]), std::max(k[2], k[3]));
        int skipped = 0;
        for (int i = 0; i < 4; ++i) {
            if (k[i] == top && skipped == 0) {
                skipped = 1;
                continue;
            }
            fn(k[i]);
        }
    };
    for (std::size_t t = 0; t < nt; ++t) {
        if (used(t))
            forLowerThree(mesh.tets[t], [&](Index v) { ++offsets[v + 1]; });
    }
    for (std::size_t v = 0; v < nv; ++v)
        offsets[v + 1] += offsets[v];
    std::vector<std::uint32_t> star(offsets[nv]);
    {
        std::vector<std::uint32_t> cursor(offsets.begin(), offsets.end() - 1);
        for (std::size_t t = 0; t < nt; ++t) {
            if (used(t))
                forLowerThree(mesh.tets[t],
                              [&](Index v) { star[cursor[v]++] = static_cast<std::uint32_t>(t); });
        }
    }

    // The vertex ranges are independent; split them between threads and merge in order so the
    // result does not depend on the thread count.
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threads = star.size() < (1u << 16) ? 1 : std::min<std::size_t>(hw, 8);
    std::vector<FaceMatch> parts(threads);
    std::vector<std::size_t> bounds(threads + 1, nv);
    bounds[0] = 0;
    for (std::size_t i = 1; i < threads; ++i) {
        // Balance by star size, not by vertex count.
        const std::uint32_t target = static_cast<std::uint32_t>(star.size() * i / threads);
        bounds[i] = static_cast<std::size_t>(
            std::lower_bound(offsets.begin(), offsets.end(), target) - offsets.begin());
        bounds[i] = std::clamp(bounds[i], bounds[i - 1], nv);
    }
    if (threads == 1) {
        matchRange(mesh, offsets, star, 0, nv, wantPairs, parts[0]);
    } else {
        std::vector<std::thread> pool;
        for (std::size_t i = 1; i < threads; ++i)
            pool.emplace_back([&, i] {
                matchRange(mesh, offsets, star, bounds[i], bounds[i + 1], wantPairs, parts[i]);
            });
        matchRange(mesh, offsets, star, bounds[0], bounds[1], wantPairs, parts[0]);
        for (std::thread &t : pool)
            t.join();
    }

    FaceMatch result = std::move(parts[0]);
    std::size_t pairCount = 0;
    for (const FaceMatch &part : parts)
        pairCount += part.pairs.size();
    result.pairs.reserve(pairCount);
    for (std::size_t i = 1; i < threads; ++i) {
        result.boundaryFaces += parts[i].boundaryFaces;
        result.nonManifoldFaces += parts[i].nonManifoldFaces;
        result.misorientedFaces += parts[i].misorientedFaces;
        result.faceCount += parts[i].faceCount;
        result.pairs.insert(result.pairs.end(), parts[i].pairs.begin(), parts[i].pairs.end());
    }
    return result;
}

} // namespace fourveo::detail
