// Cross-sections of the generated shapes: watertight, outward, with the analytic 3D volume and
// area of the solid the hyperplane cuts out.
#include "trimesh_measure.h"

#include <fourveo/math/transform.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/shapes/shapes.h>

#include <QtTest>

#include <cmath>
#include <random>

using namespace fourveo;

namespace {

const double kDodecahedronVolume = (15.0 + 7.0 * std::sqrt(5.0)) / 4.0;         // per edge³
const double kDodecahedronArea = 3.0 * std::sqrt(25.0 + 10.0 * std::sqrt(5.0)); // per edge²

template <class Mesh>
test::TriMeshMeasure sliceAt(const Mesh &mesh, double w, const Mat5 &objectToView) {
    SliceOptions options;
    options.w = w;
    return test::measureTriMesh(slice(mesh, objectToView, options));
}

template <class Mesh>
test::TriMeshMeasure sliceAt(const Mesh &mesh, double w) {
    return sliceAt(mesh, w, Mat5::Identity());
}

// Watertight, outward, and the volume within `tolerance` (relative) of `volume`.
void verifySlice(const test::TriMeshMeasure &m, double volume, double tolerance = 1e-12) {
    QVERIFY2(m.watertight, m.summary().c_str());
    QVERIFY2(m.outward(), m.summary().c_str());
    QCOMPARE(m.invalidIndices, std::size_t(0));
    QCOMPARE(m.repeatedIndexTriangles, std::size_t(0));
    if (std::abs(m.volume - volume) > tolerance * volume)
        QFAIL(qPrintable(QStringLiteral("slice volume %1, expected %2 (%3)")
                             .arg(m.volume, 0, 'g', 17)
                             .arg(volume, 0, 'g', 17)
                             .arg(QString::fromStdString(m.summary()))));
}

// The 24-cell perm(±1, ±1, 0, 0) is {|x_i| ≤ 1, |x|₁ ≤ 2} (its 8 cells lie on x_i = ±1, its 16
// on ±x ± y ± z ± w = 2). At w = c with 0 ≤ c ≤ 1 the slice is the cube [−1, 1]³ with the corners
// beyond |x| + |y| + |z| = 2 − c cut off. In corner coordinates u = 1 − |x| (etc.) a cut corner
// is {u, v, w ∈ [0, 1], u + v + w < 1 + c}, of volume ((1 + c)³ − 3c³)/6 (the simplex of side
// 1 + c minus the three pieces beyond u, v or w = 1, each a simplex of side c). So
// V(c) = 8 − (8/6)((1 + c)³ − 3c³): 20/3 at c = 0 (the cuboctahedron), 4 at c = 0.5 and 4/3 at
// c = 1 (the octahedral cell).
double icositetrachoronSliceVolume(double c) {
    c = std::abs(c);
    return 8.0 - (8.0 / 6.0) * ((1.0 + c) * (1.0 + c) * (1.0 + c) - 3.0 * c * c * c);
}

double ballSliceVolume(double r, double h) {
    return 4.0 / 3.0 * kPi * std::pow(r * r - h * h, 1.5);
}

} // namespace

class TestShapesSlices : public QObject {
    Q_OBJECT
    // Unit hyperspheres by segment count, prepared once for the data-driven slices.
    std::vector<std::pair<int, PreparedMesh>> m_spheres;

private slots:
    void initTestCase() {
        for (int s : {4, 8, 12, 16})
            m_spheres.emplace_back(s, PreparedMesh(shapes::makeHypersphere(1.0, s)));
    }

    void hexadecachoronSliceIsAnOctahedron_data() {
        QTest::addColumn<double>("c");
        // c = 0: six vertices lie on the hyperplane; c = ±1: only a vertex does (no solid).
        for (double c : {0.0, 0.25, -0.25, 0.5, -0.7, 0.9})
            QTest::newRow(qPrintable(QString::number(c))) << c;
    }
    void hexadecachoronSliceIsAnOctahedron() {
        QFETCH(double, c);
        const test::TriMeshMeasure m = sliceAt(shapes::makeHexadecachoron(1.0), c);
        const double a = 1.0 - std::abs(c);
        verifySlice(m, 4.0 / 3.0 * a * a * a);
        // The octahedron |x| + |y| + |z| ≤ a: 8 equilateral faces of edge a√2.
        QVERIFY(std::abs(m.area - 4.0 * std::sqrt(3.0) * a * a) < 1e-12);
        QVERIFY((m.boundsMax - Vec3(a, a, a)).norm() < 1e-12);
    }
    void hexadecachoronSliceAtAVertexIsEmpty() {
        SliceOptions options;
        options.w = 1.0;
        QVERIFY(
            slice(shapes::makeHexadecachoron(1.0), Mat5::Identity(), options).triangles.empty());
    }
    void movingTheShapeEqualsMovingTheHyperplane() {
        const TetMesh4 mesh = shapes::makeHexadecachoron(2.0);
        const test::TriMeshMeasure moved =
            sliceAt(mesh, 0.0, translationMatrix(Vec4(0.3, -0.2, 0.1, -0.8)));
        verifySlice(moved, 4.0 / 3.0 * 1.2 * 1.2 * 1.2);
        QVERIFY((moved.boundsMax - Vec3(1.5, 1.0, 1.3)).norm() < 1e-12);
    }

    void icositetrachoronSliceAtZeroIsACuboctahedron() {
        const test::TriMeshMeasure m = sliceAt(shapes::makeIcositetrachoron(1.0), 0.0);
        verifySlice(m, 20.0 / 3.0);
        QCOMPARE(icositetrachoronSliceVolume(0.0), 20.0 / 3.0);
        // Cuboctahedron of edge √2: 6 squares and 8 equilateral triangles, area (6 + 2√3)·2.
        QVERIFY(std::abs(m.area - (6.0 + 2.0 * std::sqrt(3.0)) * 2.0) < 1e-12);
    }
    void icositetrachoronSliceVolumeMatchesTheDerivation_data() {
        QTest::addColumn<double>("c");
        for (double c : {0.5, -0.5, 0.2, 0.8, -0.95})
            QTest::newRow(qPrintable(QString::number(c))) << c;
    }
    void icositetrachoronSliceVolumeMatchesTheDerivation() {
        QFETCH(double, c);
        verifySlice(sliceAt(shapes::makeIcositetrachoron(1.0), c), icositetrachoronSliceVolume(c));
    }
    void icositetrachoronSliceAtHalfHasVolumeFour() {
        QCOMPARE(icositetrachoronSliceVolume(0.5), 4.0);
        // Scale 2 scales the 3D slice by 2³.
        verifySlice(sliceAt(shapes::makeIcositetrachoron(2.0), 1.0), 4.0 * 8.0);
    }

    void hypersphereSliceApproachesTheBallFromBelow_data() {
        QTest::addColumn<double>("h");
        for (double h : {0.0, 0.3, -0.5, 0.8})
            QTest::newRow(qPrintable(QString::number(h))) << h;
    }
    void hypersphereSliceApproachesTheBallFromBelow() {
        QFETCH(double, h);
        const double r = 1.0;
        const double exact = ballSliceVolume(r, h);
        double previousError = 1.0;
        for (const auto &[s, sphere] : m_spheres) {
            const test::TriMeshMeasure m = sliceAt(sphere, h);
            QVERIFY2(m.outward(), m.summary().c_str());
            const double error = (exact - m.volume) / exact;
            QVERIFY2(error > 0.0, qPrintable(QString::number(s)));
            QVERIFY2(error < previousError, qPrintable(QString::number(s)));
            previousError = error;
        }
        // Measured at 16 segments: 0.42% at h = 0, 0.74% at h = 0.5, 1.6% at h = 0.8 (the
        // relative error grows as the slice shrinks towards the pole).
        QVERIFY(previousError < 0.02);
        if (std::abs(h) <= 0.5)
            QVERIFY(previousError < 0.01);
    }
    void rotatedHypersphereSlicesLikeTheBall() {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> angle(-kPi, kPi);
        const PreparedMesh mesh(shapes::makeHypersphere(2.0, 16));
        for (int trial = 0; trial < 4; ++trial) {
            PlaneAngles a{};
            for (double &x : a)
                x = angle(rng);
            const test::TriMeshMeasure m = sliceAt(mesh, 0.5, affineFromLinear(rotationMatrix(a)));
            QVERIFY2(m.outward(), m.summary().c_str());
            const double exact = ballSliceVolume(2.0, 0.5);
            QVERIFY(m.volume < exact);
            QVERIFY(m.volume > 0.98 * exact);
        }
    }

    void hypercrystalSliceIsTheDodecahedron_data() {
        QTest::addColumn<double>("edge");
        QTest::addColumn<double>("height");
        QTest::addColumn<double>("w");
        QTest::newRow("unit, w = 0") << 1.0 << 1.0 << 0.0;
        QTest::newRow("unit, w = 0.3") << 1.0 << 1.0 << 0.3;
        QTest::newRow("edge 2, w = -0.7") << 2.0 << 1.5 << -0.7;
        QTest::newRow("edge 0.5, w = 0.01") << 0.5 << 0.1 << 0.01;
    }
    void hypercrystalSliceIsTheDodecahedron() {
        QFETCH(double, edge);
        QFETCH(double, height);
        QFETCH(double, w);
        const test::TriMeshMeasure m = sliceAt(shapes::makeHypercrystal(edge, height), w);
        verifySlice(m, kDodecahedronVolume * edge * edge * edge, 1e-12);
        QVERIFY(std::abs(m.area - kDodecahedronArea * edge * edge) < 1e-12 * m.area);
        QVERIFY(std::abs(kDodecahedronVolume - 7.6631) < 1e-4);
    }
    void hypercrystalSliceOutsideItsHeightIsEmpty() {
        SliceOptions options;
        options.w = 0.6;
        QVERIFY(
            slice(shapes::makeHypercrystal(1.0, 1.0), Mat5::Identity(), options).triangles.empty());
    }
};

QTEST_APPLESS_MAIN(TestShapesSlices)
#include "test_shapes_slices.moc"
