#pragma once
// Deterministic random 4D data for the math tests: vectors, angles and rotations.
#include <fourveo/math/transform.h>
#include <fourveo/math/types.h>

#include <Eigen/LU>
#include <Eigen/QR>

#include <random>

namespace fourveo::test {

class Random {
public:
    explicit Random(unsigned long long seed)
        : m_engine(seed) {}

    double uniform(double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(m_engine);
    }
    double normal() { return std::normal_distribution<double>(0.0, 1.0)(m_engine); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(m_engine); }

    Vec4 vec4(double range = 1.0) {
        return Vec4(uniform(-range, range), uniform(-range, range), uniform(-range, range),
                    uniform(-range, range));
    }

    /// Six angles, each anywhere in (−π, π).
    PlaneAngles angles() {
        PlaneAngles a{};
        for (double &v : a)
            v = uniform(-kPi, kPi);
        return a;
    }

    /// A product of 1..12 plane rotations in random planes with random angles.
    Mat4 rotationFromPlanes() {
        Mat4 r = Mat4::Identity();
        const int count = integer(1, 12);
        for (int i = 0; i < count; ++i)
            r = planeRotation(static_cast<Plane>(integer(0, kPlaneCount - 1)), uniform(-kPi, kPi)) *
                r;
        return r;
    }

    /// A rotation from the QR factorisation of a Gaussian matrix (Haar-distributed once the
    /// signs of R's diagonal are moved into Q), with det fixed to +1 by flipping one column.
    Mat4 rotationFromQR() {
        Mat4 g;
        for (int i = 0; i < 16; ++i)
            g(i / 4, i % 4) = normal();
        Eigen::HouseholderQR<Mat4> qr(g);
        Mat4 q = qr.householderQ();
        const Mat4 r = qr.matrixQR();
        for (int i = 0; i < 4; ++i) {
            if (r(i, i) < 0)
                q.col(i) *= -1;
        }
        if (q.determinant() < 0)
            q.col(integer(0, 3)) *= -1;
        return q;
    }

private:
    std::mt19937_64 m_engine;
};

template <class A, class B>
double maxAbsDiff(const Eigen::MatrixBase<A> &a, const Eigen::MatrixBase<B> &b) {
    return (a - b).cwiseAbs().maxCoeff();
}

inline Vec4 axis(int i) {
    return Vec4::Unit(i);
}

} // namespace fourveo::test
