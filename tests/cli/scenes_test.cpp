// Scenes through the plugins: RegistryShapeSource (the document's shapes from the registry's
// generators) and the demo scenes of resources/scenes/ (canonical, and what the brief asks for).
#include <fourveo/anim/curve.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/skin.h>
#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/validate.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/registry_shape_source.h>
#include <fourveo/viz/frame_geometry.h>

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

using namespace fourveo;

namespace {

/// Reports what it was given as the position of its one vertex: (n, scale, flag, kind index).
class ProbeGenerator : public sdk::ShapeGenerator {
public:
    std::string id() const override { return "probe"; }
    std::string label() const override { return "Probe"; }
    std::string description() const override { return "echoes its parameters"; }
    std::vector<sdk::ParameterSpec> parameters() const override {
        sdk::ParameterSpec n{"n", "N", "", sdk::ParameterType::Int, 2, 1, 10, {}, {}};
        sdk::ParameterSpec scale{"scale", "Scale", "", sdk::ParameterType::Double, 1, 0, 5, {}, {}};
        sdk::ParameterSpec flag{"flag", "Flag", "", sdk::ParameterType::Bool, 0, 0, 0, {}, {}};
        sdk::ParameterSpec kind{"kind", "Kind",         "", sdk::ParameterType::Choice, 0, 0, 0,
                                {},     {"a", "b", "c"}};
        sdk::ParameterSpec label{"label", "Label", "", sdk::ParameterType::String, 0, 0,
                                 0,       "x",     {}};
        return {n, scale, flag, kind, label};
    }
    bool generate(const sdk::ResolvedParameters &p, TetMesh4 &out,
                  std::string *error) const override {
        if (p.number("scale") == 4) {
            *error = "scale 4 is unlucky";
            return false;
        }
        out = TetMesh4();
        out.positions.push_back(
            Vec4(p.number("n"), p.number("scale"), p.number("flag"), p.number("kind")));
        lastKind = p.text("kind");
        return true;
    }
    static inline std::string lastKind;
};

std::string sceneDir() {
    return FOURVEO_SOURCE_DIR "/resources/scenes/";
}

struct Loaded {
    sdk::PluginRegistry registry;
    std::unique_ptr<session::RegistryShapeSource> source;
    doc::Scene scene;
    std::vector<std::string> warnings;
    std::string error;
    bool ok = false;
    explicit Loaded(const std::string &path) {
        registry.loadDefault();
        source = std::make_unique<session::RegistryShapeSource>(registry);
        scene.setShapeSource(source.get());
        ok = doc::loadScene(scene, path, &error, &warnings);
    }
};

const doc::Node *byName(const doc::Scene &scene, const std::string &name) {
    for (const doc::Node *n : scene.nodes())
        if (n->name() == name)
            return n;
    return nullptr;
}

} // namespace

class ScenesTest : public QObject {
    Q_OBJECT

private:
    sdk::PluginRegistry m_probes;

private slots:
    void initTestCase() { QVERIFY(m_probes.addShapeGenerator(std::make_unique<ProbeGenerator>())); }

    void numbersReachTheGeneratorExactly() {
        const session::RegistryShapeSource source(m_probes);
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(source.generate("probe", {{"n", 3}, {"scale", 0.1}, {"flag", 1}, {"kind", 2}},
                                 mesh, &error),
                 error.c_str());
        QCOMPARE(mesh.positions.at(0), Vec4(3, 0.1, 1, 2)); // 0.1 exactly, through its text
        QCOMPARE(ProbeGenerator::lastKind, std::string("c"));
        QVERIFY(source.generate("probe", {}, mesh, &error)); // defaults
        QCOMPARE(mesh.positions.at(0), Vec4(2, 1, 0, 0));
    }

    void badShapesAreRefusedWithAMessage_data() {
        QTest::addColumn<QString>("generator");
        QTest::addColumn<QString>("parameter");
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown generator") << "nope"
                                           << "" << 0.0 << "no shape generator 'nope'";
        QTest::newRow("unknown parameter") << "probe"
                                           << "size" << 1.0 << "size";
        QTest::newRow("out of range") << "probe"
                                      << "n" << 11.0 << "n";
        QTest::newRow("not whole") << "probe"
                                   << "n" << 2.5 << "n";
        QTest::newRow("choice index") << "probe"
                                      << "kind" << 1.5 << "not the index of one of its 3 choices";
        QTest::newRow("choice past the end") << "probe"
                                             << "kind" << 3.0 << "not the index";
        QTest::newRow("text") << "probe"
                              << "label" << 1.0 << "takes text";
        QTest::newRow("generator fails") << "probe"
                                         << "scale" << 4.0 << "probe: scale 4 is unlucky";
    }
    void badShapesAreRefusedWithAMessage() {
        QFETCH(QString, generator);
        QFETCH(QString, parameter);
        QFETCH(double, value);
        QFETCH(QString, message);
        const session::RegistryShapeSource source(m_probes);
        doc::ShapeParameters params;
        if (!parameter.isEmpty())
            params[parameter.toStdString()] = value;
        TetMesh4 mesh;
        mesh.positions.push_back(Vec4(9, 9, 9, 9));
        std::string error;
        QVERIFY(!source.generate(generator.toStdString(), params, mesh, &error));
        QVERIFY2(QString::fromStdString(error).contains(message), error.c_str());
        QCOMPARE(mesh.positions.size(), std::size_t(1)); // untouched
        QCOMPARE(mesh.positions[0], Vec4(9, 9, 9, 9));
    }

    void thePluginsHypercubeComesThroughTheSource() {
        sdk::PluginRegistry registry;
        registry.loadDefault();
        const session::RegistryShapeSource source(registry);
        TetMesh4 mesh;
        std::string error;
        QVERIFY2(source.generate("hypercube", {{"size", 2}}, mesh, &error), error.c_str());
        QCOMPARE(mesh.tetCount(), std::size_t(48));
    }

    void theGeneratorWritesTheCommittedScenes() {
        QTemporaryDir dir;
        QProcess p;
        p.start(QStringLiteral(FOURVEO_MAKE_SCENES_PATH), {dir.path()});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        for (const char *name : {"passing-through.fourveo", "hypergrid.fourveo",
                                 "shape-gallery.fourveo", "hyper-tentacle.fourveo"}) {
            std::string made, committed, error;
            QVERIFY2(readFile(dir.filePath(name).toStdString(), made, &error), error.c_str());
            QVERIFY2(readFile(sceneDir() + name, committed, &error), error.c_str());
            QVERIFY2(made == committed, name);
        }
    }

    void eachDemoSceneLoadsAndSavesToTheSameBytes_data() {
        QTest::addColumn<QString>("name");
        QTest::newRow("passing-through") << "passing-through.fourveo";
        QTest::newRow("hypergrid") << "hypergrid.fourveo";
        QTest::newRow("shape-gallery") << "shape-gallery.fourveo";
        QTest::newRow("hyper-tentacle") << "hyper-tentacle.fourveo";
    }
    void eachDemoSceneLoadsAndSavesToTheSameBytes() {
        QFETCH(QString, name);
        const std::string path = sceneDir() + name.toStdString();
        Loaded loaded(path);
        QVERIFY2(loaded.ok, loaded.error.c_str());
        QVERIFY(loaded.warnings.empty());
        std::string text, error;
        QVERIFY(readFile(path, text, &error));
        QVERIFY(doc::serializeScene(loaded.scene) == text);
    }

    // The rigging demo: a rotor-blend skinned tentacle on a chain of at least five joints,
    // swinging through xw and yw. As it bends its cross-section with the 3D world changes shape,
    // and the posed 4D mesh stays closed and outward and keeps its 4-volume (rotor blend).
    void theHyperTentacleBendsItsCrossSectionAndKeepsItsVolume() {
        Loaded l(sceneDir() + "hyper-tentacle.fourveo");
        QVERIFY2(l.ok, l.error.c_str());
        const doc::Node *tentacle = byName(l.scene, "tentacle");
        QVERIFY(tentacle && tentacle->mesh4() && tentacle->skin());
        QCOMPARE(tentacle->skin()->data().method, doc::SkinMethod::Rotor);
        QVERIFY(tentacle->skin()->data().joints.size() >= 5);
        for (const doc::NodeId joint : tentacle->skin()->data().joints) {
            const doc::Node *j = l.scene.node(joint);
            QVERIFY(j && j->type() == doc::NodeType::Joint4);
        }
        const doc::Node *bent = byName(l.scene, "joint4");
        QVERIFY(bent && bent->curve(doc::Channel::Rxw) && bent->curve(doc::Channel::Ryw));

        auto posed = [&](double frame) {
            TetMesh4 mesh;
            const doc::EvaluatedScene evaluated = doc::evaluate(l.scene, frame);
            bool skinned = false;
            if (!doc::shapeWorldMesh(l.scene, evaluated, tentacle->id(), mesh, &skinned) ||
                !skinned)
                mesh = {};
            return mesh;
        };
        auto section = [&](double frame) {
            const viz::FrameGeometry geometry =
                viz::computeFrameGeometry(doc::evaluate(l.scene, frame), {});
            std::vector<Vec3> points;
            for (const viz::ObjectGeometry &object : geometry.objects)
                if (object.id == tentacle->id())
                    points = object.mesh.positions;
            return points;
        };
        const TetMesh4 rest = posed(1);
        const MeshReport restReport = validateMesh(rest);
        QVERIFY(restReport.valid());
        const std::vector<Vec3> restSection = section(1);
        QVERIFY(!restSection.empty());
        for (const double frame : {40.0, 80.0, 120.0, 160.0}) {
            const TetMesh4 mesh = posed(frame);
            QCOMPARE(mesh.vertexCount(), rest.vertexCount());
            const MeshReport report = validateMesh(mesh);
            QVERIFY2(report.closed && report.oriented && report.outward,
                     qPrintable(QString("frame %1").arg(frame)));
            QVERIFY2(std::abs(report.volume / restReport.volume - 1.0) < 0.03,
                     qPrintable(QString("frame %1: volume %2 of %3")
                                    .arg(frame)
                                    .arg(report.volume)
                                    .arg(restReport.volume)));
            // The cross-section is another shape: its vertex count or its extent changes.
            const std::vector<Vec3> cut = section(frame);
            double restTop = -1e300, top = -1e300;
            for (const Vec3 &p : restSection)
                restTop = std::max(restTop, p.y());
            for (const Vec3 &p : cut)
                top = std::max(top, p.y());
            QVERIFY2(cut.size() != restSection.size() || std::abs(top - restTop) > 0.05,
                     qPrintable(QString("frame %1").arg(frame)));
        }
    }

    // The demo's IK handle on the last two bones: FK while ikBlend is 0 (the tip swings with the
    // wave), the tip at the goal while it is 1 (frames 85 to 95, the goal within reach all the
    // while), and FK again at the end; the joints below swing through xw and yw all along.
    void theHyperTentaclesTipReachesForTheIkGoalWhileIkBlendIsOne() {
        Loaded l(sceneDir() + "hyper-tentacle.fourveo");
        QVERIFY2(l.ok, l.error.c_str());
        const doc::Node *ik = byName(l.scene, "tentacleIk");
        const doc::Node *root = byName(l.scene, "joint4");
        const doc::Node *tip = byName(l.scene, "joint6");
        QVERIFY(ik && root && tip);
        QCOMPARE(ik->type(), doc::NodeType::IkHandle4);
        QCOMPARE(ik->ikHandle().root, root->id());
        QCOMPARE(ik->ikHandle().end, tip->id());
        QVERIFY(ik->curve(doc::Channel::IkBlend));
        QCOMPARE(ik->valueAt(doc::Channel::IkBlend, 1), 0.0);
        QCOMPARE(ik->valueAt(doc::Channel::IkBlend, 95), 1.0);
        QCOMPARE(ik->valueAt(doc::Channel::IkBlend, 180), 0.0);
        auto world = [&](const doc::EvaluatedScene &e, const doc::Node *node) {
            return Vec4(e.find(node->id())->world.topRightCorner<4, 1>());
        };
        for (double frame = 1; frame <= 180; frame += 1) {
            const double blend = ik->valueAt(doc::Channel::IkBlend, frame);
            QVERIFY2(blend >= 0.0 && blend <= 1.0, qPrintable(QString::number(frame)));
            const doc::EvaluatedScene e = doc::evaluate(l.scene, frame);
            const Vec4 goal = world(e, ik);
            const Vec4 fk = l.scene.worldMatrix(tip->id(), frame).topRightCorner<4, 1>();
            if (blend == 1.0) {
                QVERIFY2((world(e, tip) - goal).norm() < 1e-9,
                         qPrintable(QString("frame %1: %2 from the goal")
                                        .arg(frame)
                                        .arg((world(e, tip) - goal).norm())));
                QVERIFY((fk - goal).norm() > 0.1); // the FK pose alone is elsewhere
            } else if (blend == 0.0) {
                QVERIFY((world(e, tip) - fk).norm() < 1e-12);
            }
        }
        // The tentacle swings through both planes under the IK (the chain below the handle).
        const doc::Node *bent = byName(l.scene, "joint3");
        QVERIFY(bent && bent->curve(doc::Channel::Rxw) && bent->curve(doc::Channel::Ryw));
        QVERIFY(bent->valueAt(doc::Channel::Ryw, 95) != 0.0);
    }

    void passingThroughHasItsCast() {
        Loaded l(sceneDir() + "passing-through.fourveo");
        QVERIFY(l.ok);
        QCOMPARE(l.scene.timeSettings().start, 1.0);
        QCOMPARE(l.scene.timeSettings().end, 120.0);
        const doc::Node *cube = byName(l.scene, "hypercube");
        QVERIFY(cube && cube->mesh4());
        QCOMPARE(cube->shape().generatorId, std::string("hypercube"));
        QVERIFY(cube->curve(doc::Channel::Rxw) && cube->curve(doc::Channel::Tw));
        // It travels along w through the 3D world: behind it at the start, past it at the end.
        QCOMPARE(cube->valueAt(doc::Channel::Tw, 1), -2.5);
        QCOMPARE(cube->valueAt(doc::Channel::Tw, 120), 2.5);
        const doc::Node *sphere = byName(l.scene, "hypersphere");
        QVERIFY(sphere && sphere->mesh4() && sphere->curve(doc::Channel::Ty));
        QVERIFY(sphere->valueAt(doc::Channel::Ty, 120) > sphere->valueAt(doc::Channel::Ty, 1));
        const doc::Node *ground = byName(l.scene, "ground");
        QVERIFY(ground && ground->type() == doc::NodeType::Object3 && ground->mesh3());
        QCOMPARE(ground->mesh3()->triangles.size(), std::size_t(320));
    }

    void theShapeGalleryHoldsEveryGeneratorOfThePlugins() {
        Loaded l(sceneDir() + "shape-gallery.fourveo");
        QVERIFY2(l.ok, l.error.c_str());
        sdk::PluginRegistry registry;
        registry.loadDefault();
        std::vector<std::string> inGallery;
        for (const doc::Node *node : l.scene.nodes()) {
            if (node->type() == doc::NodeType::Camera4)
                continue; // the gallery's camera, which shows the shapes apart
            QVERIFY2(node->mesh4(), node->name().c_str());
            QVERIFY(node->curve(doc::Channel::Rxw));
            inGallery.push_back(node->shape().generatorId);
        }
        // A new generator belongs in the gallery too (tests/cli/make_demo_scenes.cpp).
        for (const sdk::ShapeGenerator *generator : registry.shapeGenerators())
            QVERIFY2(std::find(inGallery.begin(), inGallery.end(), generator->id()) !=
                         inGallery.end(),
                     generator->id().c_str());
        QCOMPARE(inGallery.size(), registry.shapeGenerators().size());
    }

    void theShapeGallerysProjectionsStayApartAsTheyTurn() {
        // In the Both and Projection views each shape must be seen on its own: the 3D boxes of
        // their perspective projections (what those viewports draw) may not overlap, at any
        // point of the turn in xw, seen from above (x and z) where the grid lays them out.
        Loaded l(sceneDir() + "shape-gallery.fourveo");
        QVERIFY2(l.ok, l.error.c_str());
        viz::FrameGeometryOptions options;
        options.mode = viz::GeometryMode::Projection;
        for (double frame = 1; frame <= 120; frame += 7) {
            const viz::FrameGeometry geometry =
                viz::computeFrameGeometry(doc::evaluate(l.scene, frame), options);
            struct Box {
                std::string name;
                double x0, x1, z0, z1;
            };
            std::vector<Box> boxes;
            for (const viz::ObjectGeometry &object : geometry.objects) {
                if (object.mesh.positions.empty())
                    continue;
                Box box{l.scene.node(object.id)->name(), 1e300, -1e300, 1e300, -1e300};
                for (const Vec3 &p : object.mesh.positions) {
                    box.x0 = std::min(box.x0, p.x());
                    box.x1 = std::max(box.x1, p.x());
                    box.z0 = std::min(box.z0, p.z());
                    box.z1 = std::max(box.z1, p.z());
                }
                boxes.push_back(box);
            }
            QCOMPARE(boxes.size(), std::size_t(16));
            for (std::size_t i = 0; i < boxes.size(); ++i)
                for (std::size_t j = i + 1; j < boxes.size(); ++j) {
                    const Box &a = boxes[i], &b = boxes[j];
                    const bool apart = a.x1 < b.x0 || b.x1 < a.x0 || a.z1 < b.z0 || b.z1 < a.z0;
                    QVERIFY2(apart, qPrintable(QString("frame %1: %2 overlaps %3")
                                                   .arg(frame)
                                                   .arg(QString::fromStdString(a.name),
                                                        QString::fromStdString(b.name))));
                }
        }
    }

    void hypergridIs27HypercubesInAGroupTurningInXyYwZw() {
        Loaded l(sceneDir() + "hypergrid.fourveo");
        QVERIFY(l.ok);
        QCOMPARE(l.scene.timeSettings().end, 240.0);
        const doc::Node *grid = byName(l.scene, "hypergrid");
        QVERIFY(grid && grid->type() == doc::NodeType::Group);
        QCOMPARE(grid->childCount(), std::size_t(27));
        for (const doc::Channel c : {doc::Channel::Rxy, doc::Channel::Ryw, doc::Channel::Rzw})
            QVERIFY(grid->curve(c) && grid->valueAt(c, 241) > grid->valueAt(c, 1));
        for (std::size_t i = 0; i < grid->childCount(); ++i) {
            const doc::Node *cube = grid->child(i);
            QCOMPARE(cube->shape().generatorId, std::string("hypercube"));
            QVERIFY(cube->mesh4());
            for (const doc::Channel c : {doc::Channel::Tx, doc::Channel::Ty, doc::Channel::Tz}) {
                const double v = cube->value(c);
                QVERIFY(v == -2 || v == 0 || v == 2);
            }
        }
    }
};

QTEST_GUILESS_MAIN(ScenesTest)
#include "scenes_test.moc"
