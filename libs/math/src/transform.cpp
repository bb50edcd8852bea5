#include <fourveo/math/transform.h>

#include <Eigen/LU>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fourveo {

namespace {
constexpr std::array<std::array<int, 2>, kPlaneCount> kPlaneAxes{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
constexpr std::array<const char *, kPlaneCount> kPlaneNames{"xy", "xz", "xw", "yz", "yw", "zw"};
} // namespace

std::array<int, 2> planeAxes(Plane plane) {
    return kPlaneAxes[static_cast<int>(plane)];
}

const char *planeName(Plane plane) {
    return kPlaneNames[static_cast<int>(plane)];
}

bool planeFromName(const char *name, Plane &plane) {
    if (name == nullptr)
        return false;
    for (int i = 0; i < kPlaneCount; ++i) {
        if (std::strcmp(name, kPlaneNames[i]) == 0) {
            plane = static_cast<Plane>(i);
            return true;
        }
    }
    return false;
}

Mat4 planeRotation(Plane plane, double radians) {
    const auto [a, b] = planeAxes(plane);
    const double c = std::cos(radians);
    const double s = std::sin(radians);
    Mat4 r = Mat4::Identity();
    // Column a is the image of e_a: cos·e_a + sin·e_b; column b the image of e_b.
    r(a, a) = c;
    r(b, a) = s;
    r(a, b) = -s;
    r(b, b) = c;
    return r;
}

Mat4 rotationMatrix(const PlaneAngles &radians) {
    Mat4 r = Mat4::Identity();
    // XY is applied first, so it stands rightmost: R = R_zw·R_yw·R_yz·R_xw·R_xz·R_xy. Multiplying
    // by R_ab on the left only mixes rows a and b, which saves five full 4x4 products per call.
    for (int i = 0; i < kPlaneCount; ++i) {
        if (radians[i] == 0.0)
            continue;
        const auto [a, b] = kPlaneAxes[i];
        const double c = std::cos(radians[i]);
        const double s = std::sin(radians[i]);
        const Eigen::RowVector4d rowA = r.row(a);
        const Eigen::RowVector4d rowB = r.row(b);
        r.row(a) = c * rowA - s * rowB;
        r.row(b) = s * rowA + c * rowB;
    }
    return r;
}

Mat4 shearMatrix(const ShearCoefficients &h) {
    Mat4 m = Mat4::Identity();
    for (int i = 0; i < kPlaneCount; ++i) {
        const auto [row, col] = kPlaneAxes[i];
        m(row, col) = h[i];
    }
    return m;
}

Mat5 translationMatrix(const Vec4 &t) {
    Mat5 m = Mat5::Identity();
    m.topRightCorner<4, 1>() = t;
    return m;
}

Mat5 scaleMatrix(const Vec4 &s) {
    Mat5 m = Mat5::Identity();
    m.topLeftCorner<4, 4>() = s.asDiagonal();
    return m;
}

Mat5 affineFromLinear(const Mat4 &linear, const Vec4 &translation) {
    Mat5 m = Mat5::Identity();
    m.topLeftCorner<4, 4>() = linear;
    m.topRightCorner<4, 1>() = translation;
    return m;
}

Mat5 composeTransform(const TransformComponents &c) {
    const Mat4 linear =
        rotationMatrix(c.rotate) * shearMatrix(c.shear) * Mat4(c.scale.asDiagonal());
    return affineFromLinear(linear, c.translate);
}

Mat5 inverseAffine(const Mat5 &m) {
    const Mat4 inv = m.topLeftCorner<4, 4>().inverse();
    return affineFromLinear(inv, -inv * m.topRightCorner<4, 1>());
}

PlaneAngles rotationAngles(const Mat4 &r) {
    // Row x of R depends only on the x-planes: (c1c2c3, −s1c2c3, −s2c3, −s3) for angles
    // a1 = xy, a2 = xz, a3 = xw. Peel them off, then the y-planes from row y, then zw.
    // Every angle comes from atan2 against the norm of the remaining entries (not asin), so the
    // peeled factor reproduces the row to rounding even near gimbal lock (c3 or c5 ≈ 0); the
    // angles picked there are arbitrary but the product stays exact.
    PlaneAngles a{};
    a[2] = std::atan2(-r(0, 3), std::hypot(r(0, 0), r(0, 1), r(0, 2)));
    a[1] = std::atan2(-r(0, 2), std::hypot(r(0, 0), r(0, 1)));
    a[0] = std::atan2(-r(0, 1), r(0, 0));
    const Mat4 xPlanes = planeRotation(Plane::XW, a[2]) * planeRotation(Plane::XZ, a[1]) *
                         planeRotation(Plane::XY, a[0]);
    const Mat4 rest = r * xPlanes.transpose(); // R_zw·R_yw·R_yz
    // Row y of R_zw·R_yw·R_yz is (0, c5c4, −c5s4, −s5) for a4 = yz, a5 = yw.
    a[4] = std::atan2(-rest(1, 3), std::hypot(rest(1, 1), rest(1, 2)));
    a[3] = std::atan2(-rest(1, 2), rest(1, 1));
    const Mat4 yPlanes = planeRotation(Plane::YW, a[4]) * planeRotation(Plane::YZ, a[3]);
    const Mat4 zw = rest * yPlanes.transpose();
    a[5] = std::atan2(zw(3, 2), zw(2, 2));
    return a;
}

bool decomposeTransform(const Mat5 &m, TransformComponents &out) {
    if (!m.row(4).isApprox(Mat5::Identity().row(4)) || !m.allFinite())
        return false;
    const Mat4 linear = m.topLeftCorner<4, 4>();
    // L = R·(H·S): a QR factorisation with an orthogonal R and an upper-triangular U = H·S.
    Eigen::HouseholderQR<Mat4> qr(linear);
    Mat4 q = qr.householderQ();
    Mat4 u = qr.matrixQR().triangularView<Eigen::Upper>();
    // Singular when a diagonal entry of U vanishes relative to the largest: that axis is
    // flattened and no scale/shear split exists. A relative test accepts tiny uniform scales.
    const double largest = u.diagonal().cwiseAbs().maxCoeff();
    if (!(largest > 0.0) || u.diagonal().cwiseAbs().minCoeff() <= 1e-14 * largest)
        return false;
    // Make U's diagonal positive by moving signs into Q.
    for (int i = 0; i < 4; ++i) {
        if (u(i, i) < 0) {
            u.row(i) *= -1;
            q.col(i) *= -1;
        }
    }
    // A mirroring matrix leaves det Q = −1: carry the reflection as a negative scale x.
    if (q.determinant() < 0) {
        q.col(0) *= -1;
        u.row(0) *= -1;
    }
    TransformComponents c;
    c.translate = m.topRightCorner<4, 1>();
    c.scale = u.diagonal();
    const Mat4 h = u * c.scale.cwiseInverse().asDiagonal(); // H_ij = U_ij / s_j
    for (int i = 0; i < kPlaneCount; ++i) {
        const auto [row, col] = kPlaneAxes[i];
        c.shear[i] = h(row, col);
    }
    c.rotate = rotationAngles(q);
    out = c;
    return true;
}

} // namespace fourveo
