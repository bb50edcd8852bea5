#pragma once
// Hand-built closed boundaries for the mesh tests. The winding is chosen combinatorially from
// docs/conventions.md (never from a computed normal), so tests check normals and volumes by it.
#include <fourveo/mesh/tetmesh4.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace fourveo::test {

/// The boundary of the tesseract [−h, h]⁴: 8 cubic cells of 6 tetrahedra (Kuhn triangulation).
/// Vertex i has coordinate k = ±h where bit k of i is set / clear. Cell order: axis a = 0..3,
/// sign −, then +; each cell is also recorded as a 4DO cell.
inline TetMesh4 makeTesseract(double h = 1.0) {
    TetMesh4 mesh;
    for (int i = 0; i < 16; ++i)
        mesh.positions.emplace_back((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h,
                                    (i & 8) ? h : -h);
    for (int axis = 0; axis < 4; ++axis) {
        for (int s : {-1, 1}) {
            // The cell's own axes b < c < d. A frame (b1, b2, b3) of the cell is positive when
            // det[b1, b2, b3, outward] > 0; det[e_b, e_c, e_d, e_axis] = (−1)^(3 − axis).
            std::array<int, 3> local{};
            int n = 0;
            for (int k = 0; k < 4; ++k)
                if (k != axis)
                    local[n++] = k;
            const int frameSign = s * (((3 - axis) % 2) ? -1 : 1);
            const Index base = s > 0 ? (1u << axis) : 0u;
            std::array<int, 3> perm = {0, 1, 2};
            std::vector<Index> cell;
            do {
                // Path 000 → 111 along local axes perm[0], perm[1], perm[2]: its local
                // det[c1 − c0, c2 − c0, c3 − c0] is the sign of the permutation.
                const int inversions =
                    (perm[0] > perm[1]) + (perm[0] > perm[2]) + (perm[1] > perm[2]);
                const int permSign = (inversions % 2) ? -1 : 1;
                Tet t{};
                Index v = base;
                t[0] = v;
                for (int step = 0; step < 3; ++step) {
                    v |= 1u << local[perm[step]];
                    t[step + 1] = v;
                }
                if (permSign * frameSign < 0)
                    std::swap(t[2], t[3]);
                cell.push_back(static_cast<Index>(mesh.tets.size()));
                mesh.tets.push_back(t);
            } while (std::next_permutation(perm.begin(), perm.end()));
            mesh.addCell(cell);
        }
    }
    return mesh;
}

/// The boundary of [−1, 1]⁴ with every cubic cell cut into n³ cubes of 6 tetrahedra
/// (48·n³ tetrahedra), wound like makeTesseract. For large-mesh tests and benchmarks.
inline TetMesh4 makeSubdividedTesseract(int n) {
    TetMesh4 mesh;
    const int side = n + 1;
    std::vector<Index> vertexOf(static_cast<std::size_t>(side) * side * side * side, ~Index(0));
    auto vertex = [&](const std::array<int, 4> &g) {
        const std::size_t key =
            ((static_cast<std::size_t>(g[3]) * side + g[2]) * side + g[1]) * side + g[0];
        if (vertexOf[key] == ~Index(0)) {
            vertexOf[key] = static_cast<Index>(mesh.positions.size());
            mesh.positions.emplace_back(2.0 * g[0] / n - 1.0, 2.0 * g[1] / n - 1.0,
                                        2.0 * g[2] / n - 1.0, 2.0 * g[3] / n - 1.0);
        }
        return vertexOf[key];
    };
    for (int axis = 0; axis < 4; ++axis) {
        for (int s : {-1, 1}) {
            std::array<int, 3> local{};
            int m = 0;
            for (int k = 0; k < 4; ++k)
                if (k != axis)
                    local[m++] = k;
            const int frameSign = s * (((3 - axis) % 2) ? -1 : 1);
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    for (int k = 0; k < n; ++k) {
                        std::array<int, 3> perm = {0, 1, 2};
                        do {
                            const int inversions =
                                (perm[0] > perm[1]) + (perm[0] > perm[2]) + (perm[1] > perm[2]);
                            const int permSign = (inversions % 2) ? -1 : 1;
                            std::array<int, 4> g{};
                            g[axis] = s > 0 ? n : 0;
                            g[local[0]] = i;
                            g[local[1]] = j;
                            g[local[2]] = k;
                            Tet t{};
                            t[0] = vertex(g);
                            for (int step = 0; step < 3; ++step) {
                                ++g[local[perm[step]]];
                                t[step + 1] = vertex(g);
                            }
                            if (permSign * frameSign < 0)
                                std::swap(t[2], t[3]);
                            mesh.tets.push_back(t);
                        } while (std::next_permutation(perm.begin(), perm.end()));
                    }
        }
    }
    return mesh;
}

/// The boundary of the 4-simplex 0, e1, e2, e3, e4 (4-volume 1/24). With our winding the face
/// opposite vertex i, listed in increasing order, is outward when i is odd and must be flipped
/// (v2 ↔ v3) when i is even: det[b1, b2, b3, n] > 0 is the opposite of Stokes' outward-first rule.
inline TetMesh4 makePentachoron() {
    TetMesh4 mesh;
    mesh.positions = {Vec4(0, 0, 0, 0), Vec4(1, 0, 0, 0), Vec4(0, 1, 0, 0), Vec4(0, 0, 1, 0),
                      Vec4(0, 0, 0, 1)};
    for (Index skip = 0; skip < 5; ++skip) {
        Tet t{};
        int n = 0;
        for (Index v = 0; v < 5; ++v)
            if (v != skip)
                t[n++] = v;
        if (skip % 2 == 0)
            std::swap(t[2], t[3]);
        mesh.tets.push_back(t);
    }
    return mesh;
}

/// A height field of side² positions and 2·(side − 1)² triangles over [-3.1, …] × [-2.2, …],
/// with smooth per-position normals: coordinates with the digit counts of real slices.
inline TriMesh3 makeWavyHeightField(int side) {
    TriMesh3 m;
    for (int j = 0; j < side; ++j) {
        for (int i = 0; i < side; ++i) {
            const double x = i * 0.0137 - 3.1, y = j * 0.0121 - 2.2;
            m.positions.emplace_back(x, y, std::sin(x) * std::cos(y));
            m.normals.push_back(Vec3(std::cos(x), std::sin(y), 1.0).normalized());
        }
    }
    for (int j = 0; j + 1 < side; ++j) {
        for (int i = 0; i + 1 < side; ++i) {
            const Index a = static_cast<Index>(j * side + i), b = a + 1,
                        c = a + static_cast<Index>(side), d = c + 1;
            m.triangles.push_back({a, b, d});
            m.triangles.push_back({a, d, c});
        }
    }
    m.triangleNormals = m.triangles;
    return m;
}

} // namespace fourveo::test
