// GPU buffers of a frame: solid slices with their normals and colour, projections with lines,
// translucent faces and the depth cue along view w, "both" split between the two, flat normals
// where a mesh has none, buffers reused between frames (index lists kept while the topology
// key stays), and the ground grid.
#include <fourveo/viz/render_buffers.h>

#include "viz_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/projection.h>
#include <fourveo/mesh/slice.h>

#include <Eigen/Geometry>

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace fourveo;
using namespace fourveo::viz;
using namespace fourveo::viz::test;

namespace {

FrameGeometry frameOf(const std::string &nodes, GeometryMode mode) {
    const auto scene = sceneFromNodes(nodes);
    FrameGeometryOptions options;
    options.mode = mode;
    options.projection = ProjectionKind::Parallel;
    return computeFrameGeometry(doc::evaluate(*scene, 1), options);
}

Vec3 at(const std::vector<float> &v, std::size_t vertex, int stride, int offset) {
    const float *p = v.data() + vertex * stride + offset;
    return Vec3(p[0], p[1], p[2]);
}

std::array<float, 4> colorAt(const std::vector<float> &v, std::size_t vertex, int stride,
                             int offset) {
    const float *p = v.data() + vertex * stride + offset;
    return {p[0], p[1], p[2], p[3]};
}

} // namespace

class TestRenderBuffers : public QObject {
    Q_OBJECT
private slots:
    void hypercubeSliceIsASolidCubeWithFaceNormals() {
        const FrameGeometry g =
            frameOf(hypercube(1, "cube", R"("colorR": 0.2, "colorG": 0.6, "colorB": 0.9)"),
                    GeometryMode::Slice);
        QCOMPARE(g.objects.size(), std::size_t(1));
        ObjectBuffers b;
        buildObjectBuffers(g.objects[0], {}, b);
        QCOMPARE(b.id, doc::NodeId(1));
        const TriMesh3 &mesh = g.objects[0].mesh;
        QCOMPARE(b.solidIndices.size(), 3 * mesh.triangles.size());
        QVERIFY(b.faceIndices.empty() && b.lineIndices.empty() && b.projectionVertices.empty());
        // A cube has creased edges: at least one vertex per (corner, face), at most one per
        // triangle corner.
        QVERIFY(b.solidVertexCount() >= 24 && b.solidVertexCount() <= 3 * mesh.triangles.size());
        for (std::size_t v = 0; v < b.solidVertexCount(); ++v) {
            const Vec3 p = at(b.solidVertices, v, kSolidStride, 0);
            const Vec3 n = at(b.solidVertices, v, kSolidStride, 3);
            QVERIFY(std::abs(n.norm() - 1) < 1e-6);
            int axis = 0;
            n.cwiseAbs().maxCoeff(&axis);
            QVERIFY2(std::abs(std::abs(n[axis]) - 1) < 1e-6, "a cube normal is not axis-aligned");
            QVERIFY2(std::abs(p[axis] - n[axis]) < 1e-6,
                     "the normal does not face out of its face");
            const auto c = colorAt(b.solidVertices, v, kSolidStride, 6);
            QCOMPARE(c[3], 1.0f);
            QVERIFY(std::abs(c[0] - 0.2f) < 1e-6 && std::abs(c[1] - 0.6f) < 1e-6 &&
                    std::abs(c[2] - 0.9f) < 1e-6);
        }
        // Counter-clockwise from outside: every triangle's normal points out; the surface of
        // the cube [−1, 1]³ is 24.
        double area = 0;
        for (std::size_t t = 0; t < b.solidIndices.size(); t += 3) {
            const Vec3 a = at(b.solidVertices, b.solidIndices[t], kSolidStride, 0);
            const Vec3 c = at(b.solidVertices, b.solidIndices[t + 1], kSolidStride, 0);
            const Vec3 d = at(b.solidVertices, b.solidIndices[t + 2], kSolidStride, 0);
            const Vec3 n = (c - a).cross(d - a);
            QVERIFY(n.dot((a + c + d) / 3) > 0);
            area += n.norm() / 2;
        }
        QVERIFY(std::abs(area - 24) < 1e-4);
    }

    void hypersphereSliceHasSmoothSharedNormals() {
        const auto scene = sceneFromNodes(
            R"({"id": 1, "name": "ball", "type": "shape4", "parent": null,
                "shape": {"generator": "hypersphere", "parameters": {"radius": 1, "segments": 8}}})");
        const FrameGeometry g = computeFrameGeometry(doc::evaluate(*scene, 1));
        const TriMesh3 &mesh = g.objects.at(0).mesh;
        QVERIFY(mesh.triangles.size() > 100);
        ObjectBuffers b;
        buildObjectBuffers(g.objects[0], {}, b);
        QCOMPARE(b.solidIndices.size(), 3 * mesh.triangles.size());
        // Smooth: corners share vertices, far fewer than one per corner.
        QVERIFY(b.solidVertexCount() < mesh.triangles.size());
        QVERIFY(b.solidVertexCount() >= mesh.positions.size());
        double worst = 1;
        for (std::size_t v = 0; v < b.solidVertexCount(); ++v) {
            const Vec3 p = at(b.solidVertices, v, kSolidStride, 0);
            const Vec3 n = at(b.solidVertices, v, kSolidStride, 3);
            worst = std::min(worst, n.dot(p.normalized()));
        }
        QVERIFY2(worst > 0.95, "a sphere's slice normal is far from radial");
    }

    void meshWithoutNormalsGetsFlatFaceNormals() {
        ObjectGeometry o;
        o.id = 5;
        o.is3D = true;
        o.color = {1, 0, 0, 0.5};
        o.mesh.positions = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0), Vec3(0, 0, 2)};
        o.mesh.triangles = {{0, 1, 2}, {0, 3, 1}};
        ObjectBuffers b;
        buildObjectBuffers(o, {}, b);
        QCOMPARE(b.solidVertexCount(), std::size_t(6));
        QCOMPARE(b.solidIndices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
        for (std::size_t v = 0; v < 3; ++v)
            QVERIFY((at(b.solidVertices, v, kSolidStride, 3) - Vec3(0, 0, 1)).norm() < 1e-6);
        for (std::size_t v = 3; v < 6; ++v)
            QVERIFY((at(b.solidVertices, v, kSolidStride, 3) - Vec3(0, 1, 0)).norm() < 1e-6);
        QCOMPARE(colorAt(b.solidVertices, 4, kSolidStride, 6),
                 (std::array<float, 4>{1, 0, 0, 0.5}));
    }

    void projectionRecordsViewWPerPosition() {
        // The tesseract turned 30° in xw: w' = sin·x + cos·w and x' = cos·x − sin·w, so every
        // projected vertex has x'² + w'² = 2.
        const FrameGeometry g =
            frameOf(hypercube(1, "cube", R"("rxw": 30)"), GeometryMode::Projection);
        const TriMesh3 &mesh = g.objects.at(0).mesh;
        QCOMPARE(mesh.w.size(), mesh.positions.size());
        QCOMPARE(mesh.positions.size(), std::size_t(16));
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            QVERIFY(std::abs(mesh.positions[i].x() * mesh.positions[i].x() + mesh.w[i] * mesh.w[i] -
                             2) < 1e-9);
        // A slice into the same mesh leaves no stale w.
        TriMesh3 reused = mesh;
        slice(PreparedMesh(shapes::makeHypercube()), Mat5::Identity(), SliceOptions{}, reused);
        QVERIFY(reused.w.empty());
        QVERIFY(!reused.triangles.empty());
    }

    void projectionHasLinesTranslucentFacesAndADepthCueAlongW() {
        const FrameGeometry g =
            frameOf(hypercube(1, "cube", R"("rxw": 30)"), GeometryMode::Projection);
        const ObjectGeometry &o = g.objects.at(0);
        ObjectBuffers b;
        buildObjectBuffers(o, {}, b);
        QVERIFY(b.solidIndices.empty() && b.solidVertices.empty());
        QCOMPARE(b.projectionVertexCount(), o.mesh.positions.size());
        QCOMPARE(b.lineIndices.size(), 2 * o.mesh.segments.size());
        QCOMPARE(b.faceIndices.size(), 3 * o.mesh.triangles.size());
        QCOMPARE(o.mesh.segments.size(), std::size_t(32)); // the tesseract's edges
        // Order the vertices by view w: red minus blue grows with w (grey base colour), red
        // above the 3D world and blue below.
        std::vector<std::size_t> order(b.projectionVertexCount());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(),
                  [&](auto i, auto j) { return o.mesh.w[i] < o.mesh.w[j]; });
        double previous = -10;
        for (const std::size_t i : order) {
            QVERIFY((at(b.projectionVertices, i, kLineStride, 0) - o.mesh.positions[i]).norm() <
                    1e-6);
            const auto c = colorAt(b.projectionVertices, i, kLineStride, 3);
            const double redness = c[0] - c[2];
            QVERIFY2(redness >= previous - 1e-6, "the depth cue is not ordered along w");
            previous = redness;
            QVERIFY(o.mesh.w[i] > 0 ? c[0] > c[2] : c[2] > c[0]);
            QCOMPARE(c[3], 1.0f);
        }
        QVERIFY(b.faceIndices.size() % 3 == 0);
        QVERIFY(*std::max_element(b.faceIndices.begin(), b.faceIndices.end()) <
                b.projectionVertexCount());
        RenderBufferOptions off;
        off.depthCue = false;
        buildObjectBuffers(o, off, b);
        QCOMPARE(colorAt(b.projectionVertices, 0, kLineStride, 3),
                 (std::array<float, 4>{0.8f, 0.8f, 0.8f, 1})); // the default colour
    }

    void depthCueColorIsUnchangedOnTheHyperplaneAndSaturates() {
        const RenderBufferOptions o;
        const doc::Color4 base{0.5, 0.5, 0.5, 0.8};
        QCOMPARE(depthCueColor(base, 0.0, o), base);
        const auto far = depthCueColor(base, 10.0, o),
                   edge = depthCueColor(base, o.depthCueRange, o);
        QCOMPARE(far, edge); // full strength from depthCueRange on
        QVERIFY(std::abs(far[0] - (0.5 + o.depthCueStrength * (o.aboveColor[0] - 0.5))) < 1e-12);
        QCOMPARE(far[3], 0.8);
        const auto half = depthCueColor(base, -o.depthCueRange / 2, o);
        QVERIFY(std::abs(half[2] - (0.5 + 0.5 * o.depthCueStrength * (o.belowColor[2] - 0.5))) <
                1e-12);
    }

    void bothDrawsTheSectionSolidAndTheProjectionTranslucent() {
        const FrameGeometry g = frameOf(hypercube(1, "cube", R"("rxw": 30)"), GeometryMode::Both);
        const ObjectGeometry &o = g.objects.at(0);
        QVERIFY(!o.section.triangles.empty() && !o.mesh.triangles.empty());
        ObjectBuffers b;
        buildObjectBuffers(o, {}, b);
        QCOMPARE(b.solidIndices.size(), 3 * o.section.triangles.size());
        QCOMPARE(b.faceIndices.size(), 3 * o.mesh.triangles.size());
        QCOMPARE(b.lineIndices.size(), 2 * o.mesh.segments.size());
        QCOMPARE(b.projectionVertexCount(), std::size_t(16)); // the tesseract's vertices
        // The solid vertices are the section's positions, each with a unit normal.
        for (std::size_t v = 0; v < b.solidVertexCount(); ++v) {
            const Vec3 p = at(b.solidVertices, v, kSolidStride, 0);
            const bool onSection =
                std::any_of(o.section.positions.begin(), o.section.positions.end(),
                            [&](const Vec3 &q) { return (q - p).norm() < 1e-6; });
            QVERIFY(onSection);
            QVERIFY(std::abs(at(b.solidVertices, v, kSolidStride, 3).norm() - 1) < 1e-6);
        }
    }

    void malformedIndicesAreDroppedNotRead() {
        ObjectGeometry o;
        o.mode = GeometryMode::Both;
        o.mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
        o.mesh.w = {0.5, -0.5, 0};
        // Projection: one face in range, one out; one segment in range, one out.
        o.mesh.triangles = {{0, 1, 2}, {0, 1, 9}};
        o.mesh.segments = {{0, 1}, {1, 7}};
        // Section: one triangle in range, one out, normals indexed out of range on the second.
        o.section.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
        o.section.triangles = {{0, 2, 1}, {0, 1, 8}};
        o.section.normals = {Vec3(0, 0, 1)};
        o.section.triangleNormals = {{0, 0, 0}, {0, 0, 5}};
        ObjectBuffers b;
        buildObjectBuffers(o, {}, b);
        QCOMPARE(b.solidIndices.size(), std::size_t(3));
        QCOMPARE(b.solidVertexCount(), std::size_t(3));
        QCOMPARE(b.faceIndices, (std::vector<std::uint32_t>{0, 1, 2}));
        QCOMPARE(b.lineIndices, (std::vector<std::uint32_t>{0, 1}));
        QCOMPARE(b.projectionVertexCount(), std::size_t(3));
        QCOMPARE(b.indexKey, std::uint64_t(0)); // a mesh without a key never names its lists
        o.section.triangleNormals.pop_back();   // normals no longer per triangle: flat
        buildObjectBuffers(o, {}, b);
        QCOMPARE(b.solidVertexCount(), std::size_t(3));
        QVERIFY((at(b.solidVertices, 0, kSolidStride, 3) - Vec3(0, 0, -1)).norm() < 1e-6);
    }

    void unchangedTopologyKeepsTheIndexListsAndAChangedOneReplacesThem() {
        const auto scene = sceneFromNodes(hypercube(1, "a", R"("rxw": 20)") + ", " +
                                          hypercube(2, "b", R"("tx": 3, "rxw": 40)"));
        FrameGeometryOptions options;
        options.mode = GeometryMode::Projection;
        options.projection = ProjectionKind::Parallel;
        options.projectionFaceNormals = false;
        options.dropDegenerateFaces = false;
        FrameGeometry g;
        computeFrameGeometry(doc::evaluate(*scene, 1), options, g);
        const ObjectGeometry &a = g.objects.at(0);
        QVERIFY(a.mesh.topologyKey != 0);
        ObjectBuffers b;
        buildObjectBuffers(a, {}, b);
        QCOMPARE(b.indexKey, a.mesh.topologyKey);
        const std::vector<std::uint32_t> faces = b.faceIndices, lines = b.lineIndices;
        const std::vector<float> vertices = b.projectionVertices;
        // The same mesh moved: same key, same lists, new vertices.
        g.objects[0].mesh.positions[0] += Vec3(0.5, 0, 0);
        buildObjectBuffers(g.objects[0], {}, b);
        QCOMPARE(b.faceIndices, faces);
        QCOMPARE(b.lineIndices, lines);
        QVERIFY(b.projectionVertices != vertices);
        QCOMPARE(at(b.projectionVertices, 0, kLineStride, 0).x(), vertices[0] + 0.5);
        // Another mesh's lists in the same buffers: its key differs, so they are copied.
        ObjectGeometry other = g.objects.at(1);
        QVERIFY(other.mesh.topologyKey != 0 && other.mesh.topologyKey != a.mesh.topologyKey);
        other.mesh.triangles.pop_back(); // and different lists, without a key
        other.mesh.topologyKey = 0;
        buildObjectBuffers(other, {}, b);
        QCOMPARE(b.faceIndices.size(), 3 * other.mesh.triangles.size());
        QCOMPARE(b.indexKey, std::uint64_t(0));
    }

    void buffersAreReusedBetweenFrames() {
        const FrameGeometry g = frameOf(hypercube(1, "a", R"("rxw": 20)") + ", " +
                                            hypercube(2, "b", R"("tx": 3, "rxw": 40)"),
                                        GeometryMode::Both);
        FrameBuffers b;
        buildRenderBuffers(g, {}, b, 2);
        QCOMPARE(b.objects.size(), std::size_t(2));
        const float *solid = b.objects[1].solidVertices.data();
        const float *proj = b.objects[1].projectionVertices.data();
        const auto *faces = b.objects[1].faceIndices.data();
        const std::vector<float> before = b.objects[1].solidVertices;
        buildRenderBuffers(g, {}, b, 2);
        QCOMPARE(b.objects[1].solidVertices.data(), solid);
        QCOMPARE(b.objects[1].projectionVertices.data(), proj);
        QCOMPARE(b.objects[1].faceIndices.data(), faces);
        QCOMPARE(b.objects[1].solidVertices, before);
        QCOMPARE(b.objects[1].id, doc::NodeId(2));
        // Threads never change the result.
        FrameBuffers one;
        buildRenderBuffers(g, {}, one, 1);
        for (std::size_t k = 0; k < 2; ++k) {
            QCOMPARE(one.objects[k].solidVertices, b.objects[k].solidVertices);
            QCOMPARE(one.objects[k].faceIndices, b.objects[k].faceIndices);
        }
    }

    void groundGridHasItsLinesAndAxisColours() {
        GroundGridOptions o;
        o.halfExtent = 2;
        o.spacing = 1;
        o.majorEvery = 2;
        std::vector<float> grid;
        buildGroundGrid(o, grid);
        QCOMPARE(grid.size(), std::size_t(10 * 2 * kLineStride)); // 5 lines each way
        int xAxis = 0, zAxis = 0, major = 0;
        for (std::size_t v = 0; v < grid.size() / kLineStride; v += 2) {
            const Vec3 a = at(grid, v, kLineStride, 0), b = at(grid, v + 1, kLineStride, 0);
            QCOMPARE(a.y(), 0.0);
            QCOMPARE((b - a).norm(), 4.0);
            const auto c = colorAt(grid, v, kLineStride, 3);
            if (c[0] == float(o.xAxisColor[0]) && c[2] == float(o.xAxisColor[2])) {
                ++xAxis;
                QVERIFY(a.z() == 0 && b.z() == 0);
            } else if (c[0] == float(o.zAxisColor[0]) && c[2] == float(o.zAxisColor[2])) {
                ++zAxis;
                QVERIFY(a.x() == 0 && b.x() == 0);
            } else if (c[0] == float(o.majorColor[0])) {
                ++major;
            }
        }
        QCOMPARE(xAxis, 1);
        QCOMPARE(zAxis, 1);
        QCOMPARE(major, 4); // ±2 each way
        o.spacing = 0;
        buildGroundGrid(o, grid);
        QVERIFY(grid.empty());
    }
};

QTEST_APPLESS_MAIN(TestRenderBuffers)
#include "test_viz_render_buffers.moc"
