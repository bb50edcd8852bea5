// The per-tetrahedron case table, exhaustively: every one of the 16 sign cases, on random
// tetrahedra (with vertices exactly on the hyperplane too), under exact and random transforms,
// mirroring or not. Each produced polygon must lie in the tetrahedron, hit every crossing edge,
// and be counter-clockwise seen from outside: face normal · xyz(outward 4D normal in view) > 0.
#include "slice_cases.h"
#include "slice_test_util.h"
#include "trimesh_measure.h"

#include <fourveo/math/transform.h>
#include <fourveo/math/vector4.h>
#include <fourveo/mesh/slice.h>

#include <Eigen/Geometry>

#include <QtTest/QtTest>

#include <array>
#include <random>

using namespace fourveo;

namespace {

struct CaseStats {
    int tetrahedra = 0;
    int triangles = 0;
};

/// Slices the single tetrahedron whose VIEW-space vertices are `view` (object space is
/// inverse(M)·view) and checks the result. Returns false (with a message) on the first problem.
bool checkTetrahedron(const std::array<Vec4, 4> &view, const Mat5 &objectToView, double W,
                      CaseStats &stats, QString &why) {
    const Mat5 viewToObject = inverseAffine(objectToView);
    TetMesh4 mesh;
    for (const Vec4 &v : view)
        mesh.positions.push_back(transformPoint(viewToObject, v));
    mesh.tets.push_back({0, 1, 2, 3});
    std::array<Vec4, 4> p{};
    for (int i = 0; i < 4; ++i)
        p[i] = transformPoint(objectToView, mesh.positions[i]);
    const double det = objectToView.topLeftCorner<4, 4>().determinant();
    const Vec4 outward = (det < 0 ? -1.0 : 1.0) * cross4(p[1] - p[0], p[2] - p[0], p[3] - p[0]);

    unsigned mask = 0;
    for (int i = 0; i < 4; ++i)
        mask |= (p[i].w() >= W ? 1u : 0u) << i;

    SliceOptions options;
    options.w = W;
    options.threads = 1;
    const TriMesh3 out = slice(mesh, objectToView, options);
    ++stats.tetrahedra;
    stats.triangles += static_cast<int>(out.triangles.size());

    // The exact cut points: one per edge with an endpoint below and one above (tie rule).
    std::vector<Vec3> expected;
    for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) {
            const bool upA = p[a].w() >= W, upB = p[b].w() >= W;
            if (upA == upB)
                continue;
            const Vec4 &lo = upA ? p[b] : p[a], &hi = upA ? p[a] : p[b];
            const double t = (W - lo.w()) / (hi.w() - lo.w());
            const Vec3 q = (lo + t * (hi - lo)).head<3>();
            bool seen = false;
            for (const Vec3 &e : expected)
                seen |= (e - q).norm() < 1e-9;
            if (!seen)
                expected.push_back(q);
        }
    const std::size_t wantTriangles = expected.size() > 2 ? expected.size() - 2 : 0;
    if (out.triangles.size() != wantTriangles ||
        out.positions.size() != (wantTriangles ? expected.size() : 0)) {
        why = QString("case %1: %2 triangles, %3 vertices; expected %4 distinct cut points")
                  .arg(mask)
                  .arg(out.triangles.size())
                  .arg(out.positions.size())
                  .arg(expected.size());
        return false;
    }
    double scale = 0;
    for (const Vec4 &v : p)
        scale = std::max(scale, v.norm());
    for (const Vec3 &q : out.positions) {
        bool found = false;
        for (const Vec3 &e : expected)
            found |= (e - q).norm() <= 1e-9 * (1 + scale);
        double residual = 0;
        const Eigen::Vector4d l =
            test::barycentric(p[0], p[1], p[2], p[3], Vec4(q.x(), q.y(), q.z(), W), residual);
        if (!found || residual > 1e-9 * (1 + scale) || l.minCoeff() < -1e-9) {
            why = QString("case %1: vertex (%2, %3, %4) is not a cut point inside the tetrahedron")
                      .arg(mask)
                      .arg(q.x())
                      .arg(q.y())
                      .arg(q.z());
            return false;
        }
    }
    for (const auto &t : out.triangles) {
        const Vec3 f = (out.positions[t[1]] - out.positions[t[0]])
                           .cross(out.positions[t[2]] - out.positions[t[0]]);
        if (!(f.dot(outward.head<3>()) > 0)) {
            why = QString("case %1: triangle is clockwise seen from outside (det %2)")
                      .arg(mask)
                      .arg(det);
            return false;
        }
    }
    return true;
}

/// View-space tetrahedra for `mask`: xyz uniform in a cube, w above (≥ W) or below (< W) the
/// hyperplane by a margin, or exactly on it when `ties` allows.
std::array<Vec4, 4> randomTetrahedron(std::mt19937 &rng, unsigned mask, double W, bool ties) {
    std::uniform_real_distribution<double> coord(-1.0, 1.0), gap(0.01, 1.0), coin(0.0, 1.0);
    for (;;) {
        std::array<Vec4, 4> v{};
        for (int i = 0; i < 4; ++i) {
            const bool up = (mask >> i) & 1u;
            double w = up ? W + gap(rng) : W - gap(rng);
            if (up && ties && coin(rng) < 0.3)
                w = W;
            v[i] = Vec4(coord(rng), coord(rng), coord(rng), w);
        }
        // Keep well-shaped tetrahedra (a 3-volume not tiny for the edge lengths), so the
        // orientation test is meaningful.
        const Vec4 n = cross4(v[1] - v[0], v[2] - v[0], v[3] - v[0]);
        double longest = 0;
        for (int a = 0; a < 4; ++a)
            for (int b = a + 1; b < 4; ++b)
                longest = std::max(longest, (v[a] - v[b]).norm());
        if (n.norm() > 1e-3 * longest * longest * longest && n.head<3>().norm() > 1e-3 * n.norm())
            return v;
    }
}

void runCases(const Mat5 &objectToView, bool ties, int perCase, unsigned seed) {
    std::mt19937 rng(seed);
    for (const double W : {0.0, 0.375, -1.25}) {
        for (unsigned mask = 0; mask < 16; ++mask) {
            CaseStats stats;
            for (int i = 0; i < perCase; ++i) {
                QString why;
                const auto tet = randomTetrahedron(rng, mask, W, ties);
                if (!checkTetrahedron(tet, objectToView, W, stats, why))
                    QFAIL(qPrintable(why));
            }
            // Cases 0 and 15 give nothing; with no ties every other case gives a polygon.
            if (mask == 0 || mask == 15)
                QCOMPARE(stats.triangles, 0);
            else if (!ties)
                QVERIFY(stats.triangles >= stats.tetrahedra);
        }
    }
}

/// Exact transforms (permutations, mirrors, exactly representable translations): view w is
/// computed without rounding, so ties stay ties.
std::vector<Mat5> exactTransforms() {
    std::vector<Mat5> out;
    out.push_back(Mat5::Identity());
    Mat5 mirrorX = Mat5::Identity();
    mirrorX(0, 0) = -1;
    out.push_back(mirrorX);
    Mat5 swapXY = Mat5::Identity();
    swapXY(0, 0) = swapXY(1, 1) = 0;
    swapXY(0, 1) = swapXY(1, 0) = 1;
    out.push_back(swapXY);
    Mat5 mirrorW = Mat5::Identity();
    mirrorW(3, 3) = -1;
    mirrorW(0, 4) = 0.5;
    mirrorW(3, 4) = 0.25;
    out.push_back(mirrorW);
    return out;
}

} // namespace

class SliceCasesTest : public QObject {
    Q_OBJECT
private slots:
    void tableListsTrianglesAndConvexQuads() {
        for (int mirror = 0; mirror < 2; ++mirror)
            for (unsigned mask = 0; mask < 16; ++mask) {
                const auto &sc = detail::kSliceCases[mirror][mask];
                const int above = __builtin_popcount(mask);
                const int want = (above == 0 || above == 4) ? 0 : (above == 2 ? 4 : 3);
                QCOMPARE(int(sc.cornerCount), want);
                // Every corner is a crossing edge, each once, and consecutive corners share a
                // vertex of the tetrahedron (a simple, convex polygon).
                for (int k = 0; k < sc.cornerCount; ++k) {
                    const auto &e = kEdgeSlot[sc.corners[k]];
                    QVERIFY(((mask >> e[0]) & 1u) != ((mask >> e[1]) & 1u));
                    const auto &n = kEdgeSlot[sc.corners[(k + 1) % sc.cornerCount]];
                    QVERIFY(sc.corners[k] != sc.corners[(k + 1) % sc.cornerCount]);
                    QVERIFY(e[0] == n[0] || e[0] == n[1] || e[1] == n[0] || e[1] == n[1]);
                }
            }
    }

    void allSixteenCasesOrientedWithoutTies() { runCases(Mat5::Identity(), false, 300, 1); }

    void allSixteenCasesOrientedWithVerticesExactlyOnTheHyperplane() {
        unsigned seed = 10;
        for (const Mat5 &m : exactTransforms())
            runCases(m, true, 300, seed++);
    }

    void allSixteenCasesKeepHandednessUnderRandomRigidAndMirroringTransforms() {
        std::mt19937 rng(77);
        std::uniform_real_distribution<double> shift(-2.0, 2.0);
        for (int i = 0; i < 8; ++i) {
            Mat4 linear = test::randomRotation(rng);
            if (i % 2 == 1)
                linear.col(i % 4) *= -1.0; // mirror
            if (i >= 4)
                linear *= Vec4(0.5, 2.0, 1.5, 0.75).asDiagonal(); // non-uniform scale
            const Mat5 m =
                affineFromLinear(linear, Vec4(shift(rng), shift(rng), shift(rng), shift(rng)));
            runCases(m, false, 60, 100 + i);
        }
    }

    void zeroAreaTrianglesAreDroppedForSliversAndNearTies() {
        // A flat tetrahedron (all four vertices in the x-w plane): its cut is a segment.
        TetMesh4 flat;
        flat.positions = {Vec4(0, 0, 0, -1), Vec4(1, 0, 0, -1), Vec4(0, 0, 0, 1), Vec4(1, 0, 0, 1)};
        flat.tets.push_back({0, 1, 2, 3});
        QVERIFY(slice(flat, Mat5::Identity()).triangles.empty());

        // Vertices a hair above or below the hyperplane (down to the smallest subnormal): cut
        // points crowd at those vertices, and no triangle of exactly zero area may come out.
        std::mt19937 rng(31);
        std::uniform_real_distribution<double> coord(-1.0, 1.0), coin(0.0, 1.0);
        const double hairs[] = {4.9e-324, 1e-300, 1e-200, 1e-30, 1e-17, 1e-15};
        int triangles = 0;
        for (int i = 0; i < 4000; ++i) {
            TetMesh4 mesh;
            for (int v = 0; v < 4; ++v) {
                const double hair = hairs[static_cast<int>(coin(rng) * 6)];
                const double r = coin(rng);
                const double w = r < 0.3 ? hair : (r < 0.5 ? -hair : (r < 0.75 ? coord(rng) : 0.0));
                mesh.positions.emplace_back(coord(rng), coord(rng), coord(rng), w);
            }
            mesh.tets.push_back({0, 1, 2, 3});
            SliceOptions o;
            o.threads = 1;
            for (const bool normals : {false, true}) {
                o.normals = normals;
                const TriMesh3 s = slice(mesh, Mat5::Identity(), o);
                const auto meas = test::measureTriMesh(s);
                QCOMPARE(meas.zeroAreaTriangles, std::size_t(0));
                QCOMPARE(meas.unusedVertices, std::size_t(0));
                triangles += static_cast<int>(s.triangles.size());
            }
        }
        QVERIFY(triangles > 1000);
    }
};

QTEST_APPLESS_MAIN(SliceCasesTest)
#include "test_slice_cases.moc"
