// Paint Skin Weights in libs/viz: the brush reaches only the vertices of tetrahedra the
// hyperplane cuts, within its 4D radius; the heat ramp's colours; heat values carried through
// the slicer and the projector into per-vertex colours and the render buffers.
#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/math/transform.h>
#include <fourveo/viz/frame_geometry.h>
#include <fourveo/viz/render_buffers.h>
#include <fourveo/viz/skin_brush.h>
#include <fourveo/viz/weight_heat.h>

#include <QtTest>

#include <cmath>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace {

bool near(const doc::Color4 &a, const doc::Color4 &b, double tolerance = 1e-6) {
    for (int k = 0; k < 4; ++k)
        if (std::abs(a[k] - b[k]) > tolerance)
            return false;
    return true;
}

// Tetrahedron 0 (vertices 0..3) straddles w = 0; tetrahedron 1 (vertices 4..7) lies above it.
TetMesh4 twoTets() {
    TetMesh4 m;
    m.positions = {Vec4(0, 0, 0, -1),  Vec4(1, 0, 0, 1),   Vec4(0, 1, 0, 1),   Vec4(5, 0, 1, 1),
                   Vec4(0, 0, 0, 0.5), Vec4(1, 0, 0, 0.5), Vec4(0, 1, 0, 0.5), Vec4(0, 0, 1, 2)};
    m.tets = {{0, 1, 2, 3}, {4, 5, 6, 7}};
    return m;
}

} // namespace

class VizSkinBrushTest : public QObject {
    Q_OBJECT
private slots:
    void brushTakesOnlyTheCutTetrahedraVerticesWithinTheRadius() {
        const TetMesh4 m = twoTets();
        const Mat5 identity = Mat5::Identity();
        // Radius 2 around the origin: vertices 0, 1, 2 (distances 1, √2, √2) of the cut
        // tetrahedron; 3 is √27 away. Vertices 4..6 are as near but their tetrahedron is not cut.
        QCOMPARE(brushVertices(m, identity, Vec4::Zero(), 2.0),
                 (std::vector<std::uint32_t>{0, 1, 2}));
        // Exactly on the radius counts: vertex 0 is at distance 1.
        QCOMPARE(brushVertices(m, identity, Vec4::Zero(), 1.0), (std::vector<std::uint32_t>{0}));
        QVERIFY(brushVertices(m, identity, Vec4::Zero(), 0.5).empty());
        QVERIFY(brushVertices(m, identity, Vec4::Zero(), -1.0).empty());
        QVERIFY(brushVertices(m, identity, Vec4::Zero(), NAN).empty());
    }

    void theHyperplaneIsTheViewsNotTheMeshs() {
        // Moving the mesh down by 1 in view w cuts the second tetrahedron (w from −0.5 to 1) and
        // keeps the first (−2 … 0; a vertex at 0 counts as above). Vertex 0 is 1.5 away, 7 is 1.8.
        const TetMesh4 m = twoTets();
        Mat5 down = Mat5::Identity();
        down(3, 4) = -1.0;
        QCOMPARE(brushVertices(m, down, Vec4(0, 0, 0, 0.5), 1.6),
                 (std::vector<std::uint32_t>{0, 1, 2, 4, 5, 6}));
        down(3, 4) = -1.5; // now all of the first is below, the second is cut
        QCOMPARE(brushVertices(m, down, Vec4(0, 0, 0, 0.5), 1.6),
                 (std::vector<std::uint32_t>{4, 5, 6}));
    }

    void brushHitIsOnTheCrossSectionInWorldSpace() {
        // The tesseract moved by 2 in world x, seen through a view shifted by 0.5 in w: the
        // section is the cube [1, 3] × [−1, 1]², and a ray down −z through x = 2, y = 0.5 meets
        // it at z = 1, which is the world point (2, 0.5, 1, −view w shift).
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("tx": 2)"));
        doc::EvaluatedScene evaluated = doc::evaluate(*scene, 1);
        evaluated.view = Mat5::Identity();
        evaluated.view(3, 4) = 0.5; // view w = world w + 0.5: the hyperplane is world w = −0.5
        const Ray down{Vec3(2, 0.5, 10), Vec3(0, 0, -1)};
        for (const GeometryMode mode : {GeometryMode::Slice, GeometryMode::Both}) {
            FrameGeometryOptions options;
            options.mode = mode;
            const auto hit =
                brushHit(down, computeFrameGeometry(evaluated, options), evaluated.view);
            QVERIFY(hit);
            QCOMPARE(hit->shape, doc::NodeId(1));
            QVERIFY((hit->point - Vec3(2, 0.5, 1)).norm() < 1e-9);
            QVERIFY((hit->world - Vec4(2, 0.5, 1, -0.5)).norm() < 1e-9);
        }
        // A projection alone is no cross-section; a ray beside the shape meets nothing.
        FrameGeometryOptions projection;
        projection.mode = GeometryMode::Projection;
        QVERIFY(!brushHit(down, computeFrameGeometry(evaluated, projection), evaluated.view));
        QVERIFY(!brushHit({Vec3(6, 0, 10), Vec3(0, 0, -1)}, computeFrameGeometry(evaluated),
                          evaluated.view));
    }

    void heatRampIsBlackRedWhiteAtZeroHalfAndOne() {
        QVERIFY(near(heatColor(0.0), {0, 0, 0, 1}));
        QVERIFY(near(heatColor(0.25), {0, 0, 1, 1}));
        QVERIFY(near(heatColor(0.5), {1, 0, 0, 1}));
        QVERIFY(near(heatColor(0.75), {1, 1, 0, 1}));
        QVERIFY(near(heatColor(1.0), {1, 1, 1, 1}));
        QVERIFY(near(heatColor(0.625), {1, 0.5, 0, 1}));
        QVERIFY(near(heatColor(-3.0), heatColor(0.0)));
        QVERIFY(near(heatColor(7.0), heatColor(1.0)));
        QVERIFY(near(heatColor(NAN), heatColor(0.0)));
    }

    void sliceVerticesTakeTheHeatOfTheInterpolatedValue() {
        const auto scene = sceneFromNodes(hypercube(1, "cube", R"("rxw": 30)"));
        const doc::EvaluatedScene evaluated = doc::evaluate(*scene, 1);
        const TetMesh4 &mesh = evaluated.shapes[0].mesh->mesh();
        // The value is linear in the mesh's x, so interpolating along a cut edge gives exactly
        // the value at the cut point; the cut's view x is x/cos30° (see test_viz_frame_geometry),
        // so value = (x + 1) / 2 = (x' cos30° + 1) / 2.
        auto heat = std::make_shared<VertexHeat>();
        heat->shape = 1;
        for (const Vec4 &p : mesh.positions)
            heat->values.push_back((p.x() + 1.0) / 2.0);
        FrameGeometryOptions options;
        options.heat = heat;
        const FrameGeometry g = computeFrameGeometry(evaluated, options);
        const ObjectGeometry &o = g.objects[0];
        QVERIFY(!o.mesh.positions.empty());
        QCOMPARE(o.colors.size(), o.mesh.positions.size());
        QVERIFY(o.mesh.texcoords.empty()); // the carrier is not left in the output
        const double c = std::cos(M_PI / 6);
        for (std::size_t i = 0; i < o.colors.size(); ++i)
            QVERIFY(near(o.colors[i], heatColor((o.mesh.positions[i].x() * c + 1.0) / 2.0)));

        // The render buffers draw those colours instead of the shape's.
        ObjectBuffers buffers;
        buildObjectBuffers(o, {}, buffers);
        QVERIFY(buffers.solidVertexCount() > 0);
        for (std::size_t v = 0; v < buffers.solidVertexCount(); ++v) {
            const float *f = buffers.solidVertices.data() + v * kSolidStride;
            const doc::Color4 want = heatColor((f[0] * c + 1.0) / 2.0);
            QVERIFY(near({f[6], f[7], f[8], f[9]}, want, 1e-5));
        }

        // Without heat (or with values of another shape) the shape keeps its colour.
        heat->shape = 2;
        QVERIFY(computeFrameGeometry(evaluated, options).objects[0].colors.empty());
    }

    void projectionVerticesTakeTheHeatOfTheirVertex() {
        const auto scene = sceneFromNodes(hypercube(1, "cube"));
        const doc::EvaluatedScene evaluated = doc::evaluate(*scene, 1);
        const TetMesh4 &mesh = evaluated.shapes[0].mesh->mesh();
        auto heat = std::make_shared<VertexHeat>();
        heat->shape = 1;
        for (const Vec4 &p : mesh.positions)
            heat->values.push_back(p.w() > 0 ? 1.0 : 0.5); // white above, red below
        FrameGeometryOptions options;
        options.heat = heat;
        options.mode = GeometryMode::Both;
        options.projection = ProjectionKind::Parallel;
        const ObjectGeometry o = computeFrameGeometry(evaluated, options).objects[0];
        QCOMPARE(o.colors.size(), o.mesh.positions.size());
        QCOMPARE(o.mesh.w.size(), o.mesh.positions.size());
        for (std::size_t i = 0; i < o.colors.size(); ++i)
            QVERIFY(near(o.colors[i], o.mesh.w[i] > 0 ? heatColor(1.0) : heatColor(0.5)));
        // The section at w = 0 is halfway along every edge from w = −1 to 1: 0.75, yellow.
        QVERIFY(!o.sectionColors.empty());
        QCOMPARE(o.sectionColors.size(), o.section.positions.size());
        for (const doc::Color4 &color : o.sectionColors)
            QVERIFY(near(color, heatColor(0.75)));
        ObjectBuffers buffers;
        buildObjectBuffers(o, {}, buffers);
        for (std::size_t v = 0; v < buffers.projectionVertexCount(); ++v) {
            const float *f = buffers.projectionVertices.data() + v * kLineStride;
            QVERIFY(near({f[3], f[4], f[5], f[6]}, heatColor(1.0), 1e-6) ||
                    near({f[3], f[4], f[5], f[6]}, heatColor(0.5), 1e-6));
        }
    }
};

QTEST_APPLESS_MAIN(VizSkinBrushTest)
#include "test_viz_skin_brush.moc"
