// Weighted curves: Maya's monotonic correction keeps every span a function of time, even with
// extreme tangents, and curves are continuous at keys in both modes.
#include "anim_test_util.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/segment.h>

#include <QTest>

#include <algorithm>

using namespace fourveo::anim;
using fourveo::anim::test::curveThrough;
using fourveo::anim::test::near;
using fourveo::anim::test::randomPoints;

namespace {

double bezier(double p0, double p1, double p2, double p3, double u) {
    const double v = 1.0 - u;
    return v * v * v * p0 + 3.0 * v * v * u * p1 + 3.0 * v * u * u * p2 + u * u * u * p3;
}

double bezierSlope(double p0, double p1, double p2, double p3, double u) {
    const double v = 1.0 - u;
    return 3.0 * (v * v * (p1 - p0) + 2.0 * v * u * (p2 - p1) + u * u * (p3 - p2));
}

// The monotonic region of the symmetric control vector [0, x1, 1 − x2, 1].
double ellipse(double x1, double x2) {
    return x1 * x1 + x2 * x2 + x1 * x2 - 2.0 * (x1 + x2) + 1.0;
}

} // namespace

class AnimBezierTest : public QObject {
    Q_OBJECT
private slots:
    void extremeTangentsNeverGoBackInTime() {
        // Tangent x up to 6 span lengths puts control points far past the other key. Sampling
        // the corrected Bezier by its parameter, independently of the evaluator's root finding,
        // x(u) must never decrease and evaluateCurve(x(u)) must be y(u).
        std::mt19937 rng(777);
        std::uniform_real_distribution<double> lengthFactor(0.0, 6.0);
        std::uniform_real_distribution<double> slope(-20.0, 20.0);
        int corrected = 0;
        int tight = 0;
        for (int trial = 0; trial < 40; ++trial) {
            Curve c = curveThrough(randomPoints(rng, 8), TangentType::Auto, true);
            for (std::size_t i = 0; i < c.size(); ++i) {
                const double span = i + 1 < c.size() ? c.key(i + 1).frame - c.key(i).frame : 5.0;
                const double xin = lengthFactor(rng) * span;
                const double xout = lengthFactor(rng) * span;
                QVERIFY(c.setInTangent(i, xin, slope(rng) * xin));
                QVERIFY(c.setOutTangent(i, xout, slope(rng) * xout));
            }
            for (std::size_t i = 0; i + 1 < c.size(); ++i) {
                const SpanControls raw = spanControls(c.key(i), c.key(i + 1));
                SpanControls s = raw;
                makeBezierMonotonic(s);
                if (s.x1 != raw.x1 || s.x2 != raw.x2)
                    ++corrected;
                double previousX = s.x0;
                const double range = s.x3 - s.x0;
                for (int j = 0; j <= 4000; ++j) {
                    const double u = j / 4000.0;
                    const double x = bezier(s.x0, s.x1, s.x2, s.x3, u);
                    const double y = bezier(s.y0, s.y1, s.y2, s.y3, u);
                    if (x < previousX - 1e-12)
                        QFAIL("x(u) decreased: the curve went back in time");
                    previousX = x;
                    const double v = evaluateCurve(c, x);
                    const double tolerance = 1e-9 * (1.0 + std::abs(y));
                    if (bezierSlope(s.x0, s.x1, s.x2, s.x3, u) > 0.05 * range) {
                        if (!near(v, y, tolerance))
                            QFAIL(qPrintable(
                                QString("span %1 u %2: %3 vs %4").arg(i).arg(u).arg(v).arg(y)));
                        ++tight;
                    } else {
                        // Where the corrected curve is (nearly) vertical the value at one frame is
                        // ill-conditioned: y must lie between the values a hair either side.
                        const double d = 1e-9 * range;
                        const double a = evaluateCurve(c, x - d);
                        const double b = evaluateCurve(c, x + d);
                        const bool between = y >= std::min({a, b, v}) - tolerance &&
                                             y <= std::max({a, b, v}) + tolerance;
                        if (!between)
                            QFAIL(qPrintable(QString("span %1 u %2: %3 not in [%4, %5]")
                                                 .arg(i)
                                                 .arg(u)
                                                 .arg(y)
                                                 .arg(a)
                                                 .arg(b)));
                    }
                }
            }
        }
        QVERIFY(tight > 100000); // most samples are checked tightly
        QVERIFY(corrected > 50); // the trials really exercised the correction
    }

    void correctionPullsControlsIntoTheMonotonicEllipse() {
        // nX1 = 2 (past the next key), nX2 = 0.5: x2' = 0.5, outside the ellipse before.
        SpanControls s{0, 0, 20, 30, 5, 1, 10, 2};
        QVERIFY(ellipse(2.0, 0.5) > 0.0);
        makeBezierMonotonic(s);
        const double x1 = s.x1 / 10.0;
        const double x2 = 1.0 - s.x2 / 10.0;
        QVERIFY(ellipse(x1, x2) <= 1e-9);
        // x1 ≥ 4/3 cannot be kept: both go to the ellipse's corner (4/3, 1/3).
        QVERIFY(near(x1, 4.0 / 3.0, 1e-9));
        QVERIFY(near(x2, 1.0 / 3.0, 1e-9));
        // The moved out control keeps its direction from the key: y scales with x.
        QVERIFY(near(s.y1 / s.x1, 30.0 / 20.0, 1e-9));
        QVERIFY(near((2.0 - s.y2) / (10.0 - s.x2), (2.0 - 1.0) / (10.0 - 5.0), 1e-9));
    }

    void correctionKeepsX1AndMovesX2WhenX1IsReachable() {
        // nX1 = 1.2 < 4/3, nX2 = 0.99 (x2' = 0.01, outside): x2' goes onto the ellipse's lower
        // branch for x1 = 1.2, (0.8 − √0.48)/2 ≈ 0.0536.
        SpanControls s{0, 0, 12, 3, 9.9, 4, 10, 5};
        QVERIFY(ellipse(1.2, 0.01) > 0.0);
        makeBezierMonotonic(s);
        QVERIFY(near(s.x1, 12.0, 1e-12));
        const double x2 = 1.0 - s.x2 / 10.0;
        QVERIFY(std::abs(ellipse(1.2, x2)) < 1e-8);
        QVERIFY(near(x2, (0.8 - std::sqrt(0.48)) / 2.0, 1e-9));
    }

    void controlsInsideTheSpanAreNotCorrected() {
        SpanControls s{0, 0, 9, 3, 1, 4, 10, 5};
        const SpanControls before = s;
        makeBezierMonotonic(s);
        QCOMPARE(s.x1, before.x1);
        QCOMPARE(s.x2, before.x2);
        QCOMPARE(s.y1, before.y1);
        QCOMPARE(s.y2, before.y2);
    }

    void thirdsMakeWeightedEqualToHermite() {
        // With every tangent x the adjacent span length, both inner controls sit at the thirds,
        // x(u) is linear and the weighted Bezier is the same cubic as the Hermite.
        std::mt19937 rng(4242);
        const auto points = randomPoints(rng, 20);
        for (const TangentType type : {TangentType::Auto, TangentType::Spline}) {
            const Curve plain = curveThrough(points, type, false);
            const Curve weighted = curveThrough(points, type, true);
            for (int j = 0; j <= 2000; ++j) {
                const double f = points.front().first +
                                 (points.back().first - points.front().first) * j / 2000.0;
                QVERIFY(near(evaluateCurve(plain, f), evaluateCurve(weighted, f), 1e-9));
            }
        }
    }

    void curvesAreContinuousAtKeys() {
        std::mt19937 rng(99);
        std::uniform_real_distribution<double> slope(-5.0, 5.0);
        for (int weighted = 0; weighted < 2; ++weighted) {
            Curve c = curveThrough(randomPoints(rng, 10), TangentType::Auto, weighted);
            for (std::size_t i = 0; i < c.size(); i += 2) {
                QVERIFY(c.setInTangent(i, 4.0, slope(rng) * 4.0));
                QVERIFY(c.setOutTangent(i, 7.0, slope(rng) * 7.0));
            }
            for (const Key &k : c.keys()) {
                QCOMPARE(evaluateCurve(c, k.frame), k.value);
                QVERIFY(near(evaluateCurve(c, k.frame - 1e-8), k.value, 1e-4));
                QVERIFY(near(evaluateCurve(c, k.frame + 1e-8), k.value, 1e-4));
            }
        }
    }

    void weightedLengthChangesTheShapeHermiteIgnoresIt() {
        // The same slopes with longer tangents: Hermite is unchanged, the Bezier is not.
        Curve c = curveThrough({{0, 0}, {10, 10}}, TangentType::Auto);
        c.setOutTangent(0, 3.0, 0.0);
        c.setInTangent(1, 3.0, 0.0);
        const double shortPlain = evaluateCurve(c, 2.0);
        c.setOutTangent(0, 9.0, 0.0);
        c.setInTangent(1, 9.0, 0.0);
        QVERIFY(near(evaluateCurve(c, 2.0), shortPlain, 1e-15));
        c.setWeighted(true);
        const double longWeighted = evaluateCurve(c, 2.0);
        c.setOutTangent(0, 3.0, 0.0);
        c.setInTangent(1, 3.0, 0.0);
        QVERIFY(evaluateCurve(c, 2.0) > longWeighted + 0.1); // longer flat handle holds lower
    }
};

QTEST_APPLESS_MAIN(AnimBezierTest)
#include "test_anim_bezier.moc"
