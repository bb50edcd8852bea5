#pragma once
// IK handles drawn in the viewports (docs/architecture.md, Rigging), as Maya draws an ikHandle:
// a cross at the goal (the handle's world position), a line from the chain's root joint to the
// goal, and the pole vector as a line from the root joint. Projected as joints and markers are
// (world → view, view w dropped), so the goal of a chain on the hyperplane is drawn where its
// joints are. Plain data, no Qt3D: the viewport uploads the lines, picking takes the goals as
// spheres.
#include <fourveo/document/evaluate.h>
#include <fourveo/viz/picking.h>

#include <fourveo/math/types.h>

#include <functional>
#include <vector>

namespace fourveo::doc {
class Scene;
}

namespace fourveo::viz {

/// Half the length of each arm of the goal's cross, and the radius a click picks it within.
constexpr double kIkGoalRadius = 0.2;

constexpr doc::Color4 kIkHandleColor{1.0, 0.72, 0.25, 1.0}; ///< goal and root line: amber
constexpr doc::Color4 kIkPoleColor{0.85, 0.45, 1.0, 1.0};   ///< the pole vector: violet

struct IkHandleMarker {
    doc::NodeId id = doc::kNoNode;
    doc::NodeId root = doc::kNoNode;
    Vec3 goal = Vec3::Zero();           ///< view x, y, z of the goal
    double goalViewW = 0.0;             ///< the goal's signed distance from the hyperplane
    Vec3 rootPosition = Vec3::Zero();   ///< the root joint, as this frame poses it
    Vec3 poleEnd = Vec3::Zero();        ///< root + pole vector (world), projected
    doc::Color4 color = kIkHandleColor; ///< the selection colour (joints.h) when selected
    bool selected = false;
};

/// The visible IK handles of `frame` (an evaluate() of `scene`) whose root joint is posed in it,
/// ordered by id; those whose goal, root or pole is not finite are left out. `selected` says
/// which to draw in the selection colour (may be empty: none).
void computeIkHandles(const doc::Scene &scene, const doc::EvaluatedScene &frame,
                      const std::function<bool(doc::NodeId)> &selected,
                      std::vector<IkHandleMarker> &out);
std::vector<IkHandleMarker> computeIkHandles(const doc::Scene &scene,
                                             const doc::EvaluatedScene &frame,
                                             const std::function<bool(doc::NodeId)> &selected = {});

/// The handles as lines: kLineStride floats a vertex (render_buffers.h), two vertices a line —
/// the goal's cross (three lines of 2·kIkGoalRadius along view x, y, z), root → goal, and
/// root → pole end. Reuses `out`.
void buildIkHandleLines(const std::vector<IkHandleMarker> &handles, std::vector<float> &out);

/// The goals as pickable spheres of kIkGoalRadius, for pick().
void appendIkHandlePickSpheres(const std::vector<IkHandleMarker> &handles,
                               std::vector<PickSphere> &out);

} // namespace fourveo::viz
