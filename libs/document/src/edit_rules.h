#pragma once
// Private: rules and helpers the commands share.
#include <fourveo/document/node.h>

#include <fourveo/math/rotor4.h>
#include <fourveo/math/types.h>

#include <optional>
#include <string>
#include <vector>

namespace fourveo::doc {

class Scene;

/// 3D objects live in the 3D world: under the root or another 3D object only, and 4D nodes are
/// never under a 3D object.
bool canParent(const Node &parent, NodeType childType);

/// The ids that exist (not the root), without repeats and without nodes below another one of
/// them, in the order given. Sets `error` and returns false for an unknown id or an empty list.
bool topMostNodes(const Scene &scene, const std::vector<NodeId> &ids, std::vector<NodeId> &out,
                  std::string &error);

/// Writes a local matrix into `animation`'s channels as of `frame`: static values, or keys on
/// animated channels; the rotation becomes a rotor key when the node uses a non-empty rotor
/// track. Angles are moved by whole turns to lie near the current ones. Fails (with `error`)
/// when the matrix is singular or needs channels the node does not have (tolerance 1e-9).
bool writeLocalTransform(const Node &node, const Mat5 &local, double frame, Animation &animation,
                         std::string &error);

/// Sets the channel at `frame`: a key when animated (keeping the tangent types of a key already
/// there), the static value otherwise.
void writeChannel(Animation &animation, Channel channel, double frame, double value);

/// A channel that is locked in `before` and whose value or curve differs in `after` (a rotation
/// channel also counts as changed when the rotation mode or the rotor track changes); nullopt
/// when the edit leaves every locked channel as it was.
std::optional<Channel> changedLockedChannel(const Animation &before, const Animation &after);

/// "tx of cube is locked": the refusal of an edit to a locked channel.
std::string lockedMessage(const Node &node, Channel channel);

/// The rotor with normalisation as a fixed point, so reading the saved numbers back gives the
/// very same rotor (byte-identical round trips).
Rotor4 stableRotor(const Rotor4 &rotor);

} // namespace fourveo::doc
