#pragma once
// Private: the only way to change a Scene. Commands (and the file reader) call these; each
// emits the matching ChangeEvent. Nothing here is an undo step by itself.
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>

#include <memory>
#include <string>
#include <vector>

namespace fourveo::doc {

class SceneEditor {
public:
    // Nodes outside the scene (being built, or held by a command).
    static std::unique_ptr<Node> createNode(NodeId id, NodeType type, std::string name);
    static Animation &animationOf(Node &node) { return node.m_animation; }
    static void setShapeOf(Node &node, ShapeSpec spec, Mesh4Ptr mesh);
    static void setMesh3Of(Node &node, Mesh3Ptr mesh) { node.m_mesh3 = std::move(mesh); }
    static void setNameOf(Node &node, std::string name) { node.m_name = std::move(name); }
    static void setJointOf(Node &node, const JointAttributes &joint) { node.m_joint = joint; }
    static void setSkinOf(Node &node, SkinPtr skin) { node.m_skin = std::move(skin); }
    static void setIkHandleOf(Node &node, const IkHandleAttributes &ik) { node.m_ikHandle = ik; }
    /// A deep copy of `node` and its subtree with fresh ids from `scene` (and unique names for
    /// the top node); curves and meshes are shared.
    static std::unique_ptr<Node> cloneSubtree(Scene &scene, const Node &node);

    static NodeId allocateId(Scene &scene);
    /// "name" when free (in the scene and in `alsoTaken`), else name1, name2, ... (trailing
    /// digits of `name` replaced).
    static std::string uniqueName(const Scene &scene, const std::string &name,
                                  const std::vector<std::string> &alsoTaken = {});

    // Structure. Indices are clamped; −1 (or past the end) appends.
    static void insertNode(Scene &scene, NodeId parent, int index, std::unique_ptr<Node> node);
    static std::unique_ptr<Node> takeNode(Scene &scene, NodeId id);
    static void moveNode(Scene &scene, NodeId id, NodeId newParent, int index);

    // Values.
    static void setName(Scene &scene, NodeId id, std::string name);
    static void setAnimation(Scene &scene, NodeId id, const Animation &animation);
    static void setShape(Scene &scene, NodeId id, ShapeSpec spec, Mesh4Ptr mesh);
    /// Emit JointChanged / SkinChanged.
    static void setJoint(Scene &scene, NodeId id, const JointAttributes &joint);
    static void setSkin(Scene &scene, NodeId id, SkinPtr skin);
    static void setActiveCamera(Scene &scene, NodeId camera);
    static void setTimeSettings(Scene &scene, const TimeSettings &settings);

    /// Moves all of `source`'s contents (nodes, settings, current frame, views) into `target`,
    /// empties and cleans target's undo stack, and emits SceneReset. `source` is left empty.
    static void replaceContents(Scene &target, Scene &source);

private:
    static Node &mutableNode(Scene &scene, NodeId id);
    static void registerSubtree(Scene &scene, Node &node);
    static void unregisterSubtree(Scene &scene, Node &node);
    static void emitSubtree(Scene &scene, const Node &node, bool added);
};

/// The whole node at `id`, or null (convenience for commands).
const Node *findNode(const Scene &scene, NodeId id);

} // namespace fourveo::doc
