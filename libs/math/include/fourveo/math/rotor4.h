#pragma once
// Rotor4: a 4D rotation as a pair of unit quaternions (left, right), x ↦ qL · x · qR with the
// 4-vector (x, y, z, w) read as the quaternion w + x·i + y·j + z·k. (qL, qR) and (−qL, −qR) are the
// same rotation (the double cover): operations that compare or blend rotors flip both together.
#include <fourveo/math/transform.h>
#include <fourveo/math/types.h>

#include <Eigen/Geometry>

namespace fourveo {

/// Six bivector components in Plane order (xy xz xw yz yw zw); log/exp use radians.
using Bivector4 = PlaneAngles;

class Rotor4 {
public:
    Rotor4(); ///< identity
    /// Normalises both quaternions; one already unit to rounding is kept bit for bit, so
    /// Rotor4(r.left(), r.right()) is r exactly.
    Rotor4(const Eigen::Quaterniond &left, const Eigen::Quaterniond &right);

    /// A simple rotation R_ab(θ) with the sign convention of planeRotation().
    static Rotor4 fromPlaneAngle(Plane plane, double radians);
    /// A double rotation: θ1 in `plane`, θ2 in the plane orthogonal to it (xy ⟂ zw, xz ⟂ yw,
    /// xw ⟂ yz), with the orthogonal plane's orientation as in planeRotation().
    static Rotor4 fromDoubleRotation(Plane plane, double radians1, double radians2);
    /// The six channel angles in the fixed rotate order: fromPlaneAngles(a).toMatrix() ==
    /// rotationMatrix(a).
    static Rotor4 fromPlaneAngles(const PlaneAngles &radians);
    /// From a rotation matrix (orthogonal, det +1).
    static Rotor4 fromMatrix(const Mat4 &rotation);
    /// exp of a bivector: exp(log(r)) is the same rotation as r.
    static Rotor4 exp(const Bivector4 &bivector);

    Mat4 toMatrix() const;
    Vec4 rotate(const Vec4 &v) const;
    /// Composition: (a * b).toMatrix() == a.toMatrix() * b.toMatrix() (b applied first).
    Rotor4 operator*(const Rotor4 &other) const;
    Rotor4 inverse() const;
    /// The bivector of the shortest rotation to this orientation (angles in [0, π]).
    Bivector4 log() const;
    /// The two rotation angles (π ≥ θ1 ≥ θ2 ≥ 0) of the invariant planes.
    std::array<double, 2> angles() const;
    /// The same rotation with the sign of (qL, qR) chosen jointly so that qL.w + qR.w ≥ 0, the
    /// representative whose angles are at most π.
    Rotor4 canonical() const;
    /// True when both rotors are the same rotation: (qL, qR) or (−qL, −qR) within `tolerance`
    /// (max-norm of the coefficient differences, summed over both quaternions).
    bool isSameRotation(const Rotor4 &other, double tolerance = 1e-12) const;

    /// Spherical interpolation along the shorter path: returns a at t = 0 and b at t = 1, and
    /// both angles of the relative double rotation scale linearly with t.
    static Rotor4 slerp(const Rotor4 &a, const Rotor4 &b, double t);

    const Eigen::Quaterniond &left() const { return m_left; }
    const Eigen::Quaterniond &right() const { return m_right; }

private:
    Eigen::Quaterniond m_left;
    Eigen::Quaterniond m_right;
};

} // namespace fourveo
