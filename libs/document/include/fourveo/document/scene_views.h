#pragma once
// How the studio showed a scene when it was saved: which viewports there were, how they were laid
// out, each one's display mode, 4D-to-3D projection and 3D orbit camera (the file's optional
// "views" block, docs/scene-format.md). Maya keeps the same in the scene file (its
// uiConfigurationScriptNode and the cameras' transforms).
//
// View state, not scene content: plain data the studio fills from its viewports before it writes
// the file and shows after it opens one. The document only keeps it and files it; nothing
// evaluates or exports it, and fourveo-cli does not use it.
#include <fourveo/math/types.h>
#include <fourveo/mesh/projection.h>

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace fourveo::doc {

/// How a viewport draws the 4D shapes: every one as a slice, a projection or both, or each as
/// its own displayMode says.
enum class ViewportMode : std::uint8_t { Slice, Projection, Both, PerShape };

/// "slice", "projection", "both", "per-shape".
std::string_view viewportModeName(ViewportMode mode);
std::optional<ViewportMode> viewportModeFromName(std::string_view name);
/// "perspective", "parallel".
std::string_view projectionKindName(ProjectionKind kind);
std::optional<ProjectionKind> projectionKindFromName(std::string_view name);

/// A viewport's 3D orbit camera, as the viewport keeps it (viz::Camera3): the eye is at
/// target + distance·(cos pitch·sin yaw, sin pitch, cos pitch·cos yaw), world y up.
struct ViewCamera {
    Vec3 target = Vec3::Zero();
    double distance = 8.0;      ///< > 0
    double yawDegrees = 35.0;   ///< about world +y
    double pitchDegrees = 25.0; ///< −90..90: the eye above the target
    double fovYDegrees = 45.0;  ///< vertical field of view, 0 < fov < 180
    double nearPlane = 0.04;    ///< 0 < near < far
    double farPlane = 1600.0;
    friend bool operator==(const ViewCamera &, const ViewCamera &) = default;
};

struct ViewportView {
    ViewportMode mode = ViewportMode::Slice;
    ProjectionKind projection = ProjectionKind::Perspective;
    ViewCamera camera;
    /// False for a viewport of a window of its own (the third and later) whose window was closed.
    /// The first two are always shown.
    bool shown = true;
    friend bool operator==(const ViewportView &, const ViewportView &) = default;
};

struct SceneViews {
    /// The share of the width the first viewport takes of the first two, which sit side by side
    /// (0 or 1: one of them is collapsed).
    double split = 0.5;
    /// In order: "Viewport 1", "Viewport 2", ... At least one.
    std::vector<ViewportView> viewports;
    friend bool operator==(const SceneViews &, const SceneViews &) = default;
};

} // namespace fourveo::doc
