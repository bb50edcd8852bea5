#pragma once
// The 4D transformation widget (paper section 4.3) as plain geometry in view space: translate
// and scale handles along the node's rotated principal axes, parallel-projected to the 3D world,
// and the six rotation circles of 32 vertices in the rotated planes.
#include <fourveo/document/evaluate.h>

#include <fourveo/math/transform.h>
#include <fourveo/math/types.h>

#include <array>
#include <optional>

namespace fourveo::viz {

enum class Tool { Select, Translate, Rotate, Scale };

/// Which way the move handle's arrows point (Maya's Move Tool "Axis Orientation"): along the
/// node's own rotated axes (Object, the paper's widget) or along the scene's x, y, z and w
/// (World). Rotation circles and scale handles always follow the node's own axes.
enum class AxisOrientation { Object, World };

constexpr int kCircleVertexCount = 32;

/// Handle colours: x red, y green, z blue, w yellow.
doc::Color4 axisColor(int axis);
/// Rotation circle colours: yz red, xz green, xy blue, xw yellow, zw cyan, yw magenta.
doc::Color4 planeColor(Plane plane);
/// The active handle is drawn white, not in another axis colour.
doc::Color4 handleHighlightColor();

/// Where a node's axes point: the basis of its handles and of its drags.
struct NodeAxes {
    doc::NodeId id = doc::kNoNode;
    bool is3D = false; ///< a 3D object: no w axis, no xw/yw/zw rotation, no view transform
    /// The node's local rotation R (parent space): axis a of the node is R·e_a in its parent.
    /// Recovered from the world matrices (QR of the local linear part, as decomposeTransform):
    /// equal to the rotation channels' matrix for positive scales; a negative scale shows as a
    /// half-turn (that axis's handle points the way the scaled axis does).
    Mat4 rotation = Mat4::Identity();
    /// The axes the handles stand for, as parent-space directions (column a for axis a): the
    /// node's rotation R (Object), or the scene's world axes taken into parent space, the
    /// inverse of the parent's world linear part (World). viewAxes and viewScale are of these.
    Mat4 frame = Mat4::Identity();
    AxisOrientation orientation = AxisOrientation::Object;
    /// Parent space → view space, linear part (view · parent world; for a 3D object only the
    /// parent's 3D part, since 3D objects live in view space).
    Mat4 parentToView = Mat4::Identity();
    /// The node's origin (its pivot) in view space; the handles' 3D centre is its xyz.
    Vec4 origin = Vec4::Zero();
    /// Column a: unit view-space direction of axis a, unit(parentToView·frame·e_a) (zero when
    /// the axis collapses, e.g. under a zero scale in a parent).
    Mat4 viewAxes = Mat4::Zero();
    /// |parentToView·frame·e_a|: view units per unit of frame column a.
    Vec4 viewScale = Vec4::Zero();
};

/// Nullopt when the node is unknown or its or its parent's world matrix is singular or not
/// finite. In World orientation the axes are the world's, seen through the 4D view: after a
/// 90° xw turn of the node its x handle still points along view x (unless the view is turned).
std::optional<NodeAxes> nodeAxes(const doc::EvaluatedScene &scene, doc::NodeId node,
                                 AxisOrientation orientation = AxisOrientation::Object);

struct AxisHandle {
    int axis = 0; ///< 0..3 for x, y, z, w
    /// xyz of the unit view-space axis, normalised; zero when the axis is perpendicular to
    /// the hyperplane.
    Vec3 direction = Vec3::Zero();
    /// |xyz| of the unit view-space axis, in [0, 1]: 1 when the axis lies in the hyperplane.
    double length = 0.0;
    /// origin + size·length·direction: where the cone or cube sits.
    Vec3 tip = Vec3::Zero();
    doc::Color4 color{1, 1, 1, 1};
    /// False for axes a node does not have (w of a 3D object): not drawn, not draggable.
    bool enabled = true;
};

struct RotationCircle {
    int plane = 0; ///< index of fourveo::Plane, the channel order rxy rxz rxw ryz ryw rzw
    /// origin + size·xyz(cos θ_k·u + sin θ_k·v), θ_k = 2πk/32, u and v the view-space axes of
    /// the plane (a then b of planeAxes). Increasing k is a positive rotation (a towards b).
    std::array<Vec3, kCircleVertexCount> points{};
    doc::Color4 color{1, 1, 1, 1};
    /// False for planes a node does not rotate in (xw, yw, zw of a 3D object).
    bool enabled = true;
};

struct HandleSet {
    bool valid = false;         ///< false: unknown node or singular transform; nothing to draw
    Vec3 origin = Vec3::Zero(); ///< the node's pivot, view xyz
    double size = 1.0;          ///< handle length and circle radius in the 3D world
    std::array<AxisHandle, 4> axes{};
    std::array<RotationCircle, 6> circles{};
};

/// The handles of `node` at the scene's frame. `size` scales handle lengths and the circle
/// radius (the viewport passes one that keeps them constant on screen).
HandleSet computeHandles(const doc::EvaluatedScene &scene, doc::NodeId node, double size = 1.0);
/// The same from precomputed axes.
HandleSet computeHandles(const NodeAxes &axes, double size = 1.0);

/// d/dθ of circle point `vertex` (taken modulo 32) in 3D, per radian: the direction a drag
/// along the circle follows. Exact for the circle's parameterisation (its neighbours' central
/// difference over 2·sin(2π/32)); includes the size the circle was built with.
Vec3 circleTangent(const RotationCircle &circle, int vertex);

} // namespace fourveo::viz
