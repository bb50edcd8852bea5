// Two-bone IK in 4D: reachable goals are reached with the bone lengths kept and the middle joint
// in the plane of root, goal and pole on the pole's side; unreachable goals straighten the chain
// towards them; degenerate input stays finite; the deltas reproduce the new chain; FK/IK blend.
#include <fourveo/math/rotor4.h>
#include <fourveo/rig/two_bone_ik.h>

#include <QTest>

#include <cmath>
#include <random>

using namespace fourveo;
using namespace fourveo::rig;

namespace {

Vec4 randomVec(std::mt19937 &rng, double scale = 1.0) {
    std::uniform_real_distribution<double> u(-scale, scale);
    return Vec4(u(rng), u(rng), u(rng), u(rng));
}

bool isRotation(const Mat4 &m) {
    return (m.transpose() * m - Mat4::Identity()).cwiseAbs().maxCoeff() < 1e-12 &&
           std::abs(m.determinant() - 1.0) < 1e-12;
}

bool finite(const TwoBoneIkResult &r) {
    return r.middle.allFinite() && r.end.allFinite() && r.rootDelta.allFinite() &&
           r.middleDelta.allFinite();
}

} // namespace

class RigTwoBoneIkTest : public QObject {
    Q_OBJECT
private slots:
    void reachableGoal_isReachedWithBoneLengthsKeptAndMiddleInThePolePlane() {
        std::mt19937 rng(1);
        for (int trial = 0; trial < 1000; ++trial) {
            const Vec4 root = randomVec(rng, 2.0);
            const Vec4 middle = root + randomVec(rng);
            const Vec4 end = middle + randomVec(rng);
            const double upper = (middle - root).norm(), lower = (end - middle).norm();
            // A goal strictly inside the reachable shell.
            const Vec4 dir = randomVec(rng).normalized();
            std::uniform_real_distribution<double> f(0.05, 0.95);
            const double dist =
                std::abs(upper - lower) + f(rng) * (upper + lower - std::abs(upper - lower));
            const Vec4 goal = root + dist * dir;
            const Vec4 pole = randomVec(rng);
            const TwoBoneIkResult r = solveTwoBoneIk(root, middle, end, goal, pole);
            QVERIFY(r.reached);
            QVERIFY((r.end - goal).norm() < 1e-9);
            QVERIFY(std::abs((r.middle - root).norm() - upper) < 1e-9);
            QVERIFY(std::abs((r.end - r.middle).norm() - lower) < 1e-9);
            // The middle lies in root + span(u, pole⊥): its offset has no component outside.
            const Vec4 u = (goal - root).normalized();
            const Vec4 v = (pole - pole.dot(u) * u).normalized();
            const Vec4 m = r.middle - root;
            QVERIFY((m - m.dot(u) * u - m.dot(v) * v).norm() < 1e-9);
            QVERIFY(m.dot(v) >= -1e-12); // on the pole's side
        }
    }

    void deltas_areRotationsThatCarryTheOldBonesOntoTheNewOnes() {
        std::mt19937 rng(2);
        for (int trial = 0; trial < 200; ++trial) {
            const Vec4 root = randomVec(rng), middle = root + randomVec(rng),
                       end = middle + randomVec(rng);
            const TwoBoneIkResult r =
                solveTwoBoneIk(root, middle, end, randomVec(rng, 2.0), randomVec(rng));
            QVERIFY(isRotation(r.rootDelta));
            QVERIFY(isRotation(r.middleDelta));
            // The root's delta moves the middle; then the middle's delta, about the new middle,
            // moves the carried end onto the new end.
            QVERIFY((root + r.rootDelta * (middle - root) - r.middle).norm() < 1e-9);
            const Vec4 carried = r.rootDelta * (end - middle);
            QVERIFY((r.middle + r.middleDelta * carried - r.end).norm() < 1e-9);
        }
    }

    void simpleRotation_isMinimal_fixingThePlaneOrthogonalToBothDirections() {
        const Vec4 a(1, 2, 0, 0), b(0, 1, 3, 0);
        const Mat4 r = simpleRotationBetween(a, b);
        QVERIFY(isRotation(r));
        QVERIFY((r * a.normalized() - b.normalized()).norm() < 1e-12);
        // w and the direction orthogonal to a and b within xyz stay where they are.
        QVERIFY((r * Vec4::UnitW() - Vec4::UnitW()).norm() < 1e-12);
        const Vec3 n = Vec3(1, 2, 0).cross(Vec3(0, 1, 3));
        const Vec4 n4(n[0], n[1], n[2], 0);
        QVERIFY((r * n4 - n4).norm() < 1e-12);
        // Opposite directions: a half turn in the plane of a and the hint.
        const Mat4 h = simpleRotationBetween(Vec4::UnitX(), -Vec4::UnitX(), Vec4::UnitZ());
        QVERIFY(isRotation(h));
        QVERIFY((h * Vec4::UnitX() + Vec4::UnitX()).norm() < 1e-12);
        QVERIFY((h * Vec4::UnitY() - Vec4::UnitY()).norm() < 1e-12);
    }

    void simpleRotation_isAccurateForTinyAngles() {
        // sqrt(1 − cos²) would turn by ~1e-8 here; the angle comes from atan2(sin, cos).
        const Vec4 a(1, 0, 0, 0);
        for (const double angle : {1e-13, 1e-10, 1e-7}) {
            const Vec4 b(std::cos(angle), 0, 0, std::sin(angle));
            const Mat4 r = simpleRotationBetween(a, b);
            QVERIFY(isRotation(r));
            QVERIFY2((r * a - b).norm() < 1e-15, qPrintable(QString::number((r * a - b).norm())));
            QVERIFY(std::abs(r(3, 0) - std::sin(angle)) < 1e-16);
        }
        // A chain already at its goal, with the pole along its bend, stays where it is.
        const Vec4 root(0, 0.5, 0, 0), middle(1.5, 0.5, 0, 0),
            end(1.5 + std::cos(0.5), 0.5 + std::sin(0.5), 0, 0);
        const Vec4 u = (end - root).normalized();
        const Vec4 bend = (middle - root) - (middle - root).dot(u) * u;
        const TwoBoneIkResult r = solveTwoBoneIk(root, middle, end, end, bend);
        QVERIFY((r.rootDelta - Mat4::Identity()).cwiseAbs().maxCoeff() < 1e-14);
        QVERIFY((r.middleDelta - Mat4::Identity()).cwiseAbs().maxCoeff() < 1e-14);
    }

    void unreachableGoal_straightensTheChainTowardsIt() {
        const Vec4 root(0, 0, 0, 0), middle(1, 0, 0, 0), end(1, 1, 0, 0);
        const Vec4 goal(0, 0, 5, 5);
        const TwoBoneIkResult r = solveTwoBoneIk(root, middle, end, goal, Vec4::UnitY());
        QVERIFY(!r.reached);
        const Vec4 u = goal.normalized();
        QVERIFY((r.middle - u).norm() < 1e-9);
        QVERIFY((r.end - 2.0 * u).norm() < 1e-9);
    }

    void degenerateInput_givesFiniteResults() {
        const Vec4 root(0, 0, 0, 0), middle(1, 0, 0, 0), end(1, 1, 0, 0);
        struct Case {
            Vec4 root, middle, end, goal, pole;
        };
        const std::vector<Case> cases{
            {root, middle, end, root, Vec4::UnitY()},                // goal at the root
            {root, middle, end, Vec4(0, 0, 1, 0), Vec4(0, 0, 3, 0)}, // pole along the goal
            {root, middle, end, Vec4(0, 0, 1, 0), Vec4::Zero()},     // no pole
            {root, root, root, Vec4(1, 0, 0, 0), Vec4::UnitY()},     // zero-length bones
            {root, middle, Vec4(2, 0, 0, 0), Vec4(2, 0, 0, 0), Vec4(1, 0, 0, 0)}, // straight
            {root, middle, Vec4(2, 0, 0, 0), Vec4(-2, 0, 0, 0), Vec4::Zero()},    // behind
        };
        for (const Case &c : cases) {
            const TwoBoneIkResult r = solveTwoBoneIk(c.root, c.middle, c.end, c.goal, c.pole);
            QVERIFY(finite(r));
            QVERIFY(std::abs((r.middle - c.root).norm() - (c.middle - c.root).norm()) < 1e-9);
            QVERIFY(std::abs((r.end - r.middle).norm() - (c.end - c.middle).norm()) < 1e-9);
        }
        // Goal at the root with equal bones: the chain folds; the middle goes along the pole.
        const TwoBoneIkResult folded = solveTwoBoneIk(root, middle, end, root, Vec4::UnitZ());
        QVERIFY(finite(folded));
        QVERIFY(folded.reached);
    }

    void fkIkBlend_slerpsBetweenTheRotors() {
        const Rotor4 fk = Rotor4::fromPlaneAngle(Plane::XY, 0.2);
        const Rotor4 ik = Rotor4::fromPlaneAngle(Plane::XY, 1.0);
        QVERIFY(blendFkIk(fk, ik, 0.0).isSameRotation(fk, 1e-12));
        QVERIFY(blendFkIk(fk, ik, 1.0).isSameRotation(ik, 1e-12));
        QVERIFY(
            blendFkIk(fk, ik, 0.5).isSameRotation(Rotor4::fromPlaneAngle(Plane::XY, 0.6), 1e-12));
        // The sign of the IK pair does not matter.
        const Rotor4 negated(Eigen::Quaterniond(-ik.left().coeffs()),
                             Eigen::Quaterniond(-ik.right().coeffs()));
        QVERIFY(blendFkIk(fk, negated, 0.5).isSameRotation(blendFkIk(fk, ik, 0.5), 1e-12));
    }
};

QTEST_APPLESS_MAIN(RigTwoBoneIkTest)
#include "test_rig_two_bone_ik.moc"
