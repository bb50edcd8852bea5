// Pins M = T·R·H·S (scale, then shear, rotate, translate), the shear layout, and that
// decomposeTransform() and inverseAffine() undo composeTransform().
#include "math_test_util.h"

#include <fourveo/math/transform.h>

#include <Eigen/LU>
#include <QTest>

using namespace fourveo;
using fourveo::test::maxAbsDiff;

namespace {

test::Random &rng() {
    static test::Random r(31);
    return r;
}

TransformComponents randomComponents(bool canonicalAngles) {
    TransformComponents c;
    c.translate = rng().vec4(10.0);
    c.rotate = rng().angles();
    if (canonicalAngles) {
        // The ranges where the angle extraction is unique: xz, xw, yw within ±π/2.
        for (int k : {1, 2, 4})
            c.rotate[k] = rng().uniform(-0.49 * kPi, 0.49 * kPi);
    }
    for (double &h : c.shear)
        h = rng().uniform(-2.0, 2.0);
    for (int i = 0; i < 4; ++i)
        c.scale[i] = rng().uniform(0.1, 5.0);
    return c;
}

void verifySameComponents(const TransformComponents &a, const TransformComponents &b, double tol) {
    QVERIFY(maxAbsDiff(a.translate, b.translate) < tol);
    QVERIFY(maxAbsDiff(a.scale, b.scale) < tol);
    for (int k = 0; k < kPlaneCount; ++k) {
        QVERIFY2(std::abs(a.rotate[k] - b.rotate[k]) < tol, planeName(static_cast<Plane>(k)));
        QVERIFY2(std::abs(a.shear[k] - b.shear[k]) < tol, planeName(static_cast<Plane>(k)));
    }
}

} // namespace

class TestMathTransform : public QObject {
    Q_OBJECT
private slots:
    void shearMatrix_isUnitUpperTriangularWithDocumentedLayout() {
        const ShearCoefficients h{2, 3, 5, 7, 11, 13}; // hxy hxz hxw hyz hyw hzw
        Mat4 expected;
        expected << 1, 2, 3, 5, //
            0, 1, 7, 11,        //
            0, 0, 1, 13,        //
            0, 0, 0, 1;
        QVERIFY(shearMatrix(h) == expected);
    }

    void shearMatrix_appliesDocumentedFormula() {
        const ShearCoefficients h{0.5, -1.0, 2.0, 0.25, -0.75, 3.0};
        const Vec4 p(1.5, -2.0, 0.5, 4.0);
        const Vec4 expected(p.x() + h[0] * p.y() + h[1] * p.z() + h[2] * p.w(),
                            p.y() + h[3] * p.z() + h[4] * p.w(), p.z() + h[5] * p.w(), p.w());
        QVERIFY(maxAbsDiff(shearMatrix(h) * p, expected) < 1e-15);
    }

    void composeTransform_scalesThenShearsThenRotatesThenTranslates() {
        // scale x by 2, shear hxy = 1, rotate xy by 90°, translate x by 10:
        // e_y → (0,1) → shear (1,1) → rotate (−1,1) → (9,1); e_x → (2,0) → (2,0) → (0,2) → (10,2).
        TransformComponents c;
        c.scale = Vec4(2, 1, 1, 1);
        c.shear[static_cast<int>(Plane::XY)] = 1.0;
        c.rotate[static_cast<int>(Plane::XY)] = kPi / 2;
        c.translate = Vec4(10, 0, 0, 0);
        const Mat5 m = composeTransform(c);
        QVERIFY(maxAbsDiff(transformPoint(m, Vec4(0, 1, 0, 0)), Vec4(9, 1, 0, 0)) < 1e-14);
        QVERIFY(maxAbsDiff(transformPoint(m, Vec4(1, 0, 0, 0)), Vec4(10, 2, 0, 0)) < 1e-14);
        // Directions ignore the translation.
        QVERIFY(maxAbsDiff(transformVector(m, Vec4(1, 0, 0, 0)), Vec4(0, 2, 0, 0)) < 1e-14);
    }

    void composeTransform_matchesStepByStepOnRandomPoints() {
        for (int i = 0; i < 500; ++i) {
            const TransformComponents c = randomComponents(false);
            const Vec4 p = rng().vec4(3.0);
            const Vec4 scaled = c.scale.cwiseProduct(p);
            const Vec4 sheared = shearMatrix(c.shear) * scaled;
            const Vec4 rotated = rotationMatrix(c.rotate) * sheared;
            const Vec4 expected = rotated + c.translate;
            QVERIFY(maxAbsDiff(transformPoint(composeTransform(c), p), expected) < 1e-12);
            const Mat5 m = composeTransform(c);
            QVERIFY(m.row(4) == Mat5::Identity().row(4));
        }
    }

    void decomposeTransform_roundTripsRandomComponents() {
        for (int i = 0; i < 2000; ++i) {
            const TransformComponents c = randomComponents(true);
            TransformComponents back;
            QVERIFY(decomposeTransform(composeTransform(c), back));
            verifySameComponents(back, c, 1e-9);
        }
    }

    void decomposeTransform_roundTripsNegativeScaleX() {
        for (int i = 0; i < 2000; ++i) {
            TransformComponents c = randomComponents(true);
            c.scale.x() = -c.scale.x();
            TransformComponents back;
            QVERIFY(decomposeTransform(composeTransform(c), back));
            verifySameComponents(back, c, 1e-9);
        }
    }

    void decomposeTransform_recomposesMirroringMatrices() {
        // Any pattern of negative scales: the components differ (a pair of flips is a rotation),
        // but they rebuild the same matrix, and a mirroring matrix comes back with scale x < 0.
        for (int i = 0; i < 2000; ++i) {
            TransformComponents c = randomComponents(false);
            for (int k = 0; k < 4; ++k) {
                if (rng().integer(0, 1) == 1)
                    c.scale[k] = -c.scale[k];
            }
            const Mat5 m = composeTransform(c);
            TransformComponents back;
            QVERIFY(decomposeTransform(m, back));
            QVERIFY(maxAbsDiff(composeTransform(back), m) < 1e-9);
            const bool mirrored = m.topLeftCorner<4, 4>().determinant() < 0;
            QCOMPARE(back.scale.x() < 0, mirrored);
            QVERIFY(back.scale.tail<3>().minCoeff() > 0);
        }
    }

    void decomposeTransform_acceptsTinyUniformScale() {
        TransformComponents c = randomComponents(true);
        c.scale = Vec4::Constant(1e-80);
        TransformComponents back;
        QVERIFY(decomposeTransform(composeTransform(c), back));
        QVERIFY(std::abs(back.scale.x() / 1e-80 - 1.0) < 1e-9);
    }

    void decomposeTransform_rejectsSingularAndNonAffineMatrices() {
        TransformComponents out;
        TransformComponents c = randomComponents(true);
        c.scale.z() = 0.0;
        QVERIFY(!decomposeTransform(composeTransform(c), out));
        QVERIFY(!decomposeTransform(Mat5::Zero(), out));

        Mat5 projective = Mat5::Identity();
        projective(4, 3) = 0.5;
        QVERIFY(!decomposeTransform(projective, out));

        Mat5 notFinite = Mat5::Identity();
        notFinite(1, 2) = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(!decomposeTransform(notFinite, out));
    }

    void inverseAffine_undoesRandomTransforms() {
        for (int i = 0; i < 1000; ++i) {
            const Mat5 m = composeTransform(randomComponents(false));
            QVERIFY(maxAbsDiff(inverseAffine(m) * m, Mat5::Identity()) < 1e-9);
            const Vec4 p = rng().vec4(5.0);
            QVERIFY(maxAbsDiff(transformPoint(inverseAffine(m), transformPoint(m, p)), p) < 1e-9);
        }
    }

    void translationAndScaleMatrices_actOnPoints() {
        const Vec4 p(1, 2, 3, 4);
        QVERIFY(transformPoint(translationMatrix(Vec4(1, -1, 2, -2)), p) == Vec4(2, 1, 5, 2));
        QVERIFY(transformPoint(scaleMatrix(Vec4(2, 3, -1, 0.5)), p) == Vec4(2, 6, -3, 2));
        const Mat5 a = affineFromLinear(2.0 * Mat4::Identity(), Vec4(0, 0, 0, 1));
        QVERIFY(transformPoint(a, p) == Vec4(2, 4, 6, 9));
    }
};

QTEST_APPLESS_MAIN(TestMathTransform)
#include "test_math_transform.moc"
