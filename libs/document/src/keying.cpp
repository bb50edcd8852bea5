#include <fourveo/document/keying.h>

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/channel_edit.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>

#include "message.h"

#include <QCoreApplication>
#include <QUndoStack>

#include <cmath>
#include <functional>

namespace fourveo::doc {

namespace {

/// A locked rotation channel keeps the rotor track too (SetChannelLocksCommand).
bool rotationLocked(const Node &node) {
    for (const Channel r : kRotationChannels)
        if (node.isLocked(r))
            return true;
    return false;
}

/// Makes and pushes the commands as one undo step (a macro only when there are several). Each
/// is made only after the one before it is pushed: an animation command snapshots the nodes it
/// changes when it is made.
using MakeCommand = std::function<SceneCommand *()>;
bool pushAll(Scene &scene, const std::vector<MakeCommand> &makers, const QString &text,
             std::string *error) {
    if (makers.size() == 1)
        return scene.push(makers.front()(), error);
    scene.undoStack()->beginMacro(text);
    bool ok = true;
    for (const MakeCommand &make : makers)
        ok = scene.push(make(), error) && ok;
    scene.undoStack()->endMacro();
    return ok;
}

} // namespace

bool setTransformKeys(Scene &scene, const std::vector<NodeId> &nodes, double frame,
                      std::string *error) {
    // Set Key is "show what you show now, as keys": the shown-value edit with auto key on, so
    // a rotor-mode node is keyed on its track, and locked channels are left out, not refused.
    ShownValues values;
    values.frame = frame;
    for (const NodeId id : nodes) {
        const Node *node = scene.node(id);
        if (!node)
            continue;
        for (int i = channelIndex(Channel::Tx); i <= channelIndex(Channel::Hzw); ++i) {
            const Channel c = channelAt(i);
            if (isEditableChannel(*node, c, Keying::Every))
                values.channels.push_back({{id, c}, node->valueAt(c, frame)});
        }
        if (rotationFollowsRotor(*node, Keying::Every) && !rotationLocked(*node))
            values.orientations.push_back({id, node->orientationAt(frame)});
    }
    if (values.empty()) {
        if (error)
            *error = message(QT_TRANSLATE_NOOP("fourveo::doc", "Nothing selected to key."));
        return false;
    }
    // Named by what it keys: "Set Key on hypercube at 12".
    return scene.push(new SetShownValuesCommand(scene, values, Keying::Every), error);
}

bool deleteKeysAt(Scene &scene, const std::vector<NodeId> &nodes, double frame,
                  std::string *error) {
    std::vector<KeyRef> keys;
    std::vector<MakeCommand> rotorDeletes;
    for (const NodeId id : nodes) {
        const Node *node = scene.node(id);
        if (!node)
            continue;
        for (int i = 0; i < kChannelCount; ++i) {
            const Channel c = channelAt(i);
            const anim::Curve *curve = node->isLocked(c) ? nullptr : node->curve(c);
            if (const auto k = curve ? curve->findKey(frame) : std::nullopt)
                keys.push_back({id, c, curve->key(*k).frame});
        }
        if (const anim::RotorTrack *track = rotationLocked(*node) ? nullptr : node->rotorTrack())
            for (const auto &key : track->keys())
                if (std::abs(key.frame - frame) < 1e-9)
                    rotorDeletes.push_back([&scene, id, f = key.frame] {
                        return new DeleteRotorKeysCommand(scene, id, {f});
                    });
    }
    std::vector<MakeCommand> commands;
    if (!keys.empty())
        commands.push_back([&scene, keys] { return new DeleteKeysCommand(scene, keys); });
    commands.insert(commands.end(), rotorDeletes.begin(), rotorDeletes.end());
    if (commands.empty()) {
        if (error)
            *error = message(
                QT_TRANSLATE_NOOP("fourveo::doc", "The selection has no key at this frame."));
        return false;
    }
    return pushAll(scene, commands,
                   QCoreApplication::translate("fourveo::doc::Commands", "Delete Keys"), error);
}

} // namespace fourveo::doc
