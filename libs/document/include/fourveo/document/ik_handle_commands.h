#pragma once
// The two-bone IK handle's edits (docs/architecture.md, Rigging): Maya's ikHandle with the
// rotate-plane solver. The handle is an `ikHandle4` node: its world position is the goal, its
// channels poleVectorX..W (world space, relative to the root joint) and ikBlend (0 FK .. 1 IK)
// are keyable like any channel (SetAttributeCommand, the keying commands), and its chain
// (IkHandleAttributes, node.h) is fixed when it is made. evaluate() solves it after the FK pose
// and before skinning.
//
// Deleting a joint of a handle's chain deletes the handle in the same step (DeleteNodesCommand,
// as Maya does); reparenting the middle or the end joint of a chain is refused (delete the
// handle first), so a handle always names a whole root → middle → end chain.
#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>

#include <string>
#include <vector>

namespace fourveo::doc {

class Scene;

/// Why `root` and `end` are not a chain a two-bone IK handle can drive (both joints of the
/// scene, the end's parent a joint — the middle — whose parent is the root), naming the node at
/// fault; empty when they are. `verb` starts the message ("create IK handle").
std::string ikChainError(const Scene &scene, NodeId root, NodeId end, const char *verb);

/// The IK handles whose chain has `joint` as its root, middle or end joint, in id order.
std::vector<NodeId> ikHandlesOnJoint(const Scene &scene, NodeId joint);

/// Makes an IK handle for the chain root → middle → end (Maya's Create IK Handle) at the top
/// of the scene, named `name` (made unique; "ikHandle" when empty). It is placed where the end
/// joint is at the scene's current frame (its FK world position, Scene::worldMatrix), with the
/// pole vector along the chain's current bend (the middle's offset from the root, orthogonal to
/// the root → end line, normalised; for a straight chain the world axis most across it, y
/// first, made orthogonal to it) and a blend of 1, so
/// making it leaves the pose as it was. Refused (one located message, nothing changed) when the
/// chain is not root → middle → end joints or a joint is missing.
class CreateIkHandleCommand : public AddNodeCommand {
public:
    CreateIkHandleCommand(Scene &scene, NodeId root, NodeId end, const std::string &name = {});
};

} // namespace fourveo::doc
