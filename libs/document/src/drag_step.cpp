#include <fourveo/document/drag_step.h>

#include <fourveo/document/scene.h>
#include <fourveo/document/scene_command.h>

#include <QUndoStack>

namespace fourveo::doc {

bool DragStep::push(Scene &scene, SceneCommand *command, std::string *error) {
    QUndoStack *stack = scene.undoStack();
    const int before = stack->index();
    // The step is ours only while it is the last command and nothing was undone past it.
    const bool merge = m_step && before == m_index && before == stack->count() &&
                       stack->command(before - 1) == m_step;
    command->setMergeable(merge);
    if (!scene.push(command, error))
        return false;
    const int after = stack->index();
    if (after == before + 1) {
        // A new step (the first push, or the stack would not merge): later pushes merge into it.
        m_step = stack->command(after - 1);
        m_index = after;
    } else if (after != before || !merge) {
        // The merged step became a no-op (the drag is back where it started) and the stack
        // dropped it, or a first push changed nothing: either way there is no step now.
        reset();
    }
    return true;
}

void DragStep::reset() {
    m_step = nullptr;
    m_index = -1;
}

} // namespace fourveo::doc
