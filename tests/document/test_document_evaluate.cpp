// evaluate(): world matrices along the hierarchy and over time, what is visible, 3D objects,
// the view, and identical results from several threads at once.
#include "document_test_util.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/anim/curve.h>
#include <fourveo/math/transform.h>

#include <thread>

using namespace fourveo;
using namespace fourveo::doc;

class TestDocumentEvaluate : public QObject {
    Q_OBJECT

    static NodeId add(Scene &scene, NodeType type, const std::string &name,
                      NodeId parent = kNoNode) {
        ShapeSpec spec;
        if (type == NodeType::Shape4)
            spec = {"hypercube", {{"size", 2.0}}};
        auto *cmd = new AddNodeCommand(scene, type, name, parent, spec);
        const NodeId id = cmd->nodeId();
        std::string error;
        if (!scene.push(cmd, &error))
            qFatal("add: %s", error.c_str());
        return id;
    }
    static void push(Scene &scene, SceneCommand *cmd) {
        std::string error;
        if (!scene.push(cmd, &error))
            qFatal("push: %s", error.c_str());
    }

private slots:
    void keyedTranslateWMovesTheShapeAsTheCurveSays() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId cube = add(scene, NodeType::Shape4, "cube");
        push(scene,
             new SetKeysCommand(scene, {{cube, Channel::Tw, 1, -2}, {cube, Channel::Tw, 25, 2}}));
        push(scene, new SetTangentsCommand(scene, {{cube, Channel::Tw, 1}, {cube, Channel::Tw, 25}},
                                           {anim::TangentType::Linear, anim::TangentType::Linear,
                                            std::nullopt, std::nullopt, std::nullopt}));
        for (double frame : {1.0, 7.0, 13.0, 19.0, 25.0, 40.0}) {
            const EvaluatedScene e = evaluate(scene, frame);
            QCOMPARE(e.frame, frame);
            QCOMPARE(e.shapes.size(), std::size_t(1));
            const double expectedW = frame >= 25 ? 2.0 : -2.0 + 4.0 * (frame - 1) / 24.0;
            FOURVEO_COMPARE_MAT5(e.shapes[0].world, translationMatrix(Vec4(0, 0, 0, expectedW)),
                                 1e-12);
            QCOMPARE(e.shapes[0].mesh, scene.node(cube)->mesh4());
        }
    }

    void hierarchyMultipliesParentWorldByLocal() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId top = add(scene, NodeType::Group, "top");
        const NodeId mid = add(scene, NodeType::Group, "mid", top);
        const NodeId leaf = add(scene, NodeType::Shape4, "leaf", mid);
        push(scene, new SetAttributeCommand(scene, {{top, Channel::Tx}, {top, Channel::Rxw}},
                                            {1.0, 90.0}));
        push(scene,
             new SetAttributeCommand(scene, {{mid, Channel::Sy}, {mid, Channel::Hxz}}, {2.0, 0.5}));
        push(scene, new SetAttributeCommand(scene, {{leaf, Channel::Tw}, {leaf, Channel::Ryz}},
                                            {3.0, 30.0}));
        const EvaluatedScene e = evaluate(scene, 1);
        TransformComponents t, m, l;
        t.translate = Vec4(1, 0, 0, 0);
        t.rotate[int(Plane::XW)] = kPi / 2;
        m.scale = Vec4(1, 2, 1, 1);
        m.shear[1] = 0.5;
        l.translate = Vec4(0, 0, 0, 3);
        l.rotate[int(Plane::YZ)] = kPi / 6;
        const Mat5 expected = composeTransform(t) * composeTransform(m) * composeTransform(l);
        FOURVEO_COMPARE_MAT5(e.find(leaf)->world, expected, 1e-12);
        FOURVEO_COMPARE_MAT5(e.find(mid)->world, Mat5(composeTransform(t) * composeTransform(m)),
                             1e-12);
        // The leaf's centre (origin) lands at top's rotation applied to (0,0,0,3): x → w, so w →
        // −x.
        const Vec4 centre = transformPoint(e.find(leaf)->world, Vec4::Zero());
        QVERIFY((centre - Vec4(1 - 3, 0, 0, 0)).norm() < 1e-12);
        QCOMPARE(e.find(leaf)->parent, mid);
        QCOMPARE(e.nodes.size(), std::size_t(3));
    }

    void hiddenParentsHideTheirShapes() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        const NodeId group = add(scene, NodeType::Group, "g");
        const NodeId a = add(scene, NodeType::Shape4, "a", group);
        const NodeId b = add(scene, NodeType::Shape4, "b");
        push(scene,
             new SetAttributeCommand(scene, b, Channel::DisplayMode, double(DisplayMode::Both)));
        push(scene, new SetAttributeCommand(scene, b, Channel::Marker, 0));
        push(scene, new SetAttributeCommand(scene, {{b, Channel::ColorR}, {b, Channel::ColorA}},
                                            {0.25, 0.5}));
        EvaluatedScene e = evaluate(scene, 1);
        QCOMPARE(e.shapes.size(), std::size_t(2));
        QCOMPARE(e.shapes[0].id, a); // tree order
        QCOMPARE(e.shapes[1].displayMode, DisplayMode::Both);
        QCOMPARE(e.shapes[1].marker, false);
        QCOMPARE(e.shapes[1].color, (Color4{0.25, 0.8, 0.8, 0.5}));
        push(scene, new SetAttributeCommand(scene, group, Channel::Visibility, 0));
        e = evaluate(scene, 1);
        QCOMPARE(e.shapes.size(), std::size_t(1));
        QCOMPARE(e.shapes[0].id, b);
        QVERIFY(!e.find(a)->visible);
        push(scene,
             new SetAttributeCommand(scene, b, Channel::DisplayMode, double(DisplayMode::Hidden)));
        QVERIFY(evaluate(scene, 1).shapes.empty());
    }

    void threeDObjectsGetTheirThreeDTransform() {
        Scene scene;
        TriMesh3 tri;
        tri.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
        tri.triangles = {{0, 1, 2}};
        auto *import = new ImportMeshCommand(scene, tri, "floor");
        const NodeId floor = import->nodeId();
        push(scene, import);
        push(scene, new SetAttributeCommand(scene,
                                            {{floor, Channel::Tx},
                                             {floor, Channel::Tz},
                                             {floor, Channel::Rxy},
                                             {floor, Channel::Sz}},
                                            {2.0, -1.0, 90.0, 3.0}));
        const EvaluatedScene e = evaluate(scene, 1);
        QCOMPARE(e.objects.size(), std::size_t(1));
        Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
        expected.topLeftCorner<3, 3>() << 0, -1, 0, 1, 0, 0, 0, 0, 3;
        expected.topRightCorner<3, 1>() = Vec3(2, 0, -1);
        QVERIFY((e.objects[0].transform - expected).cwiseAbs().maxCoeff() < 1e-12);
        QCOMPARE(e.find(floor)->world(3, 3), 1.0); // w untouched
        QCOMPARE(e.objects[0].mesh, scene.node(floor)->mesh3());
    }

    void viewIsTheInverseOfTheActiveCameraWorld() {
        Scene scene;
        EvaluatedScene e = evaluate(scene, 1);
        QCOMPARE(e.view, Mat5(Mat5::Identity()));
        QCOMPARE(e.perspectiveDistance, 2.0);
        QCOMPARE(e.camera, kNoNode);
        const NodeId camera = add(scene, NodeType::Camera4, "cam");
        push(scene,
             new SetAttributeCommand(
                 scene,
                 {{camera, Channel::Tw}, {camera, Channel::Rzw}, {camera, Channel::EyeDistance}},
                 {5.0, 20.0, 7.0}));
        e = evaluate(scene, 1);
        FOURVEO_COMPARE_MAT5(e.view, inverseAffine(e.find(camera)->world), 1e-15);
        QCOMPARE(e.perspectiveDistance, 7.0);
        // A second camera only counts once it is made active.
        const NodeId other = add(scene, NodeType::Camera4, "cam2");
        QCOMPARE(evaluate(scene, 1).camera, camera);
        push(scene, new SetActiveCameraCommand(scene, other));
        QCOMPARE(evaluate(scene, 1).camera, other);
        FOURVEO_COMPARE_MAT5(evaluate(scene, 1).view, Mat5(Mat5::Identity()), 0);
    }

    void twoThreadsEvaluatingAtOnceGetIdenticalResults() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        NodeId parent = kNoNode;
        for (int i = 0; i < 200; ++i) {
            const NodeId id = add(scene, i % 3 ? NodeType::Shape4 : NodeType::Group,
                                  "n" + std::to_string(i), i % 5 ? parent : kNoNode);
            push(scene, new SetKeysCommand(scene, {{id, Channel::Tw, 1, double(i % 7)},
                                                   {id, Channel::Tw, 30, -1.0},
                                                   {id, Channel::Rxw, 1, 0},
                                                   {id, Channel::Rxw, 40, double(i)}}));
            parent = id;
        }
        auto run = [&](std::vector<EvaluatedScene> &out) {
            for (int f = 0; f < 60; ++f)
                out.push_back(evaluate(scene, f * 0.5));
        };
        std::vector<EvaluatedScene> a, b;
        std::thread t1([&] { run(a); });
        std::thread t2([&] { run(b); });
        t1.join();
        t2.join();
        QCOMPARE(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            QCOMPARE(a[i].nodes.size(), b[i].nodes.size());
            for (std::size_t n = 0; n < a[i].nodes.size(); ++n)
                QVERIFY(a[i].nodes[n].world == b[i].nodes[n].world);
            QCOMPARE(a[i].shapes.size(), b[i].shapes.size());
            for (std::size_t s = 0; s < a[i].shapes.size(); ++s)
                QVERIFY(a[i].shapes[s].world == b[i].shapes[s].world &&
                        a[i].shapes[s].mesh == b[i].shapes[s].mesh);
        }
        // And the same as one thread alone.
        QVERIFY(evaluate(scene, 7.5).nodes[123].world == a[15].nodes[123].world);
    }
};

QTEST_GUILESS_MAIN(TestDocumentEvaluate)
#include "test_document_evaluate.moc"
