#pragma once
// Test meshes for the rig tests: the boundary of a 4D box split into a grid, each boundary cube
// cut into six tetrahedra (Kuhn's triangulation), outward wound. The cubes on the x < 0 side use
// the mirror image of the x > 0 side's triangulation, and grid coordinates are exact multiples
// of the step around x = 0, so the mesh is exactly symmetric under x → −x (nx even).
#include <fourveo/math/vector4.h>
#include <fourveo/mesh/tetmesh4.h>

#include <algorithm>
#include <array>
#include <map>

namespace fourveo::rig::test {

inline TetMesh4 gridBox(const std::array<int, 4> &cells, const Vec4 &halfSize) {
    TetMesh4 mesh;
    std::map<std::array<int, 4>, Index> ids;
    auto vertex = [&](const std::array<int, 4> &g) {
        auto [it, inserted] = ids.try_emplace(g, static_cast<Index>(mesh.positions.size()));
        if (inserted) {
            Vec4 p;
            for (int a = 0; a < 4; ++a)
                p[a] = (g[a] - cells[a] / 2) * (2.0 * halfSize[a] / cells[a]);
            mesh.positions.push_back(p);
        }
        return it->second;
    };
    for (int a = 0; a < 4; ++a) {
        std::array<int, 3> others{};
        for (int b = 0, k = 0; b < 4; ++b)
            if (b != a)
                others[k++] = b;
        for (int side = 0; side < 2; ++side) {
            const Vec4 outward = (side ? 1.0 : -1.0) * Vec4::Unit(a);
            std::array<int, 3> c{};
            for (c[0] = 0; c[0] < cells[others[0]]; ++c[0])
                for (c[1] = 0; c[1] < cells[others[1]]; ++c[1])
                    for (c[2] = 0; c[2] < cells[others[2]]; ++c[2]) {
                        std::array<int, 4> start{};
                        std::array<int, 4> step{};
                        start[a] = side ? cells[a] : 0;
                        for (int k = 0; k < 3; ++k) {
                            const int b = others[k];
                            const bool flip = b == 0 && c[k] < cells[0] / 2;
                            start[b] = flip ? c[k] + 1 : c[k];
                            step[b] = flip ? -1 : 1;
                        }
                        std::array<int, 3> perm{0, 1, 2};
                        do {
                            std::array<int, 4> g = start;
                            Tet tet{};
                            tet[0] = vertex(g);
                            for (int k = 0; k < 3; ++k) {
                                g[others[perm[k]]] += step[others[perm[k]]];
                                tet[k + 1] = vertex(g);
                            }
                            const Vec4 &p0 = mesh.positions[tet[0]];
                            const Vec4 n =
                                cross4(mesh.positions[tet[1]] - p0, mesh.positions[tet[2]] - p0,
                                       mesh.positions[tet[3]] - p0);
                            if (n.dot(outward) < 0.0)
                                std::swap(tet[2], tet[3]);
                            mesh.tets.push_back(tet);
                        } while (std::next_permutation(perm.begin(), perm.end()));
                    }
        }
    }
    return mesh;
}

/// 4-volume enclosed by the boundary with these positions (tetmesh4.h): (1/24) Σ det[…, v0].
inline double enclosedVolume(const TetMesh4 &mesh, const std::vector<Vec4> &positions) {
    double sum = 0.0;
    for (const Tet &t : mesh.tets) {
        Mat4 m;
        m.col(0) = positions[t[1]] - positions[t[0]];
        m.col(1) = positions[t[2]] - positions[t[0]];
        m.col(2) = positions[t[3]] - positions[t[0]];
        m.col(3) = positions[t[0]];
        sum += m.determinant();
    }
    return sum / 24.0;
}

/// The vertex at exactly the mirror image x → −x of each vertex (the grid box is symmetric).
inline std::vector<Index> mirrorMapX(const TetMesh4 &mesh) {
    std::map<std::array<double, 4>, Index> at;
    for (Index v = 0; v < mesh.positions.size(); ++v) {
        const Vec4 &p = mesh.positions[v];
        at[{p[0], p[1], p[2], p[3]}] = v;
    }
    std::vector<Index> mirror(mesh.positions.size());
    for (Index v = 0; v < mesh.positions.size(); ++v) {
        const Vec4 &p = mesh.positions[v];
        mirror[v] = at.at({-p[0] + 0.0, p[1], p[2], p[3]});
    }
    return mirror;
}

} // namespace fourveo::rig::test
