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

} // namespace fourveo::doc
