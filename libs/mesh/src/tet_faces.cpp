#include "tet_faces.h"

#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <thread>

namespace fourveo::detail {

namespace {

// One face inside the group of its smallest vertex: the other two vertices and its use.
struct FaceEntry {
    std::uint64_t key; // (b << 32) | c
    FaceUse use;
};

// A tetrahedron's vertices in increasing order, and the parity of the permutation that sorts
// them: five compare-exchanges without a branch.
struct SortedTet {
    std::uint32_t s[4];
    std::uint32_t parity;
};
inline void compareExchange(std::uint32_t &a, std::uint32_t &b, std::uint32_t &parity) {
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    parity ^= a > b ? 1u : 0u;
    a = lo;
    b = hi;
}
inline SortedTet sortTet(const Tet &k) {
    SortedTet r{{k[0], k[1], k[2], k[3]}, 0};
    compareExchange(r.s[0], r.s[1], r.parity);
    compareExchange(r.s[2], r.s[3], r.parity);
    compareExchange(r.s[0], r.s[2], r.parity);
    compareExchange(r.s[1], r.s[3], r.parity);
    compareExchange(r.s[1], r.s[2], r.parity);
    return r;
}

// The smallest and second smallest vertex of a tetrahedron (equal when it repeats its smallest).
inline void lowerTwo(const Tet &k, std::uint32_t &lowest, std::uint32_t &second) {
    const std::uint32_t lo1 = std::min(k[0], k[1]), hi1 = std::max(k[0], k[1]);
    const std::uint32_t lo2 = std::min(k[2], k[3]), hi2 = std::max(k[2], k[3]);
    lowest = std::min(lo1, lo2);
    second = std::min(std::max(lo1, lo2), std::min(hi1, hi2));
}

// Sorts a star's faces by key only: the runs of one key are all the matching reads, and the order
// within a run does not matter. A star holds a few dozen faces, where insertion sort on the one
// 64-bit key beats std::sort with a two-key comparison.
void sortByKey(std::vector<FaceEntry> &entries) {
    if (entries.size() > 64) {
        std::sort(entries.begin(), entries.end(),
                  [](const FaceEntry &x, const FaceEntry &y) { return x.key < y.key; });
        return;
    }
    FaceEntry *data = entries.data();
    for (std::size_t i = 1; i < entries.size(); ++i) {
        const FaceEntry entry = data[i];
        std::size_t j = i;
        for (; j > 0 && data[j - 1].key > entry.key; --j)
            data[j] = data[j - 1];
        data[j] = entry;
    }
}

// One block's stars (matchFaces): `size` entries at `data`.
struct StarBlock {
    std::uint32_t *data;
    std::size_t size;
    std::uint32_t &operator[](std::size_t i) const { return data[i]; }
};

// Matches the faces whose smallest vertex lies in [first, last), using the star of each vertex:
// vertex v's star is star[offsets[v] - base, offsets[v + 1] - base), and an entry (t << 1) | 0
// there says v is t's smallest vertex (the smallest of the three faces through it), (t << 1) | 1
// that v is its second smallest (the smallest of the face opposite the smallest).
void matchRange(const TetMesh4 &mesh, const std::vector<std::uint32_t> &offsets,
                const StarBlock &star, std::uint32_t base, std::size_t first, std::size_t last,
                bool wantPairs, FaceMatch &result) {
    std::vector<FaceEntry> entries;
    entries.reserve(64);
    // A star entry gives two faces on average and a closed surface pairs them: reserving one
    // pair per entry spares the pairs' regrowth, which cost as much as the matching.
    if (wantPairs)
        result.pairs.reserve(result.pairs.size() + (offsets[last] - offsets[first]) + 16);
    // The boundary orientation an oriented tetrahedron [k0 k1 k2 k3] induces on the face opposite
    // k_i is the remaining vertices in order with sign (−1)^i. Sorted, [s0 s1 s2 s3] has the
    // tetrahedron's orientation times the sorting's sign σ, so the face opposite s_j, whose
    // vertices are the others in increasing order, has parity σ ^ (j & 1) in that order.
    auto add = [&](std::uint32_t b, std::uint32_t c, std::uint32_t t, std::uint32_t parity) {
        entries.push_back({(static_cast<std::uint64_t>(b) << 32) | c, (t << 1) | parity});
    };
    for (std::size_t v = first; v < last; ++v) {
        entries.clear();
        for (std::uint32_t i = offsets[v]; i < offsets[v + 1]; ++i) {
            const std::uint32_t entry = star[i - base];
            const std::uint32_t t = entry >> 1;
            const SortedTet k = sortTet(mesh.tets[t]);
            if (entry & 1u) {
                add(k.s[2], k.s[3], t, k.parity); // the face opposite s0, through s1 = v
            } else {                              // the three faces through s0 = v
                add(k.s[2], k.s[3], t, k.parity ^ 1u);
                add(k.s[1], k.s[3], t, k.parity);
                add(k.s[1], k.s[2], t, k.parity ^ 1u);
            }
        }
        sortByKey(entries);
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
                    // The smaller use first, as a sort by (key, use) would give them.
                    if (wantPairs)
                        result.pairs.push_back({std::min(entries[run].use, entries[run + 1].use),
                                                std::max(entries[run].use, entries[run + 1].use)});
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

    // Every face through a tetrahedron's smallest vertex has it as its smallest vertex, and the
    // face opposite it has the second smallest: list each tetrahedron in the stars of those two
    // (a counting sort, no per-face storage).
    std::vector<std::uint32_t> offsets(nv + 1, 0);
    auto forLowerTwo = [&](std::size_t t, auto &&fn) {
        std::uint32_t lowest = 0, second = 0;
        lowerTwo(mesh.tets[t], lowest, second);
        const auto tag = static_cast<std::uint32_t>(t) << 1;
        fn(lowest, tag);
        fn(second, tag | 1u);
    };
    for (std::size_t t = 0; t < nt; ++t) {
        if (used(t))
            forLowerTwo(t, [&](Index v, std::uint32_t) { ++offsets[v + 1]; });
    }
    for (std::size_t v = 0; v < nv; ++v)
        offsets[v + 1] += offsets[v];

    // The stars of all vertices at once would take 8 bytes per tetrahedron, half a mesh's own
    // 16: they are built for one block of vertices at a time, each block another pass over the
    // tetrahedra. Four blocks (2 bytes per tetrahedron) keep those passes cheap beside the
    // matching; small meshes take one.
    const std::uint32_t blockEntries = std::max(std::uint32_t(1) << 19, offsets[nv] / 4 + 1);
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    std::vector<FaceMatch> parts;
    // Every entry of a block's star is written before it is read: no zeroing (a vector's would
    // touch the memory once more), one allocation for the largest block.
    std::unique_ptr<std::uint32_t[]> starMemory;
    std::size_t starCapacity = 0;
    std::vector<std::uint32_t> cursor;
    for (std::size_t blockFirst = 0; blockFirst < nv;) {
        const std::uint32_t base = offsets[blockFirst];
        std::size_t blockLast = static_cast<std::size_t>(
            std::upper_bound(offsets.begin() + static_cast<std::ptrdiff_t>(blockFirst) + 1,
                             offsets.end(), base + blockEntries) -
            offsets.begin() - 1);
        blockLast = std::clamp(blockLast, blockFirst + 1, nv); // one vertex at least
        const std::size_t starSize = offsets[blockLast] - base;
        if (starSize > starCapacity) {
            starMemory.reset(); // the old block's memory first, so the two are never both held
            starMemory.reset(new std::uint32_t[starSize]);
            starCapacity = starSize;
        }
        const StarBlock star{starMemory.get(), starSize};
        cursor.assign(offsets.begin() + static_cast<std::ptrdiff_t>(blockFirst),
                      offsets.begin() + static_cast<std::ptrdiff_t>(blockLast));
        for (std::size_t t = 0; t < nt; ++t) {
            if (used(t))
                forLowerTwo(t, [&](Index v, std::uint32_t entry) {
                    if (v >= blockFirst && v < blockLast)
                        star[cursor[v - blockFirst]++ - base] = entry;
                });
        }

        // The vertex ranges are independent; split them between threads and merge in order so
        // the result does not depend on the thread count.
        const std::size_t threads = star.size < (1u << 16) ? 1 : std::min<std::size_t>(hw, 8);
        std::vector<std::size_t> bounds(threads + 1, blockLast);
        bounds[0] = blockFirst;
        for (std::size_t i = 1; i < threads; ++i) {
            // Balance by star size, not by vertex count.
            const std::uint32_t target = base + static_cast<std::uint32_t>(star.size * i / threads);
            bounds[i] = static_cast<std::size_t>(
                std::lower_bound(offsets.begin() + static_cast<std::ptrdiff_t>(blockFirst),
                                 offsets.begin() + static_cast<std::ptrdiff_t>(blockLast), target) -
                offsets.begin());
            bounds[i] = std::clamp(bounds[i], bounds[i - 1], blockLast);
        }
        const std::size_t firstPart = parts.size();
        parts.resize(firstPart + threads);
        std::vector<std::thread> pool;
        for (std::size_t i = 1; i < threads; ++i)
            pool.emplace_back([&, i] {
                matchRange(mesh, offsets, star, base, bounds[i], bounds[i + 1], wantPairs,
                           parts[firstPart + i]);
            });
        matchRange(mesh, offsets, star, base, bounds[0], bounds[1], wantPairs, parts[firstPart]);
        for (std::thread &t : pool)
            t.join();
        blockFirst = blockLast;
    }

    FaceMatch result;
    std::size_t pairCount = 0;
    for (const FaceMatch &part : parts)
        pairCount += part.pairs.size();
    result.pairs.reserve(pairCount);
    for (FaceMatch &part : parts) {
        result.boundaryFaces += part.boundaryFaces;
        result.nonManifoldFaces += part.nonManifoldFaces;
        result.misorientedFaces += part.misorientedFaces;
        result.faceCount += part.faceCount;
        result.pairs.insert(result.pairs.end(), part.pairs.begin(), part.pairs.end());
        part.pairs = {}; // free as it goes: the pairs are the largest array here
    }
    return result;
}

} // namespace fourveo::detail
