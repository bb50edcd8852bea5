#pragma once
// Small helpers for the slicing tests: random transforms and geometric predicates.
#include <fourveo/math/transform.h>
#include <fourveo/math/vector4.h>
#include <fourveo/mesh/tetmesh4.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>

#include <random>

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

} // namespace fourveo::test
