#pragma once
// Small helpers for the slicing tests: random transforms and geometric predicates.
#include <fourveo/math/transform.h>
#include <fourveo/math/vector4.h>
#include <fourveo/mesh/tetmesh4.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace fourveo::test {

/// A random rotation: six plane angles uniform in [−π, π).
inline Mat4 randomRotation(std::mt19937 &rng) {
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    PlaneAngles a{};
    for (double &x : a)
        x = angle(rng);
    return rotationMatrix(a);
}

/// Barycentric coordinates of point q in the tetrahedron (a, b, c, d) of 4-space, by least squares;
/// `residual` is the distance from q to the tetrahedron's 3-flat.
inline Eigen::Vector4d barycentric(const Vec4 &a, const Vec4 &b, const Vec4 &c, const Vec4 &d,
                                   const Vec4 &q, double &residual) {
    Eigen::Matrix<double, 4, 3> e;
    e.col(0) = b - a;
    e.col(1) = c - a;
    e.col(2) = d - a;
    const Eigen::Vector3d l = e.colPivHouseholderQr().solve(q - a);
    residual = (e * l - (q - a)).norm();
    return Eigen::Vector4d(1 - l.sum(), l[0], l[1], l[2]);
}

/// A slice as a set: per triangle its corner positions and corner normals (zero without normals),
/// turned so that the smallest corner comes first (the winding kept), sorted by position. Two
/// preparations of one mesh in different orders slice to the same set.
using CanonicalTriangle = std::array<double, 18>;
inline std::vector<CanonicalTriangle> canonicalTriangles(const TriMesh3 &mesh) {
    std::vector<CanonicalTriangle> out;
    out.reserve(mesh.triangles.size());
    const bool normals = mesh.triangleNormals.size() == mesh.triangles.size();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        std::array<std::array<double, 6>, 3> corner{};
        for (int c = 0; c < 3; ++c) {
            const Vec3 &p = mesh.positions[mesh.triangles[t][std::size_t(c)]];
            const Vec3 n = normals ? mesh.normals[mesh.triangleNormals[t][std::size_t(c)]]
                                   : Vec3::Zero().eval();
            corner[std::size_t(c)] = {p[0], p[1], p[2], n[0], n[1], n[2]};
        }
        const auto first = std::min_element(corner.begin(), corner.end(), [](auto &a, auto &b) {
            return std::lexicographical_compare(a.begin(), a.begin() + 3, b.begin(), b.begin() + 3);
        });
        std::rotate(corner.begin(), first, corner.end());
        CanonicalTriangle k{};
        for (int c = 0; c < 3; ++c) {
            for (int i = 0; i < 3; ++i) {
                k[std::size_t(3 * c + i)] = corner[std::size_t(c)][std::size_t(i)];
                k[std::size_t(9 + 3 * c + i)] = corner[std::size_t(c)][std::size_t(3 + i)];
            }
        }
        out.push_back(k);
    }
    std::sort(out.begin(), out.end());
    return out;
}

/// The largest coordinate difference between two canonical slices of as many triangles
/// (infinity when the counts differ).
inline double canonicalDifference(const std::vector<CanonicalTriangle> &a,
                                  const std::vector<CanonicalTriangle> &b) {
    if (a.size() != b.size())
        return INFINITY;
    double most = 0;
    for (std::size_t t = 0; t < a.size(); ++t)
        for (std::size_t i = 0; i < a[t].size(); ++i)
            most = std::max(most, std::abs(a[t][i] - b[t][i]));
    return most;
}

} // namespace fourveo::test
