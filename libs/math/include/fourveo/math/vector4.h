#pragma once
// 4D vector products.
#include <fourveo/math/types.h>

namespace fourveo {

/// det[a, b, c, d] with the vectors as columns.
double det4(const Vec4 &a, const Vec4 &b, const Vec4 &c, const Vec4 &d);

/// The 4D cross product: the vector n with x·n = det[a, b, c, x] for every x, so
/// det[a, b, c, n] = |n|² > 0 for independent a, b, c. (Hollasch's printed determinant gives −n.)
Vec4 cross4(const Vec4 &a, const Vec4 &b, const Vec4 &c);

} // namespace fourveo
