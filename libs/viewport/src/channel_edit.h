#pragma once
// How the viewport writes channel values: through the document's commands, so every edit is on
// the undo stack. A drag pushes one edit per mouse move; all but the first are mergeable, so the
// drag is one undo step (scene_command.h).
#include <fourveo/document/channels.h>

#include <string>
#include <vector>

namespace fourveo::doc {
class Scene;
class SceneCommand;
} // namespace fourveo::doc

namespace fourveo::viewport {

/// Keys rather than static values: with auto-key on, or when one of the channels is animated
/// (a static value would not change what an animated channel evaluates to). Decided once per
/// drag, so every push of the drag is the same kind of command and they merge.
bool editNeedsKeys(const doc::Scene &scene, doc::NodeId node,
                   const std::vector<doc::Channel> &channels, bool autoKey);

/// The pushes of one drag. An edit merges only into the step this drag made and that is still
/// the top of the stack: a first move that changes nothing leaves no step, and a drag back to
/// where it started makes its step obsolete (the stack drops it); neither may merge the drag
/// into an older, unrelated step.
class DragSession {
public:
    explicit DragSession(doc::Scene &scene)
        : m_scene(scene) {}
    /// Pushes `command` (taking it), mergeable when this drag's step is on top.
    bool push(doc::SceneCommand *command, std::string *error = nullptr);
    /// The next push starts a new step.
    void reset() { m_stepIndex = -1; }

private:
    doc::Scene &m_scene;
    int m_stepIndex = -1;
};

/// Sets the channels of `node` to `values`: keys at the scene's current frame when `keys`, else
/// static values. False (with `error`) when the document refuses the values.
bool pushChannelEdit(DragSession &session, doc::Scene &scene, doc::NodeId node,
                     const std::vector<doc::Channel> &channels, const std::vector<double> &values,
                     bool keys, std::string *error = nullptr);

} // namespace fourveo::viewport
