#pragma once
// "This channel should show this value at the current frame": the one rule that the channel box,
// the viewport's handles and camera moves, the outliner's eye and scripts follow.
//
// - A channel with a curve, with auto key on (Keying::AutoKey, Maya's default of keying only
//   channels that have keys), or any channel with Keying::Every (Set Key), gets a key at the
//   current frame, snapped to a whole frame (anim::snapToFrame, where every key the studio sets
//   lands). A new key has clamped auto tangents (stepped for flag and enum channels); a key
//   already there keeps its tangents and takes the value.
// - A channel with a curve, with auto key off (Keying::Off), shows the value "changed, not
//   keyed" (UnkeyedValues in node.h) at the current frame until it is keyed or the frame changes.
// - Any other channel gets the value as its static value.
// - A locked channel keeps its value: the edit is refused (a static value equal to the locked
//   one is no change and passes).
// - The six rotation channels of a node whose rotor track turns it (rotationFollowsRotor) do not
//   decide its rotation: setting one is refused. Such a node's rotation is set as an orientation:
//   keyed on its rotor track at the current frame (snapped the same way) with auto key on or by
//   Set Key, else shown unkeyed like a channel's value.
//
// Everything one call sets is one SetShownValuesCommand, so a typed value, a Set of several
// selected nodes or a whole drag (with DragStep, drag_step.h) is one undo step.
#include <fourveo/document/channels.h>

#include <fourveo/math/rotor4.h>

#include <optional>
#include <string>
#include <vector>

namespace fourveo::doc {

class Node;
class Scene;

/// One channel of one node and the value it should show at the current frame.
struct ChannelValue {
    ChannelRef target;
    double value = 0.0;
};

/// The orientation a node should show at the current frame (a node whose rotor track turns it).
struct OrientationValue {
    NodeId node = kNoNode;
    Rotor4 orientation;
};

/// Whether an edit keys what it changes.
enum class Keying {
    Off,     ///< auto key off: animated channels show the value unkeyed, others take it static
    AutoKey, ///< auto key on: animated channels (and rotor tracks) are keyed, others static
    Every,   ///< Set Key: every channel given is keyed, animated or not
};

/// Keying::AutoKey when `autoKey`, else Keying::Off: what an interactive edit does.
constexpr Keying keyingFor(bool autoKey) {
    return autoKey ? Keying::AutoKey : Keying::Off;
}

struct ShownValues {
    std::vector<ChannelValue> channels;
    std::vector<OrientationValue> orientations;
    /// Where keys go (snapped): the scene's current frame when unset. Set Key on a frame the
    /// user is not looking at uses it; every interactive edit leaves it unset.
    std::optional<double> frame;
    bool empty() const { return channels.empty() && orientations.empty(); }
};

/// `values[i]` for `channels[i]` of `node` (the lists have one length).
ShownValues shownValues(NodeId node, const std::vector<Channel> &channels,
                        const std::vector<double> &values);

/// True when the rotor track, not the six rotation channels, turns `node` for an edit: it is in
/// rotor mode and has a track, or gets its first key because the edit is a Set Key.
bool rotationFollowsRotor(const Node &node, Keying keying);

/// True when an edit may set `channel` of `node`: the node has it, it is not locked, and it is not
/// a rotation channel that the rotor track overrides.
bool isEditableChannel(const Node &node, Channel channel, Keying keying);

/// Sets `values` by the rule above as one undo step. False (with `error`, nothing changed) when
/// the document refuses any of them; true and no step when they are what the channels show.
bool setShownValues(Scene &scene, const ShownValues &values, Keying keying,
                    std::string *error = nullptr);

/// True when `channel` of `node` shows a changed, not keyed value at the scene's current frame.
bool isUnkeyed(const Scene &scene, const Node &node, Channel channel);

} // namespace fourveo::doc
