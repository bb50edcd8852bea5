// Pre and post infinity against values derived by hand, near the keyed range and ±1000 frames
// away.
#include "anim_test_util.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/infinity.h>

#include <QTest>

using namespace fourveo::anim;
using fourveo::anim::test::curveThrough;
using fourveo::anim::test::near;

namespace {

// A curve with an uneven shape: keys at 10, 14, 23 (range 13, so ±1000 is not a key).
Curve shapedCurve(InfinityType pre, InfinityType post, bool weighted = false) {
    Curve c = curveThrough({{10, 2}, {14, 5}, {17, 4.5}, {23, 3}}, TangentType::Auto, weighted);
    c.setPreInfinity(pre);
    c.setPostInfinity(post);
    return c;
}

// Whole ranges from `first` (floor), and the phase in [0, range).
struct Phase {
    double cycles;
    double phase;
};
Phase phaseOf(double frame, double first, double range) {
    const double k = std::floor((frame - first) / range);
    return {k, frame - first - k * range};
}

const double kFrames[] = {-1000.0, -777.7, -40.0, -3.5, 9.5, 24.0, 30.0, 41.5, 999.3, 1000.0};

} // namespace

class AnimInfinityTest : public QObject {
    Q_OBJECT
private slots:
    void constantHoldsTheEndValues() {
        const Curve c = shapedCurve(InfinityType::Constant, InfinityType::Constant);
        QCOMPARE(evaluateCurve(c, -1000.0), 2.0);
        QCOMPARE(evaluateCurve(c, 9.0), 2.0);
        QCOMPARE(evaluateCurve(c, 24.0), 3.0);
        QCOMPARE(evaluateCurve(c, 1000.0), 3.0);
    }

    void cycleRepeatsWithThePeriodOfTheRange() {
        for (int weighted = 0; weighted < 2; ++weighted) {
            const Curve c = shapedCurve(InfinityType::Cycle, InfinityType::Cycle, weighted);
            const Curve inside =
                shapedCurve(InfinityType::Constant, InfinityType::Constant, weighted);
            for (const double f : kFrames) {
                const Phase p = phaseOf(f, 10.0, 13.0);
                QVERIFY2(near(evaluateCurve(c, f), evaluateCurve(inside, 10.0 + p.phase), 1e-9),
                         qPrintable(QString::number(f)));
            }
        }
        // By hand: 13 frames after 24 is 24 again, i.e. 11 into the range (frame 21).
        const Curve c = shapedCurve(InfinityType::Cycle, InfinityType::Cycle);
        QVERIFY(near(evaluateCurve(c, 37.0), evaluateCurve(c, 24.0), 1e-12));
        QVERIFY(near(evaluateCurve(c, 24.0), evaluateCurve(c, 11.0), 1e-12));
        QVERIFY(near(evaluateCurve(c, 9.0), evaluateCurve(c, 22.0), 1e-12));
    }

    void cycleWithOffsetAddsTheValueChangePerCycle() {
        const Curve c = shapedCurve(InfinityType::CycleWithOffset, InfinityType::CycleWithOffset);
        const Curve inside = shapedCurve(InfinityType::Constant, InfinityType::Constant);
        const double change = 3.0 - 2.0;
        for (const double f : kFrames) {
            const Phase p = phaseOf(f, 10.0, 13.0);
            QVERIFY2(near(evaluateCurve(c, f),
                          evaluateCurve(inside, 10.0 + p.phase) + p.cycles * change, 1e-9),
                     qPrintable(QString::number(f)));
        }
        // Continuous at the range ends: the offset makes last and first meet.
        QVERIFY(near(evaluateCurve(c, 23.0 + 1e-9), 3.0, 1e-6));
        QVERIFY(near(evaluateCurve(c, 10.0 - 1e-9), 2.0, 1e-6));
        QVERIFY(near(evaluateCurve(c, 36.0), 4.0, 1e-12)); // 23 + 13: last + 1 change
    }

    void oscillateMirrorsEveryOtherCycle() {
        const Curve c = shapedCurve(InfinityType::Oscillate, InfinityType::Oscillate);
        const Curve inside = shapedCurve(InfinityType::Constant, InfinityType::Constant);
        for (const double f : kFrames) {
            const Phase p = phaseOf(f, 10.0, 13.0);
            const bool mirrored = std::fmod(std::abs(p.cycles), 2.0) == 1.0;
            const double folded = mirrored ? 23.0 - p.phase : 10.0 + p.phase;
            QVERIFY2(near(evaluateCurve(c, f), evaluateCurve(inside, folded), 1e-9),
                     qPrintable(QString::number(f)));
        }
        // By hand: mirrored about the end keys right outside them.
        QVERIFY(near(evaluateCurve(c, 25.0), evaluateCurve(c, 21.0), 1e-12));
        QVERIFY(near(evaluateCurve(c, 8.0), evaluateCurve(c, 12.0), 1e-12));
        QVERIFY(near(evaluateCurve(c, 38.0), evaluateCurve(c, 12.0), 1e-12)); // forwards again
    }

    void linearCurveGivesHandValuesInEveryMode() {
        // Keys (0, 0) and (10, 10) with linear tangents: f(t) = t inside.
        Curve c = curveThrough({{0, 0}, {10, 10}}, TangentType::Linear);
        c.setPreInfinity(InfinityType::Linear);
        c.setPostInfinity(InfinityType::Linear);
        for (const double f : {-1000.0, -3.5, 12.0, 1000.0})
            QVERIFY(near(evaluateCurve(c, f), f, 1e-9));

        c.setPreInfinity(InfinityType::CycleWithOffset);
        c.setPostInfinity(InfinityType::CycleWithOffset);
        for (const double f : {-1000.0, -1003.0, -3.5, 12.0, 997.0, 1000.0})
            QVERIFY2(near(evaluateCurve(c, f), f, 1e-9), qPrintable(QString::number(f)));

        // Oscillate: the triangle wave 10 − |(t mod 20) − 10|.
        c.setPreInfinity(InfinityType::Oscillate);
        c.setPostInfinity(InfinityType::Oscillate);
        const std::pair<double, double> tri[] = {{15, 5},    {25, 5},    {-3, 3},
                                                 {-13, 7},   {1000, 0},  {1005, 5},
                                                 {-1003, 3}, {-1000, 0}, {-1010, 10}};
        for (const auto &[f, v] : tri)
            QVERIFY2(near(evaluateCurve(c, f), v, 1e-9), qPrintable(QString::number(f)));

        // Cycle: a sawtooth t mod 10, which takes the first key's value at whole periods after
        // the curve and the last key's value at whole periods before it (Maya's convention).
        c.setPreInfinity(InfinityType::Cycle);
        c.setPostInfinity(InfinityType::Cycle);
        const std::pair<double, double> saw[] = {{12, 2},   {-3, 7}, {1003, 3},
                                                 {-997, 3}, {20, 0}, {-10, 10}};
        for (const auto &[f, v] : saw)
            QVERIFY2(near(evaluateCurve(c, f), v, 1e-9), qPrintable(QString::number(f)));
    }

    void linearInfinityFollowsTheEndTangents() {
        Curve c = curveThrough({{0, 1}, {10, 3}}, TangentType::Auto);
        c.setPreInfinity(InfinityType::Linear);
        c.setPostInfinity(InfinityType::Linear);
        // Auto end tangents are flat: linear infinity is constant.
        QCOMPARE(evaluateCurve(c, -1000.0), 1.0);
        QCOMPARE(evaluateCurve(c, 1000.0), 3.0);
        // Fixed tangents: pre = 1 − (0 − t)·(−2/4) (descending into the first key, so higher
        // before it), post = 3 + (t − 10)·(1.5/6).
        QVERIFY(c.setInTangent(0, 4.0, -2.0));
        QVERIFY(c.setOutTangent(1, 6.0, 1.5));
        QVERIFY(near(evaluateCurve(c, -1000.0), 501.0, 1e-9));
        QVERIFY(near(evaluateCurve(c, -2.0), 2.0, 1e-12));
        QVERIFY(near(evaluateCurve(c, 1000.0), 3.0 + 990.0 * 0.25, 1e-9));
        QVERIFY(near(evaluateCurve(c, 14.0), 4.0, 1e-12));
        // Pre and post are independent.
        c.setPostInfinity(InfinityType::Constant);
        QCOMPARE(evaluateCurve(c, 1000.0), 3.0);
        QVERIFY(near(evaluateCurve(c, -2.0), 2.0, 1e-12));
    }

    void oneKeyCurveHolds() {
        Curve c;
        c.setKey(5, 7);
        for (const InfinityType t :
             {InfinityType::Constant, InfinityType::Linear, InfinityType::Cycle,
              InfinityType::CycleWithOffset, InfinityType::Oscillate}) {
            c.setPreInfinity(t);
            c.setPostInfinity(t);
            QCOMPARE(evaluateCurve(c, -1000.0), 7.0);
            QCOMPARE(evaluateCurve(c, 1000.0), 7.0);
        }
        QCOMPARE(evaluateCurve(Curve(), 3.0), 0.0);
    }

    void mapInfinityFoldsIntoTheRange() {
        const InfinityMapping post =
            mapInfinity(InfinityType::CycleWithOffset, false, 0, 10, 1, 4, 1234.5);
        QVERIFY(near(post.frame, 4.5, 1e-9));
        QVERIFY(near(post.valueOffset, 123 * 3.0, 1e-9));
        const InfinityMapping pre =
            mapInfinity(InfinityType::CycleWithOffset, true, 0, 10, 1, 4, -1234.5);
        QVERIFY(near(pre.frame, 5.5, 1e-9));
        QVERIFY(near(pre.valueOffset, -124 * 3.0, 1e-9));
        const InfinityMapping osc = mapInfinity(InfinityType::Oscillate, false, 0, 10, 1, 4, 13);
        QVERIFY(near(osc.frame, 7.0, 1e-12));
    }

    void evaluationIsFiniteForNonFiniteFrames() {
        Curve c = shapedCurve(InfinityType::Cycle, InfinityType::Oscillate);
        QCOMPARE(evaluateCurve(c, std::nan("")), 2.0);
        QVERIFY(std::isfinite(evaluateCurve(c, std::numeric_limits<double>::infinity())));
        QVERIFY(std::isfinite(evaluateCurve(c, -std::numeric_limits<double>::infinity())));
    }
};

QTEST_APPLESS_MAIN(AnimInfinityTest)
#include "test_anim_infinity.moc"
