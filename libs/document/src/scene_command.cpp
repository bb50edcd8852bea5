#include <fourveo/document/scene_command.h>

#include <fourveo/document/animation_changes.h>
#include <fourveo/document/scene.h>

#include "scene_editor.h"

namespace fourveo::doc {

SceneCommand::SceneCommand(Scene &scene, const QString &text)
    : QUndoCommand(text)
    , m_scene(&scene) {}

void SceneCommand::fail(std::string message) {
    m_error = std::move(message);
    setObsolete(true);
}

Animation &AnimationChanges::edit(const Scene &scene, NodeId node) {
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i] == node)
            return after[i];
    nodes.push_back(node);
    before.push_back(scene.node(node)->animation());
    after.push_back(before.back());
    return after.back();
}

bool AnimationChanges::isNoOp() const {
    for (std::size_t i = 0; i < nodes.size(); ++i)
        if (!sameAnimation(before[i], after[i]))
            return false;
    return true;
}

void AnimationChanges::apply(Scene &scene, bool redo) const {
    for (std::size_t i = 0; i < nodes.size(); ++i)
        SceneEditor::setAnimation(scene, nodes[i], redo ? after[i] : before[i]);
}

} // namespace fourveo::doc
