#include <fourveo/math/angle_continuity.h>

#include <Eigen/LU>

#include <cmath>

namespace fourveo {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// The rotation generator of a (nearly) skew matrix, one entry per plane in Plane order.
Vec6 planeParts(const Mat4 &m) {
    constexpr int a[6] = {0, 0, 0, 1, 1, 2}, b[6] = {1, 2, 3, 2, 3, 3};
    Vec6 v;
    for (int i = 0; i < 6; ++i)
        v[i] = 0.5 * (m(b[i], a[i]) - m(a[i], b[i]));
    return v;
}

/// Newton steps on R(angles) = target from `angles`; false when the Jacobian is singular or
/// the steps do not converge.
bool refine(PlaneAngles &angles, const Mat4 &target) {
    for (int iteration = 0; iteration < 30; ++iteration) {
        const Mat4 r = rotationMatrix(angles);
        const Vec6 error = planeParts(r.transpose() * target);
        if (error.norm() < 1e-15)
            return true;
        Mat6 jacobian;
        constexpr double h = 1e-6;
        for (int i = 0; i < 6; ++i) {
            PlaneAngles plus = angles, minus = angles;
            plus[std::size_t(i)] += h;
            minus[std::size_t(i)] -= h;
            jacobian.col(i) = planeParts(r.transpose() *
                                         (rotationMatrix(plus) - rotationMatrix(minus)) / (2 * h));
        }
        // At a gimbal singularity the Jacobian loses rank and Newton could land on any of the
        // angle sets that meet there: refused, so the caller steps over the point.
        const Eigen::FullPivLU<Mat6> lu(jacobian);
        if (lu.rcond() < 1e-6)
            return false;
        const Vec6 step = lu.solve(error);
        for (int i = 0; i < 6; ++i)
            angles[std::size_t(i)] += step[i];
        if (step.norm() < 1e-15)
            break;
    }
    return planeParts(rotationMatrix(angles).transpose() * target).norm() < 1e-12;
}

double nearestTurn(double angle, double reference) {
    constexpr double turn = 2 * 3.14159265358979323846;
    return angle - turn * std::round((angle - reference) / turn);
}

} // namespace

PlaneAngles rotationAnglesAlong(const PlaneAngles &start, const Rotor4 &target) {
    const Rotor4 from = Rotor4::fromPlaneAngles(start);
    const auto [theta1, theta2] = (from.inverse() * target).angles();
    // Small steps along the path (2° at most), each a few Newton iterations from the angles of
    // the step before.
    constexpr double kStep = 2 * 3.14159265358979323846 / 180;
    const int steps = std::max(1, int(std::ceil(std::max(theta1, theta2) / kStep)));
    PlaneAngles angles = start;
    for (int s = 1; s <= steps; ++s) {
        const Mat4 goal = Rotor4::slerp(from, target, double(s) / steps).toMatrix();
        PlaneAngles next = angles;
        if (refine(next, goal)) {
            angles = next;
        } else if (s == steps) {
            // The end itself is singular: any of its angle sets, near the last angles.
            next = rotationAngles(goal);
            for (int i = 0; i < kPlaneCount; ++i)
                next[std::size_t(i)] = nearestTurn(next[std::size_t(i)], angles[std::size_t(i)]);
            angles = next;
        }
        // A singular point on the way is stepped over: the next step starts from the last angles
        // reached, where the Jacobian is still regular.
    }
    return angles;
}

} // namespace fourveo
