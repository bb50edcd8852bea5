#pragma once
// Commands on curves and rotor tracks, and the camera look-at. Each computes the new animation
// of the nodes it touches when it is made; undo and redo swap snapshots (AnimationChanges).
// Keys are addressed by (node, channel, frame); frames snap to whole frames by default.
#include <fourveo/document/animation_changes.h>
#include <fourveo/document/channel_edit.h>
#include <fourveo/document/channels.h>
#include <fourveo/document/scene_command.h>

#include <fourveo/anim/key.h>
#include <fourveo/math/rotor4.h>
#include <fourveo/math/view.h>

#include <optional>
#include <vector>

namespace fourveo::doc {

/// The base: merges a drag (same class, same nodes, mergeable) into one step.
class AnimationCommand : public SceneCommand {
public:
    void undo() override;
    void redo() override;
    bool mergeWith(const QUndoCommand *other) override;

protected:
    using SceneCommand::SceneCommand;
    Animation &edit(NodeId node);
    /// Call at the end of the derived constructor: obsolete when nothing changes.
    void finish();

private:
    AnimationChanges m_changes;
};

struct KeySpec {
    NodeId node = kNoNode;
    Channel channel = Channel::Tx;
    double frame = 0.0;
    double value = 0.0;
};

/// Sets keys (creating curves as needed). New keys get clamped auto tangents (stepped for flag
/// and enum channels); a key already at the frame keeps its tangents and takes the value.
/// Refused for non-keyable channels and invalid values.
class SetKeysCommand : public AnimationCommand {
public:
    SetKeysCommand(Scene &scene, const std::vector<KeySpec> &keys, bool snapToFrames = true);
    int id() const override { return int(CommandId::SetKeys); }
};

/// Channel values and orientations as the nodes should show them at the current frame: static
/// values, keys or rotor keys by the rule in channel_edit.h, in one step (one snapshot per node,
/// so a static value and a key on one node do not undo each other). Merges with the next push of
/// a drag on the same nodes. Refused as a whole when any value is.
class SetShownValuesCommand : public AnimationCommand {
public:
    SetShownValuesCommand(Scene &scene, const ShownValues &values, Keying keying);
    int id() const override { return int(CommandId::SetShownValues); }
};

/// Keys for `channels` of `node` at `frame` with the values they have there (the "S" key).
std::vector<KeySpec> keysAtCurrentValues(const Scene &scene, NodeId node,
                                         const std::vector<Channel> &channels, double frame);

/// Deletes keys. A curve left without keys goes away and its channel keeps the value the curve
/// had at the scene's current frame. Refused when a key does not exist.
class DeleteKeysCommand : public AnimationCommand {
public:
    DeleteKeysCommand(Scene &scene, const std::vector<KeyRef> &keys);
};

/// Moves keys by (frameOffset, valueOffset), keeping their tangents. With snapping the new
/// frames are rounded to whole frames. Refused when a moved key would land on a key that is not
/// moving, or two moved keys on one frame, or a value becomes invalid.
class MoveKeysCommand : public AnimationCommand {
public:
    MoveKeysCommand(Scene &scene, const std::vector<KeyRef> &keys, double frameOffset,
                    double valueOffset, bool snapToFrames = true);
    /// One value offset per key (a drag in the graph editor's normalised view moves each curve
    /// by its own scale).
    MoveKeysCommand(Scene &scene, const std::vector<KeyRef> &keys, double frameOffset,
                    const std::vector<double> &valueOffsets, bool snapToFrames = true);
    int id() const override { return int(CommandId::MoveKeys); }
};

/// What to change on each key's tangents; unset parts stay. A vector (x ≥ 0, slope y/x) makes
/// that tangent Fixed.
struct TangentChange {
    std::optional<anim::TangentType> inType;
    std::optional<anim::TangentType> outType;
    std::optional<std::array<double, 2>> inVector;
    std::optional<std::array<double, 2>> outVector;
    /// Break (true) or unify (false) the key's tangents. Unifying without vectors also turns the
    /// in and out vectors to one direction (anim::unifiedTangents), making them Fixed.
    std::optional<bool> broken;
};

class SetTangentsCommand : public AnimationCommand {
public:
    SetTangentsCommand(Scene &scene, const std::vector<KeyRef> &keys, const TangentChange &change);
    int id() const override { return int(CommandId::SetTangents); }
};

/// Pre and/or post infinity of animated channels.
class SetInfinityCommand : public AnimationCommand {
public:
    SetInfinityCommand(Scene &scene, const std::vector<ChannelRef> &channels,
                       std::optional<anim::InfinityType> pre,
                       std::optional<anim::InfinityType> post);
    int id() const override { return int(CommandId::SetInfinity); }
};

/// Weighted (Bezier) or non-weighted (Hermite) tangents for animated channels.
class SetCurveWeightedCommand : public AnimationCommand {
public:
    SetCurveWeightedCommand(Scene &scene, const std::vector<ChannelRef> &channels, bool weighted);
    int id() const override { return int(CommandId::SetCurveWeighted); }
};

/// Locks or unlocks channels (Maya's Lock / Unlock Selected): while locked, no command changes
/// a channel's value or curve, nor a locked rotation channel's rotor track. Refused for a
/// channel the node does not have; no step when every channel already is so.
class SetChannelLocksCommand : public AnimationCommand {
public:
    SetChannelLocksCommand(Scene &scene, const std::vector<ChannelRef> &channels, bool locked);
};

/// Sets an orientation key on a node's rotor track (the node's rotation mode is not changed).
class SetRotorKeyCommand : public AnimationCommand {
public:
    SetRotorKeyCommand(Scene &scene, NodeId node, double frame, const Rotor4 &rotor,
                       bool snapToFrames = true);
    int id() const override { return int(CommandId::SetRotorKey); }
};

class DeleteRotorKeysCommand : public AnimationCommand {
public:
    DeleteRotorKeysCommand(Scene &scene, NodeId node, const std::vector<double> &frames);
};

/// Switches a node between Euler rotation channels and a rotor track, keeping its keyed poses
/// (what Maya's "change rotation interpolation" does). To rotor: an orientation key at every
/// frame where a rotation channel has a key, the pose the channels give there; the rotation
/// curves go (the channels keep their values at the current frame). To Euler: the six rotation
/// channels keyed at every rotor key with the key's angles, Euler-filtered so they turn on
/// without ±360° jumps, clamped auto tangents; the track goes. Between keys the interpolation
/// changes (rotor slerp against per-channel curves). Without keys only the mode changes; to the
/// mode the node has already, nothing (no undo step).
class ConvertRotationCommand : public AnimationCommand {
public:
    ConvertRotationCommand(Scene &scene, NodeId node, RotationMode mode);
};

/// Animate > Euler Filter: removes the ±360° jumps from the rotation curves of `nodes` (each
/// key within 180° of the one before, anim::eulerFilter). Nodes without rotation curves are
/// left alone; when no key moves, nothing happens (no undo step).
class EulerFilterCommand : public AnimationCommand {
public:
    EulerFilterCommand(Scene &scene, const std::vector<NodeId> &nodes);
};

/// Points a camera: its transform (at the scene's current frame) becomes the one whose inverse
/// is lookAt(From, To, Up, Over), and its eye distance |From − To|, so the perspective eye sits
/// at From. Refused for degenerate vectors and under a parent that is not rigid.
class CameraLookAtCommand : public AnimationCommand {
public:
    CameraLookAtCommand(Scene &scene, NodeId camera, const Camera4 &lookAt);
    int id() const override { return int(CommandId::CameraLookAt); }
};

} // namespace fourveo::doc
