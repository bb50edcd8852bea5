#include "tet_faces.h"

#include <algorithm>
#include <array>

namespace fourveo::detail {

namespace {

// One face inside the group of its smallest vertex: the other two vertices and its use.
struct FaceEntry {
    std::uint32_t b, c;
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

template <typename Fn>
inline void forEachFace(const Tet &k, std::uint32_t t, Fn &&fn) {
    for (int f = 0; f < 4; ++f) {
        std::uint32_t a = k[kFaceVerts[f][0]], b = k[kFaceVerts[f][1]], c = k[kFaceVerts[f][2]];
        const std::uint32_t parity = sort3(a, b, c) ^ kFaceSign[f];
        fn(a, b, c, (t << 1) | parity);
    }
}

} // namespace

FaceMatch matchFaces(const TetMesh4 &mesh, const std::vector<std::uint8_t> &skip, bool wantPairs) {
    FaceMatch result;
    const std::size_t nv = mesh.positions.size();
    const std::size_t nt = mesh.tets.size();
    auto used = [&](std::size_t t) { return skip.empty() || skip[t] == 0; };

    // Counting sort of the faces by their smallest vertex.
    std::vector<std::uint32_t> offsets(nv + 1, 0);
    std::size_t total = 0;
    for (std::size_t t = 0; t < nt; ++t) {
        if (!used(t))
            continue;
        forEachFace(mesh.tets[t], 0, [&](std::uint32_t a, std::uint32_t, std::uint32_t, FaceUse) {
            ++offsets[a + 1];
        });
        total += 4;
    }
    if (total == 0)
        return result;
    for (std::size_t v = 0; v < nv; ++v)
        offsets[v + 1] += offsets[v];
    std::vector<FaceEntry> entries(total);
    std::vector<std::uint32_t> cursor(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < nt; ++t) {
        if (!used(t))
            continue;
        forEachFace(mesh.tets[t], static_cast<std::uint32_t>(t),
                    [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, FaceUse use) {
                        entries[cursor[a]++] = FaceEntry{b, c, use};
                    });
    }
    cursor = {};

    auto keyOf = [](const FaceEntry &e) { return (static_cast<std::uint64_t>(e.b) << 32) | e.c; };
    for (std::size_t v = 0; v < nv; ++v) {
        FaceEntry *first = entries.data() + offsets[v];
        FaceEntry *last = entries.data() + offsets[v + 1];
        std::sort(first, last, [&](const FaceEntry &x, const FaceEntry &y) {
            const auto kx = keyOf(x), ky = keyOf(y);
            return kx != ky ? kx < ky : x.use < y.use;
        });
        for (FaceEntry *run = first; run != last;) {
            FaceEntry *end = run + 1;
            std::size_t odd = faceUseParity(run->use);
            while (end != last && keyOf(*end) == keyOf(*run)) {
                odd += faceUseParity(end->use);
                ++end;
            }
            const std::size_t n = static_cast<std::size_t>(end - run);
            ++result.faceCount;
            if (n == 1) {
                ++result.boundaryFaces;
            } else {
                // Consistent neighbours cancel: as many uses of one parity as of the other.
                if (2 * odd != n)
                    ++result.misorientedFaces;
                if (n == 2) {
                    if (wantPairs)
                        result.pairs.push_back({run[0].use, run[1].use});
                } else {
                    ++result.nonManifoldFaces;
                }
            }
            run = end;
        }
    }
    return result;
}

} // namespace fourveo::detail
