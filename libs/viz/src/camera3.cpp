#include <fourveo/viz/camera3.h>

#include <Eigen/Geometry>

#include <cmath>

namespace fourveo::viz {

namespace {

/// Unit vector from the target to the eye.
Vec3 backward(const Camera3 &c) {
    const double yaw = degToRad(c.yawDegrees), pitch = degToRad(c.pitchDegrees);
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}

double tanHalfFov(const Camera3 &c) {
    return std::tan(degToRad(c.fovYDegrees) / 2);
}

} // namespace

Vec3 Camera3::eye() const {
    return target + distance * backward(*this);
}

Vec3 Camera3::forward() const {
    return -backward(*this);
}

// Right depends on yaw only, so the frame stays defined at any pitch (no look-at singularity
// when the eye is straight above the target).
Vec3 Camera3::right() const {
    const double yaw = degToRad(yawDegrees);
    return {std::cos(yaw), 0.0, -std::sin(yaw)};
}

Vec3 Camera3::up() const {
    return backward(*this).cross(right());
}

Eigen::Matrix4d Camera3::viewMatrix() const {
    const Vec3 r = right(), u = up(), b = backward(*this), e = eye();
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.row(0) << r.transpose(), -r.dot(e);
    m.row(1) << u.transpose(), -u.dot(e);
    m.row(2) << b.transpose(), -b.dot(e);
    return m;
}

Eigen::Matrix4d Camera3::projectionMatrix(double aspect) const {
    const double f = 1.0 / tanHalfFov(*this);
    const double n = nearPlane, fa = farPlane;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = f / aspect;
    m(1, 1) = f;
    m(2, 2) = (fa + n) / (n - fa);
    m(2, 3) = 2 * fa * n / (n - fa);
    m(3, 2) = -1;
    return m;
}

Ray Camera3::rayThrough(double px, double py, double width, double height) const {
    Ray ray;
    ray.origin = eye();
    ray.direction = forward();
    if (!(width > 0) || !(height > 0) || !std::isfinite(px) || !std::isfinite(py))
        return ray;
    const double t = tanHalfFov(*this), aspect = width / height;
    const double ndcX = 2 * px / width - 1, ndcY = 1 - 2 * py / height;
    ray.direction = (forward() + right() * (ndcX * t * aspect) + up() * (ndcY * t)).normalized();
    return ray;
}

double Camera3::depthOf(const Vec3 &world) const {
    return (world - eye()).dot(forward());
}

std::optional<Vec2> Camera3::toScreen(const Vec3 &world, double width, double height) const {
    if (!(width > 0) || !(height > 0))
        return std::nullopt;
    const Vec3 d = world - eye();
    const double depth = d.dot(forward());
    if (!(depth > nearPlane))
        return std::nullopt;
    const double t = tanHalfFov(*this), aspect = width / height;
    const double ndcX = d.dot(right()) / (depth * t * aspect), ndcY = d.dot(up()) / (depth * t);
    return Vec2((ndcX + 1) / 2 * width, (1 - ndcY) / 2 * height);
}

double Camera3::worldPerPixel(double depth, double height) const {
    return height > 0 ? 2 * depth * tanHalfFov(*this) / height : 0.0;
}

std::array<float, 16> toFloatColumnMajor(const Eigen::Matrix4d &m) {
    std::array<float, 16> out{};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            out[std::size_t(c * 4 + r)] = static_cast<float>(m(r, c));
    return out;
}

std::array<float, 16> toFloatRowMajor(const Eigen::Matrix4d &m) {
    std::array<float, 16> out{};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out[std::size_t(r * 4 + c)] = static_cast<float>(m(r, c));
    return out;
}

} // namespace fourveo::viz
