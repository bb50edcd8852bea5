#pragma once
// The scene at one frame, as plain values: what viewports, exporters and the CLI draw.
// evaluate() is a pure function of a const Scene: no caches, safe from several threads at once
// (edits must not run at the same time, see scene.h).
#include <fourveo/document/shared_mesh.h>
#include <fourveo/document/types.h>

#include <fourveo/math/types.h>

#include <array>
#include <vector>

namespace fourveo::doc {

class Scene;

struct EvaluatedNode {
    NodeId id = kNoNode;
    NodeType type = NodeType::Group;
    NodeId parent = kNoNode;
    /// parent world · local. For 3D objects the 3D transform embedded in 5x5 (w untouched); it
    /// acts in view space, the 3D world.
    Mat5 world = Mat5::Identity();
    /// Own visibility and that of every ancestor.
    bool visible = true;
};

using Color4 = std::array<double, 4>; ///< RGBA, 0..1

struct EvaluatedShape {
    NodeId id = kNoNode;
    /// The shape's mesh; for a skinned shape (`skinned`) the deformed mesh of this frame, made
    /// for it, in world space: the skin's output ignores the shape's own transform after bind
    /// (as Maya's skin cluster does), so `world` is then the identity.
    Mesh4Ptr mesh;
    Mat5 world = Mat5::Identity();
    Color4 color{1, 1, 1, 1};
    DisplayMode displayMode = DisplayMode::Slice;
    bool marker = true;
    bool skinned = false; ///< `mesh` is the deformed mesh in world space (see above)
};

struct EvaluatedObject3 {
    NodeId id = kNoNode;
    Mesh3Ptr mesh;
    Eigen::Matrix4d transform = Eigen::Matrix4d::Identity(); ///< homogeneous 3D, view space
    Color4 color{1, 1, 1, 1};
};

struct EvaluatedScene {
    double frame = 0.0;
    /// Every node but the root, ordered by id.
    std::vector<EvaluatedNode> nodes;
    /// Visible 4D shapes with a mesh and a display mode other than Hidden, in tree order.
    std::vector<EvaluatedShape> shapes;
    /// Visible 3D objects with a mesh, in tree order.
    std::vector<EvaluatedObject3> objects;
    /// World → view: inverse of the active camera's world matrix; identity without a camera.
    Mat5 view = Mat5::Identity();
    /// The active camera's eye distance (2 without a camera, the default camera's).
    double perspectiveDistance = 2.0;
    NodeId camera = kNoNode;

    /// Binary search in `nodes`; null when absent.
    const EvaluatedNode *find(NodeId id) const;
};

EvaluatedScene evaluate(const Scene &scene, double frame);

/// The mesh of the 4D shape `shape` in world space as `frame` (an evaluate() of `scene`) poses
/// it, whether the shape is visible or not: a skinned shape's deformed mesh (without normals,
/// which would be the rest pose's), else its mesh under its world matrix (normals carried by
/// the inverse transpose). False when `shape` is not a 4D shape with a mesh. `skinned` (when
/// given) tells which of the two it was.
bool shapeWorldMesh(const Scene &scene, const EvaluatedScene &frame, NodeId shape, TetMesh4 &out,
                    bool *skinned = nullptr);
/// The same into an existing value, reusing its storage (for playback loops).
void evaluate(const Scene &scene, double frame, EvaluatedScene &out);

} // namespace fourveo::doc
