// Every tangent type: the vectors it produces and the shape of the spans it makes, and that
// auto/spline tangents follow an edited neighbour while fixed ones keep their vectors.
#include "anim_test_util.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/segment.h>
#include <fourveo/anim/tangents.h>

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace fourveo::anim;
using fourveo::anim::test::curveThrough;
using fourveo::anim::test::near;
using fourveo::anim::test::randomPoints;

namespace {

double slope(const Tangent &t) {
    return t.y / t.x;
}

} // namespace

class AnimTangentsTest : public QObject {
    Q_OBJECT
private slots:
    void unifiedTangentsTakeTheMeanAngleAndKeepTheirLengths() {
        Key key;
        key.in = {TangentType::Fixed, 3.0, 3.0};  // 45°, length 3√2
        key.out = {TangentType::Fixed, 4.0, 0.0}; // 0°, length 4
        Tangent in, out;
        QVERIFY(unifiedTangents(key, in, out));
        const double angle = std::numbers::pi / 8; // 22.5°
        QVERIFY(near(std::atan2(in.y, in.x), angle, 1e-12));
        QVERIFY(near(std::atan2(out.y, out.x), angle, 1e-12));
        QVERIFY(near(std::hypot(in.x, in.y), 3.0 * std::sqrt(2.0), 1e-12));
        QVERIFY(near(std::hypot(out.x, out.y), 4.0, 1e-12));
        QCOMPARE(in.type, TangentType::Fixed);
        // Already one direction, or a vertical tangent: nothing to do.
        key.in = {TangentType::Auto, 2.0, 1.0};
        key.out = {TangentType::Auto, 6.0, 3.0};
        QVERIFY(!unifiedTangents(key, in, out));
        key.in = {TangentType::Fixed, 0.0, 1.0};
        QVERIFY(!unifiedTangents(key, in, out));
    }

    void aFollowingTangentTakesTheDraggedDirectionWithItsOwnLength() {
        const Tangent other =
            followingTangent({TangentType::Fixed, 1.0, 1.0}, {TangentType::Auto, 5.0, 0.0});
        QVERIFY(near(other.y / other.x, 1.0, 1e-12));
        QVERIFY(near(std::hypot(other.x, other.y), 5.0, 1e-12));
        QCOMPARE(other.type, TangentType::Fixed);
    }

    void autoNeverOvershootsOnRandomKeys() {
        std::mt19937 rng(12345);
        for (int weighted = 0; weighted < 2; ++weighted) {
            for (int trial = 0; trial < 50; ++trial) {
                const Curve c = curveThrough(randomPoints(rng, 12), TangentType::Auto, weighted);
                for (std::size_t i = 0; i + 1 < c.size(); ++i) {
                    const Key &a = c.key(i);
                    const Key &b = c.key(i + 1);
                    const double lo = std::min(a.value, b.value) - 1e-9;
                    const double hi = std::max(a.value, b.value) + 1e-9;
                    for (int j = 0; j <= 200; ++j) {
                        const double f = a.frame + (b.frame - a.frame) * j / 200.0;
                        const double v = evaluateCurve(c, f);
                        if (v < lo || v > hi)
                            QFAIL(qPrintable(
                                QString("span %1 frame %2 value %3").arg(i).arg(f).arg(v)));
                    }
                }
            }
        }
    }

    void autoIsFlatAtLocalExtremesAndEnds() {
        const Curve c =
            curveThrough({{0, 1}, {5, 8}, {9, -3}, {20, 2}, {25, 2}, {30, 7}}, TangentType::Auto);
        QCOMPARE(c.key(0).out.y, 0.0); // end
        QCOMPARE(c.key(1).in.y, 0.0);  // maximum
        QCOMPARE(c.key(1).out.y, 0.0);
        QCOMPARE(c.key(2).in.y, 0.0); // minimum
        QCOMPARE(c.key(2).out.y, 0.0);
        QCOMPARE(c.key(3).out.y, 0.0); // plateau (equal neighbour)
        QCOMPARE(c.key(4).in.y, 0.0);  // plateau
        QCOMPARE(c.key(5).in.y, 0.0);  // end
        // The curve is flat at the maximum: a symmetric difference quotient vanishes.
        const double h = 1e-4;
        QVERIFY(std::abs(evaluateCurve(c, 5 + h) - evaluateCurve(c, 5 - h)) / (2 * h) < 1e-3);
        QVERIFY(evaluateCurve(c, 5 + h) < 8.0 && evaluateCurve(c, 5 - h) < 8.0);
    }

    void autoIsFlatWhenDescendingIntoAPlateau() {
        // The one corner where AnimX's sign test yields a sloped (overshooting) tangent.
        const Curve c = curveThrough({{0, 10}, {10, 0}, {20, 0}}, TangentType::Auto);
        QCOMPARE(c.key(1).out.y, 0.0);
        for (int j = 1; j < 100; ++j)
            QVERIFY(evaluateCurve(c, 10 + j * 0.1) >= 0.0);
    }

    void autoAndSplineTangentXIsTheAdjacentSpanLength() {
        for (const TangentType type :
             {TangentType::Auto, TangentType::Spline, TangentType::Flat, TangentType::Linear}) {
            const Curve c = curveThrough({{0, 0}, {4, 3}, {10, 5}}, type);
            QCOMPARE(c.key(0).in.x, 4.0); // end key copies the other side
            QCOMPARE(c.key(0).out.x, 4.0);
            QCOMPARE(c.key(1).in.x, 4.0);
            QCOMPARE(c.key(1).out.x, 6.0);
            QCOMPARE(c.key(2).in.x, 6.0);
            QCOMPARE(c.key(2).out.x, 6.0);
        }
    }

    void weightedAutoPutsControlPointsAtThirds() {
        const Curve c = curveThrough({{0, 0}, {4, 3}, {10, 5}}, TangentType::Auto, true);
        const SpanControls s = spanControls(c.key(0), c.key(1));
        QVERIFY(near(s.x1, 4.0 / 3.0, 1e-15));
        QVERIFY(near(s.x2, 8.0 / 3.0, 1e-15));
    }

    void splineSlopeIsTheNeighbourChordAndTheEndChordAtEnds() {
        const Curve c = curveThrough({{0, 0}, {4, 3}, {10, 5}}, TangentType::Spline);
        QVERIFY(near(slope(c.key(1).in), 5.0 / 10.0, 1e-15));
        QVERIFY(near(slope(c.key(1).out), 5.0 / 10.0, 1e-15));
        QVERIFY(near(slope(c.key(0).out), 3.0 / 4.0, 1e-15));
        QVERIFY(near(slope(c.key(0).in), 3.0 / 4.0, 1e-15));
        QVERIFY(near(slope(c.key(2).in), 2.0 / 6.0, 1e-15));
        // Unlike auto, spline overshoots at an extreme: at key 1 of (0,0) (4,3) (10,-5) it is not
        // flat, so the first span rises above 3 just before it.
        const Curve d = curveThrough({{0, 0}, {4, 3}, {10, -5}}, TangentType::Spline);
        QVERIFY(near(slope(d.key(1).out), -0.5, 1e-15));
        QVERIFY(evaluateCurve(d, 3.8) > 3.05);
    }

    void linearSpansAreExactlyLinear() {
        for (int weighted = 0; weighted < 2; ++weighted) {
            const Curve c =
                curveThrough({{0, 0}, {4, 3}, {10, -5}, {11, 40}}, TangentType::Linear, weighted);
            for (std::size_t i = 0; i + 1 < c.size(); ++i) {
                const Key &a = c.key(i);
                const Key &b = c.key(i + 1);
                QCOMPARE(spanMethod(a, b), SpanMethod::Linear);
                for (int j = 0; j <= 50; ++j) {
                    const double s = j / 50.0;
                    const double f = a.frame + s * (b.frame - a.frame);
                    QVERIFY(near(evaluateCurve(c, f), a.value + s * (b.value - a.value), 1e-12));
                }
            }
            // The vectors point at the neighbours (at the ends, along the end chord).
            QVERIFY(near(slope(c.key(1).in), 3.0 / 4.0, 1e-15));
            QVERIFY(near(slope(c.key(1).out), -8.0 / 6.0, 1e-15));
            QVERIFY(near(slope(c.key(0).in), 3.0 / 4.0, 1e-15));
            QVERIFY(near(slope(c.key(3).out), 45.0, 1e-13));
        }
    }

    void linearOnOneSideOnlyBendsTheSpan() {
        Curve c = curveThrough({{0, 0}, {10, 10}, {20, 0}}, TangentType::Linear);
        c.setTangentTypes(1, TangentType::Flat, TangentType::Flat);
        QCOMPARE(spanMethod(c.key(0), c.key(1)), SpanMethod::Curve);
        // Hermite with m0 = 1 (the chord), m1 = 0: f(5) = .5·10 + 10·.125·1 = 6.25.
        QVERIFY(near(evaluateCurve(c, 5.0), 6.25, 1e-12));
    }

    void flatHasZeroDerivativeAtKeys() {
        for (int weighted = 0; weighted < 2; ++weighted) {
            const Curve c =
                curveThrough({{0, 0}, {4, 3}, {10, 5}, {12, -2}}, TangentType::Flat, weighted);
            for (const Key &k : c.keys()) {
                QCOMPARE(k.in.y, 0.0);
                QCOMPARE(k.out.y, 0.0);
            }
            const double h = 1e-5;
            for (std::size_t i = 1; i + 1 < c.size(); ++i) {
                const double t = c.key(i).frame;
                const double v = c.key(i).value;
                QVERIFY(std::abs(evaluateCurve(c, t + h) - v) / h < 1e-3);
                QVERIFY(std::abs(evaluateCurve(c, t - h) - v) / h < 1e-3);
            }
        }
    }

    void steppedHoldsAndSteppedNextJumps() {
        Curve c = curveThrough({{0, 1}, {10, 4}, {20, -2}}, TangentType::Stepped);
        for (const double f : {0.0, 0.001, 5.0, 9.999})
            QCOMPARE(evaluateCurve(c, f), 1.0);
        QCOMPARE(evaluateCurve(c, 10.0), 4.0);
        QCOMPARE(evaluateCurve(c, 19.5), 4.0);
        QCOMPARE(evaluateCurve(c, 20.0), -2.0);

        c = curveThrough({{0, 1}, {10, 4}, {20, -2}}, TangentType::SteppedNext);
        QCOMPARE(evaluateCurve(c, 0.0), 1.0);
        for (const double f : {0.001, 5.0, 9.999, 10.0})
            QCOMPARE(evaluateCurve(c, f), 4.0);
        QCOMPARE(evaluateCurve(c, 10.001), -2.0);
        QCOMPARE(evaluateCurve(c, 20.0), -2.0);
    }

    void stepIsDecidedByTheOutTangentOfTheSpanStart() {
        Curve c = curveThrough({{0, 1}, {10, 4}}, TangentType::Auto);
        c.setTangentTypes(1, TangentType::Stepped, TangentType::Auto); // an in side: no effect
        QVERIFY(evaluateCurve(c, 5.0) > 1.0 && evaluateCurve(c, 5.0) < 4.0);
        c.setTangentTypes(0, TangentType::Auto, TangentType::Stepped);
        QCOMPARE(evaluateCurve(c, 5.0), 1.0);
    }

    void autoAndSplineFollowAMovedNeighbourFixedDoNot() {
        Curve c = curveThrough({{0, 0}, {10, 4}, {20, 10}, {30, 12}}, TangentType::Auto);
        c.setTangentTypes(2, TangentType::Spline, TangentType::Spline);
        c.setTangentTypes(3, TangentType::Fixed, TangentType::Fixed);
        QVERIFY(c.setInTangent(3, 5.0, 1.0));
        QVERIFY(near(slope(c.key(1).out), 0.5, 1e-15));
        QVERIFY(near(slope(c.key(2).out), 8.0 / 20.0, 1e-15));

        // Move key 0 up to 2 and key 3 to (40, 20): key 1 auto: target (10−2)/20 = .4,
        // prev3 = 3·2/10 = .6, next3 = 1.8 → .4. Key 2 spline: (20 − 4)/30.
        QVERIFY(c.moveKey(0, 0, 2).has_value());
        QVERIFY(c.moveKey(3, 40, 20).has_value());
        QVERIFY(near(slope(c.key(1).out), 0.4, 1e-15));
        QVERIFY(near(slope(c.key(1).in), 0.4, 1e-15));
        QVERIFY(near(slope(c.key(2).in), 16.0 / 30.0, 1e-15));
        QCOMPARE(c.key(2).in.x, 10.0);
        QCOMPARE(c.key(2).out.x, 20.0); // the span to key 3 grew
        QCOMPARE(c.key(3).in.x, 5.0);   // fixed: unchanged
        QCOMPARE(c.key(3).in.y, 1.0);

        // Inserting a key between updates both neighbours; removing it restores them.
        const double before = slope(c.key(1).out);
        QVERIFY(c.setKey(15, 9).has_value());
        QVERIFY(!near(slope(c.key(1).out), before, 1e-6));
        QVERIFY(c.removeKey(2));
        QVERIFY(near(slope(c.key(1).out), before, 1e-15));
    }

    void settingAVectorMakesItFixedAndRejectsBadInput() {
        Curve c = curveThrough({{0, 0}, {10, 4}, {20, 10}}, TangentType::Auto);
        QVERIFY(c.setOutTangent(1, 3.0, -1.0));
        QCOMPARE(c.key(1).out.type, TangentType::Fixed);
        QCOMPARE(c.key(1).in.type, TangentType::Auto);
        QVERIFY(!c.setOutTangent(1, -1.0, 0.0)); // backwards in time
        QVERIFY(!c.setOutTangent(1, std::nan(""), 0.0));
        QVERIFY(!c.setOutTangent(7, 1.0, 0.0));
        QCOMPARE(c.key(1).out.x, 3.0);
        QCOMPARE(c.key(1).out.y, -1.0);
        QVERIFY(!c.moveKey(0, 10, 1).has_value()); // onto another key
        QVERIFY(!c.setKey(std::numeric_limits<double>::infinity(), 1.0).has_value());
        QCOMPARE(c.size(), std::size_t(3));
        QCOMPARE(c.key(0).frame, 0.0);
    }

    void setKeysSortsAndReportsDuplicates() {
        Curve c;
        std::vector<Key> keys(3);
        keys[0].frame = 5;
        keys[1].frame = 1;
        keys[2].frame = 3;
        QVERIFY(c.setKeys(keys));
        QCOMPARE(c.key(0).frame, 1.0);
        QCOMPARE(c.key(2).frame, 5.0);
        keys[2].frame = 5;
        std::string error;
        QVERIFY(!c.setKeys(keys, &error));
        QVERIFY(error.find("frame 5") != std::string::npos);
        QCOMPARE(c.key(1).frame, 3.0); // unchanged
    }

    void setKeyOnAnExistingFrameKeepsItsTypes() {
        Curve c = curveThrough({{0, 0}, {10, 4}}, TangentType::Linear);
        const auto index = c.setKey(10, 7, TangentType::Flat, TangentType::Flat);
        QCOMPARE(index.value(), std::size_t(1));
        QCOMPARE(c.size(), std::size_t(2));
        QCOMPARE(c.key(1).value, 7.0);
        QCOMPARE(c.key(1).in.type, TangentType::Linear);
    }

    void snapRoundsToWholeFrames() {
        QCOMPARE(snapToFrame(3.4), 3.0);
        QCOMPARE(snapToFrame(3.5), 4.0);
        QCOMPARE(snapToFrame(-2.5), -3.0);
        QCOMPARE(snapToFrame(-2.2), -2.0);
    }

    void typeNamesRoundTrip() {
        for (int i = 0; i <= static_cast<int>(TangentType::Fixed); ++i) {
            const auto t = static_cast<TangentType>(i);
            QCOMPARE(tangentTypeFromName(tangentTypeName(t)).value(), t);
        }
        for (int i = 0; i <= static_cast<int>(InfinityType::Oscillate); ++i) {
            const auto t = static_cast<InfinityType>(i);
            QCOMPARE(infinityTypeFromName(infinityTypeName(t)).value(), t);
        }
        QVERIFY(!tangentTypeFromName("clamped").has_value());
        QCOMPARE(tangentTypeName(TangentType::SteppedNext), std::string_view("stepped-next"));
    }
};

QTEST_APPLESS_MAIN(AnimTangentsTest)
#include "test_anim_tangents.moc"
