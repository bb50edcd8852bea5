#pragma once
// Joints drawn as 4D bones (docs/architecture.md, Rigging): a joint is a small octahedron at its
// world position, a bone a thin double pyramid from each joint to each of its child joints, as
// Maya and Blender draw them. Positions are projected the way projected markers are (markers.h):
// world → view, then parallel to the hyperplane view w = 0 (view w dropped), so a joint on the
// hyperplane sits exactly where the slices of the shapes it moves are drawn. Plain data, no Qt3D:
// the viewport uploads the triangles, picking takes the joints as spheres.
#include <fourveo/document/evaluate.h>
#include <fourveo/viz/camera3.h>
#include <fourveo/viz/picking.h>

#include <fourveo/math/types.h>

#include <functional>
#include <optional>
#include <vector>

namespace fourveo::doc {
class Scene;
}

namespace fourveo::viz {

/// A joint's drawn (and picked) radius is this times its display radius (JointAttributes::radius):
/// 0.15 at the default radius 0.5, the size of a projected marker on the hyperplane.
constexpr double kJointMarkerScale = 0.3;
/// A bone's half width at its widest, as a fraction of its length (capped by the joint's radius).
constexpr double kBoneWidthFraction = 0.1;
/// Where along the bone the double pyramid is widest (from its start).
constexpr double kBoneWidestAt = 0.15;

constexpr doc::Color4 kBoneColor{0.55, 0.62, 0.85, 1.0};       ///< an unselected bone
constexpr doc::Color4 kJointSelectedColor{0.4, 1.0, 0.6, 1.0}; ///< the selection colour

struct JointMarker {
    doc::NodeId id = doc::kNoNode;
    Vec3 position = Vec3::Zero();  ///< view x, y, z of the joint's origin
    double viewW = 0.0;            ///< its signed distance from the hyperplane
    double radius = 0.15;          ///< kJointMarkerScale · display radius
    doc::Color4 color{1, 1, 1, 1}; ///< as a marker's (markerColor), or the selection colour
    bool selected = false;
};

struct Bone {
    doc::NodeId parent = doc::kNoNode; ///< the joint the bone starts at
    doc::NodeId child = doc::kNoNode;  ///< the child joint it points to
    Vec3 start = Vec3::Zero();         ///< the parent's projected position
    Vec3 end = Vec3::Zero();           ///< the child's projected position
    double width = 0.0;                ///< half width at the widest point
    doc::Color4 color = kBoneColor;    ///< selection colour when the parent joint is selected
};

struct JointDrawing {
    std::vector<JointMarker> joints; ///< visible joints, ordered by id
    std::vector<Bone> bones;         ///< one per visible joint with a visible parent joint
};

/// The joints and bones of `frame` (an evaluate() of `scene`): every visible joint4 and a bone
/// from each visible joint to each visible child joint. `selected` says which joints to draw in
/// the selection colour (may be empty: none). Joints whose matrices are not finite are left out.
void computeJoints(const doc::Scene &scene, const doc::EvaluatedScene &frame,
                   const std::function<bool(doc::NodeId)> &selected, JointDrawing &out);
JointDrawing computeJoints(const doc::Scene &scene, const doc::EvaluatedScene &frame,
                           const std::function<bool(doc::NodeId)> &selected = {});

/// The drawing as lit, flat-shaded triangles: kSolidStride floats a vertex (render_buffers.h),
/// three vertices a triangle, no indices. An octahedron (8 faces) a joint, a double pyramid (8
/// faces) a bone. Reuses `out`.
void buildJointTriangles(const JointDrawing &drawing, std::vector<float> &out);

/// The joints as pickable spheres (position and drawn radius), for pick().
void appendJointPickSpheres(const JointDrawing &drawing, std::vector<PickSphere> &out);

/// Where the Joint Tool places a joint for a click at pixel (px, py) of a width × height
/// viewport: the point of the 3D world under the cursor at the depth of the camera's target (the
/// ray meets the plane through `camera.target` facing the camera), on the view's hyperplane
/// (view w = 0), taken to world space through the inverse of `view`. nullopt when the ray does
/// not meet that plane in front of the eye or the result is not finite.
std::optional<Vec4> hyperplanePoint(const Camera3 &camera, const Mat5 &view, double px, double py,
                                    double width, double height);

} // namespace fourveo::viz
