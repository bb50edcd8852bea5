#include "tesseract_lattice.h"

#include <fourveo/math/vector4.h>

#include <algorithm>
#include <array>
#include <limits>

namespace fourveo::shapes::detail {

namespace {

constexpr Index kNoVertex = std::numeric_limits<Index>::max();

constexpr std::array<std::array<int, 3>, 6> kPermutations{
    {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

} // namespace

TetMesh4 subdividedTesseractBoundary(const std::vector<double> &gridCoordinates) {
    const int s = static_cast<int>(gridCoordinates.size()) - 1;
    const std::size_t n = static_cast<std::size_t>(s) + 1;
    auto onBoundary = [s](int c) { return c == 0 || c == s; };

    TetMesh4 mesh;
    // Vertices: every lattice point with at least one coordinate on a side of the tesseract.
    std::vector<Index> vertexOf(n * n * n * n, kNoVertex);
    auto latticeIndex = [n](const std::array<int, 4> &c) {
        return ((static_cast<std::size_t>(c[0]) * n + c[1]) * n + c[2]) * n + c[3];
    };
    const std::size_t interior = s > 1 ? static_cast<std::size_t>(s - 1) : 0;
    mesh.positions.reserve(n * n * n * n - interior * interior * interior * interior);
    std::array<int, 4> c{};
    for (c[0] = 0; c[0] <= s; ++c[0]) {
        for (c[1] = 0; c[1] <= s; ++c[1]) {
            for (c[2] = 0; c[2] <= s; ++c[2]) {
                for (c[3] = 0; c[3] <= s; ++c[3]) {
                    if (!std::any_of(c.begin(), c.end(), onBoundary))
                        continue;
                    vertexOf[latticeIndex(c)] = static_cast<Index>(mesh.positions.size());
                    mesh.positions.emplace_back(gridCoordinates[c[0]], gridCoordinates[c[1]],
                                                gridCoordinates[c[2]], gridCoordinates[c[3]]);
                }
            }
        }
    }

    // Tetrahedra and cells: 8 cubic cells (axis a at side −1 or +1), s³ sub-cubes each.
    const std::size_t subCubes = 8 * static_cast<std::size_t>(s) * s * s;
    mesh.tets.reserve(6 * subCubes);
    mesh.cellOffsets.reserve(subCubes + 1);
    mesh.cellTets.reserve(6 * subCubes);
    mesh.cellOffsets.push_back(0);
    for (int axis = 0; axis < 4; ++axis) {
        std::array<int, 3> others{};
        for (int k = 0, o = 0; k < 4; ++k) {
            if (k != axis)
                others[o++] = k;
        }
        for (int side : {0, s}) {
            // Whether each diagonal path needs v2 and v3 swapped to face outward: the sign of
            // det[e1, e2, e3, v0] on the unit template, unchanged by the positive per-axis
            // scaling of the real grid.
            std::array<bool, 6> swap{};
            for (std::size_t p = 0; p < kPermutations.size(); ++p) {
                Vec4 v0 = Vec4::Zero();
                v0[axis] = side == 0 ? -1.0 : 1.0;
                Vec4 e1 = Vec4::Unit(others[kPermutations[p][0]]);
                Vec4 e2 = e1 + Vec4::Unit(others[kPermutations[p][1]]);
                Vec4 e3 = e2 + Vec4::Unit(others[kPermutations[p][2]]);
                swap[p] = det4(e1, e2, e3, v0) < 0.0;
            }
            std::array<int, 4> base{};
            base[axis] = side;
            for (int i = 0; i < s; ++i) {
                for (int j = 0; j < s; ++j) {
                    for (int k = 0; k < s; ++k) {
                        base[others[0]] = i;
                        base[others[1]] = j;
                        base[others[2]] = k;
                        for (std::size_t p = 0; p < kPermutations.size(); ++p) {
                            std::array<int, 4> corner = base;
                            Tet tet{};
                            tet[0] = vertexOf[latticeIndex(corner)];
                            for (int step = 0; step < 3; ++step) {
                                ++corner[others[kPermutations[p][step]]];
                                tet[step + 1] = vertexOf[latticeIndex(corner)];
                            }
                            if (swap[p])
                                std::swap(tet[2], tet[3]);
                            mesh.cellTets.push_back(static_cast<Index>(mesh.tets.size()));
                            mesh.tets.push_back(tet);
                        }
                        mesh.cellOffsets.push_back(static_cast<Index>(mesh.cellTets.size()));
                    }
                }
            }
        }
    }

    // Polylines: a lattice line along `axis` lies on the boundary when one of its fixed
    // coordinates is on a side.
    mesh.polylineOffsets.push_back(0);
    for (int axis = 0; axis < 4; ++axis) {
        std::array<int, 3> others{};
        for (int k = 0, o = 0; k < 4; ++k) {
            if (k != axis)
                others[o++] = k;
        }
        std::array<int, 4> p{};
        for (p[others[0]] = 0; p[others[0]] <= s; ++p[others[0]]) {
            for (p[others[1]] = 0; p[others[1]] <= s; ++p[others[1]]) {
                for (p[others[2]] = 0; p[others[2]] <= s; ++p[others[2]]) {
                    if (!onBoundary(p[others[0]]) && !onBoundary(p[others[1]]) &&
                        !onBoundary(p[others[2]]))
                        continue;
                    std::array<int, 4> q = p;
                    for (q[axis] = 0; q[axis] <= s; ++q[axis])
                        mesh.polylineVertices.push_back(vertexOf[latticeIndex(q)]);
                    mesh.polylineOffsets.push_back(
                        static_cast<Index>(mesh.polylineVertices.size()));
                }
            }
        }
    }
    return mesh;
}

} // namespace fourveo::shapes::detail
