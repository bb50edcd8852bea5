// The 3D-to-4D operators: every result is a closed, outward, conforming solid with the 4-volume of
// its closed form, its slices between the caps are the input solid, and inputs that bound no solid
// (open, non-manifold, inconsistently wound) or do not suit an operator are refused with a message
// saying why.
#include "trimesh_measure.h"

#include "solid_check.h"

#include <fourveo/mesh/slice.h>
#include <fourveo/mesh/validate.h>
#include <fourveo/modelling/operators.h>

#include <Eigen/Geometry>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace fourveo;
using modelling::applyOperator;
using modelling::findOperator;

namespace {

using Voxel = std::array<int, 3>;

// The surface of a union of cubes of side `size` on a grid (lower corner at offset + size·cell):
// one quad per face between a filled and an empty cell, counter-clockwise seen from outside.
// Shared grid corners are one vertex, so the surface is conforming (no T-junctions).
TriMesh3 voxels(const std::vector<Voxel> &cells, double size = 1.0,
                const Vec3 &offset = Vec3::Zero()) {
    const std::set<Voxel> filled(cells.begin(), cells.end());
    TriMesh3 mesh;
    std::map<Voxel, Index> corners;
    auto corner = [&](const Voxel &c) {
        auto [it, inserted] = corners.emplace(c, Index(mesh.positions.size()));
        if (inserted)
            mesh.positions.push_back(offset + size * Vec3(c[0], c[1], c[2]));
        return it->second;
    };
    for (const Voxel &cell : cells)
        for (int axis = 0; axis < 3; ++axis)
            for (int side : {-1, 1}) {
                Voxel next = cell;
                next[axis] += side;
                if (filled.count(next))
                    continue;
                const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                std::array<Index, 4> quad;
                const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
                for (int i = 0; i < 4; ++i) {
                    Voxel c = cell;
                    c[axis] += side > 0 ? 1 : 0;
                    c[u] += du[i];
                    c[v] += dv[i];
                    quad[i] = corner(c);
                }
                if (side < 0) // e_u × e_v = e_axis: reverse for the face looking down the axis
                    std::swap(quad[1], quad[3]);
                mesh.triangles.push_back({quad[0], quad[1], quad[2]});
                mesh.triangles.push_back({quad[0], quad[2], quad[3]});
            }
    return mesh;
}

// The cube [−1, 1]³ moved by `offset`: 8 vertices, 12 triangles, volume 8.
TriMesh3 cube(const Vec3 &offset = Vec3::Zero()) {
    return voxels({{0, 0, 0}}, 2.0, offset - Vec3(1, 1, 1));
}

// An icosahedron subdivided twice (320 triangles) on the sphere of `radius` around `centre`.
TriMesh3 icosphere(double radius = 1.0, const Vec3 &centre = Vec3::Zero()) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                           {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                           {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::array<Index, 3>> f = {
        {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
        {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
        {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int level = 0; level < 2; ++level) {
        std::map<std::pair<Index, Index>, Index> mid;
        auto middle = [&](Index a, Index b) {
            auto key = std::minmax(a, b);
            auto [it, inserted] = mid.emplace(key, Index(p.size()));
            if (inserted)
                p.push_back(0.5 * (p[a] + p[b]));
            return it->second;
        };
        std::vector<std::array<Index, 3>> next;
        for (const auto &tri : f) {
            const Index ab = middle(tri[0], tri[1]), bc = middle(tri[1], tri[2]),
                        ca = middle(tri[2], tri[0]);
            next.push_back({tri[0], ab, ca});
            next.push_back({tri[1], bc, ab});
            next.push_back({tri[2], ca, bc});
            next.push_back({ab, bc, ca});
        }
        f = next;
    }
    TriMesh3 mesh;
    for (const Vec3 &q : p)
        mesh.positions.push_back(centre + radius * q.normalized());
    mesh.triangles = f;
    return mesh;
}

// A torus around the z axis (not star-shaped): major radius R, minor r, on a grid.
TriMesh3 torus(double R, double r, int major = 24, int minor = 12) {
    TriMesh3 mesh;
    for (int i = 0; i < major; ++i)
        for (int j = 0; j < minor; ++j) {
            const double a = 2 * kPi * i / major, b = 2 * kPi * j / minor;
            mesh.positions.push_back(Vec3((R + r * std::cos(b)) * std::cos(a),
                                          (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)));
        }
    auto at = [&](int i, int j) { return Index((i % major) * minor + (j % minor)); };
    for (int i = 0; i < major; ++i)
        for (int j = 0; j < minor; ++j) {
            mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return mesh;
}

TriMesh3 flipped(TriMesh3 mesh) {
    for (auto &t : mesh.triangles)
        std::swap(t[1], t[2]);
    return mesh;
}

// Every triangle with its own three corners, as an OBJ importer that splits at seams may give.
TriMesh3 unwelded(const TriMesh3 &mesh) {
    TriMesh3 out;
    for (const auto &t : mesh.triangles) {
        const Index base = Index(out.positions.size());
        for (Index v : t)
            out.positions.push_back(mesh.positions[v]);
        out.triangles.push_back({base, base + 1, base + 2});
    }
    return out;
}

double volume3(const TriMesh3 &mesh) {
    return test::measureTriMesh(mesh).volume;
}

TetMesh4 apply(const char *op, const TriMesh3 &surface, const sdk::ParameterValues &values = {}) {
    TetMesh4 out;
    std::string error;
    const auto *o = findOperator(op);
    if (!o)
        qFatal("no operator %s", op);
    if (!applyOperator(*o, surface, values, out, &error))
        qWarning("%s failed: %s", op, error.c_str());
    return out;
}

std::string refusal(const char *op, const TriMesh3 &surface,
                    const sdk::ParameterValues &values = {}) {
    TetMesh4 out;
    std::string error;
    if (applyOperator(*findOperator(op), surface, values, out, &error))
        return "(accepted)";
    return error;
}

void verifySlice(const TetMesh4 &mesh, double w, double volume, double tolerance = 1e-12) {
    SliceOptions options;
    options.w = w;
    const test::TriMeshMeasure m = test::measureTriMesh(slice(mesh, Mat5::Identity(), options));
    QVERIFY2(m.watertight, m.summary().c_str());
    QVERIFY2(m.outward(), m.summary().c_str());
    if (std::abs(m.volume - volume) > tolerance * volume)
        QFAIL(qPrintable(QStringLiteral("slice at w = %1: volume %2, expected %3")
                             .arg(w)
                             .arg(m.volume, 0, 'g', 17)
                             .arg(volume, 0, 'g', 17)));
}

bool contains(const std::string &text, const char *part) {
    return text.find(part) != std::string::npos;
}

// The 4-volume of a polyhedral revolution with n steps, exactly: each step from angle θ to θ + δ
// sweeps every tetrahedron T of the solid into a 4-prism of volume sin δ·∫_T ρ dV (ρ the distance
// from the axis plane: the step's second copy stands sin δ·ρ off the first copy's 3-space), so
// Pappus' 2π·∫ρ dV becomes n·sin(2π/n)·∫ρ dV, for any input.
double polygonFactor(int n) {
    return n * std::sin(2 * kPi / n) / (2 * kPi);
}

// The L: two long arms meeting at the cell (0, 0, 0). Its centroid lies outside the kernel (the
// corner cube), so the cap needs the linear programme.
TriMesh3 longL() {
    std::vector<Voxel> cells;
    for (int i = 0; i < 5; ++i)
        cells.push_back({i, 0, 0});
    for (int j = 1; j < 5; ++j)
        cells.push_back({0, j, 0});
    return voxels(cells);
}

// A ring of eight cubes around an empty one: a torus, not star-shaped, of volume 8.
TriMesh3 voxelRing(const Vec3 &offset = Vec3::Zero()) {
    std::vector<Voxel> cells;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (i != 1 || j != 1)
                cells.push_back({i, j, 0});
    return voxels(cells, 1.0, offset);
}

} // namespace

class TestModellingOperators : public QObject {
    Q_OBJECT
private slots:
    void tableListsEachOperatorOnceWithDeclaredParameters() {
        std::set<std::string> ids;
        for (const auto &op : modelling::operators()) {
            QVERIFY(ids.insert(op.id).second);
            QVERIFY(!op.label.empty() && !op.description.empty() && op.apply);
            QCOMPARE(findOperator(op.id), &op);
        }
        QCOMPARE(ids, (std::set<std::string>{"prism", "pyramid", "spin", "circle_product"}));
        QVERIFY(findOperator("nothing") == nullptr);
        // The product with a segment is the prism (an oblique one is the prism sheared along w).
        QVERIFY(contains(findOperator("prism")->label, "product with a segment"));
        const auto &spin = findOperator("spin")->parameters;
        QCOMPARE(spin.size(), std::size_t(2));
        QCOMPARE(spin[0].id, std::string("plane"));
        QCOMPARE(spin[0].choices, (std::vector<std::string>{"xy", "yz", "zx"}));
        QCOMPARE(spin[1].id, std::string("segments"));
        QCOMPARE(spin[1].minimum, 3.0);
    }

    void badParameterIsRefusedByName() {
        const std::string error = refusal("prism", cube(), {{"height", "-1"}});
        QVERIFY2(contains(error, "height"), error.c_str());
        const std::string plane = refusal("spin", cube(Vec3(0, 0, 2)), {{"plane", "xw"}});
        QVERIFY2(contains(plane, "plane"), plane.c_str());
    }

    void prismOfTheCubeIsTheTesseract() {
        const TetMesh4 mesh = apply("prism", cube(), {{"height", "2"}});
        FOURVEO_VERIFY_SOLID(mesh, 16.0);
        const MeshReport r = validateMesh(mesh);
        QCOMPARE(r.boundsMin, Vec4(-1, -1, -1, -1));
        QCOMPARE(r.boundsMax, Vec4(1, 1, 1, 1));
        QCOMPARE(mesh.cellCount(), std::size_t(8)); // two caps and the six faces × the segment
        // The tesseract's 32 edges: the cube's 12 at each cap and 8 along w, each of length 2.
        QCOMPARE(mesh.polylineCount(), std::size_t(32));
        for (std::size_t i = 0; i < mesh.polylineCount(); ++i) {
            QCOMPARE(mesh.polylineOffsets[i + 1] - mesh.polylineOffsets[i], Index(2));
            const Vec4 a = mesh.positions[mesh.polylineVertices[mesh.polylineOffsets[i]]];
            const Vec4 b = mesh.positions[mesh.polylineVertices[mesh.polylineOffsets[i] + 1]];
            QCOMPARE((a - b).norm(), 2.0);
        }
        verifySlice(mesh, 0.3, 8.0);
        verifySlice(mesh, -0.99, 8.0);
    }

    void prismOfTheSphereHasVolumeTimesHeight() {
        const TriMesh3 sphere = icosphere(1.0, Vec3(0.5, 0, 0));
        const double v3 = volume3(sphere);
        const TetMesh4 mesh = apply("prism", sphere, {{"height", "1.5"}, {"centred", "off"}});
        FOURVEO_VERIFY_SOLID(mesh, v3 * 1.5);
        const MeshReport r = validateMesh(mesh);
        QCOMPARE(r.boundsMin.w(), 0.0);
        QCOMPARE(r.boundsMax.w(), 1.5);
        QCOMPARE(mesh.cellCount(), std::size_t(3)); // the caps and one smooth side
        // The caps' rims: the sphere's 480 edges at each end, no corners to join them.
        QCOMPARE(mesh.polylineCount(), std::size_t(2 * 480));
        verifySlice(mesh, 0.2, v3);
        verifySlice(mesh, 1.0, v3);
    }

    void sliceOfASmoothPrismShadesSmoothly() {
        // Vertex normals follow the sphere, so the slice's corner normals point (almost) radially,
        // closer than the flat faces of the 320-triangle sphere would (about 0.99).
        const Vec3 centre(0.5, 0, 0);
        const TetMesh4 mesh = apply("prism", icosphere(1.0, centre));
        QCOMPARE(mesh.normals.size(), mesh.vertexCount());
        for (const Vec4 &n : mesh.normals)
            QVERIFY(std::abs(n.norm() - 1.0) < 1e-12);
        SliceOptions options;
        options.w = 0.2;
        const TriMesh3 cut = slice(mesh, Mat5::Identity(), options);
        QVERIFY(!cut.triangles.empty());
        double worst = 1.0;
        for (std::size_t t = 0; t < cut.triangles.size(); ++t)
            for (int i = 0; i < 3; ++i) {
                const Vec3 radial = (cut.positions[cut.triangles[t][i]] - centre).normalized();
                worst = std::min(worst, cut.normals[cut.triangleNormals[t][i]].dot(radial));
            }
        QVERIFY2(worst > 0.999, qPrintable(QString::number(worst, 'g', 17)));
    }

    void prismOfAStarShapedSolidConesFromItsKernel() {
        // The centroid of the L sees the inner faces of the arms from behind; the cap is coned
        // from a point of the corner cube instead.
        const TriMesh3 l = longL();
        QCOMPARE(volume3(l), 9.0);
        const TetMesh4 mesh = apply("prism", l, {{"height", "2"}});
        FOURVEO_VERIFY_SOLID(mesh, 18.0);
        verifySlice(mesh, 0.5, 9.0);
        const TetMesh4 cone = apply("pyramid", l, {{"height", "2"}});
        FOURVEO_VERIFY_SOLID(cone, 9.0 * 2.0 / 4.0);
        // Three arms along x, y and z: the centroid (1.27, 1.27, 1.27) is outside the kernel.
        std::vector<Voxel> cells{{0, 0, 0}};
        for (int i = 1; i < 5; ++i) {
            cells.push_back({i, 0, 0});
            cells.push_back({0, i, 0});
            cells.push_back({0, 0, i});
        }
        const TriMesh3 tripod = voxels(cells, 0.5, Vec3(-3, 1, 2));
        QCOMPARE(volume3(tripod), 13.0 / 8.0);
        FOURVEO_VERIFY_SOLID(apply("prism", flipped(tripod), {{"height", "0.5"}}), 13.0 / 16.0);
    }

    void prismOfSpikyStarShapedSolids() {
        // The sphere's vertices pushed out to random radii (0.2 to 3), around a point off the
        // origin: every face is still seen from inside by that point, but the centroid often does
        // not see them all, so the kernel comes from the linear programme.
        std::mt19937 random(6);
        std::uniform_real_distribution<double> radius(0.2, 3.0);
        int centroidOutside = 0;
        for (int trial = 0; trial < 20; ++trial) {
            const Vec3 centre(0.3 * trial, -1.0, 0.5);
            TriMesh3 spiky = icosphere(1.0);
            for (Vec3 &p : spiky.positions)
                p = centre + radius(random) * p;
            const double v3 = volume3(spiky);
            modelling::ClosedSurface s;
            std::string error;
            QVERIFY(modelling::closedSurface(spiky, s, &error));
            for (const auto &t : s.triangles) {
                const Vec3 a = s.positions[t[0]], b = s.positions[t[1]], c = s.positions[t[2]];
                if ((b - a).cross(c - a).dot(a - s.centroid) <= 0.0) {
                    ++centroidOutside;
                    break;
                }
            }
            FOURVEO_VERIFY_SOLID(apply("prism", spiky, {{"height", "0.7"}}), 0.7 * v3, 1e-11);
            FOURVEO_VERIFY_SOLID(apply("pyramid", spiky, {{"height", "0.7"}}), 0.7 * v3 / 4.0,
                                 1e-11);
        }
        QVERIFY2(centroidOutside >= 10, qPrintable(QString::number(centroidOutside)));
    }

    void separatePiecesAreEachConedFromTheirOwnKernel() {
        // Two cubes apart: the whole is not star-shaped, each piece is.
        TriMesh3 two = cube(Vec3(-2, 0, 0));
        const TriMesh3 right = cube(Vec3(2, 0.5, 0));
        for (const auto &t : right.triangles)
            two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
        two.positions.insert(two.positions.end(), right.positions.begin(), right.positions.end());
        const TetMesh4 mesh = apply("prism", two, {{"height", "2"}});
        FOURVEO_VERIFY_SOLID(mesh, 32.0);
        QCOMPARE(mesh.cellCount(), std::size_t(16)); // two tesseracts' cells
        verifySlice(mesh, 0.5, 16.0);
        FOURVEO_VERIFY_SOLID(apply("pyramid", two, {{"height", "2"}}), 8.0);
    }

    void farApartPiecesMakeAPrism_data() {
        QTest::addColumn<double>("distance");
        QTest::addColumn<double>("tolerance"); // of the 4-volume, summed far from the origin
        QTest::newRow("1e4 apart") << 1e4 << 1e-11;
        // Issue 16: refused as "the mesh encloses no volume (15.999999999993932)".
        QTest::newRow("3e4 apart") << 3e4 << 1e-11;
        // Issue 16: refused as "triangle 1 ... has no area".
        QTest::newRow("1e8 apart") << 1e8 << 1e-7;
    }
    void farApartPiecesMakeAPrism() {
        // Tolerances relative to each triangle and to the volume's own terms, not to the
        // bounding box of the whole: two 2×2×2 boxes any distance apart are two tesseracts.
        QFETCH(double, distance);
        QFETCH(double, tolerance);
        TriMesh3 two = cube();
        const TriMesh3 far = cube(Vec3(distance, 0, 0));
        for (const auto &t : far.triangles)
            two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
        two.positions.insert(two.positions.end(), far.positions.begin(), far.positions.end());
        // 4-volume: 2 boxes × 8 × the height 2.
        const TetMesh4 mesh = apply("prism", two, {{"height", "2"}});
        FOURVEO_VERIFY_SOLID(mesh, 32.0, tolerance);
        QCOMPARE(mesh.cellCount(), std::size_t(16));
        const MeshReport r = validateMesh(mesh);
        QCOMPARE(r.boundsMin, Vec4(-1, -1, -1, -1));
        QCOMPARE(r.boundsMax, Vec4(distance + 1, 1, 1, 1));
    }
    void aTinyMeshMakesAPrism() {
        // The cube scaled by 1e-6 (and two such cubes 1e-2 apart): nothing is lost to an
        // absolute tolerance.
        TriMesh3 tiny = cube();
        for (Vec3 &p : tiny.positions)
            p *= 1e-6;
        const TetMesh4 one = apply("prism", tiny, {{"height", "1e-6"}});
        FOURVEO_VERIFY_SOLID(one, 8e-18 * 1e-6);
        TriMesh3 two = tiny;
        for (const auto &t : tiny.triangles)
            two.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
        for (const Vec3 &p : tiny.positions)
            two.positions.push_back(p + Vec3(1e-2, 0, 0));
        FOURVEO_VERIFY_SOLID(apply("prism", two, {{"height", "1e-6"}}), 2 * 8e-18 * 1e-6, 1e-9);
    }
    void aFlatOrLinearTriangleIsStillRefused() {
        // The relative tolerances keep refusing what has no area or no volume, far out too.
        for (const double offset : {0.0, 1e8}) {
            TriMesh3 box = cube(Vec3(offset, 0, 0));
            // Corners on a line: the third corner of triangle 1 moved onto its first edge.
            const auto t = box.triangles[0];
            box.positions[t[2]] = 0.5 * (box.positions[t[0]] + box.positions[t[1]]);
            const std::string line = refusal("prism", box);
            QVERIFY2(contains(line, "triangle 1 at") && contains(line, "has no area"),
                     line.c_str());
            // A tetrahedron squashed into the plane z = 0: its faces have area, it has no volume.
            TriMesh3 flat;
            flat.positions = {Vec3(offset, 0, 0), Vec3(offset + 1, 0, 0), Vec3(offset, 1, 0),
                              Vec3(offset + 0.3, 0.3, 0)};
            flat.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
            const std::string none = refusal("prism", flat);
            QVERIFY2(contains(none, "the mesh encloses no volume"), none.c_str());
        }
    }

    void hollowSolidIsRefusedByTheCapsAndSpunWhole() {
        // The cube [−1, 1]³ with a cavity [−0.5, 0.5]³ (wound inward): volume 7.
        TriMesh3 hollow = cube(Vec3(0, 0, 3));
        const TriMesh3 cavity = flipped(voxels({{0, 0, 0}}, 1.0, Vec3(-0.5, -0.5, 2.5)));
        for (const auto &t : cavity.triangles)
            hollow.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
        hollow.positions.insert(hollow.positions.end(), cavity.positions.begin(),
                                cavity.positions.end());
        QCOMPARE(volume3(hollow), 7.0);
        const std::string error = refusal("prism", hollow);
        QVERIFY2(contains(error, "piece 2 of 2 (at (-0.5, -0.5, 2.5)) faces inward"),
                 error.c_str());
        // Spin needs no cap: 2π·3·7 with 16-gons.
        FOURVEO_VERIFY_SOLID(apply("spin", hollow, {{"segments", "16"}}),
                             42.0 * kPi * polygonFactor(16));
    }

    void prismAndPyramidRefuseASolidThatIsNotStarShaped() {
        for (const TriMesh3 &ring : {voxelRing(), torus(2.0, 0.5)}) {
            for (const char *op : {"prism", "pyramid"}) {
                const std::string error = refusal(op, ring);
                QVERIFY2(contains(error, "star-shaped"), error.c_str());
                QVERIFY2(contains(error, "spin and product with a circle take any closed mesh"),
                         error.c_str());
            }
        }
    }

    void pyramidHasAQuarterOfVolumeTimesHeight() {
        const TetMesh4 mesh = apply("pyramid", cube(), {{"height", "2"}});
        FOURVEO_VERIFY_SOLID(mesh, 8.0 * 2.0 / 4.0);
        QCOMPARE(mesh.cellCount(), std::size_t(7));      // the base and the six faces' cones
        QCOMPARE(mesh.polylineCount(), std::size_t(20)); // 12 at the base, 8 to the apex
        // At w = t·h the slice is the cube shrunk toward the apex by 1 − t.
        for (double t : {0.001, 0.25, 0.5, 0.9})
            verifySlice(mesh, 2.0 * t, 8.0 * std::pow(1.0 - t, 3), 1e-11);

        const TriMesh3 sphere = icosphere(1.0);
        const double v3 = volume3(sphere);
        const TetMesh4 leaning =
            apply("pyramid", sphere,
                  {{"height", "3"}, {"apex_x", "2"}, {"apex_y", "-0.5"}, {"apex_z", "0.25"}});
        FOURVEO_VERIFY_SOLID(leaning, v3 * 3.0 / 4.0);
        QCOMPARE(validateMesh(leaning).boundsMax.x(), 2.0); // the apex, beside the ball
        verifySlice(leaning, 1.5, v3 / 8.0, 1e-11);
    }

    void spinFollowsPappus() {
        // The cube [−1, 1]² × [1, 3] around the xy plane: distance of the centroid 2, so
        // 2π·2·8 = 32π, with the circles as regular n-gons.
        const int n = 64;
        const TetMesh4 mesh = apply("spin", cube(Vec3(0, 0, 2)), {{"segments", std::to_string(n)}});
        FOURVEO_VERIFY_SOLID(mesh, 32.0 * kPi * polygonFactor(n));
        QVERIFY(std::abs(validateMesh(mesh).volume - 32 * kPi) < 32 * kPi * 2e-3);
        QCOMPARE(mesh.polylineCount(), std::size_t(8)); // the corners' circles, closed
        for (std::size_t i = 0; i < mesh.polylineCount(); ++i) {
            const Index first = mesh.polylineOffsets[i], last = mesh.polylineOffsets[i + 1] - 1;
            QCOMPARE(last - first, Index(n));
            QCOMPARE(mesh.polylineVertices[first], mesh.polylineVertices[last]);
        }
        // At w = 0 the spun cube meets the hyperplane twice: at the start and at half a turn.
        verifySlice(mesh, 0.0, 16.0, 1e-12);

        // The same around the other planes (a cube at distance along x, then along y).
        FOURVEO_VERIFY_SOLID(
            apply("spin", cube(Vec3(-2, 0, 0)), {{"plane", "yz"}, {"segments", "12"}}),
            32.0 * kPi * polygonFactor(12));
        FOURVEO_VERIFY_SOLID(
            apply("spin", cube(Vec3(0, 3, 0)), {{"plane", "zx"}, {"segments", "12"}}),
            48.0 * kPi * polygonFactor(12));
    }

    void spinTakesATorusAndAFlippedInput() {
        // The ring at z ∈ [1, 2]: centroid distance 1.5, volume 8.
        const int n = 48;
        FOURVEO_VERIFY_SOLID(apply("spin", flipped(voxelRing(Vec3(-1.5, -1.5, 1))),
                                   {{"segments", std::to_string(n)}}),
                             2 * kPi * 1.5 * 8 * polygonFactor(n));
        // A round torus lifted to z ∈ [0.5, 1.5]: 2π·1·V3, approximately.
        TriMesh3 t = torus(2.0, 0.5);
        for (Vec3 &p : t.positions)
            p.z() += 1.0;
        FOURVEO_VERIFY_SOLID(apply("spin", t, {{"segments", "32"}}),
                             2 * kPi * 1.0 * volume3(t) * polygonFactor(32), 1e-11);
        const std::string error = refusal("spin", t, {{"plane", "yz"}});
        QVERIFY2(contains(error, "crosses the yz plane"), error.c_str());
    }

    void spinKeepsFacesOnThePlaneFixed() {
        // The cube [−1, 1]² × [0, 2] touches the xy plane with a face: that face stays put and
        // the result is the square × a disc of radius 2 (a cubinder), 4·π·4 = 16π.
        const int n = 32;
        const TetMesh4 mesh = apply("spin", cube(Vec3(0, 0, 1)), {{"segments", std::to_string(n)}});
        FOURVEO_VERIFY_SOLID(mesh, 16.0 * kPi * polygonFactor(n));
        QCOMPARE(mesh.polylineCount(), std::size_t(4)); // only the corners off the plane
        verifySlice(mesh, 0.0, 16.0, 1e-12);
        // A sphere touching the plane at one vertex (its (0, 0, −1)) works too: 2π·1·V3.
        const TriMesh3 ball = icosphere(1.0, Vec3(0, 0, 1));
        QVERIFY(std::any_of(ball.positions.begin(), ball.positions.end(),
                            [](const Vec3 &p) { return p.z() == 0.0; }));
        const double v3 = volume3(ball);
        FOURVEO_VERIFY_SOLID(apply("spin", ball, {{"segments", "64"}}),
                             2 * kPi * v3 * polygonFactor(64), 1e-11);
    }

    void spinRefusesASolidCrossingThePlane() {
        const std::string error = refusal("spin", cube(Vec3(0, 0, 0.5)));
        QVERIFY2(contains(error, "crosses the xy plane"), error.c_str());
        QVERIFY2(contains(error, "z runs from -0.5 to 1.5"), error.c_str());
    }

    void circleProductIsTheSolidTimesACircle() {
        // The cube at the origin, radius 3 along z: ρ from 2 to 4, 2π·3·8 = 48π.
        const int n = 40;
        const TetMesh4 mesh =
            apply("circle_product", cube(), {{"radius", "3"}, {"segments", std::to_string(n)}});
        FOURVEO_VERIFY_SOLID(mesh, 48.0 * kPi * polygonFactor(n));
        const MeshReport r = validateMesh(mesh);
        QCOMPARE(r.boundsMin.z(), -4.0); // centred on the cube
        QCOMPARE(r.boundsMax.z(), 4.0);
        verifySlice(mesh, 0.0, 16.0);
        // A ball gives a spheritorus: 2π·R·V3.
        const TriMesh3 ball = icosphere(1.0, Vec3(1, 2, 3));
        const double v3 = volume3(ball);
        const TetMesh4 spheritorus =
            apply("circle_product", ball, {{"radius", "2.5"}, {"plane", "zx"}, {"segments", "64"}});
        FOURVEO_VERIFY_SOLID(spheritorus, 2 * kPi * 2.5 * v3 * polygonFactor(64), 1e-11);
        verifySlice(spheritorus, 0.0, 2 * v3, 1e-9);
        // The torus (not star-shaped) × a circle.
        const TriMesh3 t = torus(2.0, 0.5);
        FOURVEO_VERIFY_SOLID(apply("circle_product", t, {{"radius", "1"}, {"segments", "24"}}),
                             2 * kPi * 1.0 * volume3(t) * polygonFactor(24), 1e-11);
    }

    void revolutionTooLargeToHoldIsRefused() {
        // 320 triangles × 4096 steps × 3 would be almost four million tetrahedra: fine; a
        // 20480-triangle sphere at 4096 steps is not.
        TriMesh3 big = icosphere(1.0, Vec3(0, 0, 2));
        for (int level = 0; level < 3; ++level) { // split each triangle in four, 3 times more
            TriMesh3 next;
            next.positions = big.positions;
            std::map<std::pair<Index, Index>, Index> mid;
            auto middle = [&](Index a, Index b) {
                auto [it, inserted] = mid.emplace(std::minmax(a, b), Index(next.positions.size()));
                if (inserted)
                    next.positions.push_back(0.5 * (big.positions[a] + big.positions[b]));
                return it->second;
            };
            for (const auto &t : big.triangles) {
                const Index ab = middle(t[0], t[1]), bc = middle(t[1], t[2]),
                            ca = middle(t[2], t[0]);
                next.triangles.push_back({t[0], ab, ca});
                next.triangles.push_back({t[1], bc, ab});
                next.triangles.push_back({t[2], ca, bc});
                next.triangles.push_back({ab, bc, ca});
            }
            big = next;
        }
        QCOMPARE(big.triangles.size(), std::size_t(20480));
        const std::string error = refusal("spin", big, {{"segments", "4096"}});
        QVERIFY2(contains(error, "segments: 4096 steps of 20480 triangles would make"),
                 error.c_str());
    }

    void circleProductRefusesARadiusInsideTheSolid() {
        const std::string error = refusal("circle_product", cube(), {{"radius", "1"}});
        QVERIFY2(contains(error, "radius"), error.c_str());
        QVERIFY2(contains(error, "must exceed"), error.c_str());
    }

    void openMeshIsRefusedWithWhere() {
        TriMesh3 box = cube();
        box.triangles.resize(10); // the last face (two triangles) missing
        const std::string error = refusal("prism", box);
        QVERIFY2(
            contains(error, "the mesh is not closed: 4 edges have only one triangle, first from ("),
            error.c_str());
        for (const char *op : {"pyramid", "spin", "circle_product"})
            QVERIFY(contains(refusal(op, box), "the mesh is not closed"));
    }

    void nonManifoldMeshIsRefused() {
        // Two cubes sharing only an edge: four triangles meet there.
        const std::string error =
            refusal("spin", voxels({{0, 0, 0}, {1, 1, 0}}, 1.0, Vec3(0, 0, 1)));
        QVERIFY2(
            contains(error,
                     "the mesh is not a manifold: 1 edge is shared by more than two triangles, "
                     "first from (1, 1, 1) to (1, 1, 2)"),
            error.c_str());
    }

    void inconsistentWindingIsRefused() {
        TriMesh3 box = cube();
        std::swap(box.triangles[0][1], box.triangles[0][2]);
        const std::string error = refusal("prism", box);
        QVERIFY2(contains(error, "the mesh is not consistently oriented: 3 edges"), error.c_str());
    }

    void flippedMeshIsAcceptedAndOriented() {
        modelling::ClosedSurface s;
        std::string error;
        QVERIFY(modelling::closedSurface(flipped(cube()), s, &error));
        QCOMPARE(s.volume, 8.0);
        QCOMPARE(s.centroid, Vec3(0, 0, 0));
        TriMesh3 back;
        back.positions = s.positions;
        back.triangles = s.triangles;
        QCOMPARE(volume3(back), 8.0);
        FOURVEO_VERIFY_SOLID(apply("prism", flipped(cube()), {{"height", "2"}}), 16.0);
        FOURVEO_VERIFY_SOLID(apply("pyramid", flipped(icosphere()), {{"height", "1"}}),
                             volume3(icosphere()) / 4.0);
    }

    void duplicatedPositionsAreWelded() {
        const TetMesh4 welded = apply("prism", cube(), {{"height", "2"}});
        const TetMesh4 split = apply("prism", unwelded(cube()), {{"height", "2"}});
        FOURVEO_VERIFY_SOLID(split, 16.0);
        QCOMPARE(split.vertexCount(), welded.vertexCount());
        QCOMPARE(split.tetCount(), welded.tetCount());
    }

    void failureLeavesTheOutputUnchanged() {
        TetMesh4 out = apply("prism", cube());
        const std::size_t tets = out.tetCount();
        std::string error;
        QVERIFY(!applyOperator(*findOperator("prism"), voxelRing(), {}, out, &error));
        QVERIFY(!applyOperator(*findOperator("spin"), cube(), {}, out, &error));
        QCOMPARE(out.tetCount(), tets);
        TriMesh3 empty;
        QVERIFY(!applyOperator(*findOperator("spin"), empty, {}, out, &error));
        QVERIFY2(contains(error, "no triangles"), error.c_str());
        TriMesh3 bad = cube();
        bad.triangles[3][1] = 99;
        QVERIFY(!applyOperator(*findOperator("spin"), bad, {}, out, &error));
        QVERIFY2(contains(error, "triangle 4 refers to position 100, but there are only 8"),
                 error.c_str());
        QCOMPARE(out.tetCount(), tets);
    }
};

QTEST_APPLESS_MAIN(TestModellingOperators)
#include "test_modelling_operators.moc"
