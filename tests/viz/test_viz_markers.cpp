// Projected markers (paper 4.2): the 4D centroid projected parallel to the hyperplane view
// w = 0, red above, blue below, white on it, radius at most 0.15 shrinking with |view w|.
#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/shapes/shapes.h>
#include <fourveo/viz/markers.h>

#include <QtTest>

#include <array>
#include <cmath>
#include <thread>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace {

std::vector<Marker> markersAt(const doc::Scene &scene, double frame = 1) {
    return computeMarkers(doc::evaluate(scene, frame));
}

bool near(const Vec3 &a, const Vec3 &b, double eps = 1e-12) {
    return (a - b).norm() <= eps;
}

std::string camera(int id, const std::string &attributes) {
    return R"({"id": )" + std::to_string(id) +
           R"(, "name": "cam", "type": "camera4", "parent": null, "attributes": {)" + attributes +
           "}}";
}

} // namespace

class VizMarkersTest : public QObject {
    Q_OBJECT

private slots:
    void radiusIsAtMostPoint15OnTheHyperplaneAndShrinksWithDistance() {
        QCOMPARE(markerRadius(0.0), kMarkerMaxRadius);
        QCOMPARE(kMarkerMaxRadius, 0.15);
        QVERIFY(std::abs(markerRadius(1.0) - 0.09) < 1e-15);
        QVERIFY(std::abs(markerRadius(-1.0) - 0.09) < 1e-15); // symmetric in w
        double previous = markerRadius(0.0);
        for (double w : {0.1, 0.5, 1.0, 2.0, 10.0, 1e6}) {
            const double r = markerRadius(w);
            QVERIFY(r < previous);
            QVERIFY(r > kMarkerMinRadius && r <= kMarkerMaxRadius);
            previous = r;
        }
    }

    void colourIsRedAboveBlueBelowWhiteOnTheHyperplane() {
        QCOMPARE(markerColor(0.25), kMarkerAboveColor);
        QCOMPARE(markerColor(-0.25), kMarkerBelowColor);
        QCOMPARE(markerColor(0.0), kMarkerOnColor);
        QCOMPARE(markerColor(1e-10), kMarkerOnColor); // within rounding of the hyperplane
        QVERIFY(kMarkerAboveColor[0] > 0.9 && kMarkerAboveColor[2] < 0.2);
        QVERIFY(kMarkerBelowColor[2] > 0.9 && kMarkerBelowColor[0] < 0.2);
        QCOMPARE(kMarkerOnColor, (doc::Color4{1, 1, 1, 1}));
        for (int i = 0; i < 3; ++i)
            QVERIFY(kMarkerOutlineColor[i] < 0.1); // dark outline
    }

    void centroidIsTheSolidsNotTheVertexMean() {
        // The tesseract [−1,1]⁴ plus one vertex no tetrahedron uses: the vertex mean moves, the
        // enclosed solid's centroid does not.
        TetMesh4 cube = shapes::makeHypercube(2.0);
        QVERIFY(meshCentroid(cube).norm() < 1e-12);
        cube.positions.push_back(Vec4(100, 0, 0, 0));
        QVERIFY(meshCentroid(cube).norm() < 1e-12);
        // Placed off the origin and stretched, the centroid follows the affine map.
        for (Vec4 &p : cube.positions)
            p = Vec4(3 * p.x() + 5, p.y() - 2, p.z(), 0.5 * p.w() + 7);
        QVERIFY((meshCentroid(cube) - Vec4(5, -2, 0, 7)).norm() < 1e-9);
    }

    void openOrEmptyMeshesFallBackToTheVertexMean() {
        TetMesh4 single;
        single.positions = {Vec4(0, 0, 0, 0), Vec4(4, 0, 0, 0), Vec4(0, 4, 0, 0), Vec4(0, 0, 4, 0)};
        single.tets = {{0, 1, 2, 3}}; // flat in w: encloses nothing
        QVERIFY((meshCentroid(single) - Vec4(1, 1, 1, 0)).norm() < 1e-12);
        QCOMPARE(meshCentroid(TetMesh4{}), Vec4(Vec4::Zero()));
        QCOMPARE(shapeCentroid(nullptr), Vec4(Vec4::Zero()));
    }

    void shapeCentroidIsCachedPerMeshAndFollowsANewMesh() {
        TetMesh4 cube = shapes::makeHypercube(2.0);
        for (Vec4 &p : cube.positions)
            p += Vec4(1, 2, 3, 4);
        const doc::Mesh4Ptr a = doc::makeMesh4(cube);
        QVERIFY((shapeCentroid(a) - Vec4(1, 2, 3, 4)).norm() < 1e-12);
        QCOMPARE(shapeCentroid(a), shapeCentroid(a));
        const doc::Mesh4Ptr b = doc::makeMesh4(shapes::makeHypercube(2.0));
        QVERIFY(shapeCentroid(b).norm() < 1e-12);
        QVERIFY((shapeCentroid(a) - Vec4(1, 2, 3, 4)).norm() < 1e-12);
    }

    void concurrentFirstLookupsAgree() {
        // Export workers compute markers side by side: the first use of a mesh from several
        // threads at once gives every thread the same centroid.
        TetMesh4 sphere = shapes::makeHypersphere(1.0, 6);
        for (Vec4 &p : sphere.positions)
            p += Vec4(0, 0, 0, -0.75);
        const doc::Mesh4Ptr mesh = doc::makeMesh4(std::move(sphere));
        std::array<Vec4, 4> results;
        std::vector<std::thread> threads;
        for (std::size_t i = 0; i < results.size(); ++i)
            threads.emplace_back([&, i] { results[i] = shapeCentroid(mesh); });
        for (auto &t : threads)
            t.join();
        for (const Vec4 &c : results) {
            QCOMPARE(c, results[0]);
            QVERIFY((c - Vec4(0, 0, 0, -0.75)).norm() < 1e-12); // symmetric mesh
        }
    }

    void aShapeAboveTheHyperplaneHasARedMarkerAtItsProjectedCentroid() {
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("tx": 1, "ty": -2, "tw": 0.5)"));
        const auto markers = markersAt(*scene);
        QCOMPARE(markers.size(), std::size_t(1));
        QCOMPARE(markers[0].id, doc::NodeId(1));
        QVERIFY(near(markers[0].position, Vec3(1, -2, 0)));
        QCOMPARE(markers[0].viewW, 0.5);
        QCOMPARE(markers[0].color, kMarkerAboveColor);
        QVERIFY(std::abs(markers[0].radius - (0.03 + 0.12 / 1.5)) < 1e-15);
    }

    void aShapeBelowTheHyperplaneHasASmallerBlueMarker() {
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("tz": 3, "tw": -2)"));
        const auto markers = markersAt(*scene);
        QCOMPARE(markers.size(), std::size_t(1));
        QVERIFY(near(markers[0].position, Vec3(0, 0, 3)));
        QCOMPARE(markers[0].viewW, -2.0);
        QCOMPARE(markers[0].color, kMarkerBelowColor);
        QVERIFY(std::abs(markers[0].radius - 0.07) < 1e-15);
    }

    void aShapeOnTheHyperplaneHasAWhiteMarkerOfFullRadius() {
        // Rotated and scaled about its own centre: the centroid stays at the origin.
        const auto scene =
            sceneFromNodes(hypercube(1, "cube", R"("rxw": 37, "ryz": 20, "sw": 3, "hxy": 0.5)"));
        const auto markers = markersAt(*scene);
        QCOMPARE(markers.size(), std::size_t(1));
        QVERIFY(near(markers[0].position, Vec3::Zero(), 1e-12));
        QVERIFY(std::abs(markers[0].viewW) < 1e-12);
        QCOMPARE(markers[0].color, kMarkerOnColor);
        QVERIFY(std::abs(markers[0].radius - kMarkerMaxRadius) < 1e-12);
    }

    void theMarkerFollowsTheParentTransform() {
        const std::string group = R"({"id": 1, "name": "rig", "type": "group", "parent": null,
            "attributes": {"tw": -0.25, "rxy": 90}})";
        const auto scene = sceneFromNodes(group + ", " + hypercube(2, "cube", R"("tx": 2)", 1));
        const auto markers = markersAt(*scene);
        QCOMPARE(markers.size(), std::size_t(1));
        QCOMPARE(markers[0].id, doc::NodeId(2));
        QVERIFY(near(markers[0].position, Vec3(0, 2, 0), 1e-12)); // x turned onto y
        QCOMPARE(markers[0].viewW, -0.25);
        QCOMPARE(markers[0].color, kMarkerBelowColor);
    }

    void aRotatedCameraMovesTheMarkerThroughViewW() {
        // Camera turned 90° in xw: view = R_xw(−90°), so world x becomes view −w and world w
        // becomes view x. A shape at world x = 1 sits below the hyperplane at the view origin.
        const auto scene = sceneFromNodes(hypercube(1, "a", R"("tx": 1)") + ", " +
                                              hypercube(2, "b", R"("tw": 0.5, "ty": 1)") + ", " +
                                              camera(3, R"("rxw": 90)"),
                                          "3");
        const auto markers = markersAt(*scene);
        QCOMPARE(markers.size(), std::size_t(2));
        QVERIFY(near(markers[0].position, Vec3::Zero(), 1e-12));
        QVERIFY(std::abs(markers[0].viewW + 1.0) < 1e-12);
        QCOMPARE(markers[0].color, kMarkerBelowColor);
        QVERIFY(near(markers[1].position, Vec3(0.5, 1, 0), 1e-12));
        QVERIFY(std::abs(markers[1].viewW) < 1e-12);
        QCOMPARE(markers[1].color, kMarkerOnColor);
    }

    void aMovedCameraShiftsTheHyperplane() {
        // The camera at world w = 1 puts the hyperplane there: a shape at w = 0 is below it.
        const auto scene =
            sceneFromNodes(hypercube(1, "cube") + ", " + camera(2, R"("tw": 1)"), "2");
        const auto markers = markersAt(*scene);
        QCOMPARE(markers.size(), std::size_t(1));
        QCOMPARE(markers[0].viewW, -1.0);
        QCOMPARE(markers[0].color, kMarkerBelowColor);
    }

    void onlyVisibleShapesWithTheirMarkerOnGetOne() {
        const auto scene = sceneFromNodes(
            hypercube(1, "shown") + ", " + hypercube(2, "noMarker", R"("marker": false)") + ", " +
            hypercube(3, "hidden", R"("visibility": false)") + ", " +
            hypercube(4, "displayHidden", R"("displayMode": "hidden")") + ", " +
            unitCube(5, "box") + ", " +
            hypercube(6, "projected", R"("displayMode": "projection")"));
        const auto markers = markersAt(*scene);
        QCOMPARE(markers.size(), std::size_t(2));
        QCOMPARE(markers[0].id, doc::NodeId(1));
        QCOMPARE(markers[1].id, doc::NodeId(6));
    }
};

QTEST_GUILESS_MAIN(VizMarkersTest)
#include "test_viz_markers.moc"
