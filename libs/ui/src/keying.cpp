#include <fourveo/ui/keying.h>

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>

#include <QCoreApplication>
#include <QUndoStack>

#include <cmath>
#include <functional>

namespace fourveo::ui {

namespace {

using doc::Channel;

using doc::kRotationChannels;

bool isRotation(Channel c) {
    for (const Channel r : kRotationChannels)
        if (r == c)
            return true;
    return false;
}

/// A locked rotation channel keeps the rotor track too (doc::SetChannelLocksCommand).
bool rotationLocked(const doc::Node &node) {
    for (const Channel r : kRotationChannels)
        if (node.isLocked(r))
            return true;
    return false;
}

/// Makes and pushes the commands as one undo step (a macro only when there are several). Each
/// is made only after the one before it is pushed: an animation command snapshots the nodes it
/// changes when it is made.
using MakeCommand = std::function<doc::SceneCommand *()>;
bool pushAll(doc::Scene &scene, const std::vector<MakeCommand> &makers, const QString &text,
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

bool setTransformKeys(doc::Scene &scene, const std::vector<doc::NodeId> &nodes, double frame,
                      std::string *error) {
    std::vector<doc::KeySpec> keys;
    std::vector<MakeCommand> rotorKeys;
    for (const doc::NodeId id : nodes) {
        const doc::Node *node = scene.node(id);
        if (!node)
            continue;
        const bool rotor = node->rotationMode() == doc::RotationMode::Rotor;
        std::vector<Channel> channels;
        for (int i = doc::channelIndex(Channel::Tx); i <= doc::channelIndex(Channel::Hzw); ++i) {
            const Channel c = doc::channelAt(i);
            // Maya's Set Key keys what it may: locked channels are left out, not refused.
            if (node->hasChannel(c) && !node->isLocked(c) && !(rotor && isRotation(c)))
                channels.push_back(c);
        }
        const auto nodeKeys = doc::keysAtCurrentValues(scene, id, channels, frame);
        keys.insert(keys.end(), nodeKeys.begin(), nodeKeys.end());
        if (rotor && !rotationLocked(*node))
            rotorKeys.push_back([&scene, id, frame, orientation = node->orientationAt(frame)] {
                return new doc::SetRotorKeyCommand(scene, id, frame, orientation);
            });
    }
    std::vector<MakeCommand> commands;
    if (!keys.empty())
        commands.push_back([&scene, keys] { return new doc::SetKeysCommand(scene, keys); });
    commands.insert(commands.end(), rotorKeys.begin(), rotorKeys.end());
    if (commands.empty()) {
        if (error)
            *error = QCoreApplication::translate("fourveo::ui::Keying", "Nothing selected to key.")
                         .toStdString();
        return false;
    }
    return pushAll(scene, commands, QCoreApplication::translate("fourveo::ui::Keying", "Set Key"),
                   error);
}

bool deleteKeysAt(doc::Scene &scene, const std::vector<doc::NodeId> &nodes, double frame,
                  std::string *error) {
    std::vector<doc::KeyRef> keys;
    std::vector<MakeCommand> rotorDeletes;
    for (const doc::NodeId id : nodes) {
        const doc::Node *node = scene.node(id);
        if (!node)
            continue;
        for (int i = 0; i < doc::kChannelCount; ++i) {
            const Channel c = doc::channelAt(i);
            const anim::Curve *curve = node->isLocked(c) ? nullptr : node->curve(c);
            if (const auto k = curve ? curve->findKey(frame) : std::nullopt)
                keys.push_back({id, c, curve->key(*k).frame});
        }
        if (const anim::RotorTrack *track = rotationLocked(*node) ? nullptr : node->rotorTrack())
            for (const auto &key : track->keys())
                if (std::abs(key.frame - frame) < 1e-9)
                    rotorDeletes.push_back([&scene, id, f = key.frame] {
                        return new doc::DeleteRotorKeysCommand(scene, id, {f});
                    });
    }
    std::vector<MakeCommand> commands;
    if (!keys.empty())
        commands.push_back([&scene, keys] { return new doc::DeleteKeysCommand(scene, keys); });
    commands.insert(commands.end(), rotorDeletes.begin(), rotorDeletes.end());
    if (commands.empty()) {
        if (error)
            *error = QCoreApplication::translate("fourveo::ui::Keying",
                                                 "The selection has no key at this frame.")
                         .toStdString();
        return false;
    }
    return pushAll(scene, commands,
                   QCoreApplication::translate("fourveo::ui::Keying", "Delete Keys"), error);
}

} // namespace fourveo::ui
