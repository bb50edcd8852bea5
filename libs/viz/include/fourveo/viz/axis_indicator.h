#pragma once
// The small 4D axis gizmo: where the four world axes x, y, z, w point in view space, seen in the
// 3D world (parallel projection). An axis along view w shows as a dot.
#include <fourveo/document/evaluate.h>

#include <fourveo/math/types.h>

#include <array>
#include <vector>

namespace fourveo::viz {

using Vec2 = Eigen::Vector2d;

struct IndicatorAxis {
    int axis = 0; ///< 0..3 for world x, y, z, w
    char label = 'x';
    /// xyz of the unit view-space direction of the world axis, normalised; zero when the axis
    /// is along view w.
    Vec3 direction = Vec3::Zero();
    double length = 0.0; ///< |xyz| of that unit direction, in [0, 1]
    double viewW = 0.0;  ///< its view w component: > 0 towards the 4D eye, for a depth cue
    doc::Color4 color{1, 1, 1, 1}; ///< axisColor(axis)
};

/// From a world → view matrix (only its linear part matters; columns are normalised).
std::array<IndicatorAxis, 4> computeAxisIndicator(const Mat5 &view);
inline std::array<IndicatorAxis, 4> computeAxisIndicator(const doc::EvaluatedScene &scene) {
    return computeAxisIndicator(scene.view);
}

/// The label letter ('x', 'y', 'z' or 'w') or sign ('+' or '-', the sides of an edge-on ring's
/// turn) as straight strokes in the square [−½, ½]² (x right, y up), for drawing it with lines;
/// none for any other character.
std::vector<std::array<Vec2, 2>> labelStrokes(char label);

} // namespace fourveo::viz
