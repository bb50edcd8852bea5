#include "channel_edit.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/value_commands.h>

#include <QUndoStack>

namespace fourveo::viewport {

bool editNeedsKeys(const doc::Scene &scene, doc::NodeId node,
                   const std::vector<doc::Channel> &channels, bool autoKey) {
    if (autoKey)
        return true;
    const doc::Node *n = scene.node(node);
    if (!n)
        return false;
    for (doc::Channel c : channels)
        if (n->curve(c))
            return true;
    return false;
}

bool DragSession::push(doc::SceneCommand *command, std::string *error) {
    QUndoStack *stack = m_scene.undoStack();
    const bool merge =
        m_stepIndex >= 0 && stack->index() == m_stepIndex && stack->count() == m_stepIndex;
    command->setMergeable(merge);
    const int before = stack->index();
    const bool ok = m_scene.push(command, error);
    if (!merge)
        m_stepIndex = stack->index() > before ? stack->index() : -1;
    else if (stack->index() != m_stepIndex)
        m_stepIndex = -1; // the merged step became obsolete and is gone
    return ok;
}

bool pushChannelEdit(DragSession &session, doc::Scene &scene, doc::NodeId node,
                     const std::vector<doc::Channel> &channels, const std::vector<double> &values,
                     bool keys, std::string *error) {
    doc::SceneCommand *command = nullptr;
    if (keys) {
        std::vector<doc::KeySpec> specs;
        specs.reserve(channels.size());
        for (std::size_t i = 0; i < channels.size(); ++i)
            specs.push_back({node, channels[i], scene.currentFrame(), values[i]});
        command = new doc::SetKeysCommand(scene, specs);
    } else {
        std::vector<doc::ChannelRef> targets;
        targets.reserve(channels.size());
        for (doc::Channel c : channels)
            targets.push_back({node, c});
        command = new doc::SetAttributeCommand(scene, std::move(targets), values);
    }
    return session.push(command, error);
}

} // namespace fourveo::viewport
