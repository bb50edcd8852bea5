#pragma once
// Animate > Set Key and Delete Keys on whole nodes, as Maya's S does: the transform of every
// selected node is keyed at the current frame with the values it has there. A node in rotor
// mode gets an orientation key on its rotor track instead of keys on the six angles.
#include <fourveo/document/types.h>

#include <string>
#include <vector>

namespace fourveo::doc {

class Scene;

/// Keys translate, rotate (or the rotor track), scale and shear of `nodes` at `frame`, with
/// their values there; one undo step. False (with `error`) when nothing could be keyed.
bool setTransformKeys(Scene &scene, const std::vector<NodeId> &nodes, double frame,
                      std::string *error = nullptr);

/// Deletes every key of `nodes` at `frame` (channel curves and rotor tracks); one undo step.
/// False (with `error`) when there is no key there.
bool deleteKeysAt(Scene &scene, const std::vector<NodeId> &nodes, double frame,
                  std::string *error = nullptr);

} // namespace fourveo::doc
