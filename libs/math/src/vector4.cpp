#include <fourveo/math/vector4.h>

#include <Eigen/LU>

namespace fourveo {

double det4(const Vec4 &a, const Vec4 &b, const Vec4 &c, const Vec4 &d) {
    Mat4 m;
    m << a, b, c, d;
    return m.determinant();
}

Vec4 cross4(const Vec4 &a, const Vec4 &b, const Vec4 &c) {
    // n_i = det[a, b, c, e_i], the cofactors of the last column: expanding det[a, b, c, x] along
    // x gives x·n. Each entry is a signed 3x3 minor of the rows that remain.
    auto minor3 = [&](int r0, int r1, int r2) {
        return a[r0] * (b[r1] * c[r2] - b[r2] * c[r1]) - b[r0] * (a[r1] * c[r2] - a[r2] * c[r1]) +
               c[r0] * (a[r1] * b[r2] - a[r2] * b[r1]);
    };
    // Cofactor of entry (i, 3) is (−1)^(i+3) · minor without row i.
    return Vec4(-minor3(1, 2, 3), minor3(0, 2, 3), -minor3(0, 1, 3), minor3(0, 1, 2));
}

} // namespace fourveo
