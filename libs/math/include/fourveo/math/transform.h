#pragma once
// Affine 4D transforms: the six plane rotations, shear, scale, translation and M = T·R·H·S.
#include <fourveo/math/types.h>

#include <array>

namespace fourveo {

/// The six rotation planes in the fixed channel order rxy rxz rxw ryz ryw rzw.
enum class Plane { XY = 0, XZ, XW, YZ, YW, ZW };
constexpr int kPlaneCount = 6;

/// Axis indices (0..3 for x..w) of a plane: R_ab rotates e_a towards e_b.
std::array<int, 2> planeAxes(Plane plane);
/// "xy", "xz", ...: the channel suffix used in files and on the command line.
const char *planeName(Plane plane);
/// Parses "xy".."zw" (also "yx" etc. are rejected); returns false when the name is unknown.
bool planeFromName(const char *name, Plane &plane);

/// R_ab(θ): e_a → cos θ·e_a + sin θ·e_b, e_b → −sin θ·e_a + cos θ·e_b. Radians.
Mat4 planeRotation(Plane plane, double radians);

/// Six plane angles in radians, indexed by Plane.
using PlaneAngles = std::array<double, kPlaneCount>;
/// The default rotate order: XY first, then XZ, XW, YZ, YW, ZW, so
/// R = R_zw·R_yw·R_yz·R_xw·R_xz·R_xy.
Mat4 rotationMatrix(const PlaneAngles &radians);

/// Shear coefficients hxy hxz hxw hyz hyw hzw, indexed like Plane.
using ShearCoefficients = std::array<double, kPlaneCount>;
/// Unit upper-triangular: x' = x + hxy·y + hxz·z + hxw·w, y' = y + hyz·z + hyw·w, z' = z + hzw·w.
Mat4 shearMatrix(const ShearCoefficients &h);

/// The channels of a node's local transform.
struct TransformComponents {
    Vec4 translate = Vec4::Zero();
    PlaneAngles rotate{};      ///< radians
    ShearCoefficients shear{}; ///< unitless
    Vec4 scale = Vec4::Ones();
};

/// M = T·R·H·S: scale, then shear, rotate, translate.
Mat5 composeTransform(const TransformComponents &c);

/// Splits an affine matrix back into T·R·H·S. The linear part L = R·H·S is a QR factorisation
/// (R orthogonal, H·S upper triangular); a mirroring matrix gets a negative scale x. Rotation
/// angles are recovered for the fixed rotate order. Returns false when the matrix is not affine or
/// singular.
bool decomposeTransform(const Mat5 &m, TransformComponents &out);

/// Extracts the six plane angles from a rotation matrix (det +1) in the fixed rotate order,
/// so rotationMatrix(rotationAngles(R)) == R.
PlaneAngles rotationAngles(const Mat4 &rotation);

Mat5 translationMatrix(const Vec4 &t);
Mat5 scaleMatrix(const Vec4 &s);
/// Embeds a 4x4 linear map in a homogeneous 5x5 matrix.
Mat5 affineFromLinear(const Mat4 &linear, const Vec4 &translation = Vec4::Zero());
/// Inverse of an affine matrix (linear part inverted, translation carried along).
Mat5 inverseAffine(const Mat5 &m);

} // namespace fourveo
