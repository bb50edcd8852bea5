// Slice attributes: smooth normals where the surface is smooth (hypersphere: close to radial),
// flat face normals across creases (tesseract), the crease-angle option, normals under
// non-uniform and mirroring transforms, and texture coordinates interpolated along cut edges.
#include "slice_test_util.h"
#include "trimesh_measure.h"

#include <fourveo/math/transform.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/shapes/shapes.h>

#include <Eigen/Geometry>

#include <QtTest/QtTest>

#include <random>

using namespace fourveo;

namespace {

Vec3 faceNormal(const TriMesh3 &s, std::size_t t) {
    const auto &k = s.triangles[t];
    return (s.positions[k[1]] - s.positions[k[0]])
        .cross(s.positions[k[2]] - s.positions[k[0]])
        .normalized();
}

bool normalsAreUnitAndIndexed(const TriMesh3 &s) {
    if (s.triangleNormals.size() != s.triangles.size())
        return false;
    for (const auto &tn : s.triangleNormals)
        for (Index n : tn)
            if (n >= s.normals.size())
                return false;
    for (const Vec3 &n : s.normals)
        if (std::abs(n.norm() - 1.0) > 1e-12)
            return false;
    return true;
}

} // namespace

class SliceAttributesTest : public QObject {
    Q_OBJECT
private slots:
    void hypersphereSliceNormalsAreSmoothAndCloseToRadial() {
        const PreparedMesh sphere(shapes::makeHypersphere(1.0, 12));
        std::mt19937 rng(4);
        for (const double W : {0.0, 0.3, -0.62}) {
            const Mat5 m = affineFromLinear(test::randomRotation(rng));
            SliceOptions o;
            o.w = W;
            const TriMesh3 s = slice(sphere, m, o);
            QVERIFY(normalsAreUnitAndIndexed(s));
            QVERIFY(!s.triangles.empty());
            // The slice is a sphere of radius sqrt(1 − W²) centred at the origin; its normals
            // are radial there (the 4D radial normal with w dropped, normalised).
            double worst = 1;
            std::size_t shared = 0;
            for (std::size_t t = 0; t < s.triangles.size(); ++t)
                for (int c = 0; c < 3; ++c) {
                    const Vec3 radial = s.positions[s.triangles[t][c]].normalized();
                    worst = std::min(worst, s.normals[s.triangleNormals[t][c]].dot(radial));
                }
            // Smooth: corners meeting at one vertex share one normal, so there are about as
            // many normals as vertices (not one per triangle).
            shared = s.normals.size();
            QVERIFY2(worst > 0.999, qPrintable(QString("worst cos %1").arg(worst)));
            QVERIFY(shared <= s.positions.size());
        }
    }

    void tesseractSliceNormalsAreFlatFaceNormals() {
        const PreparedMesh cube(shapes::makeHypercube(2.0));
        std::mt19937 rng(6);
        const Mat5 m = affineFromLinear(test::randomRotation(rng));
        SliceOptions o;
        o.w = 0.1;
        const TriMesh3 s = slice(cube, m, o);
        QVERIFY(normalsAreUnitAndIndexed(s));
        for (std::size_t t = 0; t < s.triangles.size(); ++t)
            for (int c = 0; c < 3; ++c)
                QVERIFY(s.normals[s.triangleNormals[t][c]].dot(faceNormal(s, t)) > 1 - 1e-9);
    }

    void creaseAngleZeroMakesEveryCornerFlatAndHalfTurnMakesEverythingSmooth() {
        const PreparedMesh sphere(shapes::makeHypersphere(1.0, 6));
        SliceOptions o;
        o.w = 0.2;
        o.creaseAngleDegrees = 0.0;
        const TriMesh3 flat = slice(sphere, Mat5::Identity(), o);
        QVERIFY(normalsAreUnitAndIndexed(flat));
        for (std::size_t t = 0; t < flat.triangles.size(); ++t)
            for (int c = 0; c < 3; ++c)
                QVERIFY(flat.normals[flat.triangleNormals[t][c]].dot(faceNormal(flat, t)) >
                        1 - 1e-9);
        // 180°: every edge is smooth, so on the tesseract all corners take the interpolated
        // vertex normals... which the tesseract does not have: still flat.
        o.creaseAngleDegrees = 180.0;
        const TriMesh3 smooth = slice(sphere, Mat5::Identity(), o);
        QVERIFY(normalsAreUnitAndIndexed(smooth));
        QVERIFY(smooth.normals.size() <= smooth.positions.size());
        const PreparedMesh cube(shapes::makeHypercube(2.0));
        const TriMesh3 c = slice(cube, Mat5::Identity(), o);
        for (std::size_t t = 0; t < c.triangles.size(); ++t)
            QVERIFY(c.normals[c.triangleNormals[t][0]].dot(faceNormal(c, t)) > 1 - 1e-9);
    }

    void normalsFollowInverseTransposeUnderScaleAndMirror() {
        // Stretching the hypersphere into an ellipsoid: the slice normals must be the
        // ellipsoid's gradient directions, not the stretched radial vectors.
        const PreparedMesh sphere(shapes::makeHypersphere(1.0, 16));
        const Vec4 scale(2.0, 1.0, -0.5, 1.0); // with a mirror in z
        const Mat5 m = scaleMatrix(scale);
        SliceOptions o;
        o.w = 0.25;
        const TriMesh3 s = slice(sphere, m, o);
        QVERIFY(normalsAreUnitAndIndexed(s));
        QVERIFY(test::measureTriMesh(s).outward());
        double worst = 1;
        for (std::size_t t = 0; t < s.triangles.size(); ++t)
            for (int c = 0; c < 3; ++c) {
                const Vec3 p = s.positions[s.triangles[t][c]];
                // Gradient of x²/4 + y² + 4z² + w²: (x/4, y, 4z)·2.
                const Vec3 grad = Vec3(p.x() / 4.0, p.y(), 4.0 * p.z()).normalized();
                worst = std::min(worst, s.normals[s.triangleNormals[t][c]].dot(grad));
            }
        QVERIFY2(worst > 0.995, qPrintable(QString("worst cos %1").arg(worst)));
    }

    void texcoordsAreInterpolatedAlongCutEdges() {
        // Texture coordinates an affine function of the position: their interpolation along
        // any edge is the same function of the cut point.
        TetMesh4 mesh = shapes::makeHypercube(2.0);
        Eigen::Matrix<double, 3, 4> a;
        a << 0.5, 0.1, 0.0, 0.25, -0.2, 0.3, 0.7, 0.1, 0.0, 0.4, -0.1, 0.9;
        const Vec3 b(0.5, 0.25, 0.125);
        for (const Vec4 &p : mesh.positions)
            mesh.texcoords.push_back(a * p + b);
        const PreparedMesh prepared(std::move(mesh));
        std::mt19937 rng(12);
        const Mat5 m = affineFromLinear(test::randomRotation(rng), Vec4(0.1, 0.2, 0.3, 0.1));
        const Mat5 inv = inverseAffine(m);
        SliceOptions o;
        o.w = 0.2;
        const TriMesh3 s = slice(prepared, m, o);
        QCOMPARE(s.texcoords.size(), s.positions.size());
        QVERIFY(!s.positions.empty());
        for (std::size_t i = 0; i < s.positions.size(); ++i) {
            const Vec3 &p = s.positions[i];
            const Vec4 object = transformPoint(inv, Vec4(p.x(), p.y(), p.z(), o.w));
            QVERIFY((s.texcoords[i] - (a * object + b)).norm() < 1e-12);
        }
        o.texcoords = false;
        QVERIFY(slice(prepared, m, o).texcoords.empty());
    }

    void normalsCanBeSwitchedOff() {
        const PreparedMesh sphere(shapes::makeHypersphere(1.0, 4));
        SliceOptions o;
        o.normals = false;
        const TriMesh3 s = slice(sphere, Mat5::Identity(), o);
        QVERIFY(!s.triangles.empty());
        QVERIFY(s.normals.empty() && s.triangleNormals.empty());
    }
};

QTEST_APPLESS_MAIN(SliceAttributesTest)
#include "test_slice_attributes.moc"
