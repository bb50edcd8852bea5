#pragma once
// The pushes of one interactive drag as one undo step (scene_command.h, "Drags"). The channel
// box's virtual slider, the viewport's handles and camera moves and the graph editor's key drags
// all push through one of these.
//
// A push merges only into the step this drag made and only while that step is still the top of
// the stack. A first move that changes nothing leaves no step; a drag back to where it started
// makes its step obsolete and the stack drops it; something else pushed meanwhile (a script, a
// timer) is not this drag's step. In each case the next push starts a new step instead of merging
// the drag into an older, unrelated edit.
#include <string>

class QUndoCommand;

namespace fourveo::doc {

class Scene;
class SceneCommand;

class DragStep {
public:
    /// Pushes `command` (taking it), mergeable when this drag's step is on top. False with
    /// `error` when the document refused it.
    bool push(Scene &scene, SceneCommand *command, std::string *error = nullptr);
    /// The drag ended (or starts again): the next push starts a new step.
    void reset();
    /// True after a push that made or merged into a step that is still there.
    bool hasStep() const { return m_step != nullptr; }

private:
    const QUndoCommand *m_step = nullptr; ///< compared, never dereferenced
    int m_index = -1;                     ///< the stack's index just after m_step
};

} // namespace fourveo::doc
