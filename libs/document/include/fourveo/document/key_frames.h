#pragma once
// The key frames the timeline shows and jumps between: every key of every curve of the given
// nodes and their rotor-track keys, as Maya's time slider shows the selected objects' keys.
#include <fourveo/document/types.h>

#include <vector>

namespace fourveo::doc {

class Scene;
struct ChangeEvent;

/// Sorted ascending, each frame once. Ids that are not in the scene are skipped.
std::vector<double> keyFramesOf(const Scene &scene, const std::vector<NodeId> &nodes);

/// True when the key frames of `nodes` may have changed with this event (a curve or rotation
/// edit of one of them, a node leaving, a reset), so a timeline recomputes only when it must.
bool affectsKeyFrames(const ChangeEvent &event, const std::vector<NodeId> &nodes);

} // namespace fourveo::doc
