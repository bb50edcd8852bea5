#pragma once
// Compound edits, each one undo step: a macro of the basic commands on the scene's stack.
#include <fourveo/document/types.h>

#include <string>
#include <vector>

namespace fourveo::doc {

class Scene;

/// Puts `ids` under a new group (identity transform) that takes the place of the first of them;
/// the group sits under their common parent when they share one, else at the top level. World
/// transforms are kept. Returns the group's id, or kNoNode (with `error`) when refused.
NodeId groupNodes(Scene &scene, const std::vector<NodeId> &ids, const std::string &name = "group",
                  std::string *error = nullptr);

/// Moves a group's children to the group's parent at the group's place, keeping their world
/// transforms, and deletes the group. Returns false (with `error`) when `group` is not a group.
bool ungroupNode(Scene &scene, NodeId group, std::string *error = nullptr);

/// Ungroups the groups among `ids` (other nodes are left alone), all in one step. The children
/// that moved up go to `children`. False (with `error`) when a group cannot be ungrouped; the
/// others still are.
bool ungroupNodes(Scene &scene, const std::vector<NodeId> &ids, std::vector<NodeId> *children,
                  std::string *error = nullptr);

/// Whether the node shows at the current frame (its own visibility; nodes without the channel,
/// such as cameras, count as shown).
bool isNodeVisible(const Scene &scene, NodeId id);

/// Shows or hides `ids` at the current frame by the shown-value rule (channel_edit.h: an
/// animated visibility is keyed, a static one set), one step named Show or Hide. Nodes that
/// already are so, or have no visibility, are left alone.
bool setNodesVisible(Scene &scene, const std::vector<NodeId> &ids, bool visible,
                     std::string *error = nullptr);

} // namespace fourveo::doc
