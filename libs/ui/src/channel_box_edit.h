#pragma once
// How the channel box turns "these channels get these values" into one undo command: static
// channels through SetAttributeCommand, animated ones (with a curve) through SetKeysCommand at
// the current frame, and a selection holding both through one command that carries the two, so
// a typed value or a whole virtual-slider drag is still one undo step that merges.
#include <fourveo/document/channels.h>

#include <string>
#include <vector>

class QUndoCommand;

namespace fourveo::doc {
class Scene;
class SceneCommand;
} // namespace fourveo::doc

namespace fourveo::ui {

/// One channel of one node and the value it should show at the current frame.
struct ChannelValue {
    doc::ChannelRef target;
    double value = 0.0;
};

/// The command that sets `values` (null for an empty list). `mergeable` marks every push of a
/// drag but the first (see scene_command.h).
doc::SceneCommand *makeChannelEdit(doc::Scene &scene, const std::vector<ChannelValue> &values,
                                   bool mergeable);

/// Tracks the undo step a drag builds, so a push merges only into that step: when the step went
/// away (the drag came back to where it started) or something else was pushed meanwhile, the next
/// push starts a new step instead of merging into an older edit of the same channels.
class DragStep {
public:
    /// Pushes `values` for this drag; false with `error` when the command was refused.
    bool push(doc::Scene &scene, const std::vector<ChannelValue> &values, std::string *error);
    /// The drag ended: the next push starts a new step.
    void reset();

private:
    const QUndoCommand *m_step = nullptr; ///< compared, never dereferenced
    int m_index = -1;
};

} // namespace fourveo::ui
