#pragma once
// Commands that change the tree: add, import, delete, duplicate, rename, reparent.
#include <fourveo/document/animation_changes.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene_command.h>

#include <memory>
#include <string>
#include <vector>

namespace fourveo::doc {

class AddNodeCommand : public SceneCommand {
public:
    /// A group, a camera, or a generated 4D shape (`shape` names the generator; the mesh is made
    /// now, through the scene's ShapeSource). The name is made unique ("cube" → "cube1", ...);
    /// the node becomes child `index` of `parent` (−1: the last). The first camera of a scene
    /// becomes its active camera. 3D objects come in through ImportMeshCommand.
    AddNodeCommand(Scene &scene, NodeType type, const std::string &name, NodeId parent = kNoNode,
                   const ShapeSpec &shape = {}, int index = -1);
    ~AddNodeCommand() override;

    NodeId nodeId() const { return m_id; }
    void undo() override;
    void redo() override;

protected:
    AddNodeCommand(Scene &scene, const QString &text);
    /// Checks the parent and takes the node to insert (for subclasses).
    void setNode(std::unique_ptr<Node> node, NodeId parent, int index);

private:
    std::unique_ptr<Node> m_node; ///< owned while the node is out of the scene
    NodeId m_id = kNoNode;
    NodeId m_parent = kNoNode;
    int m_index = -1;
    bool m_activatesCamera = false;
};

/// Adds a node holding an imported mesh: a 4D shape for a TetMesh4 (stored with the scene), a
/// 3D object for a TriMesh3.
class ImportMeshCommand : public AddNodeCommand {
public:
    ImportMeshCommand(Scene &scene, TetMesh4 mesh, const std::string &name,
                      NodeId parent = kNoNode);
    ImportMeshCommand(Scene &scene, TriMesh3 mesh, const std::string &name,
                      NodeId parent = kNoNode);
};

/// Deletes nodes with everything below them; undo puts the very same nodes back where they were.
/// Deleting the active camera leaves the scene without one (until undo).
class DeleteNodesCommand : public SceneCommand {
public:
    DeleteNodesCommand(Scene &scene, std::vector<NodeId> ids);
    ~DeleteNodesCommand() override;
    void undo() override;
    void redo() override;

private:
    struct Removed {
        NodeId id;
        NodeId parent;
        int index;
        std::unique_ptr<Node> node;
    };
    std::vector<NodeId> m_ids; ///< top-most nodes only, in the order given
    std::vector<Removed> m_removed;
    NodeId m_activeCameraBefore = kNoNode;
};

/// Copies nodes with their subtrees (new ids, unique names, same curves and shared meshes);
/// each copy goes right after its original.
class DuplicateNodesCommand : public SceneCommand {
public:
    DuplicateNodesCommand(Scene &scene, std::vector<NodeId> ids);
    ~DuplicateNodesCommand() override;
    /// The ids of the copies' top nodes, in the order of the originals.
    const std::vector<NodeId> &duplicates() const { return m_copyIds; }
    void undo() override;
    void redo() override;

private:
    struct Copy {
        NodeId parent;
        NodeId after; ///< the original, which the copy follows
        std::unique_ptr<Node> node;
    };
    std::vector<Copy> m_copies;
    std::vector<NodeId> m_copyIds;
};

class RenameNodeCommand : public ChangeValue<NodeId, std::string> {
public:
    /// An empty name is refused; other names are taken as given.
    RenameNodeCommand(Scene &scene, NodeId node, const std::string &name);
    int id() const override { return int(CommandId::RenameNode); }

protected:
    std::string getValue(const NodeId &node) const override;
    void setValue(const NodeId &node, const std::string &name) override;
};

/// Moves nodes under `newParent` (kNoNode: top level), as its last children or from `index` on.
/// keepWorld keeps each node's world matrix at the scene's current frame by rewriting its local
/// channels (a key at the current frame for animated channels); otherwise the local channels
/// stay and the world follows the new parent. Refused for cycles (a node under itself), for a
/// 3D object under a 4D node or the reverse, and when keepWorld needs a transform the node's
/// channels cannot express (a camera under a scaled parent).
class ReparentNodesCommand : public SceneCommand {
public:
    ReparentNodesCommand(Scene &scene, std::vector<NodeId> ids, NodeId newParent,
                         bool keepWorld = true, int index = -1);
    void undo() override;
    void redo() override;

private:
    struct Move {
        NodeId id;
        NodeId oldParent;
        int oldIndex;
    };
    std::vector<Move> m_moves;
    NodeId m_newParent;
    int m_index;
    AnimationChanges m_animation;
};

} // namespace fourveo::doc
