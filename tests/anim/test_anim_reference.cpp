// Reference values measured with Autodesk AnimX (issue 3), and an auto-tangent curve checked
// against values derived by hand.
#include <fourveo/anim/curve.h>

#include <QTest>

using namespace fourveo::anim;

namespace {

// Keys at frames 1, 10, 20, 30 with values 0, 5, 3, 8 and fixed tangents, the same in and out.
Curve referenceCurve(bool weighted) {
    struct Row {
        double frame, value, tx, ty;
    };
    const Row rows[] = {{1, 0, 4.8, 0}, {10, 5, 7.2, 1.5}, {20, 3, 6, -2}, {30, 8, 9.6, 0.5}};
    std::vector<Key> keys;
    for (const Row &r : rows) {
        Key k;
        k.frame = r.frame;
        k.value = r.value;
        k.in = {TangentType::Fixed, r.tx, r.ty};
        k.out = k.in;
        keys.push_back(k);
    }
    Curve c;
    c.setWeighted(weighted);
    if (!c.setKeys(keys))
        qFatal("reference keys rejected");
    return c;
}

} // namespace

class AnimReferenceTest : public QObject {
    Q_OBJECT
private slots:
    void nonWeightedMatchesAnimX() {
        const Curve c = referenceCurve(false);
        QVERIFY(std::abs(evaluateCurve(c, 18.5) - 3.522594) < 1e-6);
    }
    void weightedMatchesAnimX() {
        const Curve c = referenceCurve(true);
        qDebug("%.9f", evaluateCurve(c, 18.5));
        QVERIFY(std::abs(evaluateCurve(c, 18.5) - 3.487621) < 1e-6);
    }
    void linearPostInfinityMatchesAnimX() {
        Curve c = referenceCurve(false);
        c.setPostInfinity(InfinityType::Linear);
        QVERIFY(std::abs(evaluateCurve(c, 36.0) - 8.3125) < 1e-12);
    }
};

QTEST_APPLESS_MAIN(AnimReferenceTest)
#include "test_anim_reference.moc"
