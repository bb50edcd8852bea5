#pragma once
// The basic 4D types. Column vectors, doubles, homogeneous 5-vectors (x, y, z, w, 1).
#include <Eigen/Core>

namespace fourveo {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat4 = Eigen::Matrix4d;
using Mat5 = Eigen::Matrix<double, 5, 5>;

constexpr double kPi = 3.14159265358979323846;
constexpr double degToRad(double deg) {
    return deg * (kPi / 180.0);
}
constexpr double radToDeg(double rad) {
    return rad * (180.0 / kPi);
}

/// Applies an affine 5x5 matrix to a point (w = 1 in the homogeneous coordinate).
inline Vec4 transformPoint(const Mat5 &m, const Vec4 &p) {
    return m.topLeftCorner<4, 4>() * p + m.topRightCorner<4, 1>();
}

/// Applies the linear part of an affine 5x5 matrix to a direction.
inline Vec4 transformVector(const Mat5 &m, const Vec4 &v) {
    return m.topLeftCorner<4, 4>() * v;
}

} // namespace fourveo
