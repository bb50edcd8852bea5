// The curved solids (fourveo/shapes/curved.h): valid, inscribed, with the exact 4-volume of the
// inscribed polytope where it has a closed form, converging to the solid's 4-volume like 1/n²,
// with slices through the middle that converge to the analytic cross-sections, and listed by the
// shapes plugin with their parameters.
#include "trimesh_measure.h"

#include <fourveo/math/transform.h>
#include <fourveo/math/vector4.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/mesh/validate.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/shapes/curved.h>

#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

using namespace fourveo;

namespace {

double sq(double x) {
    return x * x;
}
double rhoXY(const Vec4 &p) {
    return std::hypot(p.x(), p.y());
}
double rhoZW(const Vec4 &p) {
    return std::hypot(p.z(), p.w());
}

// Area of the regular n-gon inscribed in a circle of radius r.
double polygonArea(int n, double r) {
    return 0.5 * n * r * r * std::sin(2.0 * kPi / n);
}

// Volume of the UV polyhedron inscribed in the unit sphere (s edges around, b bands): a stack
// of frusta between parallel, aligned regular s-gons (its quads are planar trapezoids).
double uvSphereVolume(int s, int b) {
    double volume = 0.0;
    for (int a = 0; a < b; ++a) {
        const double t0 = kPi * a / b, t1 = kPi * (a + 1) / b;
        const double a0 = polygonArea(s, std::sin(t0)), a1 = polygonArea(s, std::sin(t1));
        volume += (std::cos(t0) - std::cos(t1)) / 3.0 * (a0 + a1 + std::sqrt(a0 * a1));
    }
    return volume;
}

// A polyhedral torus: the regular m-gon of circumradius r centred at distance R from the axis,
// turned in n steps. Each of the n wedges {ρ·((1 − t)e_i + t·e_{i+1}), z} has volume
// sin(2π/n)·∫∫ρ dρ dz = sin(2π/n)·R·area (its trapezoid faces are planar).
double polygonTorusVolume(int n, int m, double R, double r) {
    return n * std::sin(2.0 * kPi / n) * R * polygonArea(m, r);
}

// One parameter set of one shape: how to build it, the signed distance to its surface (≤ 0
// inside; ridge shapes as the max of their factors'), its analytic 4-volume, and whether the
// surface is smooth (every vertex normal is the gradient direction).
struct Case {
    std::function<TetMesh4()> build;
    std::function<double(const Vec4 &)> distance;
    double volume = 0.0;
    bool smooth = false;
    double scale = 1.0;  ///< size of the shape, for tolerances
    int minSegments = 3; ///< the smallest of its counts
};

Case duocylinder(double r1, double r2, int n1, int n2) {
    return {[=] { return shapes::makeDuocylinder(r1, r2, n1, n2); },
            [=](const Vec4 &p) { return std::max(rhoXY(p) - r1, rhoZW(p) - r2); },
            sq(kPi) * sq(r1) * sq(r2),
            false,
            std::max(r1, r2),
            std::min(n1, n2)};
}
Case spherinder(double r, double h, int s) {
    return {
        [=] { return shapes::makeSpherinder(r, h, s); },
        [=](const Vec4 &p) { return std::max(p.head<3>().norm() - r, std::abs(p.w()) - h / 2); },
        4.0 / 3.0 * kPi * r * r * r * h, false, std::max(r, h)};
}
Case cubinder(double r, double side, int n) {
    return {[=] { return shapes::makeCubinder(r, side, n); },
            [=](const Vec4 &p) {
                return std::max(rhoXY(p) - r,
                                std::max(std::abs(p.z()), std::abs(p.w())) - side / 2);
            },
            kPi * r * r * side * side,
            false,
            std::max(r, side),
            n};
}
Case tiger(double R1, double R2, double r, int n1, int n2, int n3) {
    return {[=] { return shapes::makeTiger(R1, R2, r, n1, n2, n3); },
            [=](const Vec4 &p) { return std::hypot(rhoXY(p) - R1, rhoZW(p) - R2) - r; },
            4.0 * kPi * kPi * kPi * r * r * R1 * R2,
            true,
            std::max(R1, R2) + r,
            std::min({n1, n2, n3})};
}
Case spheritorus(double R, double r, int s, int n) {
    return {[=] { return shapes::makeSpheritorus(R, r, s, n); },
            [=](const Vec4 &p) { return std::hypot(p.head<3>().norm() - R, p.w()) - r; },
            4.0 * kPi * kPi * R * R * r * r + kPi * kPi * sq(r * r),
            true,
            R + r,
            std::min(s, n)};
}
Case torisphere(double R, double r, int n, int s) {
    return {[=] { return shapes::makeTorisphere(R, r, n, s); },
            [=](const Vec4 &p) { return std::sqrt(sq(rhoXY(p) - R) + sq(p.z()) + sq(p.w())) - r; },
            8.0 / 3.0 * kPi * kPi * R * r * r * r,
            true,
            R + r,
            std::min(n, s)};
}

// The cases the data-driven tests run: defaults, the smallest counts, odd and unequal counts,
// unequal and thin radii.
std::vector<std::pair<const char *, Case>> cases() {
    return {
        {"duocylinder default", duocylinder(1, 1, 32, 32)},
        {"duocylinder 3 x 3", duocylinder(1, 0.5, 3, 3)},
        {"duocylinder 7 x 20, radii 2 and 0.3", duocylinder(2, 0.3, 7, 20)},
        {"spherinder default", spherinder(1, 2, 32)},
        {"spherinder 3", spherinder(1, 0.5, 3)},
        {"spherinder 13, thin", spherinder(0.2, 3, 13)},
        {"cubinder default", cubinder(1, 2, 48)},
        {"cubinder 3", cubinder(0.5, 1, 3)},
        {"cubinder 17, wide square", cubinder(1, 5, 17)},
        {"tiger default", tiger(1, 1, 0.4, 24, 24, 12)},
        {"tiger 3 x 3 x 3", tiger(1, 1, 0.5, 3, 3, 3)},
        {"tiger 10 x 7 x 5, radii 2, 1, 0.9", tiger(2, 1, 0.9, 10, 7, 5)},
        {"tiger 16 x 12 x 12, radii 2, 1, 0.9", tiger(2, 1, 0.9, 16, 12, 12)},
        {"spheritorus default", spheritorus(1, 0.4, 24, 16)},
        {"spheritorus 3 x 3", spheritorus(1, 0.5, 3, 3)},
        {"spheritorus 9 x 7, fat tube", spheritorus(1, 0.95, 9, 7)},
        {"spheritorus 12 x 12, radii 2, 0.5", spheritorus(2, 0.5, 12, 12)},
        {"torisphere default", torisphere(1, 0.4, 32, 16)},
        {"torisphere 3 x 3", torisphere(1, 0.5, 3, 3)},
        {"torisphere 7 x 11, fat tube", torisphere(2, 1.9, 7, 11)},
        {"torisphere 12 x 12, radii 1, 0.3", torisphere(1, 0.3, 12, 12)},
    };
}

void addCaseRows() {
    QTest::addColumn<int>("index");
    int i = 0;
    for (const auto &[name, c] : cases())
        QTest::newRow(name) << i++;
}

// The undirected edges of all tetrahedra.
std::set<std::pair<Index, Index>> tetEdges(const TetMesh4 &mesh) {
    std::set<std::pair<Index, Index>> edges;
    for (const Tet &t : mesh.tets)
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j)
                edges.insert({std::min(t[i], t[j]), std::max(t[i], t[j])});
    return edges;
}

// The gradient direction of a distance function, by central differences.
Vec4 gradient(const std::function<double(const Vec4 &)> &f, const Vec4 &p, double scale) {
    const double h = 1e-6 * scale;
    Vec4 g;
    for (int a = 0; a < 4; ++a) {
        const Vec4 e = h * Vec4::Unit(a);
        g[a] = f(p + e) - f(p - e);
    }
    return g.normalized();
}

double sliceVolume(const TetMesh4 &mesh, double w, QString *summary = nullptr) {
    SliceOptions options;
    options.w = w;
    const test::TriMeshMeasure m = test::measureTriMesh(slice(mesh, Mat5::Identity(), options));
    if (summary)
        *summary = QString::fromStdString(m.summary());
    return m.watertight && m.invalidIndices == 0 && m.repeatedIndexTriangles == 0 ? m.volume : -1.0;
}

// Relative error of the inscribed value below the limit at n and at 2n segments: both below,
// and the error falls by a factor 4 (second-order convergence) within [3.3, 4.7].
void verifySecondOrder(double coarse, double fine, double limit) {
    const double e1 = (limit - coarse) / limit, e2 = (limit - fine) / limit;
    const QString what = QStringLiteral("errors %1 then %2").arg(e1).arg(e2);
    QVERIFY2(e1 > 0 && e2 > 0, qPrintable(what));
    QVERIFY2(e1 / e2 > 3.3 && e1 / e2 < 4.7, qPrintable(what));
}

void verifyClose(double value, double expected, double tolerance = 1e-12) {
    if (!(std::abs(value - expected) <= tolerance * std::abs(expected)))
        QFAIL(qPrintable(
            QStringLiteral("%1, expected %2").arg(value, 0, 'g', 17).arg(expected, 0, 'g', 17)));
}

template <class F>
void verifyThrows(F f, const char *prefix) {
    try {
        f();
        QFAIL(qPrintable(QStringLiteral("no exception, expected '%1...'").arg(prefix)));
    } catch (const std::invalid_argument &e) {
        QVERIFY2(QString(e.what()).startsWith(prefix), e.what());
    }
}

sdk::ResolvedParameters resolve(const sdk::ShapeGenerator &generator,
                                const sdk::ParameterValues &values = {}) {
    sdk::ResolvedParameters resolved;
    std::string error;
    if (!sdk::resolveParameters(generator.parameters(), values, resolved, &error))
        qWarning("%s", error.c_str());
    return resolved;
}

} // namespace

class TestShapesCurved : public QObject {
    Q_OBJECT
    sdk::PluginRegistry m_registry;

private slots:
    void initTestCase() { m_registry.loadFrom({FOURVEO_SHAPES_PLUGIN_DIR}); }

    void meshIsAClosedOutwardSolidWithoutDegenerateTetrahedra_data() { addCaseRows(); }
    void meshIsAClosedOutwardSolidWithoutDegenerateTetrahedra() {
        QFETCH(int, index);
        const Case c = cases()[static_cast<std::size_t>(index)].second;
        const TetMesh4 mesh = c.build();
        const MeshReport r = validateMesh(mesh);
        QCOMPARE(r.boundaryFaces, std::size_t(0));
        QCOMPARE(r.nonManifoldFaces, std::size_t(0));
        QCOMPARE(r.misorientedFaces, std::size_t(0));
        QCOMPARE(r.degenerateTets, std::size_t(0));
        QCOMPARE(r.invalidIndices, std::size_t(0));
        QVERIFY(r.closed && r.oriented && r.outward && r.valid());
        // Inscribed: below the solid's 4-volume.
        QVERIFY2(r.volume > 0 && r.volume < c.volume, qPrintable(QString::number(r.volume)));
    }

    void everyVertexIsDistinctOnTheSurfaceWithAUnitNormal_data() { addCaseRows(); }
    void everyVertexIsDistinctOnTheSurfaceWithAUnitNormal() {
        QFETCH(int, index);
        const Case c = cases()[static_cast<std::size_t>(index)].second;
        const TetMesh4 mesh = c.build();
        QCOMPARE(mesh.normals.size(), mesh.positions.size());
        // Points that coincide on the solid (centres, poles, seams) are one vertex.
        std::set<std::array<double, 4>> distinct;
        for (const Vec4 &p : mesh.positions)
            distinct.insert({p.x(), p.y(), p.z(), p.w()});
        QCOMPARE(distinct.size(), mesh.vertexCount());
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            const Vec4 &p = mesh.positions[v];
            QVERIFY2(std::abs(c.distance(p)) < 1e-12 * c.scale, qPrintable(QString::number(v)));
            QVERIFY(std::abs(mesh.normals[v].norm() - 1.0) < 1e-12);
            if (c.smooth)
                QVERIFY(mesh.normals[v].dot(gradient(c.distance, p, c.scale)) > 1.0 - 1e-9);
            else // outward at least: on a ridge the normal lies between the pieces' normals
                QVERIFY(mesh.normals[v].dot(
                            gradient(c.distance, p + 1e-3 * mesh.normals[v], c.scale)) > 0.0);
        }
    }

    void smoothShapesTetrahedraFaceOutwardEachOne_data() { addCaseRows(); }
    void smoothShapesTetrahedraFaceOutwardEachOne() {
        // Without ridges the surface normal at a tetrahedron's centroid is well defined; every
        // tetrahedron's own normal must point within 90° of it (no folded tetrahedra). On coarse
        // grids, where a big circle's chords sag by as much as the tube is thick, the centroids
        // lie deep inside and some tetrahedra do face away from the normal there (measured: the
        // tiger at 3 x 3 x 3, the spheritorus R = 2, r = 0.5 at 6 x 6): the mesh stays a valid
        // solid, but this check is for grids of 12 segments and more.
        QFETCH(int, index);
        const Case c = cases()[static_cast<std::size_t>(index)].second;
        if (!c.smooth)
            QSKIP("ridge shape: the validator's global orientation check covers it");
        if (c.minSegments < 12)
            QSKIP("too coarse for a local reference normal");
        const TetMesh4 mesh = c.build();
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            Vec4 centroid = Vec4::Zero();
            for (Index v : mesh.tets[t])
                centroid += 0.25 * mesh.positions[v];
            QVERIFY(mesh.tetNormal(t).dot(gradient(c.distance, centroid, c.scale)) > 0.0);
        }
    }

    void cellsPartitionTheTetrahedraAndPolylinesFollowMeshEdges_data() { addCaseRows(); }
    void cellsPartitionTheTetrahedraAndPolylinesFollowMeshEdges() {
        QFETCH(int, index);
        const TetMesh4 mesh = cases()[static_cast<std::size_t>(index)].second.build();
        QVERIFY(mesh.cellCount() > 0);
        QCOMPARE(mesh.cellTets.size(), mesh.tetCount());
        std::vector<int> uses(mesh.tetCount(), 0);
        for (Index t : mesh.cellTets) {
            QVERIFY(t < mesh.tetCount());
            ++uses[t];
        }
        QVERIFY(std::all_of(uses.begin(), uses.end(), [](int u) { return u == 1; }));
        for (std::size_t cell = 0; cell < mesh.cellCount(); ++cell)
            QVERIFY(mesh.cellOffsets[cell + 1] > mesh.cellOffsets[cell]);

        QVERIFY(mesh.polylineCount() > 0);
        const auto edges = tetEdges(mesh);
        for (std::size_t l = 0; l < mesh.polylineCount(); ++l) {
            QVERIFY(mesh.polylineOffsets[l + 1] - mesh.polylineOffsets[l] >= 2);
            for (Index i = mesh.polylineOffsets[l]; i + 1 < mesh.polylineOffsets[l + 1]; ++i) {
                const Index a = mesh.polylineVertices[i], b = mesh.polylineVertices[i + 1];
                QVERIFY(edges.count({std::min(a, b), std::max(a, b)}) == 1);
            }
        }
    }

    void productSolidsHaveTheExactVolumeOfTheInscribedProduct() {
        // The flat pieces tile the product of the inscribed polygons (or the UV polyhedron)
        // exactly.
        for (auto [n1, n2] : {std::pair{3, 3}, std::pair{7, 20}, std::pair{32, 32}})
            verifyClose(validateMesh(shapes::makeDuocylinder(2, 0.3, n1, n2)).volume,
                        polygonArea(n1, 2) * polygonArea(n2, 0.3));
        for (int n : {3, 17, 48})
            verifyClose(validateMesh(shapes::makeCubinder(1.5, 0.7, n)).volume,
                        polygonArea(n, 1.5) * 0.7 * 0.7);
        for (int s : {3, 13, 32})
            verifyClose(validateMesh(shapes::makeSpherinder(0.8, 1.3, s)).volume,
                        uvSphereVolume(s, std::max(2, s / 2)) * 0.8 * 0.8 * 0.8 * 1.3);
    }

    void volumeConvergesToTheClosedFormLikeOneOverNSquared_data() {
        QTest::addColumn<int>("index");
        QTest::addColumn<int>("fineIndex");
        // Pairs of the same shape at n and 2n segments in every direction.
        QTest::newRow("duocylinder 24, 48") << 0 << 1;
        QTest::newRow("spherinder 24, 48") << 2 << 3;
        QTest::newRow("cubinder 24, 48") << 4 << 5;
        QTest::newRow("tiger 16 x 16 x 8, doubled") << 6 << 7;
        QTest::newRow("spheritorus 16 x 12, doubled") << 8 << 9;
        QTest::newRow("torisphere 16 x 12, doubled") << 10 << 11;
    }
    void volumeConvergesToTheClosedFormLikeOneOverNSquared() {
        QFETCH(int, index);
        QFETCH(int, fineIndex);
        const std::vector<Case> pairs{duocylinder(1, 0.6, 24, 24),   duocylinder(1, 0.6, 48, 48),
                                      spherinder(1, 1.5, 24),        spherinder(1, 1.5, 48),
                                      cubinder(0.8, 1.2, 24),        cubinder(0.8, 1.2, 48),
                                      tiger(1, 1.3, 0.5, 16, 16, 8), tiger(1, 1.3, 0.5, 32, 32, 16),
                                      spheritorus(1, 0.5, 16, 12),   spheritorus(1, 0.5, 32, 24),
                                      torisphere(1, 0.5, 16, 12),    torisphere(1, 0.5, 32, 24)};
        const Case &coarse = pairs[static_cast<std::size_t>(index)];
        const Case &fine = pairs[static_cast<std::size_t>(fineIndex)];
        verifySecondOrder(validateMesh(coarse.build()).volume, validateMesh(fine.build()).volume,
                          coarse.volume);
    }

    void sliceThroughTheMiddleIsTheInscribedCrossSection() {
        // At w = 0 each slice is a polyhedron with a closed-form volume; it converges to the
        // solid's cross-section like 1/n².
        QString summary;
        // Duocylinder (n2 even: vertices at w = 0 on the zw circle): inscribed n1-gon × [−r2, r2],
        // towards the cylinder 2π·r1²·r2.
        for (int n : {16, 32}) {
            const double v = sliceVolume(shapes::makeDuocylinder(1, 0.5, n, n), 0.0, &summary);
            verifyClose(v, polygonArea(n, 1) * 1.0);
            QVERIFY2(v > 0, qPrintable(summary));
        }
        verifySecondOrder(polygonArea(16, 1) * 1.0, polygonArea(32, 1) * 1.0, 2 * kPi * 0.5);
        // Cubinder: inscribed n-gon × side, towards the cylinder π·r²·side.
        verifyClose(sliceVolume(shapes::makeCubinder(1, 2, 20), 0.0), polygonArea(20, 1) * 2);
        verifyClose(sliceVolume(shapes::makeCubinder(1, 2, 20), 0.7), polygonArea(20, 1) * 2);
        // Spherinder: the UV polyhedron, towards the ball (4/3)π·r³.
        for (int s : {16, 32})
            verifyClose(sliceVolume(shapes::makeSpherinder(1.2, 1, s), 0.0),
                        uvSphereVolume(s, s / 2) * 1.2 * 1.2 * 1.2);
        verifySecondOrder(uvSphereVolume(16, 8), uvSphereVolume(32, 16), 4.0 / 3.0 * kPi);
        // Tiger (n2 even): the two solid tori (|xy| − R1)² + (|z| − R2)² ≤ r², 4π²·R1·r² in all.
        for (int n : {12, 24})
            verifyClose(sliceVolume(shapes::makeTiger(1.5, 1, 0.4, n, n, n / 2), 0.0),
                        2 * polygonTorusVolume(n, n / 2, 1.5, 0.4));
        verifySecondOrder(2 * polygonTorusVolume(12, 6, 1.5, 0.4),
                          2 * polygonTorusVolume(24, 12, 1.5, 0.4), 4 * kPi * kPi * 1.5 * 0.16);
        // Spheritorus (tube segments even): the spherical shell R − r ≤ |xyz| ≤ R + r between
        // two UV polyhedra, towards (4/3)π·((R + r)³ − (R − r)³).
        const double shell = std::pow(1.4, 3) - std::pow(0.6, 3);
        for (int s : {16, 32})
            verifyClose(sliceVolume(shapes::makeSpheritorus(1, 0.4, s, 8), 0.0),
                        uvSphereVolume(s, s / 2) * shell);
        verifySecondOrder(uvSphereVolume(16, 8) * shell, uvSphereVolume(32, 16) * shell,
                          4.0 / 3.0 * kPi * shell);
        // Torisphere (tube segments a multiple of 4: the small sphere's equator at w = 0): the
        // solid torus (|xy| − R)² + z² ≤ r², 2π²·R·r².
        for (int n : {16, 32})
            verifyClose(sliceVolume(shapes::makeTorisphere(1, 0.4, n, n), 0.0),
                        polygonTorusVolume(n, n, 1, 0.4));
        verifySecondOrder(polygonTorusVolume(16, 16, 1, 0.4), polygonTorusVolume(32, 32, 1, 0.4),
                          2 * kPi * kPi * 0.16);
    }

    void offCentreSliceIsWatertightAndConverges() {
        // A slice at w = c that meets no vertex is no inscribed polyhedron, but it is still
        // watertight and approaches the analytic cross-section: for the spheritorus the shell
        // | |xyz| − R | ≤ √(r² − c²).
        const double c = 0.23, R = 1, r = 0.4, t = std::sqrt(r * r - c * c);
        const double exact = 4.0 / 3.0 * kPi * (std::pow(R + t, 3) - std::pow(R - t, 3));
        std::vector<double> volumes;
        for (int s : {12, 24, 48}) {
            QString summary;
            volumes.push_back(sliceVolume(shapes::makeSpheritorus(R, r, s, s), c, &summary));
            QVERIFY2(volumes.back() > 0, qPrintable(summary));
        }
        // Measured: 14.1%, 4.05%, 1.00% below.
        verifySecondOrder(volumes[0], volumes[1], exact);
        verifySecondOrder(volumes[1], volumes[2], exact);
    }
    void rotatedSlicesAreWatertightAndOutward_data() { addCaseRows(); }
    void rotatedSlicesAreWatertightAndOutward() {
        // A hyperplane in general position cuts every piece and seam of the mesh; the slice is
        // watertight only when the tetrahedra meet face to face everywhere.
        QFETCH(int, index);
        const Case c = cases()[static_cast<std::size_t>(index)].second;
        const PreparedMesh mesh(c.build());
        std::mt19937 rng(static_cast<unsigned>(index));
        std::uniform_real_distribution<double> angle(-kPi, kPi);
        for (int trial = 0; trial < 3; ++trial) {
            PlaneAngles a{};
            for (double &x : a)
                x = angle(rng);
            SliceOptions options;
            options.w = 0.05 * c.scale * trial;
            const test::TriMeshMeasure m =
                test::measureTriMesh(slice(mesh, affineFromLinear(rotationMatrix(a)), options));
            QVERIFY2(m.outward(), m.summary().c_str());
            QCOMPARE(m.repeatedIndexTriangles, std::size_t(0));
        }
    }
    void sliceAfterASmallerMeshIsStillWatertight() {
        // Regression: the slicer keeps per-thread buffers between slices; growing the vertex
        // buffers for a bigger mesh restarted the stamps without clearing the edge stamps, so
        // stale edges looked already cut and the slice tore (boundary edges). One thread, so
        // both slices use the same buffers.
        SliceOptions options;
        options.threads = 1;
        slice(shapes::makeSpheritorus(1, 0.4, 16, 8), Mat5::Identity(), options);
        options.w = 0.23;
        const test::TriMeshMeasure m = test::measureTriMesh(
            slice(shapes::makeSpheritorus(1, 0.4, 48, 48), Mat5::Identity(), options));
        QVERIFY2(m.outward(), m.summary().c_str());
    }

    void badArgumentsThrowNamingTheFunctionAndArgument() {
        const double nan = std::nan("");
        verifyThrows([] { shapes::makeDuocylinder(0, 1); }, "makeDuocylinder: radius1");
        verifyThrows([nan] { shapes::makeDuocylinder(1, nan); }, "makeDuocylinder: radius2");
        verifyThrows([] { shapes::makeDuocylinder(1, 1, 2, 8); }, "makeDuocylinder: segments1");
        verifyThrows([] { shapes::makeDuocylinder(1, 1, 8, 129); }, "makeDuocylinder: segments2");
        verifyThrows([] { shapes::makeSpherinder(-1); }, "makeSpherinder: radius");
        verifyThrows([] { shapes::makeSpherinder(1, 0); }, "makeSpherinder: height");
        verifyThrows([] { shapes::makeSpherinder(1, 1, 1); }, "makeSpherinder: segments");
        verifyThrows([] { shapes::makeCubinder(1, -2); }, "makeCubinder: side");
        verifyThrows([] { shapes::makeCubinder(1, 2, 1000); }, "makeCubinder: segments");
        verifyThrows([] { shapes::makeTiger(1, 0.5, 0.5); },
                     "makeTiger: tubeRadius must be < min(radius1, radius2) = 0.5, got 0.5");
        verifyThrows([] { shapes::makeTiger(1, 1, 0.4, 8, 8, 2); }, "makeTiger: tubeSegments");
        verifyThrows([] { shapes::makeSpheritorus(1, 1.5); },
                     "makeSpheritorus: tubeRadius must be < radius = 1, got 1.5");
        verifyThrows([] { shapes::makeSpheritorus(1, 0.5, 8, 0); },
                     "makeSpheritorus: tubeSegments");
        verifyThrows([] { shapes::makeTorisphere(std::numeric_limits<double>::infinity()); },
                     "makeTorisphere: radius");
        verifyThrows([] { shapes::makeTorisphere(1, 1); }, "makeTorisphere: tubeRadius");
    }

    void pluginListsTheCurvedGeneratorsWithTheirParameters() {
        const std::vector<std::pair<std::string, std::vector<std::string>>> expected{
            {"duocylinder", {"radius1", "radius2", "segments1", "segments2"}},
            {"spherinder", {"radius", "height", "segments"}},
            {"cubinder", {"radius", "side", "segments"}},
            {"tiger",
             {"radius1", "radius2", "tubeRadius", "segments1", "segments2", "tubeSegments"}},
            {"spheritorus", {"radius", "tubeRadius", "segments", "tubeSegments"}},
            {"torisphere", {"radius", "tubeRadius", "segments", "tubeSegments"}}};
        for (const auto &[id, parameters] : expected) {
            const sdk::ShapeGenerator *g = m_registry.shapeGenerator(id);
            QVERIFY2(g, id.c_str());
            QVERIFY(!g->label().empty() && !g->description().empty());
            std::vector<std::string> ids;
            for (const sdk::ParameterSpec &p : g->parameters()) {
                ids.push_back(p.id);
                QVERIFY(!p.label.empty() && !p.description.empty());
                QVERIFY(p.minimum > 0 && p.minimum < p.maximum);
                QVERIFY(p.minimum <= p.defaultValue && p.defaultValue <= p.maximum);
                if (p.type == sdk::ParameterType::Int) {
                    QCOMPARE(p.minimum, double(shapes::kMinCurvedSegments));
                    QCOMPARE(p.maximum, double(shapes::kMaxCurvedSegments));
                }
            }
            QCOMPARE(ids, parameters);
        }
    }
    void pluginDefaultsAreInteractiveAndMatchTheCore() {
        const std::vector<std::pair<std::string, TetMesh4>> core{
            {"duocylinder", shapes::makeDuocylinder()}, {"spherinder", shapes::makeSpherinder()},
            {"cubinder", shapes::makeCubinder()},       {"tiger", shapes::makeTiger()},
            {"spheritorus", shapes::makeSpheritorus()}, {"torisphere", shapes::makeTorisphere()}};
        for (const auto &[id, expected] : core) {
            const sdk::ShapeGenerator *g = m_registry.shapeGenerator(id);
            QVERIFY2(g, id.c_str());
            TetMesh4 mesh;
            std::string error;
            QVERIFY2(g->generate(resolve(*g), mesh, &error), error.c_str());
            QVERIFY2(validateMesh(mesh).valid(), id.c_str());
            QCOMPARE(mesh.positions, expected.positions);
            QCOMPARE(mesh.tets, expected.tets);
            // A few thousand to about 50k tetrahedra.
            QVERIFY2(mesh.tetCount() >= 2000 && mesh.tetCount() <= 50000,
                     qPrintable(QString::number(mesh.tetCount())));
        }
    }
    void pluginParametersReachTheCoreAndBadCombinationsFailWithAMessage() {
        const sdk::ShapeGenerator *g = m_registry.shapeGenerator("tiger");
        QVERIFY(g);
        TetMesh4 mesh;
        std::string error;
        QVERIFY(g->generate(
            resolve(*g, {{"segments1", "5"}, {"segments2", "4"}, {"tubeSegments", "3"}}), mesh,
            &error));
        QCOMPARE(mesh.vertexCount(), std::size_t(5 * 4 * 3));
        QVERIFY(!g->generate(resolve(*g, {{"tubeRadius", "2"}}), mesh, &error));
        QCOMPARE(QString::fromStdString(error),
                 QString("makeTiger: tubeRadius must be < min(radius1, radius2) = 1, got 2"));
        sdk::ResolvedParameters resolved;
        QVERIFY(
            !sdk::resolveParameters(g->parameters(), {{"tubeSegments", "2"}}, resolved, &error));
    }
};

QTEST_GUILESS_MAIN(TestShapesCurved)
#include "test_shapes_curved.moc"
