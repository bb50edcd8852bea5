#pragma once
// Two-bone IK in 4D (an arm: root = shoulder, middle = elbow, end = wrist), analytic like Maya's
// ikRPsolver. The chain bends in the 2-plane spanned by the goal direction u = (goal − root) / |…|
// and the pole vector's component orthogonal to it: in 4D a direction and a pole fix one plane,
// as in 3D. The middle joint goes on the pole's side; bone lengths never change. A goal out of
// reach straightens the chain towards it (the end stops at the full length); one too close folds
// it (the end stops at |upper − lower| from the root).
//
// Degenerate input gets a defined, finite answer: a goal at the root takes the direction of the
// current end (else of the current middle, else +x); a pole along the goal direction (or zero)
// takes the current bend (the middle's offset from the root, orthogonal to u), else the
// coordinate axis least aligned with u.
//
// Results as world-space deltas: the root joint's new world rotation is rootDelta · old, and the
// middle joint's is middleDelta · rootDelta · old (the middle joint turns after its parent has).
// Each delta is the simple rotation in the plane of the old and new bone directions (the
// minimal one, leaving the orthogonal plane fixed).
#include <fourveo/math/rotor4.h>
#include <fourveo/math/types.h>

namespace fourveo::rig {

struct TwoBoneIkResult {
    Vec4 middle = Vec4::Zero();
    Vec4 end = Vec4::Zero();
    Mat4 rootDelta = Mat4::Identity();
    Mat4 middleDelta = Mat4::Identity();
    bool reached = false; ///< the end is at the goal (to 1e-9 of the chain length)
};

/// Solves the chain for `goal`; `pole` is a direction (Maya's pole vector, relative to the root).
TwoBoneIkResult solveTwoBoneIk(const Vec4 &root, const Vec4 &middle, const Vec4 &end,
                               const Vec4 &goal, const Vec4 &pole);

/// The simple rotation in the plane of `from` and `to` taking from's direction onto to's, the
/// identity when either is zero or they are parallel. For opposite directions the plane is the
/// one of `from` and `hint` (made orthogonal to `from`; the least aligned axis when that fails).
Mat4 simpleRotationBetween(const Vec4 &from, const Vec4 &to, const Vec4 &hint = Vec4::Zero());

/// FK/IK blend of one joint's rotation: slerp from the FK rotor (weight 0) to the IK one (1),
/// on the shorter path of the double cover. The weight is clamped to [0, 1].
Rotor4 blendFkIk(const Rotor4 &fk, const Rotor4 &ik, double weight);

} // namespace fourveo::rig
