// Slices of the tesseract [−1, 1]⁴ (fourveo_shapes_core): analytic volumes and areas, the tie
// rule at w = ±1, random orientations against an independent Monte Carlo estimate, mirroring
// transforms, and identical output whatever the thread count.
#include "slice_test_util.h"
#include "trimesh_measure.h"

#include <fourveo/math/transform.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/shapes/shapes.h>

#include <QtTest/QtTest>

#include <limits>
#include <random>
#include <thread>

using namespace fourveo;

namespace {

SliceOptions at(double w, int threads = 1) {
    SliceOptions o;
    o.w = w;
    o.threads = threads;
    return o;
}

/// The w-range of the transformed tesseract's vertices.
std::pair<double, double> viewWRange(const TetMesh4 &mesh, const Mat5 &m) {
    double lo = 1e300, hi = -1e300;
    for (const Vec4 &p : mesh.positions) {
        const double w = transformPoint(m, p).w();
        lo = std::min(lo, w);
        hi = std::max(hi, w);
    }
    return {lo, hi};
}

bool identical(const TriMesh3 &a, const TriMesh3 &b) {
    return a.positions == b.positions && a.triangles == b.triangles && a.normals == b.normals &&
           a.triangleNormals == b.triangleNormals && a.texcoords == b.texcoords;
}

} // namespace

class SliceTesseractTest : public QObject {
    Q_OBJECT
    PreparedMesh m_tesseract{shapes::makeHypercube(2.0)};

private slots:
    void axisAlignedSlicesAreUnitCubesOfVolume8AndArea24() {
        for (const double c : {-0.9, -0.5, -0.123, 0.0, 0.3, 0.77, 0.999}) {
            const TriMesh3 s = slice(m_tesseract, Mat5::Identity(), at(c));
            const auto m = test::measureTriMesh(s);
            QVERIFY2(m.watertight, m.summary().c_str());
            QVERIFY2(m.outward(), m.summary().c_str());
            QCOMPARE(m.unusedVertices, std::size_t(0));
            QVERIFY(std::abs(m.volume - 8.0) < 1e-12);
            QVERIFY(std::abs(m.area - 24.0) < 1e-12);
            QVERIFY((m.boundsMin - Vec3(-1, -1, -1)).norm() < 1e-15);
            QVERIFY((m.boundsMax - Vec3(1, 1, 1)).norm() < 1e-15);
        }
    }

    void tieRuleAtTopCellGivesThatCubeAndAtBottomCellNothing() {
        // w = +1: the vertices of the top cell lie on the hyperplane and count as above, so
        // every edge from w = −1 is cut exactly at its top vertex; the cuts at one vertex are
        // welded, and the slice is the top cell itself: a cube with 8 vertices, 12 triangles.
        const TriMesh3 top = slice(m_tesseract, Mat5::Identity(), at(1.0));
        const auto m = test::measureTriMesh(top);
        QVERIFY2(m.outward(), m.summary().c_str());
        QCOMPARE(top.positions.size(), std::size_t(8));
        QCOMPARE(m.unusedVertices, std::size_t(0));
        QCOMPARE(top.triangles.size(), std::size_t(12));
        QVERIFY(std::abs(m.volume - 8.0) < 1e-15);
        QVERIFY(std::abs(m.area - 24.0) < 1e-15);
        // w = −1: every vertex has w ≥ −1, all count as above, no tetrahedron is cut.
        const TriMesh3 bottom = slice(m_tesseract, Mat5::Identity(), at(-1.0));
        QVERIFY(bottom.triangles.empty());
        QVERIFY(bottom.positions.empty());
        // Just outside: nothing.
        QVERIFY(slice(m_tesseract, Mat5::Identity(), at(1.0 + 1e-12)).triangles.empty());
    }

    void turnsThatPutVerticesOnTheHyperplaneStayWelded() {
        // Turned 45° in xw, yw or zw, half the vertices lie on w = 0 in exact arithmetic but a
        // rounding error away in doubles (cos 45° ≠ sin 45° there). They must still be treated as
        // the ties they are: a watertight slice with volume 8/cos 45° = 8√2.
        for (const Plane plane : {Plane::XW, Plane::YW, Plane::ZW}) {
            for (const double degrees : {45.0, -45.0, 135.0}) {
                PlaneAngles angles{};
                angles[static_cast<int>(plane)] = degToRad(degrees);
                const TriMesh3 s =
                    slice(m_tesseract, affineFromLinear(rotationMatrix(angles)), at(0.0));
                const auto meas = test::measureTriMesh(s);
                QVERIFY2(meas.outward(), meas.summary().c_str());
                QCOMPARE(meas.zeroAreaTriangles, std::size_t(0));
                QVERIFY(std::abs(meas.volume - 8.0 * std::sqrt(2.0)) < 1e-9);
            }
        }
        // Two such turns at once.
        PlaneAngles both{};
        both[static_cast<int>(Plane::XW)] = degToRad(45.0);
        both[static_cast<int>(Plane::YW)] = degToRad(45.0);
        const TriMesh3 s = slice(m_tesseract, affineFromLinear(rotationMatrix(both)), at(0.0));
        const auto meas = test::measureTriMesh(s);
        QVERIFY2(meas.outward(), meas.summary().c_str());
    }

    void rotatedSliceVolumeMatchesMonteCarlo() {
        std::mt19937 rng(2024);
        for (int trial = 0; trial < 4; ++trial) {
            const Mat4 r = test::randomRotation(rng);
            const Mat5 m = affineFromLinear(r, Vec4(0.1, -0.2, 0.3, 0.05 * trial));
            const auto [lo, hi] = viewWRange(m_tesseract.mesh(), m);
            const double W = lo + (0.3 + 0.1 * trial) * (hi - lo);
            const TriMesh3 s = slice(m_tesseract, m, at(W));
            const auto meas = test::measureTriMesh(s);
            QVERIFY2(meas.outward(), meas.summary().c_str());

            // Independent estimate: sample the slice's bounding box, map each point back to
            // object space and test it against [−1, 1]⁴.
            const Mat5 inv = inverseAffine(m);
            std::uniform_real_distribution<double> u(0.0, 1.0);
            const Vec3 size = meas.boundsMax - meas.boundsMin;
            const int samples = 400000;
            int inside = 0;
            for (int i = 0; i < samples; ++i) {
                const Vec3 q = meas.boundsMin + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(size);
                const Vec4 o = transformPoint(inv, Vec4(q.x(), q.y(), q.z(), W));
                inside += o.cwiseAbs().maxCoeff() <= 1.0;
            }
            const double boxVolume = size.prod();
            const double frac = double(inside) / samples;
            const double estimate = frac * boxVolume;
            const double sigma = boxVolume * std::sqrt(frac * (1 - frac) / samples);
            QVERIFY2(std::abs(meas.volume - estimate) < 5 * sigma,
                     qPrintable(QString("slice %1, Monte Carlo %2 ± %3")
                                    .arg(meas.volume)
                                    .arg(estimate)
                                    .arg(sigma)));
        }
    }

    void thousandRandomOrientationsAndOffsetsAreWatertightAndOutward() {
        std::mt19937 rng(99);
        std::uniform_real_distribution<double> u(0.0, 1.0), shift(-3.0, 3.0);
        TriMesh3 s; // reused buffers
        for (int i = 0; i < 1000; ++i) {
            const Mat5 m = affineFromLinear(test::randomRotation(rng),
                                            Vec4(shift(rng), shift(rng), shift(rng), shift(rng)));
            const auto [lo, hi] = viewWRange(m_tesseract.mesh(), m);
            const double W = lo + (0.001 + 0.998 * u(rng)) * (hi - lo);
            slice(m_tesseract, m, at(W), s);
            const auto meas = test::measureTriMesh(s);
            QVERIFY2(meas.outward(), qPrintable(QString("orientation %1: ").arg(i) +
                                                QString::fromStdString(meas.summary())));
            QCOMPARE(meas.unusedVertices, std::size_t(0));
            QCOMPARE(meas.zeroAreaTriangles, std::size_t(0));
            // A slice of a unit-size convex body by a hyperplane through it: at most the
            // largest cross-section of the tesseract.
            QVERIFY(meas.volume > 0 && meas.volume <= 8.0 * std::sqrt(3.0) + 1e-9);
        }
    }

    void mirroringTransformStillGivesOutwardSlices() {
        std::mt19937 rng(5);
        for (int axis = 0; axis < 4; ++axis) {
            Vec4 scale(1.0, 1.0, 1.0, 1.0);
            scale[axis] = -1.5; // negative scale: det < 0
            const Mat4 r = test::randomRotation(rng);
            const Mat5 m =
                affineFromLinear(r * Mat4(scale.asDiagonal()), Vec4(0.2, 0.1, -0.3, 0.1));
            QVERIFY((m.topLeftCorner<4, 4>().determinant() < 0));
            const auto [lo, hi] = viewWRange(m_tesseract.mesh(), m);
            const TriMesh3 s = slice(m_tesseract, m, at(0.5 * (lo + hi)));
            const auto meas = test::measureTriMesh(s);
            QVERIFY2(meas.outward(), meas.summary().c_str());
        }
        // A plain mirror of x: the slice at w = 0 is still the cube of volume 8.
        Mat5 mirror = Mat5::Identity();
        mirror(0, 0) = -1;
        const auto meas = test::measureTriMesh(slice(m_tesseract, mirror, at(0.0)));
        QVERIFY2(meas.outward(), meas.summary().c_str());
        QVERIFY(std::abs(meas.volume - 8.0) < 1e-12);
    }

    void outputIsIdenticalForOneTwoAndFourThreads() {
        // Large enough for the threaded path (tens of thousands of tetrahedra to cut).
        const PreparedMesh grid(shapes::makeHypercubeGrid(8, 8, 8, 8, 1.0, 1.25));
        const PreparedMesh sphere(shapes::makeHypersphere(1.0, 16));
        std::mt19937 rng(3);
        for (const PreparedMesh *mesh : {&grid, &sphere}) {
            for (int trial = 0; trial < 3; ++trial) {
                const Mat5 m =
                    affineFromLinear(test::randomRotation(rng), Vec4(0.01, 0.02, 0.03, 0.04));
                SliceOptions o = at(0.05 * trial, 1);
                const TriMesh3 one = slice(*mesh, m, o);
                QVERIFY(one.triangles.size() > 5000);
                for (int threads : {2, 4, 0}) {
                    o.threads = threads;
                    const TriMesh3 many = slice(*mesh, m, o);
                    QVERIFY2(identical(one, many), qPrintable(QString("threads %1").arg(threads)));
                }
                const auto meas = test::measureTriMesh(one);
                QVERIFY2(meas.outward(), meas.summary().c_str());
            }
        }
        // The hypersphere at w = 0 exactly: a whole layer of vertices on the hyperplane, welded
        // by claims that several threads make at once.
        SliceOptions o = at(0.0, 1);
        const TriMesh3 one = slice(sphere, Mat5::Identity(), o);
        QVERIFY(test::measureTriMesh(one).outward());
        for (int threads : {2, 4}) {
            o.threads = threads;
            QVERIFY(identical(one, slice(sphere, Mat5::Identity(), o)));
        }
    }

    void concurrentSlicesOfOneMeshAgreeWithASerialOne() {
        // Several threads slicing one prepared mesh at once (each with its own output): one of
        // them uses the mesh's buffers, the others their own, and the pool serves one at a time.
        const PreparedMesh sphere(shapes::makeHypersphere(1.0, 12));
        std::mt19937 rng(21);
        const Mat5 m = affineFromLinear(test::randomRotation(rng));
        const TriMesh3 reference = slice(sphere, m, at(0.1, 0));
        std::vector<TriMesh3> results(4);
        std::vector<std::thread> threads;
        for (std::size_t i = 0; i < results.size(); ++i)
            threads.emplace_back([&, i] {
                for (int repeat = 0; repeat < 20; ++repeat)
                    slice(sphere, m, at(0.1, 0), results[i]);
            });
        for (std::thread &t : threads)
            t.join();
        for (const TriMesh3 &r : results)
            QVERIFY(identical(r, reference));
    }

    void unusableTransformsAndHyperplanesGiveEmptySlices() {
        Mat5 nan = Mat5::Identity();
        nan(3, 3) = std::nan("");
        QVERIFY(slice(m_tesseract, nan, at(0.0)).triangles.empty());
        Mat5 inf = Mat5::Identity();
        inf(0, 4) = std::numeric_limits<double>::infinity();
        QVERIFY(slice(m_tesseract, inf, at(0.0)).positions.size() <= 64); // no crash, no hang
        QVERIFY(slice(m_tesseract, Mat5::Identity(), at(std::nan(""))).triangles.empty());
        QVERIFY(slice(m_tesseract, Mat5::Zero(), at(0.0)).triangles.empty()); // all at w = 0: above
        // A singular (flattening) transform: no crash; whatever is cut stays welded.
        const auto flat =
            test::measureTriMesh(slice(m_tesseract, scaleMatrix(Vec4(1, 1, 0, 1)), at(0.2)));
        QCOMPARE(flat.invalidIndices, std::size_t(0));
    }

    void reusedOutputBuffersGiveTheSameResultAsFreshOnes() {
        TriMesh3 reused;
        slice(m_tesseract, Mat5::Identity(), at(0.25), reused); // fill with something else first
        std::mt19937 rng(8);
        const Mat5 m = affineFromLinear(test::randomRotation(rng));
        slice(m_tesseract, m, at(0.1), reused);
        QVERIFY(identical(reused, slice(m_tesseract, m, at(0.1))));
        // A slice that misses leaves the buffers empty.
        slice(m_tesseract, Mat5::Identity(), at(5.0), reused);
        QVERIFY(reused.positions.empty() && reused.triangles.empty() && reused.normals.empty());
    }
};

QTEST_APPLESS_MAIN(SliceTesseractTest)
#include "test_slice_tesseract.moc"
