#include <fourveo/rig/two_bone_ik.h>

#include <algorithm>
#include <cmath>

namespace fourveo::rig {

namespace {

// Lengths below this (relative to the chain) count as zero.
constexpr double kTiny = 1e-12;

// The coordinate axis least aligned with u, made orthogonal to it and unit (u unit).
Vec4 leastAlignedAxis(const Vec4 &u) {
    int axis = 0;
    u.cwiseAbs().minCoeff(&axis);
    Vec4 e = Vec4::Unit(axis);
    e -= e.dot(u) * u;
    return e.normalized();
}

} // namespace

Mat4 simpleRotationBetween(const Vec4 &from, const Vec4 &to, const Vec4 &hint) {
    const double nf = from.norm(), nt = to.norm();
    if (!(nf > 0.0) || !(nt > 0.0) || !std::isfinite(nf) || !std::isfinite(nt))
        return Mat4::Identity();
    const Vec4 a = from / nf;
    const Vec4 b = to / nt;
    double c = std::clamp(a.dot(b), -1.0, 1.0);
    Vec4 e2 = b - c * a;
    double s = e2.norm();
    if (s <= 1e-15) {
        if (c > 0.0)
            return Mat4::Identity();
        // Opposite: a half turn in the plane of a and the hint.
        e2 = hint - hint.dot(a) * a;
        e2 = e2.norm() > 1e-12 * std::max(1.0, hint.norm()) ? Vec4(e2.normalized())
                                                            : leastAlignedAxis(a);
        s = 0.0;
        return Mat4::Identity() - 2.0 * (a * a.transpose() + e2 * e2.transpose());
    }
    // The angle from both its cosine and its sine: sqrt(1 − c²) alone loses half the digits
    // of a small angle (1e-16 off in c is 1.5e-8 off in the angle), and a chain already at its
    // goal would turn by that much.
    const double angle = std::atan2(s, c);
    e2 /= s;
    c = std::cos(angle);
    s = std::sin(angle);
    // In the plane (a, e2): a → c·a + s·e2, e2 → −s·a + c·e2; the orthogonal plane stays fixed.
    return Mat4::Identity() + (c - 1.0) * (a * a.transpose() + e2 * e2.transpose()) +
           s * (e2 * a.transpose() - a * e2.transpose());
}

TwoBoneIkResult solveTwoBoneIk(const Vec4 &root, const Vec4 &middle, const Vec4 &end,
                               const Vec4 &goal, const Vec4 &pole) {
    TwoBoneIkResult r;
    const double upper = (middle - root).norm();
    const double lower = (end - middle).norm();
    const double chain = upper + lower;
    const double tiny = kTiny * std::max(1.0, chain);

    // The goal direction u.
    Vec4 toGoal = goal - root;
    double distance = toGoal.norm();
    Vec4 u;
    if (distance > tiny)
        u = toGoal / distance;
    else if ((end - root).norm() > tiny)
        u = (end - root).normalized();
    else if (upper > tiny)
        u = (middle - root).normalized();
    else
        u = Vec4::UnitX();
    if (!(distance > tiny))
        distance = 0.0;

    // The bend direction v: the pole's part orthogonal to u, else the current bend, else an axis.
    Vec4 v = pole - pole.dot(u) * u;
    if (!(v.norm() > 1e-12 * std::max(1.0, pole.norm()))) {
        v = (middle - root) - (middle - root).dot(u) * u;
        if (!(v.norm() > tiny))
            v = leastAlignedAxis(u);
    }
    v.normalize();

    // The end's distance from the root, clamped to what the bones reach.
    const double reach = std::clamp(distance, std::abs(upper - lower), chain);
    // Law of cosines at the root: the angle between u and the upper bone.
    double cosRoot = 1.0;
    if (upper > tiny && reach > tiny)
        cosRoot = std::clamp(
            (upper * upper + reach * reach - lower * lower) / (2.0 * upper * reach), -1.0, 1.0);
    else if (upper > tiny)
        cosRoot = 0.0; // the end folded back onto the root: the upper bone along the bend
    const double sinRoot = std::sqrt(std::max(0.0, 1.0 - cosRoot * cosRoot));

    r.middle = root + upper * (cosRoot * u + sinRoot * v);
    r.end = root + reach * u;
    r.reached = (goal - r.end).norm() <= 1e-9 * std::max(1.0, chain);

    // Deltas: the root turns the upper bone onto its new direction, carrying the lower bone
    // along; the middle then turns the carried lower bone onto its new direction.
    r.rootDelta = simpleRotationBetween(middle - root, r.middle - root, v);
    const Vec4 carried = r.rootDelta * (end - middle);
    r.middleDelta = simpleRotationBetween(carried, r.end - r.middle, v);
    return r;
}

Rotor4 blendFkIk(const Rotor4 &fk, const Rotor4 &ik, double weight) {
    const double t = std::isfinite(weight) ? std::clamp(weight, 0.0, 1.0) : 0.0;
    return Rotor4::slerp(fk, ik, t);
}

} // namespace fourveo::rig
