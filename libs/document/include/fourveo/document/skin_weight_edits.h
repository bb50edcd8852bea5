#pragma once
// The weight tools of the Skin menu and the Component Editor (docs/architecture.md, Rigging):
// set one weight of a vertex (the others rescaled so the row sums to 1, as Maya's Component
// Editor does), Normalize Weights, Prune Small Weights and Mirror Skin Weights. Each computes the
// new table with libs/rig's functions and pushes one SetSkinWeightsCommand, so it is one undo
// step; `vertices` empty means the whole skin. A refusal (not a skinned shape, a vertex past the
// mesh, nothing that would change, no counterpart across the plane) pushes nothing and says why
// in `error` ("normalize weights: hypercube: ...").
#include <fourveo/document/types.h>

#include <fourveo/rig/skin_weights.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace fourveo::doc {

class Scene;

/// Maya's default Prune Small Weights threshold.
inline constexpr double kDefaultPruneThreshold = 0.01;

/// Gives `vertex` the weight `weight` (0..1) for the skin's joint at `jointIndex` (an index into
/// SkinData::joints) and rescales the vertex's other weights (rig::setInfluenceWeight).
bool setSkinWeight(Scene &scene, NodeId shape, std::uint32_t vertex, std::size_t jointIndex,
                   double weight, std::string *error = nullptr);

/// Rescales the weights of `vertices` (or of all) to sum exactly 1. Refused when nothing changes.
bool normalizeSkinWeights(Scene &scene, NodeId shape, std::span<const std::uint32_t> vertices,
                          std::string *error = nullptr);

/// Drops the weights below `threshold` on `vertices` (or on all), each vertex keeping its
/// heaviest, and renormalises. Refused when no weight is below it.
bool pruneSkinWeights(Scene &scene, NodeId shape, double threshold,
                      std::span<const std::uint32_t> vertices, std::string *error = nullptr);

/// Mirror Skin Weights across the world hyperplane `axis` = 0 (0..3 for x, y, z, w) of the bind
/// pose (the skin's rest positions and its joints' bind positions): the vertices of `vertices`
/// (or all) on the receiving side take the weights of their mirror image's nearest vertex on the
/// giving side, each joint replaced by its twin across the plane (the joint nearest to its
/// mirrored bind position, within 1/1000 of the skeleton's size, else itself). `mirrored` is
/// the number of vertices that took weights. Refused when no vertex receives or none gives
/// (no counterpart), when the skin has no mesh, or when nothing changes.
bool mirrorSkinWeights(Scene &scene, NodeId shape, int axis, rig::MirrorDirection direction,
                       std::span<const std::uint32_t> vertices, std::size_t *mirrored = nullptr,
                       std::string *error = nullptr);

} // namespace fourveo::doc
