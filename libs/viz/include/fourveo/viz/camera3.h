#pragma once
// The 3D orbit camera of one viewport: it looks at the 3D world (view space of the 4D camera,
// docs/conventions.md) from outside. Independent of the scene's 4D camera; one per viewport.
//
// Conventions: world Y is up. The camera orbits `target` at `distance`; yaw turns about world +y,
// pitch lifts the eye above the target. yaw = pitch = 0 puts the eye on +z looking along −z.
// eye = target + distance·(cos p·sin y, sin p, cos p·cos y).
// Matrices act on column vectors (OpenGL): clip = projection·view·(x, y, z, 1). view maps world
// to camera space (camera looks along −z, y up); projection maps to OpenGL clip space with depth
// in [−1, 1]. Pixel coordinates have (0, 0) at the top-left corner of the viewport, x right and
// y down (as Qt mouse events), the pixel centre of column i at i + 0.5.
#include <fourveo/math/types.h>

#include <array>
#include <optional>

namespace fourveo::viz {

using Vec2 = Eigen::Vector2d;

/// A half-line: origin + t·direction, t ≥ 0, direction unit length.
struct Ray {
    Vec3 origin = Vec3::Zero();
    Vec3 direction = Vec3(0, 0, -1);
    Vec3 at(double t) const { return origin + t * direction; }
};

struct Camera3 {
    Vec3 target = Vec3::Zero();
    double distance = 8.0;
    double yawDegrees = 35.0;
    double pitchDegrees = 25.0;
    double fovYDegrees = 45.0; ///< vertical field of view
    double nearPlane = 0.04;   ///< navigation keeps near = distance / 200, far = distance · 200
    double farPlane = 1600.0;

    Vec3 eye() const;
    Vec3 forward() const; ///< unit, from the eye towards the target
    Vec3 right() const;   ///< unit, screen right
    Vec3 up() const;      ///< unit, screen up (not world y when pitched)

    /// World → camera (rigid; camera looks along −z).
    Eigen::Matrix4d viewMatrix() const;
    /// Perspective, OpenGL clip space; aspect = width / height.
    Eigen::Matrix4d projectionMatrix(double aspect) const;

    /// The ray from the eye through pixel coordinates (px, py) of a width × height viewport.
    Ray rayThrough(double px, double py, double width, double height) const;
    /// Pixel coordinates of a world point; nullopt when it is not in front of the near plane.
    /// Points outside the viewport still get (off-screen) coordinates.
    std::optional<Vec2> toScreen(const Vec3 &world, double width, double height) const;
    /// Camera-space depth (distance along forward) of a world point; negative behind the eye.
    double depthOf(const Vec3 &world) const;
    /// World units per pixel at a given depth (for constant-size handles, tracking).
    double worldPerPixel(double depth, double height) const;
};

/// Single-precision copies of a double matrix. Column-major is what glUniformMatrix4fv and
/// QMatrix4x4::data() use; row-major is what the QMatrix4x4(const float *) constructor reads.
std::array<float, 16> toFloatColumnMajor(const Eigen::Matrix4d &m);
std::array<float, 16> toFloatRowMajor(const Eigen::Matrix4d &m);

} // namespace fourveo::viz
