// repairMesh: welding, dropping degenerate tetrahedra and orienting, on hand-built boundaries.
#include "mesh_builders.h"

#include <fourveo/mesh/validate.h>

#include <QtTest>

#include <algorithm>
#include <random>

using namespace fourveo;

namespace {

// Gives every tetrahedron its own four vertex copies, each moved by less than `jitter`, with a
// colour that records which copy it is.
TetMesh4 explode(const TetMesh4 &mesh, double jitter) {
    TetMesh4 out = mesh;
    out.positions.clear();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> offset(-jitter / 2.0, jitter / 2.0);
    for (Tet &t : out.tets) {
        for (Index &v : t) {
            const Index copy = static_cast<Index>(out.positions.size());
            out.positions.push_back(mesh.positions[v] +
                                    Vec4(offset(rng), offset(rng), offset(rng), offset(rng)));
            out.colors.push_back(Rgba8{static_cast<std::uint8_t>(copy % 256), 0, 0, 255});
            v = copy;
        }
    }
    return out;
}

// A solid Klein bottle: k triangular prisms in a ring, the last glued to the first with its
// triangle mirrored (b and c swapped), so no consistent orientation exists.
TetMesh4 solidKleinBottle(int k) {
    TetMesh4 mesh;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> coord(-1.0, 1.0);
    for (int i = 0; i < 3 * k; ++i)
        mesh.positions.emplace_back(coord(rng), coord(rng), coord(rng), coord(rng));
    auto layer = [&](int i) -> std::array<Index, 3> {
        if (i == k)
            return {0, 2, 1};
        return {Index(3 * i), Index(3 * i + 1), Index(3 * i + 2)};
    };
    for (int i = 0; i < k; ++i) {
        const auto [a, b, c] = layer(i);
        const auto [a2, b2, c2] = layer(i + 1);
        mesh.tets.push_back({a, b, c, a2});
        mesh.tets.push_back({b, c, a2, b2});
        mesh.tets.push_back({c, a2, b2, c2});
    }
    return mesh;
}

// Which vertex each vertex welds into, found by comparing every pair (the lowest-numbered vertex
// within tolerance of a kept one): what findWelds' cells must reproduce.
std::vector<Index> bruteForceWelds(const std::vector<Vec4> &positions, double tolerance) {
    std::vector<Index> target(positions.size());
    std::vector<Index> kept;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        target[i] = static_cast<Index>(i);
        for (Index j : kept) {
            if ((positions[j] - positions[i]).squaredNorm() <= tolerance * tolerance) {
                target[i] = j;
                break;
            }
        }
        if (target[i] == i)
            kept.push_back(static_cast<Index>(i));
    }
    return target;
}

// The welds repairMesh makes, read back through each vertex's colour (its original number).
std::vector<Index> repairWelds(const std::vector<Vec4> &positions, double tolerance) {
    TetMesh4 mesh;
    mesh.positions = positions;
    for (std::size_t i = 0; i < positions.size(); ++i)
        mesh.colors.push_back(Rgba8{static_cast<std::uint8_t>(i & 255),
                                    static_cast<std::uint8_t>((i >> 8) & 255),
                                    static_cast<std::uint8_t>((i >> 16) & 255), 255});
    // One tetrahedron per vertex keeps the renumbering visible: its first corner.
    for (std::size_t i = 0; i < positions.size(); ++i)
        mesh.tets.push_back({static_cast<Index>(i), 0, 0, 0});
    RepairOptions options;
    options.weldTolerance = tolerance;
    options.dropDegenerate = false;
    options.orient = false;
    repairMesh(mesh, options);
    std::vector<Index> target;
    for (const Tet &t : mesh.tets) {
        const Rgba8 c = mesh.colors[t[0]];
        target.push_back(Index(c.r) | Index(c.g) << 8 | Index(c.b) << 16);
    }
    return target;
}

} // namespace

class TestMeshRepair : public QObject {
    Q_OBJECT
private slots:
    void validMeshIsLeftUnchanged() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        const TetMesh4 before = mesh;
        const RepairReport r = repairMesh(mesh);
        QCOMPARE(r.weldedVertices, std::size_t(0));
        QCOMPARE(r.droppedTets, std::size_t(0));
        QCOMPARE(r.flippedTets, std::size_t(0));
        QVERIFY(mesh.tets == before.tets);
        QVERIFY(mesh.positions == before.positions);
    }
    void weldsDuplicatedVerticesWithinTolerance() {
        TetMesh4 mesh = explode(test::makeTesseract(1.0), 1e-12);
        QCOMPARE(mesh.vertexCount(), std::size_t(192));
        QVERIFY(!validateMesh(mesh).closed);
        const RepairReport r = repairMesh(mesh);
        QCOMPARE(r.weldedVertices, std::size_t(192 - 16));
        QCOMPARE(mesh.vertexCount(), std::size_t(16));
        QCOMPARE(mesh.colors.size(), std::size_t(16));
        QCOMPARE(r.flippedTets, std::size_t(0));
        const MeshReport v = validateMesh(mesh);
        QVERIFY(v.valid());
        QVERIFY(std::abs(v.volume - 16.0) < 1e-9);
    }
    void weldedVertexKeepsTheAttributesOfItsFirstCopy() {
        TetMesh4 mesh;
        mesh.positions = {Vec4(0, 0, 0, 0), Vec4(1, 0, 0, 0), Vec4(1e-10, 0, 0, 0),
                          Vec4(2, 0, 0, 0)};
        mesh.colors = {Rgba8{1, 0, 0, 255}, Rgba8{2, 0, 0, 255}, Rgba8{3, 0, 0, 255},
                       Rgba8{4, 0, 0, 255}};
        mesh.addPolyline({2, 1, 3});
        mesh.addPolyline({0, 2}); // collapses to one vertex and disappears
        RepairOptions options;
        options.orient = false;
        const RepairReport r = repairMesh(mesh, options);
        QCOMPARE(r.weldedVertices, std::size_t(1));
        QCOMPARE(mesh.vertexCount(), std::size_t(3));
        QCOMPARE(mesh.colors[0].r, std::uint8_t(1));
        QCOMPARE(mesh.colors[2].r, std::uint8_t(4));
        QCOMPARE(mesh.polylineCount(), std::size_t(1));
        QCOMPARE(mesh.polylineVertices, (std::vector<Index>{0, 1, 2}));
    }
    void verticesFartherThanToleranceStayApart() {
        TetMesh4 mesh = explode(test::makeTesseract(1.0), 1e-6);
        RepairOptions options;
        options.weldTolerance = 1e-9;
        options.orient = false;
        QCOMPARE(repairMesh(mesh, options).weldedVertices, std::size_t(0));
    }
    void zeroToleranceWeldsExactCopiesOnly() {
        TetMesh4 mesh = explode(test::makeTesseract(1.0), 0.0);
        mesh.positions[0] += Vec4(1e-15, 0, 0, 0);
        RepairOptions options;
        options.weldTolerance = 0.0;
        const RepairReport r = repairMesh(mesh, options);
        QCOMPARE(r.weldedVertices, std::size_t(192 - 17));
    }
    void randomlyFlippedTetsComeBackValidAndOutward() {
        TetMesh4 mesh = test::makeSubdividedTesseract(3);
        const std::vector<Tet> original = mesh.tets;
        std::mt19937 rng(11);
        std::size_t flipped = 0;
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            if (rng() % 3 == 0) {
                flipTet(mesh, t);
                ++flipped;
            }
        }
        QVERIFY(flipped > 100);
        QVERIFY(!validateMesh(mesh).oriented);
        const RepairReport r = repairMesh(mesh);
        QCOMPARE(r.flippedTets, flipped);
        QVERIFY(mesh.tets == original);
        QVERIFY(validateMesh(mesh).valid());
    }
    void fullyInsideOutMeshIsTurnedOutward() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        for (std::size_t t = 0; t < mesh.tetCount(); ++t)
            flipTet(mesh, t);
        const RepairReport r = repairMesh(mesh);
        QCOMPARE(r.flippedTets, std::size_t(48));
        const MeshReport v = validateMesh(mesh);
        QVERIFY(v.valid());
        QCOMPARE(v.volume, 16.0);
    }
    void eachComponentIsTurnedOutwardOnItsOwn() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        const TetMesh4 simplex = test::makePentachoron();
        const Index base = static_cast<Index>(mesh.vertexCount());
        for (const Vec4 &p : simplex.positions)
            mesh.positions.push_back(p + Vec4(5, 0, 0, 0));
        for (Tet t : simplex.tets) {
            for (Index &v : t)
                v += base;
            std::swap(t[2], t[3]); // the second component is inside out
            mesh.tets.push_back(t);
        }
        flipTet(mesh, 0); // and one tetrahedron of the first is misoriented
        const RepairReport r = repairMesh(mesh);
        QCOMPARE(r.flippedTets, std::size_t(6));
        const MeshReport v = validateMesh(mesh);
        QVERIFY(v.valid());
        QVERIFY(std::abs(v.volume - (16.0 + 1.0 / 24.0)) < 1e-12);
    }
    void dropsDegenerateTetsAndPerTetDataFollows() {
        TetMesh4 mesh = test::makeTesseract(1.0);
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            mesh.tetColors.push_back(Rgba8{static_cast<std::uint8_t>(t), 0, 0, 255});
            mesh.tetMaterial.push_back(static_cast<std::int32_t>(t % 2));
        }
        mesh.materials = {"a", "b"};
        // A flat tetrahedron inserted at index 6, first in cell 1, and one with a repeated vertex.
        mesh.tets.insert(mesh.tets.begin() + 6, Tet{0, 1, 2, 3});
        mesh.tetColors.insert(mesh.tetColors.begin() + 6, Rgba8{200, 0, 0, 255});
        mesh.tetMaterial.insert(mesh.tetMaterial.begin() + 6, 1);
        for (Index &t : mesh.cellTets)
            if (t >= 6)
                ++t;
        mesh.cellTets.insert(mesh.cellTets.begin() + 6, 6);
        for (std::size_t c = 1; c < mesh.cellOffsets.size(); ++c)
            ++mesh.cellOffsets[c];
        mesh.tets.push_back({4, 5, 5, 6});
        mesh.tetColors.push_back(Rgba8{201, 0, 0, 255});
        mesh.tetMaterial.push_back(0);
        QCOMPARE(validateMesh(mesh).degenerateTets, std::size_t(2));

        const RepairReport r = repairMesh(mesh);
        QCOMPARE(r.droppedTets, std::size_t(2));
        QCOMPARE(mesh.tetCount(), std::size_t(48));
        QCOMPARE(mesh.tetColors.size(), std::size_t(48));
        QCOMPARE(mesh.tetMaterial.size(), std::size_t(48));
        for (std::size_t t = 0; t < 48; ++t) {
            QCOMPARE(mesh.tetColors[t].r, std::uint8_t(t));
            QCOMPARE(mesh.tetMaterial[t], std::int32_t(t % 2));
        }
        QCOMPARE(mesh.cellCount(), std::size_t(8));
        for (std::size_t c = 0; c < 8; ++c) {
            QCOMPARE(mesh.cellOffsets[c + 1] - mesh.cellOffsets[c], Index(6));
            for (Index i = mesh.cellOffsets[c]; i < mesh.cellOffsets[c + 1]; ++i)
                QCOMPARE(mesh.cellTets[i], i);
        }
        QVERIFY(validateMesh(mesh).valid());
    }
    void cellLeftWithoutTetsIsRemoved() {
        TetMesh4 mesh = test::makePentachoron();
        mesh.positions.push_back(Vec4(0, 0, 0, 0));
        mesh.tets.push_back({0, 1, 2, 5}); // 5 welds onto 0: repeated vertex
        mesh.addCell({0, 1, 2, 3, 4});
        mesh.addCell({5});
        const RepairReport r = repairMesh(mesh);
        QCOMPARE(r.weldedVertices, std::size_t(1));
        QCOMPARE(r.droppedTets, std::size_t(1));
        QCOMPARE(mesh.cellCount(), std::size_t(1));
        QVERIFY(validateMesh(mesh).valid());
    }
    void referencesPastTheArraysAreDropped() {
        TetMesh4 mesh = test::makePentachoron();
        mesh.tets.push_back({0, 1, 2, 9}); // invalid vertex: dropped with the degenerate ones
        mesh.addCell({0, 1, 7});           // tetrahedron 7 does not exist
        mesh.addCell({8});                 // nothing left: the cell goes
        mesh.addPolyline({0, 12, 1});      // vertex 12 does not exist
        const RepairReport r = repairMesh(mesh);
        QCOMPARE(r.droppedTets, std::size_t(1));
        QCOMPARE(mesh.cellCount(), std::size_t(1));
        QCOMPARE(mesh.cellTets, (std::vector<Index>{0, 1}));
        QCOMPARE(mesh.polylineVertices, (std::vector<Index>{0, 1}));
        const MeshReport v = validateMesh(mesh);
        QVERIFY(v.valid());
    }
    void nonOrientableComponentIsReportedAndLeftAlone() {
        TetMesh4 mesh = solidKleinBottle(5);
        const std::vector<Tet> before = mesh.tets;
        RepairOptions options;
        options.weldVertices = false;
        options.dropDegenerate = false;
        const RepairReport r = repairMesh(mesh, options);
        QCOMPARE(r.unorientableComponents, std::size_t(1));
        QCOMPARE(r.flippedTets, std::size_t(0));
        QVERIFY(mesh.tets == before);
    }
    void untwistedRingOfPrismsCanBeOriented() {
        // The same ring glued without the mirror is orientable: control for the test above.
        TetMesh4 mesh = solidKleinBottle(5);
        const int k = 5;
        mesh.tets.resize(3 * (k - 1));
        const Index a = 3 * (k - 1), b = a + 1, c = a + 2;
        mesh.tets.push_back({a, b, c, 0});
        mesh.tets.push_back({b, c, 0, 1});
        mesh.tets.push_back({c, 0, 1, 2});
        RepairOptions options;
        options.weldVertices = false;
        options.dropDegenerate = false;
        const RepairReport r = repairMesh(mesh, options);
        QCOMPARE(r.unorientableComponents, std::size_t(0));
        QCOMPARE(validateMesh(mesh).misorientedFaces, std::size_t(0));
    }
    void weldsMatchEveryPairComparisonOnClustersNearCellWalls() {
        // Clusters of points a little closer and a little farther than the tolerance, spread so
        // that many sit near cell walls, plus one far outlier that makes the first cells coarse.
        for (const bool outlier : {false, true}) {
            std::mt19937 rng(outlier ? 5 : 4);
            std::uniform_real_distribution<double> centre(-1.0, 1.0), unit(-1.0, 1.0);
            const double tolerance = 1e-3;
            std::vector<Vec4> points;
            for (int c = 0; c < 300; ++c) {
                const Vec4 at(centre(rng), centre(rng), centre(rng), centre(rng));
                for (int k = 0; k < 6; ++k) {
                    const Vec4 d(unit(rng), unit(rng), unit(rng), unit(rng));
                    const double r = tolerance * (k % 2 ? 0.6 : 1.4) * (0.5 + 0.5 * (k / 2));
                    points.push_back(at + d.normalized() * r);
                }
            }
            if (outlier)
                points.emplace_back(1e9, 0.0, 0.0, 0.0);
            const std::vector<Index> expected = bruteForceWelds(points, tolerance);
            QVERIFY(std::count_if(expected.begin(), expected.end(),
                                  [i = Index(0)](Index t) mutable { return t != i++; }) > 200);
            QVERIFY(repairWelds(points, tolerance) == expected);
        }
    }
    void aDenseClusterBesideAFarOutlierWeldsAsEveryPairComparisonSays() {
        // 12⁴ points 1.5·tolerance apart (none weld) and one 10⁹ away: the spacing-sized cells
        // would put the whole grid in one cell; the retry with fine cells gives the same welds.
        std::vector<Vec4> points;
        const double tolerance = 1e-6;
        for (int a = 0; a < 12; ++a)
            for (int b = 0; b < 12; ++b)
                for (int c = 0; c < 12; ++c)
                    for (int d = 0; d < 12; ++d)
                        points.emplace_back(a, b, c, d);
        for (Vec4 &p : points)
            p *= 1.5 * tolerance;
        points.push_back(points[77] + Vec4(0.5 * tolerance, 0, 0, 0)); // the one weld
        points.emplace_back(1e9, 1e9, 1e9, 1e9);
        const std::vector<Index> target = repairWelds(points, tolerance);
        QCOMPARE(target[points.size() - 2], Index(77));
        for (std::size_t i = 0; i + 2 < points.size(); ++i)
            QCOMPARE(target[i], Index(i));
        QCOMPARE(target.back(), Index(points.size() - 1));
    }
};

QTEST_APPLESS_MAIN(TestMeshRepair)
#include "test_mesh_repair.moc"
