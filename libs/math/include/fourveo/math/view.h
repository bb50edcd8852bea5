#pragma once
// 4D viewing: the look-at frame of a 4D camera and the projections from view space to 3D.
#include <fourveo/math/types.h>

#include <optional>

namespace fourveo {

/// A 4D camera as the paper's viewing model: From, To, Up, Over (world coordinates).
struct Camera4 {
    Vec4 from{0, 0, 0, 2};
    Vec4 to = Vec4::Zero();
    Vec4 up{0, 1, 0, 0};
    Vec4 over{0, 0, 1, 0};
};

/// The orthonormal view frame of a camera, as columns x, y, z, w of a rotation matrix
/// (det +1): w = unit(From − To), y from Up and z from Over by Gram–Schmidt, x completes a
/// right-handed frame. Returns nullopt when the vectors are degenerate (From = To, or Up/Over
/// dependent on the axes before them, relative to their length) or not finite.
std::optional<Mat4> lookAtFrame(const Vec4 &from, const Vec4 &to, const Vec4 &up, const Vec4 &over);

/// World → view matrix: view = frameᵀ·(p − To). Identity for the default camera.
std::optional<Mat5> lookAt(const Camera4 &camera);

/// Parallel projection: drops view w.
inline Vec3 projectParallel(const Vec4 &view) {
    return view.head<3>();
}

/// Distance below the eye (w = d) where perspective projection clips.
constexpr double kPerspectiveNearEpsilon = 1e-6;

/// Perspective projection from the eye at view w = d: p' = xyz·d/(d − w), so w = 0 is unscaled.
/// Returns nullopt for points at or beyond the near clip (w ≥ d − ε).
inline std::optional<Vec3> projectPerspective(const Vec4 &view, double d) {
    const double denom = d - view.w();
    if (denom <= kPerspectiveNearEpsilon)
        return std::nullopt;
    return Vec3(view.head<3>() * (d / denom));
}

} // namespace fourveo
