// The flat-celled polytopes (duoprism, 600-cell, 120-cell, hypercube grid): valid solids with
// their f-vectors and closed-form 4-volumes, the standard vertex coordinates, closed slices with
// known 3-volumes, slice volumes that integrate to the 4-volume, argument errors, and the shapes
// plugin listing them with their parameters.
#include "trimesh_measure.h"

#include "solid_check.h"

#include <fourveo/math/transform.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/mesh/validate.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/shapes/polytopes.h>
#include <fourveo/shapes/shapes.h>

#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

using namespace fourveo;

namespace {

const double kPhi = (1.0 + std::sqrt(5.0)) / 2.0;
const double kSqrt5 = std::sqrt(5.0);

// Closed forms per edge⁴ (600-cell, 120-cell) and per edge³ (icosidodecahedron).
const double k600CellVolume = 25.0 * (2.0 + kSqrt5) / 4.0;
const double k120CellVolume = 15.0 * (105.0 + 47.0 * kSqrt5) / 4.0;
const double kIcosidodecahedronVolume = (45.0 + 17.0 * kSqrt5) / 6.0;

double polygonArea(int n, double circumradius) {
    return 0.5 * n * circumradius * circumradius * std::sin(2.0 * kPi / n);
}

double relativeError(double value, double expected) {
    return std::abs(value - expected) / std::abs(expected);
}

// `count` distinct two-vertex feature edges, each as long as one of `lengths`.
void verifyEdges(const TetMesh4 &mesh, std::size_t count, const std::vector<double> &lengths) {
    QCOMPARE(mesh.polylineCount(), count);
    std::set<std::pair<Index, Index>> distinct;
    for (std::size_t p = 0; p < mesh.polylineCount(); ++p) {
        QCOMPARE(mesh.polylineOffsets[p + 1] - mesh.polylineOffsets[p], Index(2));
        const Index a = mesh.polylineVertices[mesh.polylineOffsets[p]];
        const Index b = mesh.polylineVertices[mesh.polylineOffsets[p] + 1];
        QVERIFY(a < mesh.vertexCount() && b < mesh.vertexCount());
        const double l = (mesh.positions[a] - mesh.positions[b]).norm();
        QVERIFY2(std::any_of(lengths.begin(), lengths.end(),
                             [l](double e) { return std::abs(l - e) < 1e-12 * e; }),
                 qPrintable(QString::number(l, 'g', 17)));
        distinct.insert({std::min(a, b), std::max(a, b)});
    }
    QCOMPARE(distinct.size(), count);
}

// Every tetrahedron in exactly one of `cells` cells, and every cell flat: its tetrahedra share
// one outward normal direction, as the tetrahedra of one polyhedral cell must.
void verifyFlatCells(const TetMesh4 &mesh, std::size_t cells) {
    QCOMPARE(mesh.cellCount(), cells);
    QCOMPARE(mesh.cellTets.size(), mesh.tetCount());
    std::vector<int> uses(mesh.tetCount(), 0);
    for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
        QVERIFY(mesh.cellOffsets[c + 1] > mesh.cellOffsets[c]);
        const Vec4 n0 = mesh.tetNormal(mesh.cellTets[mesh.cellOffsets[c]]).normalized();
        for (Index k = mesh.cellOffsets[c]; k < mesh.cellOffsets[c + 1]; ++k) {
            const Index t = mesh.cellTets[k];
            QVERIFY(t < mesh.tetCount());
            ++uses[t];
            QVERIFY((mesh.tetNormal(t).normalized() - n0).norm() < 1e-9);
        }
    }
    for (int u : uses)
        QCOMPARE(u, 1);
}

// How many vertices each cell's tetrahedra use, in cell order.
std::vector<std::size_t> cellVertexCounts(const TetMesh4 &mesh) {
    std::vector<std::size_t> counts;
    for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
        std::set<Index> vertices;
        for (Index k = mesh.cellOffsets[c]; k < mesh.cellOffsets[c + 1]; ++k)
            vertices.insert(mesh.tets[mesh.cellTets[k]].begin(), mesh.tets[mesh.cellTets[k]].end());
        counts.push_back(vertices.size());
    }
    return counts;
}

// The number of 2-faces, counted as the pairs of cells that meet across a triangle (two cells of
// these polytopes share at most one 2-face).
std::size_t adjacentCellPairs(const TetMesh4 &mesh) {
    const std::vector<std::int32_t> cellOf = mesh.cellOfTet();
    std::map<std::array<Index, 3>, std::int32_t> firstCell;
    std::set<std::pair<std::int32_t, std::int32_t>> pairs;
    for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
        for (int skip = 0; skip < 4; ++skip) {
            std::array<Index, 3> face;
            int k = 0;
            for (int i = 0; i < 4; ++i) {
                if (i != skip)
                    face[k++] = mesh.tets[t][i];
            }
            std::sort(face.begin(), face.end());
            const auto [it, inserted] = firstCell.emplace(face, cellOf[t]);
            if (!inserted && it->second != cellOf[t])
                pairs.insert({std::min(it->second, cellOf[t]), std::max(it->second, cellOf[t])});
        }
    }
    return pairs.size();
}

// Vertex sets compared exactly after rounding to 1e-9.
using Key = std::array<long long, 4>;
Key keyOf(const Vec4 &v) {
    return {std::llround(v[0] * 1e9), std::llround(v[1] * 1e9), std::llround(v[2] * 1e9),
            std::llround(v[3] * 1e9)};
}

// Every signed permutation (all or only the even ones) of `base`.
void addSignedPermutations(std::set<Key> &out, const std::array<double, 4> &base, bool evenOnly) {
    std::array<int, 4> perm{0, 1, 2, 3};
    do {
        int inversions = 0;
        for (int i = 0; i < 4; ++i) {
            for (int j = i + 1; j < 4; ++j)
                inversions += perm[i] > perm[j];
        }
        if (evenOnly && inversions % 2 != 0)
            continue;
        for (int signs = 0; signs < 16; ++signs) {
            Vec4 v;
            for (int k = 0; k < 4; ++k)
                v[perm[k]] = ((signs >> k) & 1) ? -base[k] : base[k];
            out.insert(keyOf(v));
        }
    } while (std::next_permutation(perm.begin(), perm.end()));
}

std::set<Key> scaledVertexSet(const TetMesh4 &mesh, double scale) {
    std::set<Key> keys;
    for (const Vec4 &p : mesh.positions)
        keys.insert(keyOf(p * scale));
    return keys;
}

test::TriMeshMeasure sliceAt(const PreparedMesh &mesh, double w, const Mat5 &objectToView) {
    SliceOptions options;
    options.w = w;
    return test::measureTriMesh(slice(mesh, objectToView, options));
}

// Watertight, outward, and the 3-volume within `tolerance` (relative) of `volume`.
void verifySlice(const test::TriMeshMeasure &m, double volume, double tolerance = 1e-12) {
    QVERIFY2(m.watertight, m.summary().c_str());
    QVERIFY2(m.outward(), m.summary().c_str());
    QCOMPARE(m.invalidIndices, std::size_t(0));
    QCOMPARE(m.repeatedIndexTriangles, std::size_t(0));
    if (relativeError(m.volume, volume) > tolerance)
        QFAIL(qPrintable(QStringLiteral("slice volume %1, expected %2 (%3)")
                             .arg(m.volume, 0, 'g', 17)
                             .arg(volume, 0, 'g', 17)
                             .arg(QString::fromStdString(m.summary()))));
}

// ∫ V₃(w) dw over the shape, from its slices. Between two consecutive vertex heights a convex
// polytope's section keeps its combinatorics and its vertices move linearly in w, so V₃ is a
// cubic there and two-point Gauss–Legendre integrates it exactly. Every slice taken must be
// watertight and outward.
double integratedSliceVolume(const TetMesh4 &mesh, const Mat5 &objectToView) {
    std::vector<double> heights;
    for (const Vec4 &p : mesh.positions)
        heights.push_back(transformPoint(objectToView, p)[3]);
    std::sort(heights.begin(), heights.end());
    const double scale = heights.back() - heights.front();
    const PreparedMesh prepared(mesh);
    const double g = 0.5 / std::sqrt(3.0);
    double integral = 0.0;
    double low = heights.front();
    for (double h : heights) {
        if (h - low < 1e-9 * scale)
            continue;
        const double mid = 0.5 * (low + h), d = h - low;
        for (double w : {mid - g * d, mid + g * d}) {
            const test::TriMeshMeasure m = sliceAt(prepared, w, objectToView);
            if (!m.outward()) {
                qWarning("slice at w = %.17g: %s", w, m.summary().c_str());
                return 0.0;
            }
            integral += 0.5 * d * m.volume;
        }
        low = h;
    }
    return integral;
}

Mat5 genericRotation() {
    return affineFromLinear(rotationMatrix({0.31, -0.72, 0.53, 1.1, -0.27, 0.64}));
}

// The length of the chord w = c through the regular q-gon of circumradius r (vertex j at angle
// 2πj/q in the zw plane), from the points where its edges cross the line.
double polygonChord(int q, double r, double c) {
    std::vector<double> crossings;
    for (int j = 0; j < q; ++j) {
        const double a0 = 2.0 * kPi * j / q, a1 = 2.0 * kPi * (j + 1) / q;
        const double z0 = r * std::cos(a0), w0 = r * std::sin(a0);
        const double z1 = r * std::cos(a1), w1 = r * std::sin(a1);
        if ((w0 - c) * (w1 - c) <= 0.0 && w0 != w1)
            crossings.push_back(z0 + (c - w0) / (w1 - w0) * (z1 - z0));
    }
    const auto [lo, hi] = std::minmax_element(crossings.begin(), crossings.end());
    return *hi - *lo;
}

sdk::ResolvedParameters resolve(const sdk::ShapeGenerator &generator,
                                const sdk::ParameterValues &values = {}) {
    sdk::ResolvedParameters resolved;
    std::string error;
    if (!sdk::resolveParameters(generator.parameters(), values, resolved, &error))
        qWarning("%s", error.c_str());
    return resolved;
}

template <class F>
QString invalidArgumentMessage(F &&f) {
    try {
        f();
    } catch (const std::invalid_argument &e) {
        return QString::fromStdString(e.what());
    }
    return QString();
}

} // namespace

class TestShapesPolytopes : public QObject {
    Q_OBJECT
    sdk::PluginRegistry m_registry;

private slots:
    void initTestCase() { m_registry.loadFrom({FOURVEO_SHAPES_PLUGIN_DIR}); }

    // --- 600-cell ---------------------------------------------------------------------------
    void sixHundredCellHasItsFVectorAndVolume_data() {
        QTest::addColumn<double>("radius");
        for (double r : {1.0, 2.5, 0.01})
            QTest::newRow(qPrintable(QString::number(r))) << r;
    }
    void sixHundredCellHasItsFVectorAndVolume() {
        QFETCH(double, radius);
        const TetMesh4 mesh = shapes::make600Cell(radius);
        const double edge = radius / kPhi;
        QCOMPARE(mesh.vertexCount(), std::size_t(120));
        QCOMPARE(mesh.tetCount(), std::size_t(600));
        FOURVEO_VERIFY_SOLID(mesh, k600CellVolume * std::pow(edge, 4));
        verifyEdges(mesh, 720, {edge});
        verifyFlatCells(mesh, 600);
        QCOMPARE(cellVertexCounts(mesh), std::vector<std::size_t>(600, 4));
        QCOMPARE(adjacentCellPairs(mesh), std::size_t(1200));
        for (const Vec4 &p : mesh.positions)
            QVERIFY(std::abs(p.norm() - radius) < 1e-12 * radius);
    }
    void sixHundredCellHasTheStandardVertices() {
        std::set<Key> standard;
        addSignedPermutations(standard, {1.0, 0.0, 0.0, 0.0}, false);
        addSignedPermutations(standard, {0.5, 0.5, 0.5, 0.5}, false);
        addSignedPermutations(standard, {kPhi / 2.0, 0.5, 0.5 / kPhi, 0.0}, true);
        QCOMPARE(standard.size(), std::size_t(120));
        QCOMPARE(scaledVertexSet(shapes::make600Cell(3.0), 1.0 / 3.0), standard);
    }
    void sixHundredCellSliceAtZeroIsAnIcosidodecahedronWithPentagonalCaps() {
        // Vertex-first along w, the equator w = 0 holds 30 vertices: an icosidodecahedron of
        // circumradius R and edge a = R/φ. The 12 edges joining (x, y, z, ±R/2φ) (the two
        // icosahedra next to it, xyz the even permutations of (φ, 1, 0)·R/2) cross it at their
        // midpoints, at distance R·√(φ² + 1)/2 from the centre, straight above the 12 pentagonal
        // faces (at distance √(R² − ρ²), ρ = a/(2 sin 36°) the pentagon's circumradius). So the
        // slice is the icosidodecahedron with a pentagonal pyramid on each pentagon.
        const double r = 1.5, a = r / kPhi;
        const double rho = a / (2.0 * std::sin(kPi / 5.0));
        const double height = r * std::sqrt(kPhi * kPhi + 1.0) / 2.0 - std::sqrt(r * r - rho * rho);
        const double pentagon = std::sqrt(25.0 + 10.0 * kSqrt5) / 4.0 * a * a;
        const double volume = kIcosidodecahedronVolume * a * a * a + 12.0 * pentagon * height / 3.0;
        // Surface: the 20 triangles, and 5 triangles of base a per pyramid, whose slant height
        // runs from the apex to the pentagon's inradius a/(2 tan 36°).
        const double inradius = a / (2.0 * std::tan(kPi / 5.0));
        const double area =
            20.0 * std::sqrt(3.0) / 4.0 * a * a + 60.0 * 0.5 * a * std::hypot(height, inradius);
        const test::TriMeshMeasure m =
            sliceAt(PreparedMesh(shapes::make600Cell(r)), 0.0, Mat5::Identity());
        verifySlice(m, volume);
        QVERIFY(relativeError(m.area, area) < 1e-12);
        QCOMPARE(m.triangles, std::size_t(20 + 12 * 5));
    }
    void sixHundredCellSlicesIntegrateToItsVolume() {
        const TetMesh4 mesh = shapes::make600Cell(1.0);
        const double volume = k600CellVolume * std::pow(1.0 / kPhi, 4);
        QVERIFY(relativeError(integratedSliceVolume(mesh, Mat5::Identity()), volume) < 1e-9);
        QVERIFY(relativeError(integratedSliceVolume(mesh, genericRotation()), volume) < 1e-9);
    }

    // --- 120-cell ---------------------------------------------------------------------------
    void hundredTwentyCellHasItsFVectorAndVolume_data() {
        QTest::addColumn<double>("radius");
        for (double r : {1.0, 4.0, 0.05})
            QTest::newRow(qPrintable(QString::number(r))) << r;
    }
    void hundredTwentyCellHasItsFVectorAndVolume() {
        QFETCH(double, radius);
        const TetMesh4 mesh = shapes::make120Cell(radius);
        const double edge = radius / (kPhi * kPhi * std::sqrt(2.0));
        QCOMPARE(mesh.vertexCount(), std::size_t(600));
        QCOMPARE(mesh.tetCount(), std::size_t(120 * 27));
        FOURVEO_VERIFY_SOLID(mesh, k120CellVolume * std::pow(edge, 4));
        verifyEdges(mesh, 1200, {edge});
        verifyFlatCells(mesh, 120);
        QCOMPARE(cellVertexCounts(mesh), std::vector<std::size_t>(120, 20));
        QCOMPARE(adjacentCellPairs(mesh), std::size_t(720));
        for (const Vec4 &p : mesh.positions)
            QVERIFY(std::abs(p.norm() - radius) < 1e-12 * radius);
    }
    void hundredTwentyCellHasTheStandardVertices() {
        std::set<Key> standard;
        const double ip = 1.0 / kPhi, ip2 = ip * ip, p2 = kPhi * kPhi;
        addSignedPermutations(standard, {0.0, 0.0, 2.0, 2.0}, false);
        addSignedPermutations(standard, {1.0, 1.0, 1.0, kSqrt5}, false);
        addSignedPermutations(standard, {ip2, kPhi, kPhi, kPhi}, false);
        addSignedPermutations(standard, {ip, ip, ip, p2}, false);
        addSignedPermutations(standard, {0.0, ip2, 1.0, p2}, true);
        addSignedPermutations(standard, {0.0, ip, kPhi, kSqrt5}, true);
        addSignedPermutations(standard, {ip, 1.0, kPhi, 2.0}, true);
        QCOMPARE(standard.size(), std::size_t(600));
        // Circumradius √8 is the standard list itself.
        QCOMPARE(scaledVertexSet(shapes::make120Cell(std::sqrt(8.0)), 1.0), standard);
    }
    void hundredTwentyCellSlicesAreClosedAndIntegrateToItsVolume() {
        const TetMesh4 mesh = shapes::make120Cell(2.0);
        const double edge = 2.0 / (kPhi * kPhi * std::sqrt(2.0));
        const double volume = k120CellVolume * std::pow(edge, 4);
        const test::TriMeshMeasure middle = sliceAt(PreparedMesh(mesh), 0.0, Mat5::Identity());
        QVERIFY2(middle.outward(), middle.summary().c_str());
        QVERIFY(relativeError(integratedSliceVolume(mesh, Mat5::Identity()), volume) < 1e-9);
        QVERIFY(relativeError(integratedSliceVolume(mesh, genericRotation()), volume) < 1e-9);
    }

    // --- duoprism ---------------------------------------------------------------------------
    void duoprismHasItsFVectorAndVolume_data() {
        QTest::addColumn<int>("p");
        QTest::addColumn<int>("q");
        QTest::addColumn<double>("rp");
        QTest::addColumn<double>("rq");
        QTest::newRow("3,3") << 3 << 3 << 1.0 << 1.0;
        QTest::newRow("3,4") << 3 << 4 << 1.0 << 2.0;
        QTest::newRow("5,7") << 5 << 7 << 0.5 << 1.5;
        QTest::newRow("8,3") << 8 << 3 << 2.0 << 0.25;
        QTest::newRow("3,128") << 3 << 128 << 1.0 << 1.0;
        QTest::newRow("128,128") << 128 << 128 << 3.0 << 1.0;
    }
    void duoprismHasItsFVectorAndVolume() {
        QFETCH(int, p);
        QFETCH(int, q);
        QFETCH(double, rp);
        QFETCH(double, rq);
        const TetMesh4 mesh = shapes::makeDuoprism(p, q, rp, rq);
        const auto P = std::size_t(p), Q = std::size_t(q);
        QCOMPARE(mesh.vertexCount(), P * Q);
        // Each q-gonal prism is coned from a vertex over 3(q − 2) triangles, and likewise.
        QCOMPARE(mesh.tetCount(), 6 * P * Q - 6 * P - 6 * Q);
        FOURVEO_VERIFY_SOLID(mesh, polygonArea(p, rp) * polygonArea(q, rq));
        verifyEdges(mesh, 2 * P * Q, {2.0 * rp * std::sin(kPi / p), 2.0 * rq * std::sin(kPi / q)});
        verifyFlatCells(mesh, P + Q);
        QCOMPARE(adjacentCellPairs(mesh), P * Q + P + Q);
        // First the p q-gonal prisms (2q vertices), then the q p-gonal prisms (2p).
        std::vector<std::size_t> prisms(P, 2 * Q);
        prisms.insert(prisms.end(), Q, 2 * P);
        QCOMPARE(cellVertexCounts(mesh), prisms);
        for (int i = 0; i < p; ++i) {
            for (int j = 0; j < q; ++j) {
                const Vec4 expected(
                    rp * std::cos(2.0 * kPi * i / p), rp * std::sin(2.0 * kPi * i / p),
                    rq * std::cos(2.0 * kPi * j / q), rq * std::sin(2.0 * kPi * j / q));
                QVERIFY((mesh.positions[std::size_t(i * q + j)] - expected).norm() < 1e-12);
            }
        }
    }
    void duoprismFourFourIsATesseract() {
        // Squares of circumradius √2 have edge 2: the tesseract [−1, 1]⁴ rotated by 45° in xy
        // and zw.
        const TetMesh4 mesh = shapes::makeDuoprism(4, 4, std::sqrt(2.0), std::sqrt(2.0));
        FOURVEO_VERIFY_SOLID(mesh, 16.0);
        QCOMPARE(mesh.tetCount(), shapes::makeHypercube(2.0).tetCount());
        verifyEdges(mesh, 32, {2.0});
    }
    void duoprismSliceAtZeroIsAPrism_data() {
        QTest::addColumn<int>("p");
        QTest::addColumn<int>("q");
        QTest::newRow("3,3") << 3 << 3;
        QTest::newRow("5,4") << 5 << 4;
        QTest::newRow("6,7") << 6 << 7;
        QTest::newRow("4,12") << 4 << 12;
    }
    void duoprismSliceAtZeroIsAPrism() {
        // w = 0 cuts the q-gon along its z axis, from the vertex at z = r to the opposite vertex
        // (q even) or the opposite edge's midpoint at z = −r·cos(π/q) (q odd): the slice is the
        // p-gon extruded along z by that chord.
        QFETCH(int, p);
        QFETCH(int, q);
        const double rp = 1.25, rq = 0.75;
        const double chord = q % 2 == 0 ? 2.0 * rq : rq * (1.0 + std::cos(kPi / q));
        const test::TriMeshMeasure m =
            sliceAt(PreparedMesh(shapes::makeDuoprism(p, q, rp, rq)), 0.0, Mat5::Identity());
        verifySlice(m, polygonArea(p, rp) * chord);
        QVERIFY(std::abs(m.boundsMax.z() - rq) < 1e-12);
        QVERIFY(std::abs(m.boundsMin.z() - (rq - chord)) < 1e-12);
    }
    void duoprismSliceOffCentreIsAPrismOverTheChord() {
        for (const auto &[p, q] : {std::pair{3, 5}, std::pair{7, 6}}) {
            const double rp = 1.0, rq = 2.0, c = 0.3 * rq;
            const test::TriMeshMeasure m =
                sliceAt(PreparedMesh(shapes::makeDuoprism(p, q, rp, rq)), c, Mat5::Identity());
            verifySlice(m, polygonArea(p, rp) * polygonChord(q, rq, c));
        }
    }
    void duoprismSlicesIntegrateToItsVolume() {
        const TetMesh4 mesh = shapes::makeDuoprism(5, 7, 1.0, 1.5);
        const double volume = polygonArea(5, 1.0) * polygonArea(7, 1.5);
        QVERIFY(relativeError(integratedSliceVolume(mesh, Mat5::Identity()), volume) < 1e-9);
        QVERIFY(relativeError(integratedSliceVolume(mesh, genericRotation()), volume) < 1e-9);
    }

    // --- hypercube grid ---------------------------------------------------------------------
    void hypercubeGridHasCountTesseracts_data() {
        QTest::addColumn<QVector<int>>("n");
        QTest::addColumn<double>("size");
        QTest::addColumn<double>("spacing");
        QTest::newRow("1,1,1,1") << QVector<int>{1, 1, 1, 1} << 2.0 << 2.0;
        QTest::newRow("2,3,1,2") << QVector<int>{2, 3, 1, 2} << 1.0 << 1.5;
        QTest::newRow("3,1,1,3 touching") << QVector<int>{3, 1, 1, 3} << 0.5 << 0.5;
    }
    void hypercubeGridHasCountTesseracts() {
        QFETCH(QVector<int>, n);
        QFETCH(double, size);
        QFETCH(double, spacing);
        const TetMesh4 mesh = shapes::makeHypercubeGrid(n[0], n[1], n[2], n[3], size, spacing);
        const auto count = std::size_t(n[0] * n[1] * n[2] * n[3]);
        QCOMPARE(mesh.vertexCount(), 16 * count);
        FOURVEO_VERIFY_SOLID(mesh, double(count) * std::pow(size, 4));
        verifyEdges(mesh, 32 * count, {size});
        verifyFlatCells(mesh, 8 * count);
        const MeshReport r = validateMesh(mesh);
        for (int axis = 0; axis < 4; ++axis) {
            const double half = 0.5 * ((n[axis] - 1) * spacing + size);
            QVERIFY(std::abs(r.boundsMax[axis] - half) < 1e-12);
            QVERIFY(std::abs(r.boundsMin[axis] + half) < 1e-12);
        }
    }
    void hypercubeGridSliceShowsTheMiddleLayerOfCubes() {
        // nw = 3: w = 0 is the centre of the middle layer, nx·ny·nz cubes of size³.
        const PreparedMesh odd(shapes::makeHypercubeGrid(2, 3, 2, 3, 1.0, 1.5));
        verifySlice(sliceAt(odd, 0.0, Mat5::Identity()), 12.0);
        verifySlice(sliceAt(odd, 1.5 + 0.4, Mat5::Identity()), 12.0);
        // nw = 2 with spacing > size: w = 0 lies in the gap between the layers.
        const PreparedMesh even(shapes::makeHypercubeGrid(2, 2, 2, 2, 1.0, 2.0));
        QVERIFY(slice(even, Mat5::Identity()).triangles.empty());
    }

    // --- arguments --------------------------------------------------------------------------
    void invalidArgumentsNameTheFunctionAndArgument() {
        using namespace shapes;
        QCOMPARE(invalidArgumentMessage([] { makeDuoprism(2, 4); }),
                 QString("makeDuoprism: p must be in [3, 128], got 2"));
        QCOMPARE(invalidArgumentMessage([] { makeDuoprism(3, 129); }),
                 QString("makeDuoprism: q must be in [3, 128], got 129"));
        QVERIFY(invalidArgumentMessage([] {
                    makeDuoprism(3, 3, 0.0, 1.0);
                }).startsWith("makeDuoprism: radiusP must be a finite number > 0"));
        QVERIFY(invalidArgumentMessage([] {
                    makeDuoprism(3, 3, 1.0, std::nan(""));
                }).startsWith("makeDuoprism: radiusQ must be a finite number > 0"));
        QCOMPARE(invalidArgumentMessage([] { make600Cell(-1.0); }),
                 QString("make600Cell: circumradius must be a finite number > 0, got -1"));
        QVERIFY(invalidArgumentMessage([] {
                    make120Cell(HUGE_VAL);
                }).startsWith("make120Cell: circumradius must be a finite number > 0"));
        QVERIFY(invalidArgumentMessage([] {
                    makeHypercubeGrid(1, 0, 1, 1);
                }).startsWith("makeHypercubeGrid: ny must be in"));
        QCOMPARE(invalidArgumentMessage([] { makeHypercubeGrid(1, 1, 1, 1, 2.0, 1.0); }),
                 QString("makeHypercubeGrid: spacing must be >= size"));
        QVERIFY(invalidArgumentMessage([] {
                    makeHypercubeGrid(64, 64, 64, 2);
                }).startsWith("makeHypercubeGrid: nx·ny·nz·nw must be in [1, 262144]"));
    }

    // --- the plugin -------------------------------------------------------------------------
    void pluginListsThePolytopesWithTheirParameters() {
        auto idsOf = [this](const std::string &generator) {
            std::vector<std::string> ids;
            const sdk::ShapeGenerator *g = m_registry.shapeGenerator(generator);
            if (!g)
                return ids;
            for (const sdk::ParameterSpec &p : g->parameters())
                ids.push_back(p.id);
            return ids;
        };
        QCOMPARE(idsOf("duoprism"), (std::vector<std::string>{"p", "q", "radius_p", "radius_q"}));
        QCOMPARE(idsOf("600-cell"), std::vector<std::string>{"circumradius"});
        QCOMPARE(idsOf("120-cell"), std::vector<std::string>{"circumradius"});
        QCOMPARE(idsOf("hypercube-grid"),
                 (std::vector<std::string>{"nx", "ny", "nz", "nw", "size", "spacing"}));
        for (const char *id : {"duoprism", "600-cell", "120-cell", "hypercube-grid"}) {
            const sdk::ShapeGenerator *g = m_registry.shapeGenerator(id);
            QVERIFY(!g->label().empty() && !g->description().empty());
            for (const sdk::ParameterSpec &p : g->parameters()) {
                QVERIFY(!p.label.empty() && !p.description.empty());
                QVERIFY(p.minimum > 0.0 && p.minimum < p.maximum);
                QVERIFY(p.minimum <= p.defaultValue && p.defaultValue <= p.maximum);
            }
        }
        const auto &duoprism = m_registry.shapeGenerator("duoprism")->parameters();
        QCOMPARE(duoprism[0].type, sdk::ParameterType::Int);
        QCOMPARE(duoprism[0].minimum, 3.0);
        QCOMPARE(duoprism[0].maximum, double(shapes::kMaxDuoprismSides));
    }
    void pluginDefaultsMatchTheCoreFunctions() {
        const std::vector<std::pair<std::string, TetMesh4>> core{
            {"duoprism", shapes::makeDuoprism()},
            {"600-cell", shapes::make600Cell()},
            {"120-cell", shapes::make120Cell()},
            {"hypercube-grid", shapes::makeHypercubeGrid(2, 2, 2, 2, 1.0, 2.0)}};
        for (const auto &[id, expected] : core) {
            const sdk::ShapeGenerator *g = m_registry.shapeGenerator(id);
            QVERIFY2(g, id.c_str());
            TetMesh4 mesh;
            std::string error;
            QVERIFY2(g->generate(resolve(*g), mesh, &error), error.c_str());
            QVERIFY2(validateMesh(mesh).valid(), id.c_str());
            QCOMPARE(mesh.positions, expected.positions);
            QCOMPARE(mesh.tets, expected.tets);
            QCOMPARE(mesh.cellCount(), expected.cellCount());
            QCOMPARE(mesh.polylineCount(), expected.polylineCount());
        }
    }
    void pluginParametersReachTheGenerators() {
        TetMesh4 mesh;
        const sdk::ShapeGenerator *duo = m_registry.shapeGenerator("duoprism");
        QVERIFY(duo->generate(
            resolve(*duo, {{"p", "5"}, {"q", "6"}, {"radius_p", "2"}, {"radius_q", "0.5"}}), mesh,
            nullptr));
        QCOMPARE(mesh.vertexCount(), std::size_t(30));
        QVERIFY(relativeError(validateMesh(mesh).volume,
                              polygonArea(5, 2.0) * polygonArea(6, 0.5)) < 1e-12);

        const sdk::ShapeGenerator *cell = m_registry.shapeGenerator("600-cell");
        QVERIFY(cell->generate(resolve(*cell, {{"circumradius", "3"}}), mesh, nullptr));
        QVERIFY(std::abs(mesh.positions[0].norm() - 3.0) < 1e-12);

        const sdk::ShapeGenerator *grid = m_registry.shapeGenerator("hypercube-grid");
        QVERIFY(grid->generate(resolve(*grid, {{"nx", "3"}, {"nw", "1"}, {"size", "0.5"}}), mesh,
                               nullptr));
        QCOMPARE(mesh.cellCount(), std::size_t(3 * 2 * 2 * 1 * 8));
    }
    void pluginReportsCrossParameterErrors() {
        // Ranges cannot express spacing >= size or the product limit: generate fails with the
        // core's message instead.
        const sdk::ShapeGenerator *grid = m_registry.shapeGenerator("hypercube-grid");
        TetMesh4 mesh;
        std::string error;
        QVERIFY(!grid->generate(resolve(*grid, {{"size", "3"}, {"spacing", "2"}}), mesh, &error));
        QCOMPARE(QString::fromStdString(error),
                 QString("makeHypercubeGrid: spacing must be >= size"));
        QVERIFY(!grid->generate(resolve(*grid, {{"nx", "64"}, {"ny", "64"}, {"nz", "64"}}), mesh,
                                &error));
        QVERIFY(QString::fromStdString(error).startsWith("makeHypercubeGrid: nx·ny·nz·nw"));
        sdk::ResolvedParameters bad;
        bad.numbers = {{"p", 2.0}, {"q", 4.0}, {"radius_p", 1.0}, {"radius_q", 1.0}};
        QVERIFY(!m_registry.shapeGenerator("duoprism")->generate(bad, mesh, &error));
        QCOMPARE(QString::fromStdString(error),
                 QString("makeDuoprism: p must be in [3, 128], got 2"));
    }
};

QTEST_GUILESS_MAIN(TestShapesPolytopes)
#include "test_shapes_polytopes.moc"
