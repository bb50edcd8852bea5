#pragma once
// The key frames the timeline shows and jumps between: every key of every curve of the given
// nodes and their rotor-track keys, as Maya's time slider shows the selected objects' keys.
#include <fourveo/document/types.h>

#include <vector>

namespace fourveo::doc {
class Scene;
struct ChangeEvent;
} // namespace fourveo::doc

namespace fourveo::ui {

/// Sorted ascending, each frame once. Ids that are not in the scene are skipped.
std::vector<double> keyFramesOf(const doc::Scene &scene, const std::vector<doc::NodeId> &nodes);

/// True when the key frames of `nodes` may have changed with this event (a curve or rotation
/// edit of one of them, a node leaving, a reset), so a timeline recomputes only when it must.
bool affectsKeyFrames(const doc::ChangeEvent &event, const std::vector<doc::NodeId> &nodes);

} // namespace fourveo::ui
