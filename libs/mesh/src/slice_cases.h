#pragma once
// Private: the marching-tetrahedra case table of the slicer (paper section 3, figure 3).
//
// A tetrahedron's case is the 4-bit mask of its vertices that count as above the hyperplane
// (view w ≥ W, the tie rule). Cases 0 and 15 give nothing. One vertex apart from the others gives
// a triangle on the three edges at that vertex; two and two give a quadrilateral on the four
// edges between the pairs, listed so that consecutive corners share a vertex of the tetrahedron
// (the polygon is then simple and convex, so corners 0-1-2 and 0-2-3 triangulate it).
//
// Orientation is decided here, once, without computing any normal: for a tetrahedron with a
// positive (outward) winding, the sign of (slice polygon normal) · xyz(outward 4D normal) depends
// only on the case, so the table lists every polygon already counter-clockwise as seen from
// outside. The table is derived at compile time from one example tetrahedron per case, in exact
// integer arithmetic; the slicing tests check it on random tetrahedra against cross4.
#include <array>
#include <cstdint>

#include "prepared_mesh_data.h"

namespace fourveo::detail {

struct SliceCase {
    std::uint8_t cornerCount = 0;          ///< 0, 3 or 4
    std::array<std::uint8_t, 4> corners{}; ///< edge slots (kEdgeSlot), counter-clockwise
    /// The tetrahedron vertices at the ends of each corner's edge (kEdgeSlot[corners[k]]).
    std::array<std::array<std::uint8_t, 2>, 4> ends{};
};

constexpr int edgeSlotOf(int a, int b) {
    for (int s = 0; s < 6; ++s)
        if ((kEdgeSlot[s][0] == a && kEdgeSlot[s][1] == b) ||
            (kEdgeSlot[s][0] == b && kEdgeSlot[s][1] == a))
            return s;
    return -1;
}

namespace cases {

using I4 = std::array<long long, 4>;

constexpr long long det3(long long a0, long long a1, long long a2, long long b0, long long b1,
                         long long b2, long long c0, long long c1, long long c2) {
    return a0 * (b1 * c2 - b2 * c1) - b0 * (a1 * c2 - a2 * c1) + c0 * (a1 * b2 - a2 * b1);
}

/// cross4 in integers: n with x·n = det[a, b, c, x] (docs/conventions.md).
constexpr I4 cross4i(const I4 &a, const I4 &b, const I4 &c) {
    I4 n{};
    for (int i = 0; i < 4; ++i) {
        long long r[3]{}, s[3]{}, t[3]{};
        int k = 0;
        for (int j = 0; j < 4; ++j) {
            if (j == i)
                continue;
            r[k] = a[j];
            s[k] = b[j];
            t[k] = c[j];
            ++k;
        }
        // Expansion of det[a, b, c, x] along its last column: cofactor sign (−1)^(i + 3).
        const long long minor = det3(r[0], r[1], r[2], s[0], s[1], s[2], t[0], t[1], t[2]);
        n[i] = (i % 2 == 0) ? -minor : minor;
    }
    return n;
}

constexpr SliceCase makeCase(int mask) {
    SliceCase sc;
    const int above = (mask & 1) + ((mask >> 1) & 1) + ((mask >> 2) & 1) + ((mask >> 3) & 1);
    if (above == 0 || above == 4)
        return sc;
    auto isAbove = [mask](int v) { return ((mask >> v) & 1) != 0; };
    if (above == 1 || above == 3) {
        int lone = 0;
        for (int v = 0; v < 4; ++v)
            if (isAbove(v) == (above == 1))
                lone = v;
        int k = 0;
        for (int v = 0; v < 4; ++v)
            if (v != lone)
                sc.corners[k++] = static_cast<std::uint8_t>(edgeSlotOf(lone, v));
        sc.cornerCount = 3;
    } else {
        int below[2]{}, up[2]{}, nb = 0, nu = 0;
        for (int v = 0; v < 4; ++v) {
            if (isAbove(v))
                up[nu++] = v;
            else
                below[nb++] = v;
        }
        sc.corners = {static_cast<std::uint8_t>(edgeSlotOf(below[0], up[0])),
                      static_cast<std::uint8_t>(edgeSlotOf(below[0], up[1])),
                      static_cast<std::uint8_t>(edgeSlotOf(below[1], up[1])),
                      static_cast<std::uint8_t>(edgeSlotOf(below[1], up[0]))};
        sc.cornerCount = 4;
    }
    // The example: xyz of the vertices 0, 2e_x, 2e_y, 2e_z (a positive tetrahedron in its own
    // 3-space), w = +1 above and −1 below, so every cut point is an edge midpoint (kept doubled).
    I4 p[4] = {{0, 0, 0, 0}, {2, 0, 0, 0}, {0, 2, 0, 0}, {0, 0, 2, 0}};
    for (int v = 0; v < 4; ++v)
        p[v][3] = isAbove(v) ? 1 : -1;
    I4 e[3]{};
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 4; ++j)
            e[k][j] = p[k + 1][j] - p[0][j];
    const I4 n = cross4i(e[0], e[1], e[2]);
    I4 q[3]{};
    for (int k = 0; k < 3; ++k) {
        const auto &slot = kEdgeSlot[sc.corners[k]];
        for (int j = 0; j < 4; ++j)
            q[k][j] = p[slot[0]][j] + p[slot[1]][j];
    }
    const long long u[3] = {q[1][0] - q[0][0], q[1][1] - q[0][1], q[1][2] - q[0][2]};
    const long long v[3] = {q[2][0] - q[0][0], q[2][1] - q[0][1], q[2][2] - q[0][2]};
    const long long face[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                               u[0] * v[1] - u[1] * v[0]};
    const long long dot = face[0] * n[0] + face[1] * n[1] + face[2] * n[2];
    if (dot < 0) {
        // Reverse, keeping corner 0 first.
        if (sc.cornerCount == 3) {
            const std::uint8_t t = sc.corners[1];
            sc.corners[1] = sc.corners[2];
            sc.corners[2] = t;
        } else {
            const std::uint8_t t = sc.corners[1];
            sc.corners[1] = sc.corners[3];
            sc.corners[3] = t;
        }
    }
    return sc;
}

/// Reverses every polygon: the table for a mirroring transform (det < 0).
constexpr SliceCase mirrored(SliceCase sc) {
    const int last = sc.cornerCount - 1;
    if (sc.cornerCount > 0) {
        const std::uint8_t t = sc.corners[1];
        sc.corners[1] = sc.corners[last];
        sc.corners[last] = t;
    }
    return sc;
}

constexpr std::array<SliceCase, 16> makeTable(bool mirror) {
    std::array<SliceCase, 16> table{};
    for (int m = 0; m < 16; ++m) {
        table[m] = mirror ? mirrored(makeCase(m)) : makeCase(m);
        for (int k = 0; k < table[m].cornerCount; ++k)
            table[m].ends[k] = {static_cast<std::uint8_t>(kEdgeSlot[table[m].corners[k]][0]),
                                static_cast<std::uint8_t>(kEdgeSlot[table[m].corners[k]][1])};
    }
    return table;
}

} // namespace cases

/// kSliceCases[mirror][mask]: mirror = 1 for a transform with negative determinant.
inline constexpr std::array<std::array<SliceCase, 16>, 2> kSliceCases = {cases::makeTable(false),
                                                                         cases::makeTable(true)};

// The case worked out by hand: vertex 0 below, 1–3 above. The triangle (p01, p02, p03) has
// normal −xyz(n) there, so the table must list it as p01, p03, p02.
static_assert(kSliceCases[0][14].cornerCount == 3 && kSliceCases[0][14].corners[0] == 0 &&
              kSliceCases[0][14].corners[1] == 2 && kSliceCases[0][14].corners[2] == 1);

} // namespace fourveo::detail
