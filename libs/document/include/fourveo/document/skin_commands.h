#pragma once
// Rigging's edits (docs/architecture.md, Rigging): a joint's orient and radius, Bind Skin,
// Unbind, the skin's weights, method and maximum influences, and Go to Bind Pose. One command
// per kind of edit, each one undo step; a refused one is not valid and changes nothing.
// Joints are made with AddNodeCommand(scene, NodeType::Joint4, name, parent) and parented with
// ReparentNodesCommand, like every node.
#include <fourveo/document/animation_changes.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene_command.h>
#include <fourveo/document/skin.h>

#include <fourveo/rig/automatic_weights.h>

#include <string>
#include <vector>

namespace fourveo::doc {

/// A joint's orient (finite degrees) and radius (finite, > 0). Mergeable for drags.
class SetJointAttributesCommand : public ChangeValue<NodeId, JointAttributes> {
public:
    SetJointAttributesCommand(Scene &scene, NodeId joint, const JointAttributes &attributes);
    int id() const override { return int(CommandId::SetJointAttributes); }

protected:
    JointAttributes getValue(const NodeId &node) const override;
    void setValue(const NodeId &node, const JointAttributes &attributes) override;
};

/// The work of Bind Skin, done before its command is built (it may take a while on a big mesh):
/// the bind pose of `joints` and of `shape` at the scene's current frame, and automatic weights
/// from the joints' bones (a joint's bone runs from it to each of its child joints; a joint
/// without child joints is a bone of length 0 at its position) by bone heat
/// (rig::boneHeatWeights), or, when bone heat refuses the mesh, by closest distance
/// (rig::closestDistanceWeights): `note` then says why. Refuses (with `error`, `out` unchanged)
/// a shape that is not a 4D shape with a mesh, no joints, a joint listed twice, a node that is
/// not a joint, maxInfluences < 1.
/// `progress` (may be empty) is bone heat's (rig::WeightsProgress: the fraction done, from the
/// calling thread); when it returns false the bind is cancelled: no closest-distance fallback,
/// false with the error "bind skin: cancelled", `out` unchanged.
bool prepareBindSkin(const Scene &scene, NodeId shape, const std::vector<NodeId> &joints,
                     SkinMethod method, int maxInfluences, SkinPtr &out,
                     std::string *note = nullptr, std::string *error = nullptr,
                     const rig::WeightsProgress &progress = {});

/// The base of the skin edits: swaps a shape's skin pointer.
class SkinCommand : public ChangeValue<NodeId, SkinPtr> {
protected:
    using ChangeValue::ChangeValue;
    /// The shape `node` as a 4D shape, or fails with "<verb>: ..." and returns null.
    const Node *shapeOrFail(NodeId node, const char *verb, bool mustBeBound);
    SkinPtr getValue(const NodeId &node) const override;
    void setValue(const NodeId &node, const SkinPtr &skin) override;
};

/// Binds `shape` with a skin from prepareBindSkin (or any skin whose joints are joints of the
/// scene and whose weights fit the shape's mesh). Replaces a skin the shape had.
class BindSkinCommand : public SkinCommand {
public:
    BindSkinCommand(Scene &scene, NodeId shape, SkinPtr skin);
};

/// Removes the skin: the shape shows its rest mesh under its own transform again.
class UnbindSkinCommand : public SkinCommand {
public:
    UnbindSkinCommand(Scene &scene, NodeId shape);
};

/// Replaces the weights table. Refused unless it validates against the mesh and the skin's
/// joints (rig::SkinWeights::validate: no negative, NaN or infinite weight, no vertex past the
/// mesh, sums of 1, heaviest first, at most its maxInfluences per vertex).
class SetSkinWeightsCommand : public SkinCommand {
public:
    SetSkinWeightsCommand(Scene &scene, NodeId shape, rig::SkinWeights weights);
};

class SetSkinMethodCommand : public SkinCommand {
public:
    SetSkinMethodCommand(Scene &scene, NodeId shape, SkinMethod method);
};

/// The most joints a vertex may follow (≥ 1): lowering it keeps each vertex's heaviest
/// influences and renormalises them (rig::buildSkinWeights).
class SetSkinMaxInfluencesCommand : public SkinCommand {
public:
    SetSkinMaxInfluencesCommand(Scene &scene, NodeId shape, int maxInfluences);
};

/// Sets the channels of every joint of the shape's skin back to their values at bind time, at
/// the scene's current frame (keys on animated channels, a rotor key for a joint that takes its
/// rotation from a rotor track), as one step. Refused when a joint is gone or a channel it
/// would change is locked.
class GoToBindPoseCommand : public SceneCommand {
public:
    GoToBindPoseCommand(Scene &scene, NodeId shape);
    void undo() override;
    void redo() override;

private:
    AnimationChanges m_changes;
};

} // namespace fourveo::doc
