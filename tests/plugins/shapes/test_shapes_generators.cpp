// The shape generators: every shape is a closed, consistently oriented, outward boundary without
// degenerate tetrahedra, with its analytic 4-volume, feature edges and cells.
#include "solid_check.h"

#include <fourveo/math/vector4.h>
#include <fourveo/mesh/validate.h>
#include <fourveo/shapes/shapes.h>

#include <QtTest>

#include <cmath>
#include <set>
#include <stdexcept>

using namespace fourveo;

namespace {

// Every tetrahedron belongs to exactly one cell; `cells` cells of `tetsPerCell` tetrahedra
// (0: any number).
void verifyCells(const TetMesh4 &mesh, std::size_t cells, std::size_t tetsPerCell = 0) {
    QCOMPARE(mesh.cellCount(), cells);
    QCOMPARE(mesh.cellTets.size(), mesh.tetCount());
    std::vector<int> uses(mesh.tetCount(), 0);
    for (Index t : mesh.cellTets) {
        QVERIFY(t < mesh.tetCount());
        ++uses[t];
    }
    for (int u : uses)
        QCOMPARE(u, 1);
    if (tetsPerCell != 0) {
        for (std::size_t c = 0; c < mesh.cellCount(); ++c)
            QCOMPARE(std::size_t(mesh.cellOffsets[c + 1] - mesh.cellOffsets[c]), tetsPerCell);
    }
}

// `count` distinct two-vertex feature edges, each of length `length`.
void verifyEdges(const TetMesh4 &mesh, std::size_t count, double length) {
    QCOMPARE(mesh.polylineCount(), count);
    std::set<std::pair<Index, Index>> distinct;
    for (std::size_t p = 0; p < mesh.polylineCount(); ++p) {
        QCOMPARE(mesh.polylineOffsets[p + 1] - mesh.polylineOffsets[p], Index(2));
        const Index a = mesh.polylineVertices[mesh.polylineOffsets[p]];
        const Index b = mesh.polylineVertices[mesh.polylineOffsets[p] + 1];
        QVERIFY(a < mesh.vertexCount() && b < mesh.vertexCount());
        QVERIFY(std::abs((mesh.positions[a] - mesh.positions[b]).norm() - length) < 1e-12);
        distinct.insert({std::min(a, b), std::max(a, b)});
    }
    QCOMPARE(distinct.size(), count);
}

double hypersphereVolume(double r) {
    return 0.5 * kPi * kPi * r * r * r * r;
}

} // namespace

class TestShapesGenerators : public QObject {
    Q_OBJECT
private slots:
    void hypercubeOfSizeTwoHasVolumeSixteen() {
        const TetMesh4 mesh = shapes::makeHypercube(2.0);
        QCOMPARE(mesh.vertexCount(), std::size_t(16));
        QCOMPARE(mesh.tetCount(), std::size_t(48));
        FOURVEO_VERIFY_SOLID(mesh, 16.0);
        for (const Vec4 &p : mesh.positions)
            QCOMPARE(p.cwiseAbs(), Vec4(1, 1, 1, 1));
    }
    void hypercubeVolumeScalesWithSizeToTheFourth() {
        FOURVEO_VERIFY_SOLID(shapes::makeHypercube(0.5), 0.0625);
        FOURVEO_VERIFY_SOLID(shapes::makeHypercube(3.0), 81.0);
    }
    void hypercubeHasEightCubicCellsAndThirtyTwoEdges() {
        const TetMesh4 mesh = shapes::makeHypercube(2.0);
        verifyCells(mesh, 8, 6);
        verifyEdges(mesh, 32, 2.0);
    }
    void hypercubeTetNormalsAreTheAxisOfTheirCell() {
        // Pinned (docs/conventions.md): the cell at w = +1 has normal +w, and so on per axis.
        const TetMesh4 mesh = shapes::makeHypercube(2.0);
        std::array<int, 8> perCell{};
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            const Vec4 n = mesh.tetNormal(t).normalized();
            int axis = -1;
            for (int a = 0; a < 4; ++a) {
                if (std::abs(std::abs(n[a]) - 1.0) < 1e-12)
                    axis = a;
            }
            QVERIFY(axis >= 0);
            for (const Index v : mesh.tets[t])
                QCOMPARE(mesh.positions[v][axis], n[axis]);
            ++perCell[2 * axis + (n[axis] > 0 ? 1 : 0)];
        }
        for (int count : perCell)
            QCOMPARE(count, 6);
    }
    void hypercubeCellsAreFlatCubes() {
        // Each cell's six tetrahedra share one constant coordinate and fill a cube of volume 8.
        const TetMesh4 mesh = shapes::makeHypercube(2.0);
        for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
            double volume3 = 0.0;
            for (Index i = mesh.cellOffsets[c]; i < mesh.cellOffsets[c + 1]; ++i)
                volume3 += mesh.tetNormal(mesh.cellTets[i]).norm() / 6.0;
            QVERIFY(std::abs(volume3 - 8.0) < 1e-12);
        }
    }

    void hypersphereIsValidAtEverySegmentCount() {
        for (int s = 1; s <= 10; ++s) {
            const TetMesh4 mesh = shapes::makeHypersphere(1.0, s);
            QCOMPARE(mesh.tetCount(), std::size_t(48) * s * s * s);
            const MeshReport r = validateMesh(mesh);
            QVERIFY2(r.valid(), qPrintable(QString::number(s)));
            verifyCells(mesh, std::size_t(8) * s * s * s, 6);
        }
    }
    void hypersphereVerticesAndNormalsAreRadial() {
        const double radius = 2.5;
        const TetMesh4 mesh = shapes::makeHypersphere(radius, 6);
        QCOMPARE(mesh.normals.size(), mesh.vertexCount());
        // The boundary lattice of a 6-subdivided tesseract: 7⁴ − 5⁴ points.
        QCOMPARE(mesh.vertexCount(), std::size_t(7 * 7 * 7 * 7 - 5 * 5 * 5 * 5));
        for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
            QVERIFY(std::abs(mesh.positions[v].norm() - radius) < 1e-12);
            QVERIFY(std::abs(mesh.normals[v].norm() - 1.0) < 1e-12);
            QVERIFY((mesh.normals[v] * radius - mesh.positions[v]).norm() < 1e-12);
        }
    }
    void hypersphereTetNormalsPointAwayFromTheCentre() {
        const TetMesh4 mesh = shapes::makeHypersphere(1.0, 5);
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            const Tet &k = mesh.tets[t];
            const Vec4 centroid = 0.25 * (mesh.positions[k[0]] + mesh.positions[k[1]] +
                                          mesh.positions[k[2]] + mesh.positions[k[3]]);
            QVERIFY(mesh.tetNormal(t).dot(centroid) > 0.0);
        }
    }
    void hypersphereVolumeGrowsMonotonicallyTowardsTheBallFromBelow() {
        const double radius = 1.5;
        const double exact = hypersphereVolume(radius);
        double previous = 0.0;
        double previousError = 1.0;
        for (int s = 1; s <= 16; ++s) {
            const double volume = validateMesh(shapes::makeHypersphere(radius, s)).volume;
            const double error = (exact - volume) / exact;
            QVERIFY2(volume > previous, qPrintable(QString::number(s)));
            QVERIFY2(volume < exact, qPrintable(QString::number(s)));
            QVERIFY(error < previousError);
            previous = volume;
            previousError = error;
        }
        // The error falls like 1/segments² (measured: 3.0% at 8, 0.75% at 16).
        QVERIFY(previousError < 0.01);
    }
    void hypersphereReachesAMillionTetrahedra() {
        const TetMesh4 mesh = shapes::makeHypersphere(1.0, 28);
        QVERIFY(mesh.tetCount() >= 1000000);
        const MeshReport r = validateMesh(mesh);
        QVERIFY(r.valid());
        QVERIFY(r.volume < hypersphereVolume(1.0));
        QVERIFY(r.volume > 0.997 * hypersphereVolume(1.0));
    }
    void hypersphereWireframeIsTheSubCubeGridLines() {
        const int s = 4;
        const TetMesh4 mesh = shapes::makeHypersphere(1.0, s);
        // Per axis, the lattice lines whose three fixed coordinates are not all interior.
        QCOMPARE(mesh.polylineCount(),
                 std::size_t(4 * ((s + 1) * (s + 1) * (s + 1) - (s - 1) * (s - 1) * (s - 1))));
        for (std::size_t p = 0; p < mesh.polylineCount(); ++p) {
            QCOMPARE(mesh.polylineOffsets[p + 1] - mesh.polylineOffsets[p], Index(s + 1));
            // Consecutive vertices are joined by a mesh edge: they share a tetrahedron.
        }
        std::set<std::pair<Index, Index>> meshEdges;
        for (const Tet &t : mesh.tets) {
            for (int a = 0; a < 4; ++a) {
                for (int b = a + 1; b < 4; ++b)
                    meshEdges.insert({std::min(t[a], t[b]), std::max(t[a], t[b])});
            }
        }
        for (std::size_t i = 0; i + 1 < mesh.polylineVertices.size(); ++i) {
            if (std::find(mesh.polylineOffsets.begin(), mesh.polylineOffsets.end(), i + 1) !=
                mesh.polylineOffsets.end())
                continue;
            const Index a = mesh.polylineVertices[i], b = mesh.polylineVertices[i + 1];
            QVERIFY(meshEdges.count({std::min(a, b), std::max(a, b)}) == 1);
        }
    }

    void pentachoronHasTheRegularSimplexVolume() {
        for (double r : {1.0, 0.7, 3.0}) {
            const TetMesh4 mesh = shapes::makePentachoron(r);
            QCOMPARE(mesh.vertexCount(), std::size_t(5));
            QCOMPARE(mesh.tetCount(), std::size_t(5));
            // Regular 5-cell with circumradius r: edge a = r·√(5/2), volume √5/96·a⁴.
            const double a = r * std::sqrt(2.5);
            FOURVEO_VERIFY_SOLID(mesh, std::sqrt(5.0) / 96.0 * a * a * a * a, 1e-12);
            verifyCells(mesh, 5, 1);
            verifyEdges(mesh, 10, a);
            for (const Vec4 &p : mesh.positions)
                QVERIFY(std::abs(p.norm() - r) < 1e-12);
        }
    }
    void hexadecachoronHasVolumeTwoThirdsRToTheFourth() {
        for (double r : {1.0, 2.0}) {
            const TetMesh4 mesh = shapes::makeHexadecachoron(r);
            QCOMPARE(mesh.vertexCount(), std::size_t(8));
            QCOMPARE(mesh.tetCount(), std::size_t(16));
            FOURVEO_VERIFY_SOLID(mesh, 2.0 / 3.0 * r * r * r * r);
            verifyCells(mesh, 16, 1);
            verifyEdges(mesh, 24, std::sqrt(2.0) * r);
            for (const Vec4 &p : mesh.positions)
                QCOMPARE(p.cwiseAbs().maxCoeff(), r);
        }
    }
    void icositetrachoronHasVolumeEightScaleToTheFourth() {
        for (double scale : {1.0, 0.5}) {
            const TetMesh4 mesh = shapes::makeIcositetrachoron(scale);
            QCOMPARE(mesh.vertexCount(), std::size_t(24));
            FOURVEO_VERIFY_SOLID(mesh, 8.0 * scale * scale * scale * scale);
            // Each octahedron is pulled from one vertex to the 4 faces away from it.
            verifyCells(mesh, 24, 4);
            verifyEdges(mesh, 96, std::sqrt(2.0) * scale);
            for (const Vec4 &p : mesh.positions) {
                QCOMPARE((p.cwiseAbs().array() == scale).count(), Eigen::Index(2));
                QCOMPARE((p.array() == 0.0).count(), Eigen::Index(2));
            }
        }
    }
    void icositetrachoronCellsAreFlatOctahedra() {
        // Every cell's tetrahedra lie in one hyperplane and add up to the octahedron of edge √2:
        // 3-volume (√2/3)·(√2)³ = 4/3.
        const TetMesh4 mesh = shapes::makeIcositetrachoron(1.0);
        for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
            const Vec4 n = mesh.tetNormal(mesh.cellTets[mesh.cellOffsets[c]]).normalized();
            double volume3 = 0.0;
            for (Index i = mesh.cellOffsets[c]; i < mesh.cellOffsets[c + 1]; ++i) {
                const Vec4 ni = mesh.tetNormal(mesh.cellTets[i]);
                QVERIFY((ni.normalized() - n).norm() < 1e-12);
                volume3 += ni.norm() / 6.0;
            }
            QVERIFY(std::abs(volume3 - 4.0 / 3.0) < 1e-12);
        }
    }
    void hypercrystalIsADodecahedralPrism() {
        for (auto [edge, height] :
             {std::pair{1.0, 1.0}, std::pair{0.5, 2.0}, std::pair{2.0, 0.3}}) {
            const TetMesh4 mesh = shapes::makeHypercrystal(edge, height);
            QCOMPARE(mesh.vertexCount(), std::size_t(40));
            const double dodecahedron = (15.0 + 7.0 * std::sqrt(5.0)) / 4.0 * edge * edge * edge;
            FOURVEO_VERIFY_SOLID(mesh, dodecahedron * height);
            verifyCells(mesh, 14);
            // 30 edges on each dodecahedron and 20 along w.
            QCOMPARE(mesh.polylineCount(), std::size_t(80));
            std::size_t alongW = 0, inDodecahedra = 0;
            for (std::size_t p = 0; p < mesh.polylineCount(); ++p) {
                const Vec4 d = mesh.positions[mesh.polylineVertices[mesh.polylineOffsets[p]]] -
                               mesh.positions[mesh.polylineVertices[mesh.polylineOffsets[p] + 1]];
                if (std::abs(std::abs(d.w()) - height) < 1e-12 && d.head<3>().norm() < 1e-12)
                    ++alongW;
                else if (d.w() == 0.0 && std::abs(d.norm() - edge) < 1e-12)
                    ++inDodecahedra;
            }
            QCOMPARE(alongW, std::size_t(20));
            QCOMPARE(inDodecahedra, std::size_t(60));
            for (const Vec4 &p : mesh.positions)
                QCOMPARE(std::abs(p.w()), 0.5 * height);
        }
    }
    void hypercrystalCellsAreTwoDodecahedraAndTwelvePrisms() {
        // The cells at w = ±h/2 are dodecahedra (3-volume V), the others pentagonal prisms of
        // 3-volume (pentagon area)·h with pentagon area √(25 + 10√5)/4·a².
        const double edge = 1.0, height = 1.5;
        const TetMesh4 mesh = shapes::makeHypercrystal(edge, height);
        const double dodecahedron = (15.0 + 7.0 * std::sqrt(5.0)) / 4.0;
        const double prism = std::sqrt(25.0 + 10.0 * std::sqrt(5.0)) / 4.0 * height;
        int dodecahedra = 0, prisms = 0;
        for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
            double volume3 = 0.0;
            for (Index i = mesh.cellOffsets[c]; i < mesh.cellOffsets[c + 1]; ++i)
                volume3 += mesh.tetNormal(mesh.cellTets[i]).norm() / 6.0;
            if (std::abs(volume3 - dodecahedron) < 1e-12)
                ++dodecahedra;
            else if (std::abs(volume3 - prism) < 1e-12)
                ++prisms;
        }
        QCOMPARE(dodecahedra, 2);
        QCOMPARE(prisms, 12);
    }
    void hypercubeGridIsSeparateTesseracts() {
        const TetMesh4 mesh = shapes::makeHypercubeGrid(2, 3, 1, 2, 1.0, 1.5);
        const std::size_t count = 2 * 3 * 1 * 2;
        QCOMPARE(mesh.vertexCount(), 16 * count);
        QCOMPARE(mesh.tetCount(), 48 * count);
        FOURVEO_VERIFY_SOLID(mesh, 1.0 * count);
        verifyCells(mesh, 8 * count, 6);
        verifyEdges(mesh, 32 * count, 1.0);
        // Centred on the origin: the bounds are ±(spacing·(n − 1) + size)/2 per axis.
        const MeshReport r = validateMesh(mesh);
        QVERIFY((r.boundsMax - Vec4(1.25, 2.0, 0.5, 1.25)).norm() < 1e-12);
        QVERIFY((r.boundsMin + r.boundsMax).norm() < 1e-12);
    }

    void badArgumentsThrowWithAMessage() {
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makeHypercube(0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makeHypercube(-1.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makeHypercube(std::nan("")));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makeHypersphere(1.0, 0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 shapes::makeHypersphere(1.0, shapes::kMaxHypersphereSegments + 1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makeHypersphere(INFINITY, 4));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makeHypercrystal(1.0, 0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makeHypercrystal(-2.0, 1.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makePentachoron(0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makeHexadecachoron(-1.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, shapes::makeIcositetrachoron(0.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 shapes::makeHypercubeGrid(0, 1, 1, 1, 1.0, 2.0));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 shapes::makeHypercubeGrid(2, 2, 2, 2, 1.0, 0.5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 shapes::makeHypercubeGrid(2000, 2000, 1, 1, 1.0, 2.0));
        try {
            shapes::makeHypersphere(1.0, -3);
            QFAIL("no exception");
        } catch (const std::invalid_argument &e) {
            QCOMPARE(QString(e.what()),
                     QString("makeHypersphere: segments must be in [1, 64], got -3"));
        }
    }
};

QTEST_APPLESS_MAIN(TestShapesGenerators)
#include "test_shapes_generators.moc"
