#pragma once
// Before and after snapshots of node animations: what animation-changing commands undo and redo.
// Snapshots copy values and curve pointers only (curves are shared immutable values).
#include <fourveo/document/node.h>

#include <vector>

namespace fourveo::doc {

class Scene;

struct AnimationChanges {
    std::vector<NodeId> nodes;
    std::vector<Animation> before;
    std::vector<Animation> after;

    /// The after-state of `node` to modify; the first call records the node's current animation
    /// as both before and after. The node must exist.
    Animation &edit(const Scene &scene, NodeId node);
    bool isNoOp() const;
    /// Sets every node's animation to `after` (redo) or `before` (undo), emitting a change
    /// event per changed channel.
    void apply(Scene &scene, bool redo) const;
};

} // namespace fourveo::doc
