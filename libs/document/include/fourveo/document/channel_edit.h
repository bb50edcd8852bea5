#pragma once
// "This channel should show this value at the current frame": the one rule that the channel box,
// the viewport's handles and camera moves, the outliner's eye and scripts follow.
//
// - A channel with a curve, or any channel while auto key is on, gets a key at the current
//   frame, snapped to a whole frame (anim::snapToFrame, where every key the studio sets lands).
//   A new key has clamped auto tangents (stepped for flag and enum channels); a key already
//   there keeps its tangents and takes the value.
// - Any other channel gets the value as its static value.
// - A locked channel keeps its value: the edit is refused (a static value equal to the locked
//   one is no change and passes).
// - The six rotation channels of a node whose rotor track turns it (rotationFollowsRotor) do not
//   decide its rotation: setting one is refused. Such a node's rotation is set as an orientation,
//   keyed on its rotor track at the current frame (snapped the same way).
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
/// rotor mode and has a track, or gets its first key because auto key is on.
bool rotationFollowsRotor(const Node &node, bool autoKey);

/// True when an edit may set `channel` of `node`: the node has it, it is not locked, and it is not
/// a rotation channel that the rotor track overrides.
bool isEditableChannel(const Node &node, Channel channel, bool autoKey);

/// Sets `values` by the rule above as one undo step. False (with `error`, nothing changed) when
/// the document refuses any of them; true and no step when they are what the channels show.
bool setShownValues(Scene &scene, const ShownValues &values, bool autoKey,
                    std::string *error = nullptr);

} // namespace fourveo::doc
