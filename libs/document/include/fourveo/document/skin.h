#pragma once
// The skin of a 4D shape (docs/architecture.md, Rigging): the joints that move it, their world
// matrices at bind time, the shape's own world matrix then (Maya's geomBindMatrix), the weights,
// the blend method and the joints' channel values at bind time (for Go to Bind Pose).
//
// A Skin is an immutable shared value, as curves are: undo snapshots copy the pointer, an edit
// makes a new Skin. Its derived data (the rig::SkinBinding with the centres of rotation, and the
// rest positions in world space) is computed by makeSkin and kept with it, never saved.
#include <fourveo/document/types.h>

#include <fourveo/math/rotor4.h>
#include <fourveo/math/types.h>
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/rig/skinning.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fourveo::doc {

/// The channels a joint's bind pose records, in this order: tx ty tz tw, rxy rxz rxw ryz ryw
/// rzw, sx sy sz sw.
inline constexpr int kBindPoseValueCount = 14;

/// One joint's channel values at bind time. `rotor` is set when the joint took its rotation from
/// a rotor track then (rotor mode with keys): Go to Bind Pose keys that rotor instead of the
/// angles.
struct JointBindPose {
    std::array<double, kBindPoseValueCount> values{};
    std::optional<Rotor4> rotor;
};

/// What a skin holds and a scene file saves.
struct SkinData {
    std::vector<NodeId> joints;             ///< the influences; weights refer to them by index
    std::vector<Mat5> bindMatrices;         ///< each joint's world matrix at bind time
    Mat5 geomBindMatrix = Mat5::Identity(); ///< the shape's world matrix at bind time
    rig::SkinWeights weights;               ///< one row per vertex of the shape's mesh
    SkinMethod method = SkinMethod::Linear;
    std::vector<JointBindPose> bindPose; ///< one per joint
};

class Skin {
public:
    const SkinData &data() const { return m_data; }
    /// False when the shape had no mesh when the skin was made (a generator that is not
    /// available): the skin is kept and saved, but evaluation does not deform anything.
    bool isPrepared() const { return m_prepared; }
    /// Prepared skins only.
    const rig::SkinBinding &binding() const { return m_binding; }
    /// The mesh's positions under geomBindMatrix: the rest pose in world space, what the
    /// skinning matrices act on. Prepared skins only.
    const std::vector<Vec4> &restPositions() const { return m_rest; }

private:
    friend bool makeSkin(SkinData, const TetMesh4 *, std::shared_ptr<const Skin> &, std::string *);
    SkinData m_data;
    bool m_prepared = false;
    rig::SkinBinding m_binding;
    std::vector<Vec4> m_rest;
};

using SkinPtr = std::shared_ptr<const Skin>;

/// Checks `data` and builds the skin with its derived data against `mesh` (the shape's mesh in
/// its own space; null when it has none). Refuses, leaving `out` unchanged: no joints, a joint
/// listed twice, bind matrices or bind poses not one per joint, a bind matrix or the geomBind
/// matrix that is not finite, affine and invertible, non-finite bind-pose values, and weights
/// that do not validate (rig::SkinWeights::validate) against the mesh's vertices and the joints
/// (without a mesh, against the table's own vertex count). The joints' existence is the
/// caller's to check (the commands and the file reader, which know the scene).
bool makeSkin(SkinData data, const TetMesh4 *mesh, SkinPtr &out, std::string *error = nullptr);

/// Same joints, bind matrices, weights, method and bind pose, bit for bit.
bool sameSkinData(const SkinData &a, const SkinData &b);

} // namespace fourveo::doc
