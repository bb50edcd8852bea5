#include <fourveo/document/animation_commands.h>

#include <fourveo/document/scene.h>

#include "edit_rules.h"
#include "message.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/euler_filter.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/anim/tangents.h>
#include <fourveo/math/angle_continuity.h>
#include <fourveo/math/transform.h>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

namespace fourveo::doc {

namespace {

QString commandText(const char *text) {
    return QCoreApplication::translate("fourveo::doc::Commands", text);
}

std::string channelLabel(const Node &node, Channel channel) {
    return node.name() + "." + std::string(channelInfo(channel).name);
}

std::string frameText(double frame) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", frame);
    return buffer;
}

/// Working copies of the curves a command edits, one per channel, frozen into the after-state
/// by commit().
class CurveEdits {
public:
    /// The node's curve for `channel` to change (copied on first use), or null when the channel
    /// is not animated.
    anim::Curve *curve(const Node &node, Channel channel) {
        const auto key = std::make_pair(node.id(), channelIndex(channel));
        auto it = m_curves.find(key);
        if (it != m_curves.end())
            return it->second.get();
        const anim::Curve *current = node.curve(channel);
        if (!current)
            return nullptr;
        return m_curves.emplace(key, std::make_shared<anim::Curve>(*current)).first->second.get();
    }
    /// The curve, created empty when the channel is not animated yet.
    anim::Curve &curveOrNew(const Node &node, Channel channel) {
        if (anim::Curve *c = curve(node, channel))
            return *c;
        const auto key = std::make_pair(node.id(), channelIndex(channel));
        return *m_curves.emplace(key, std::make_shared<anim::Curve>()).first->second;
    }
    /// Writes the curves into the after-states. A curve left empty goes away; its channel
    /// keeps the value the old curve had at `frame`.
    template <typename Edit>
    void commit(const Scene &scene, double frame, Edit &&edit) {
        for (auto &[key, curve] : m_curves) {
            const Node *node = scene.node(key.first);
            const Channel channel = channelAt(key.second);
            Animation &animation = edit(key.first);
            if (curve->empty()) {
                animation.curves[key.second] = nullptr;
                animation.values[key.second] = node->valueAt(channel, frame);
            } else {
                animation.curves[key.second] = curve;
            }
        }
    }

private:
    std::map<std::pair<NodeId, int>, std::shared_ptr<anim::Curve>> m_curves;
};

const Node *existingNode(const Scene &scene, NodeId id) {
    return id == kNoNode ? nullptr : scene.node(id);
}

/// The key a KeyRef names, in the working copy of its curve.
struct EditedKey {
    const Node *node = nullptr;
    anim::Curve *curve = nullptr;
    std::size_t index = 0;
};

/// Finds the key `k` in `edits`; on failure returns nullopt with "<verb>: <what is wrong>".
std::optional<EditedKey> findEditedKey(const Scene &scene, CurveEdits &edits, const KeyRef &k,
                                       const std::string &verb, std::string &error) {
    const Node *node = existingNode(scene, k.node);
    if (!node) {
        error = message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: no node %2"),
                        {verb, std::to_string(k.node)});
        return std::nullopt;
    }
    anim::Curve *curve = edits.curve(*node, k.channel);
    const auto index = curve ? curve->findKey(k.frame) : std::nullopt;
    if (!index) {
        error = message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2 has no key at %3"),
                        {verb, channelLabel(*node, k.channel), frameText(k.frame)});
        return std::nullopt;
    }
    return EditedKey{node, curve, *index};
}

/// What an edit of shown values did, for its undo entry: "Set hypercube.rxw", "Set Key on
/// hypercube.rxw at 48", "Set Key on hypercube at 12", "Set Rotation Key on cam at 3", with the
/// node when there is one, the channel when there is one.
QString shownValuesText(const Scene &scene, const ShownValues &values, bool statics, bool keys,
                        double keyFrame) {
    std::vector<NodeId> nodes;
    for (const ChannelValue &v : values.channels)
        if (std::find(nodes.begin(), nodes.end(), v.target.node) == nodes.end())
            nodes.push_back(v.target.node);
    for (const OrientationValue &o : values.orientations)
        if (std::find(nodes.begin(), nodes.end(), o.node) == nodes.end())
            nodes.push_back(o.node);
    const bool rotors = !values.orientations.empty();
    const Node *node = nodes.size() == 1 ? scene.node(nodes.front()) : nullptr;
    // One node, one channel: name both; one node: the node; several: how many.
    QString what;
    if (node && values.channels.size() == 1 && !rotors)
        what = QString::fromStdString(channelLabel(*node, values.channels.front().target.channel));
    else if (node)
        what = QString::fromStdString(node->name());
    else
        what =
            commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "%1 nodes")).arg(nodes.size());
    const QString frame = QString::fromStdString(frameText(keyFrame));
    if (keys && !statics && !rotors)
        return commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set Key on %1 at %2"))
            .arg(what, frame);
    if (rotors && !statics && !keys)
        return commandText(
                   QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set Rotation Key on %1 at %2"))
            .arg(what, frame);
    return commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set %1")).arg(what);
}

} // namespace

// --- AnimationCommand ----------------------------------------------------------------------

void AnimationCommand::undo() {
    m_changes.apply(scene(), false);
}

void AnimationCommand::redo() {
    m_changes.apply(scene(), true);
}

bool AnimationCommand::mergeWith(const QUndoCommand *other) {
    // The stack only offers commands with the same id(), that is of the same class.
    const auto *o = static_cast<const AnimationCommand *>(other);
    if (!o->isMergeable() || &o->scene() != &scene() || o->m_changes.nodes != m_changes.nodes)
        return false;
    m_changes.after = o->m_changes.after;
    setObsolete(m_changes.isNoOp());
    return true;
}

Animation &AnimationCommand::edit(NodeId node) {
    return m_changes.edit(scene(), node);
}

void AnimationCommand::finish() {
    if (!isValid())
        return;
    // A channel whose curve this edit changes shows its curve again: its unkeyed value goes
    // (so does an unkeyed orientation when the rotor track changes). An emptied set compares
    // equal to none.
    for (std::size_t i = 0; i < m_changes.nodes.size(); ++i) {
        const Animation &before = m_changes.before[i];
        Animation &after = m_changes.after[i];
        for (int c = 0; c < kChannelCount; ++c)
            if (after.unkeyed.channels[c] &&
                !sameCurve(before.curves[c].get(), after.curves[c].get()))
                after.unkeyed.channels.reset(c);
        if (after.unkeyed.orientation &&
            !sameRotorTrack(before.rotorTrack.get(), after.rotorTrack.get()))
            after.unkeyed.orientation = nullptr;
        if (after.unkeyed.empty())
            after.unkeyed = {};
    }
    // Every animation edit comes through here, so this one check keeps locked channels locked.
    for (std::size_t i = 0; i < m_changes.nodes.size(); ++i)
        if (const auto channel = changedLockedChannel(m_changes.before[i], m_changes.after[i])) {
            fail(lockedMessage(*scene().node(m_changes.nodes[i]), *channel));
            return;
        }
    if (m_changes.isNoOp())
        setObsolete(true);
}

// --- SetChannelLocksCommand ---------------------------------------------------------------

SetChannelLocksCommand::SetChannelLocksCommand(Scene &scene,
                                               const std::vector<ChannelRef> &channels, bool locked)
    : AnimationCommand(
          scene,
          locked ? commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Lock Channels"))
                 : commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Unlock Channels"))) {
    if (channels.empty()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "lock: no channels given")));
        return;
    }
    for (const ChannelRef &ref : channels) {
        const Node *node = existingNode(scene, ref.node);
        if (!node) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "lock: no node %1"),
                         {std::to_string(ref.node)}));
            return;
        }
        if (!node->hasChannel(ref.channel)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "lock: %1 has no channel %2"),
                         {node->name(), std::string(channelInfo(ref.channel).name)}));
            return;
        }
        edit(ref.node).locked[channelIndex(ref.channel)] = locked;
    }
    finish();
}

// --- SetKeysCommand ------------------------------------------------------------------------

SetKeysCommand::SetKeysCommand(Scene &scene, const std::vector<KeySpec> &keys, bool snapToFrames)
    : AnimationCommand(scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set Key"))) {
    if (keys.empty()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set key: no keys given")));
        return;
    }
    CurveEdits edits;
    for (const KeySpec &k : keys) {
        const Node *node = existingNode(scene, k.node);
        if (!node) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set key: no node %1"),
                         {std::to_string(k.node)}));
            return;
        }
        const ChannelInfo &info = channelInfo(k.channel);
        if (!node->hasChannel(k.channel) || !info.keyable) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set key: %1 is not keyable"),
                         {channelLabel(*node, k.channel)}));
            return;
        }
        if (!std::isfinite(k.frame)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set key: the frame is not finite")));
            return;
        }
        if (!isValidValue(k.channel, k.value)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set key: %1 is not a valid %2"),
                         {frameText(k.value), std::string(info.name)}));
            return;
        }
        const bool discrete = info.kind == ValueKind::Bool || info.kind == ValueKind::Enum;
        const anim::TangentType type =
            discrete ? anim::TangentType::Stepped : anim::TangentType::Auto;
        edits.curveOrNew(*node, k.channel)
            .setKey(snapToFrames ? anim::snapToFrame(k.frame) : k.frame, k.value, type, type);
    }
    edits.commit(scene, scene.currentFrame(),
                 [this](NodeId id) -> Animation & { return edit(id); });
    finish();
}

// --- SetShownValuesCommand -----------------------------------------------------------------

SetShownValuesCommand::SetShownValuesCommand(Scene &scene, const ShownValues &values, Keying keying)
    : AnimationCommand(scene, QString()) {
    if (values.empty()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set values: nothing to set")));
        return;
    }
    if (values.frame && !std::isfinite(*values.frame)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set key: the frame is not finite")));
        return;
    }
    const double keyFrame = anim::snapToFrame(values.frame.value_or(scene.currentFrame()));
    const double now = scene.currentFrame();
    CurveEdits edits;
    bool statics = false, keys = false;
    // The unkeyed values this edit leaves, starting from those already shown at this frame.
    auto unkeyedOf = [&](NodeId id) -> UnkeyedValues & {
        UnkeyedValues &unkeyed = edit(id).unkeyed;
        if (unkeyed.frame != now)
            unkeyed = {now, {}, {}, nullptr};
        return unkeyed;
    };
    std::vector<ChannelRef> seen;
    for (const ChannelValue &v : values.channels) {
        const Node *node = existingNode(scene, v.target.node);
        const ChannelInfo &info = channelInfo(v.target.channel);
        if (!node) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set attribute: no %1"),
                         {"node " + std::to_string(v.target.node)}));
            return;
        }
        if (!node->hasChannel(v.target.channel)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set attribute: %1 has no channel %2"),
                         {node->name(), std::string(info.name)}));
            return;
        }
        if (!isValidValue(v.target.channel, v.value)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set attribute: %1 is not a valid %2"),
                         {frameText(v.value), std::string(info.name)}));
            return;
        }
        if (std::find(seen.begin(), seen.end(), v.target) != seen.end()) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set attribute: %1.%2 given twice"),
                         {node->name(), std::string(info.name)}));
            return;
        }
        seen.push_back(v.target);
        if (isRotationChannel(v.target.channel) && rotationFollowsRotor(*node, keying)) {
            fail(message(
                QT_TRANSLATE_NOOP("fourveo::doc", "%1 does not turn %2: its rotor track does"),
                {channelLabel(*node, v.target.channel), node->name()}));
            return;
        }
        const int index = channelIndex(v.target.channel);
        const anim::Curve *curve = node->curve(v.target.channel);
        if (keying == Keying::Every || (curve && keying == Keying::AutoKey)) {
            if (!info.keyable) {
                fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set key: %1 is not keyable"),
                             {channelLabel(*node, v.target.channel)}));
                return;
            }
            const bool discrete = info.kind == ValueKind::Bool || info.kind == ValueKind::Enum;
            const anim::TangentType type =
                discrete ? anim::TangentType::Stepped : anim::TangentType::Auto;
            edits.curveOrNew(*node, v.target.channel).setKey(keyFrame, v.value, type, type);
            edit(v.target.node).unkeyed.channels.reset(index);
            keys = true;
        } else if (curve) {
            // Changed, not keyed: shown at this frame until keyed or the frame changes. The
            // value the curve has here is no change.
            UnkeyedValues &unkeyed = unkeyedOf(v.target.node);
            const bool onCurve =
                sanitizeCurveValue(v.target.channel, anim::evaluateCurve(*curve, now)) == v.value;
            unkeyed.channels.set(index, !onCurve);
            unkeyed.values[index] = onCurve ? 0.0 : v.value;
            statics = true;
        } else {
            edit(v.target.node).values[channelIndex(v.target.channel)] = v.value;
            statics = true;
        }
    }
    for (const OrientationValue &o : values.orientations) {
        const Node *node = existingNode(scene, o.node);
        if (!node || !node->hasChannel(Channel::Rxw)) {
            fail(message(
                QT_TRANSLATE_NOOP("fourveo::doc", "rotor key: no node with a 4D rotation %1"),
                {std::to_string(o.node)}));
            return;
        }
        Animation &animation = edit(o.node);
        if (keying == Keying::Off && animation.rotorTrack) {
            // Changed, not keyed, as for a channel with a curve.
            if (!o.orientation.left().coeffs().allFinite() ||
                !o.orientation.right().coeffs().allFinite()) {
                fail(message(
                    QT_TRANSLATE_NOOP("fourveo::doc", "rotor key: the rotor is not finite")));
                return;
            }
            UnkeyedValues &unkeyed = unkeyedOf(o.node);
            const Rotor4 onTrack = animation.rotorTrack->evaluate(now);
            const Rotor4 shown = stableRotor(o.orientation);
            const bool same = onTrack.left().coeffs() == shown.left().coeffs() &&
                              onTrack.right().coeffs() == shown.right().coeffs();
            unkeyed.orientation = same ? nullptr : std::make_shared<const Rotor4>(shown);
            statics = true;
            continue;
        }
        animation.unkeyed.orientation = nullptr;
        auto track = animation.rotorTrack
                         ? std::make_shared<anim::RotorTrack>(*animation.rotorTrack)
                         : std::make_shared<anim::RotorTrack>();
        if (!track->setKey(keyFrame, stableRotor(o.orientation))) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rotor key: the rotor is not finite")));
            return;
        }
        animation.rotorTrack = std::move(track);
    }
    edits.commit(scene, scene.currentFrame(),
                 [this](NodeId id) -> Animation & { return edit(id); });
    setText(shownValuesText(scene, values, statics, keys, keyFrame));
    finish();
}

std::vector<KeySpec> keysAtCurrentValues(const Scene &scene, NodeId node,
                                         const std::vector<Channel> &channels, double frame) {
    std::vector<KeySpec> keys;
    const Node *n = scene.node(node);
    if (!n)
        return keys;
    for (Channel c : channels)
        keys.push_back({node, c, frame, n->valueAt(c, frame)});
    return keys;
}

// --- DeleteKeysCommand ---------------------------------------------------------------------

DeleteKeysCommand::DeleteKeysCommand(Scene &scene, const std::vector<KeyRef> &keys)
    : AnimationCommand(scene,
                       commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Delete Keys"))) {
    if (keys.empty()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "delete keys: no keys given")));
        return;
    }
    CurveEdits edits;
    for (const KeyRef &k : keys) {
        std::string error;
        const auto found = findEditedKey(
            scene, edits, k, message(QT_TRANSLATE_NOOP("fourveo::doc", "delete keys")), error);
        if (!found) {
            fail(error);
            return;
        }
        found->curve->removeKey(found->index);
    }
    edits.commit(scene, scene.currentFrame(),
                 [this](NodeId id) -> Animation & { return edit(id); });
    finish();
}

// --- MoveKeysCommand -----------------------------------------------------------------------

MoveKeysCommand::MoveKeysCommand(Scene &scene, const std::vector<KeyRef> &keys, double frameOffset,
                                 double valueOffset, bool snapToFrames)
    : MoveKeysCommand(scene, keys, frameOffset, std::vector<double>(keys.size(), valueOffset),
                      snapToFrames) {}

MoveKeysCommand::MoveKeysCommand(Scene &scene, const std::vector<KeyRef> &keys, double frameOffset,
                                 const std::vector<double> &valueOffsets, bool snapToFrames)
    : AnimationCommand(scene,
                       commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Move Keys"))) {
    if (keys.empty() || valueOffsets.size() != keys.size()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "move keys: no keys given")));
        return;
    }
    if (!std::isfinite(frameOffset) || !std::all_of(valueOffsets.begin(), valueOffsets.end(),
                                                    [](double v) { return std::isfinite(v); })) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "move keys: the offsets are not finite")));
        return;
    }
    // Take every moving key out of its curve first, then put them back at their new places, so
    // keys may pass each other but never land on a key that stays.
    struct Moving {
        const Node *node;
        Channel channel;
        anim::Key key;
        double valueOffset;
    };
    std::vector<Moving> moving;
    CurveEdits edits;
    for (const KeyRef &k : keys) {
        std::string error;
        const auto found = findEditedKey(
            scene, edits, k, message(QT_TRANSLATE_NOOP("fourveo::doc", "move keys")), error);
        if (!found) {
            fail(error);
            return;
        }
        const Node *node = found->node;
        anim::Curve *curve = found->curve;
        const std::size_t index = found->index;
        moving.push_back(
            {node, k.channel, curve->key(index), valueOffsets[std::size_t(&k - keys.data())]});
        curve->removeKey(index);
    }
    for (Moving &m : moving) {
        anim::Key key = m.key;
        key.frame = key.frame + frameOffset;
        if (snapToFrames)
            key.frame = anim::snapToFrame(key.frame);
        key.value += m.valueOffset;
        if (!isValidValue(m.channel, key.value)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "move keys: %1 is not a valid %2"),
                         {frameText(key.value), std::string(channelInfo(m.channel).name)}));
            return;
        }
        anim::Curve *curve = edits.curve(*m.node, m.channel);
        if (curve->findKey(key.frame)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "move keys: %1 already has a key at %2"),
                         {channelLabel(*m.node, m.channel), frameText(key.frame)}));
            return;
        }
        if (!curve->insertKey(key)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "move keys: cannot place the key at %1"),
                         {frameText(key.frame)}));
            return;
        }
    }
    edits.commit(scene, scene.currentFrame(),
                 [this](NodeId id) -> Animation & { return edit(id); });
    finish();
}

// --- SetTangentsCommand --------------------------------------------------------------------

SetTangentsCommand::SetTangentsCommand(Scene &scene, const std::vector<KeyRef> &keys,
                                       const TangentChange &change)
    : AnimationCommand(
          scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Change Tangents"))) {
    if (keys.empty()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "tangents: no keys given")));
        return;
    }
    CurveEdits edits;
    for (const KeyRef &k : keys) {
        std::string error;
        const auto found = findEditedKey(
            scene, edits, k, message(QT_TRANSLATE_NOOP("fourveo::doc", "tangents")), error);
        if (!found) {
            fail(error);
            return;
        }
        anim::Curve *curve = found->curve;
        const std::size_t index = found->index;
        if (change.inType || change.outType) {
            const anim::Key &key = curve->key(index);
            curve->setTangentTypes(index, change.inType.value_or(key.in.type),
                                   change.outType.value_or(key.out.type));
        }
        if (change.inVector &&
            !curve->setInTangent(index, (*change.inVector)[0], (*change.inVector)[1])) {
            fail(message(QT_TRANSLATE_NOOP(
                "fourveo::doc", "tangents: the in vector needs finite numbers and x >= 0")));
            return;
        }
        if (change.outVector &&
            !curve->setOutTangent(index, (*change.outVector)[0], (*change.outVector)[1])) {
            fail(message(QT_TRANSLATE_NOOP(
                "fourveo::doc", "tangents: the out vector needs finite numbers and x >= 0")));
            return;
        }
        if (change.broken) {
            curve->setBroken(index, *change.broken);
            // Unify without vectors given: Maya turns both handles to one direction.
            anim::Tangent in, out;
            if (!*change.broken && !change.inVector && !change.outVector &&
                anim::unifiedTangents(curve->key(index), in, out)) {
                curve->setInTangent(index, in.x, in.y);
                curve->setOutTangent(index, out.x, out.y);
            }
        }
    }
    edits.commit(scene, scene.currentFrame(),
                 [this](NodeId id) -> Animation & { return edit(id); });
    finish();
}

// --- SetInfinityCommand, SetCurveWeightedCommand -------------------------------------------

EulerFilterCommand::EulerFilterCommand(Scene &scene, const std::vector<NodeId> &nodes)
    : AnimationCommand(scene,
                       commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Euler Filter"))) {
    CurveEdits edits;
    for (const NodeId id : nodes) {
        const Node *node = existingNode(scene, id);
        if (!node) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "euler filter: no node %1"),
                         {std::to_string(id)}));
            return;
        }
        for (const Channel c : kRotationChannels)
            if (anim::Curve *curve = edits.curve(*node, c))
                anim::eulerFilter(*curve);
    }
    edits.commit(scene, scene.currentFrame(),
                 [this](NodeId id) -> Animation & { return edit(id); });
    finish();
}

SetInfinityCommand::SetInfinityCommand(Scene &scene, const std::vector<ChannelRef> &channels,
                                       std::optional<anim::InfinityType> pre,
                                       std::optional<anim::InfinityType> post)
    : AnimationCommand(
          scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Change Infinity"))) {
    if (channels.empty()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "infinity: no channels given")));
        return;
    }
    CurveEdits edits;
    for (const ChannelRef &c : channels) {
        const Node *node = existingNode(scene, c.node);
        anim::Curve *curve = node ? edits.curve(*node, c.channel) : nullptr;
        if (!curve) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "infinity: no curve on node %1 %2"),
                         {std::to_string(c.node), std::string(channelInfo(c.channel).name)}));
            return;
        }
        if (pre)
            curve->setPreInfinity(*pre);
        if (post)
            curve->setPostInfinity(*post);
    }
    edits.commit(scene, scene.currentFrame(),
                 [this](NodeId id) -> Animation & { return edit(id); });
    finish();
}

SetCurveWeightedCommand::SetCurveWeightedCommand(Scene &scene,
                                                 const std::vector<ChannelRef> &channels,
                                                 bool weighted)
    : AnimationCommand(
          scene,
          weighted
              ? commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Weighted Tangents"))
              : commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Non-weighted Tangents"))) {
    if (channels.empty()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "weighted: no channels given")));
        return;
    }
    CurveEdits edits;
    for (const ChannelRef &c : channels) {
        const Node *node = existingNode(scene, c.node);
        anim::Curve *curve = node ? edits.curve(*node, c.channel) : nullptr;
        if (!curve) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "weighted: no curve on node %1 %2"),
                         {std::to_string(c.node), std::string(channelInfo(c.channel).name)}));
            return;
        }
        curve->setWeighted(weighted);
    }
    edits.commit(scene, scene.currentFrame(),
                 [this](NodeId id) -> Animation & { return edit(id); });
    finish();
}

// --- Rotor keys ----------------------------------------------------------------------------

SetRotorKeyCommand::SetRotorKeyCommand(Scene &scene, NodeId node, double frame, const Rotor4 &rotor,
                                       bool snapToFrames)
    : AnimationCommand(
          scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set Rotation Key"))) {
    const Node *n = existingNode(scene, node);
    if (!n || !n->hasChannel(Channel::Rxw)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rotor key: no node with a 4D rotation %1"),
                     {std::to_string(node)}));
        return;
    }
    if (!std::isfinite(frame)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rotor key: the frame is not finite")));
        return;
    }
    Animation &animation = edit(node);
    auto track = animation.rotorTrack ? std::make_shared<anim::RotorTrack>(*animation.rotorTrack)
                                      : std::make_shared<anim::RotorTrack>();
    if (!track->setKey(snapToFrames ? anim::snapToFrame(frame) : frame, stableRotor(rotor))) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rotor key: the rotor is not finite")));
        return;
    }
    animation.rotorTrack = std::move(track);
    finish();
}

static_assert(std::size(kRotationChannels) == std::size_t(kPlaneCount));

ConvertRotationCommand::ConvertRotationCommand(Scene &scene, NodeId node, RotationMode mode)
    : AnimationCommand(
          scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Convert Rotation"))) {
    const Node *n = existingNode(scene, node);
    if (!n || !n->hasChannel(Channel::Rxw)) {
        fail(message(
            QT_TRANSLATE_NOOP("fourveo::doc", "convert rotation: no node with a 4D rotation %1"),
            {std::to_string(node)}));
        return;
    }
    Animation &animation = edit(node);
    if (animation.rotationMode == mode) {
        finish();
        return;
    }
    const double current = scene.currentFrame();
    if (mode == RotationMode::Rotor) {
        std::vector<double> frames;
        for (const Channel c : kRotationChannels)
            if (const anim::Curve *curve = n->curve(c))
                for (const anim::Key &k : curve->keys())
                    frames.push_back(k.frame);
        std::sort(frames.begin(), frames.end());
        frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
        if (!frames.empty()) {
            auto track = std::make_shared<anim::RotorTrack>();
            for (const double f : frames) {
                PlaneAngles radians;
                for (int i = 0; i < kPlaneCount; ++i)
                    radians[std::size_t(i)] = degToRad(n->valueAt(kRotationChannels[i], f));
                track->setKey(f, stableRotor(Rotor4::fromPlaneAngles(radians)));
            }
            for (const Channel c : kRotationChannels) {
                animation.values[channelIndex(c)] = n->valueAt(c, current);
                animation.curves[channelIndex(c)] = nullptr;
            }
            animation.rotorTrack = std::move(track);
        }
    } else if (const anim::RotorTrack *track = n->rotorTrack()) {
        // Each key's angles continue from the last key's along the path the track turns by,
        // so the curves turn as the orientations did (rotationAngles() alone can jump to
        // another of the angle sets of a rotation); the Euler filter then removes ±360°.
        const auto &keys = track->keys();
        std::array<std::vector<double>, kPlaneCount> degrees;
        PlaneAngles radians = rotationAngles(keys.front().rotor.toMatrix());
        for (const anim::RotorKey &k : keys) {
            radians = rotationAnglesAlong(radians, k.rotor);
            for (int i = 0; i < kPlaneCount; ++i)
                degrees[std::size_t(i)].push_back(radToDeg(radians[std::size_t(i)]));
        }
        for (int i = 0; i < kPlaneCount; ++i) {
            anim::eulerFilterDegrees(degrees[std::size_t(i)]);
            auto curve = std::make_shared<anim::Curve>();
            for (std::size_t k = 0; k < keys.size(); ++k)
                curve->setKey(keys[k].frame, degrees[std::size_t(i)][k], anim::TangentType::Auto,
                              anim::TangentType::Auto);
            animation.curves[channelIndex(kRotationChannels[i])] = std::move(curve);
        }
        animation.rotorTrack = nullptr;
    }
    animation.rotationMode = mode;
    finish();
}

DeleteRotorKeysCommand::DeleteRotorKeysCommand(Scene &scene, NodeId node,
                                               const std::vector<double> &frames)
    : AnimationCommand(
          scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Delete Rotation Keys"))) {
    const Node *n = existingNode(scene, node);
    if (!n || !n->rotorTrack()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rotor keys: node %1 has no rotor keys"),
                     {std::to_string(node)}));
        return;
    }
    if (frames.empty()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rotor keys: no frames given")));
        return;
    }
    auto track = std::make_shared<anim::RotorTrack>(*n->rotorTrack());
    for (double frame : frames) {
        const auto &keys = track->keys();
        const auto it = std::find_if(keys.begin(), keys.end(), [&](const anim::RotorKey &k) {
            return std::abs(k.frame - frame) <= 1e-10;
        });
        if (it == keys.end()) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rotor keys: %1 has no rotor key at %2"),
                         {n->name(), frameText(frame)}));
            return;
        }
        track->removeKey(std::size_t(it - keys.begin()));
    }
    Animation &animation = edit(node);
    animation.rotorTrack = track->empty() ? nullptr : std::move(track);
    finish();
}

// --- CameraLookAtCommand -------------------------------------------------------------------

CameraLookAtCommand::CameraLookAtCommand(Scene &scene, NodeId camera, const Camera4 &lookAtArgs)
    : AnimationCommand(scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Look At"))) {
    const Node *node = existingNode(scene, camera);
    if (!node || node->type() != NodeType::Camera4) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "look at: no camera %1"),
                     {std::to_string(camera)}));
        return;
    }
    const std::optional<Mat5> view = lookAt(lookAtArgs);
    if (!view) {
        fail(message(
            QT_TRANSLATE_NOOP("fourveo::doc", "look at: From, To, Up and Over are degenerate")));
        return;
    }
    const double frame = scene.currentFrame();
    const Mat5 world = inverseAffine(*view);
    const Mat5 local = inverseAffine(scene.worldMatrix(node->parentId(), frame)) * world;
    Animation after = node->animation();
    std::string error;
    if (!writeLocalTransform(*node, local, frame, after, error)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "look at: %1"), {error}));
        return;
    }
    writeChannel(after, Channel::EyeDistance, frame, (lookAtArgs.from - lookAtArgs.to).norm());
    edit(camera) = std::move(after);
    finish();
}

} // namespace fourveo::doc
