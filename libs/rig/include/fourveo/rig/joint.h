#pragma once
// Joints: a joint's local matrix as Maya builds it, and the world matrices of a joint hierarchy.
//
// Maya's joint: local = T · jointOrient · R · S, where the joint orient is a fixed rotation set at
// rig time (so that the animated rotation starts at zero in the bone's own frame) and R is the
// animated rotation. In 4D the rotations are Rotor4s; the six plane angles in the fixed rotate
// order of docs/conventions.md (R = R_zw·R_yw·R_yz·R_xw·R_xz·R_xy) convert with
// Rotor4::fromPlaneAngles. Maya's segment scale compensate and rotate axis are left out: a child
// inherits its parent's scale, and the rotate axis is folded into the orient.
#include <fourveo/math/rotor4.h>
#include <fourveo/math/types.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fourveo::rig {

struct JointPose {
    Vec4 translate = Vec4::Zero(); ///< in the parent's space
    Rotor4 orient;                 ///< the fixed rest rotation (joint orient)
    Rotor4 rotate;                 ///< the animated rotation
    Vec4 scale = Vec4::Ones();
};

/// T · jointOrient · R · S as a homogeneous 5×5 matrix.
Mat5 jointLocalMatrix(const JointPose &pose);
/// The same, with the animated rotation given as the six plane angles (radians, Plane order)
/// in the fixed rotate order, and the orient as a Rotor4.
Mat5 jointLocalMatrix(const Vec4 &translate, const Rotor4 &orient, const PlaneAngles &rotate,
                      const Vec4 &scale);

/// World matrices of a hierarchy: world[j] = world[parents[j]] · local[j], or local[j] for a root
/// (parent −1). Parents come before their children (parents[j] < j), which makes this one pass.
/// Refuses, leaving `world` unchanged, sizes that differ or a parent that is not −1 or below j
/// ("joint 3: parent 5 does not come before it").
bool jointWorldMatrices(std::span<const std::int32_t> parents, std::span<const Mat5> local,
                        std::vector<Mat5> &world, std::string *error = nullptr);

} // namespace fourveo::rig
