// Pins the 4D look-at frame (w = unit(From − To), y from Up, z from Over, x completes a
// right-handed frame; the default camera is the identity) and the parallel and perspective
// projections (p' = xyz·d/(d − w), clip at w ≥ d − ε).
#include "math_test_util.h"

#include <fourveo/math/vector4.h>
#include <fourveo/math/view.h>

#include <Eigen/LU>
#include <QTest>

#include <limits>

using namespace fourveo;
using fourveo::test::axis;
using fourveo::test::maxAbsDiff;

namespace {

Camera4 randomCamera(test::Random &rng) {
    Camera4 c;
    c.from = rng.vec4(10.0);
    c.to = rng.vec4(10.0);
    c.up = rng.vec4(3.0);
    c.over = rng.vec4(3.0);
    return c;
}

} // namespace

class TestMathView : public QObject {
    Q_OBJECT
private slots:
    void defaultCamera_isIdentity() {
        const auto m = lookAt(Camera4{});
        QVERIFY(m.has_value());
        QVERIFY(maxAbsDiff(*m, Mat5::Identity()) == 0.0);
    }

    void lookAtFrame_isRightHandedOrthonormalForRandomCameras() {
        test::Random rng(61);
        for (int i = 0; i < 5000; ++i) {
            const Camera4 c = randomCamera(rng);
            const auto f = lookAtFrame(c.from, c.to, c.up, c.over);
            QVERIFY(f.has_value());
            QVERIFY(maxAbsDiff(f->transpose() * *f, Mat4::Identity()) < 1e-13);
            QVERIFY(std::abs(f->determinant() - 1.0) < 1e-13);
        }
    }

    void lookAtFrame_alignsAxesWithUpOverAndViewDirection() {
        test::Random rng(62);
        for (int i = 0; i < 5000; ++i) {
            const Camera4 c = randomCamera(rng);
            const Mat4 f = *lookAtFrame(c.from, c.to, c.up, c.over);
            const Vec4 x = f.col(0), y = f.col(1), z = f.col(2), w = f.col(3);
            QVERIFY(maxAbsDiff(w, (c.from - c.to).normalized()) < 1e-14);
            QVERIFY(y.dot(c.up) > 0.0);
            QVERIFY(z.dot(c.over) > 0.0);
            // Gram–Schmidt: y lies in span(w, Up), z in span(w, Up, Over).
            QVERIFY(std::abs(det4(w, c.up, y, x)) < 1e-12 && std::abs(det4(w, c.up, y, z)) < 1e-12);
            QVERIFY(std::abs(det4(w, c.up, c.over, z)) < 1e-12);
            QVERIFY(det4(x, y, z, w) > 0.0);
        }
    }

    void lookAt_mapsToToOriginAndFromOntoPlusW() {
        test::Random rng(63);
        for (int i = 0; i < 1000; ++i) {
            const Camera4 c = randomCamera(rng);
            const Mat5 m = *lookAt(c);
            QVERIFY(transformPoint(m, c.to).norm() < 1e-12);
            const Vec4 eye = transformPoint(m, c.from);
            QVERIFY(maxAbsDiff(eye, Vec4(0, 0, 0, (c.from - c.to).norm())) < 1e-12);
            // Up lands in the view (y, w) plane with positive y.
            const Vec4 up = transformVector(m, c.up);
            QVERIFY(std::abs(up.x()) < 1e-12 && std::abs(up.z()) < 1e-12 && up.y() > 0.0);
        }
    }

    void lookAt_isIndependentOfVectorLengths() {
        const Camera4 c{Vec4(1, 2, 3, 4), Vec4(-1, 0, 2, 0.5), Vec4(0.2, 1, 0.1, 0),
                        Vec4(0, 0.3, 1, 0.2)};
        Camera4 scaled = c;
        scaled.up *= 1e6;
        scaled.over *= 1e-6;
        QVERIFY(maxAbsDiff(*lookAt(c), *lookAt(scaled)) < 1e-13);
    }

    void lookAtFrame_rejectsDegenerateCameras() {
        const Vec4 from(0, 0, 0, 2), to = Vec4::Zero(), up(0, 1, 0, 0), over(0, 0, 1, 0);
        QVERIFY(!lookAtFrame(from, from, up, over)); // From = To
        QVERIFY(!lookAtFrame(from, to, Vec4::Zero(), over));
        QVERIFY(!lookAtFrame(from, to, Vec4(0, 0, 0, 5), over)); // Up along the view axis
        QVERIFY(!lookAtFrame(from, to, up, Vec4::Zero()));
        QVERIFY(!lookAtFrame(from, to, up, Vec4(0, 3, 0, -1))); // Over in span(w, Up)
        QVERIFY(!lookAtFrame(from, to, up, up));
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        QVERIFY(!lookAtFrame(Vec4(nan, 0, 0, 2), to, up, over));
        QVERIFY(!lookAtFrame(from, to, Vec4(0, inf, 0, 0), over));
        QVERIFY(!lookAt(Camera4{from, from, up, over}));
    }

    void projectParallel_dropsW() { QVERIFY(projectParallel(Vec4(1, -2, 3, 7)) == Vec3(1, -2, 3)); }

    void projectPerspective_leavesHyperplaneUnscaled() {
        const auto p = projectPerspective(Vec4(1.5, -2, 3, 0), 4.0);
        QVERIFY(p.has_value());
        QVERIFY(*p == Vec3(1.5, -2, 3));
    }

    void projectPerspective_scalesByDOverDMinusW() {
        const double d = 4.0;
        QVERIFY(maxAbsDiff(*projectPerspective(Vec4(1, 2, 3, 2), d), Vec3(2, 4, 6)) < 1e-15);
        QVERIFY(maxAbsDiff(*projectPerspective(Vec4(1, 2, 3, -4), d), Vec3(0.5, 1, 1.5)) < 1e-15);
        test::Random rng(64);
        for (int i = 0; i < 1000; ++i) {
            const Vec4 v = rng.vec4(3.0);
            const double dist = rng.uniform(3.5, 10.0);
            const auto p = projectPerspective(v, dist);
            QVERIFY(p.has_value());
            QVERIFY(maxAbsDiff(*p, Vec3(v.head<3>() * dist / (dist - v.w()))) < 1e-12);
        }
    }

    void projectPerspective_clipsAtEyeMinusEpsilon() {
        const double d = 2.0;
        const Vec4 p(1, 1, 1, 0);
        auto at = [&](double w) { return projectPerspective(Vec4(p.x(), p.y(), p.z(), w), d); };
        QVERIFY(!at(d));
        QVERIFY(!at(d + 1.0));
        QVERIFY(!at(d - 0.5 * kPerspectiveNearEpsilon));
        QVERIFY(at(d - 2.0 * kPerspectiveNearEpsilon).has_value());
        QVERIFY(at(d - 0.1).has_value());
    }
};

QTEST_APPLESS_MAIN(TestMathView)
#include "test_math_view.moc"
