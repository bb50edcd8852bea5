// .fourveo files: byte-identical round trips, the schema, atomic saves, loading that replaces the
// document only on success, a message of its own for every kind of bad file, and the version-1
// fixture that every later version must still read.
#include "../support/address_space_limit.h"
#include "document_test_util.h"
#include "schema_check.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/math/transform.h>
#include <fourveo/mesh/file_io.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <limits>
#include <random>

#include <sys/stat.h>
#include <unistd.h>

using namespace fourveo;
using namespace fourveo::doc;

namespace {

const std::string kFixture = FOURVEO_SOURCE_DIR "/tests/document/fixtures/scene-v1.fourveo";
const QString kSchema = FOURVEO_SOURCE_DIR "/docs/scene-format.schema.json";
/// The second viewport's camera in badViewsSayTheirLineAndChangeNothing's file.
const char *const kSecondCamera =
    R"("camera": {"target": [1, 2, 3], "distance": 5, "yaw": 0, "pitch": -30, "fieldOfView": 60, "near": 0.1, "far": 500})";

void push(Scene &scene, SceneCommand *command) {
    std::string error;
    if (!scene.push(command, &error))
        qFatal("push: %s", error.c_str());
}

NodeId add(Scene &scene, SceneCommand *command) {
    NodeId id = kNoNode;
    if (auto *a = dynamic_cast<AddNodeCommand *>(command))
        id = a->nodeId();
    push(scene, command);
    return id;
}

/// Three viewports, one of each mode but per-shape, one closed, cameras with awkward numbers.
SceneViews richViews() {
    SceneViews views;
    views.split = 1.0 / 3.0;
    ViewportView a;
    a.camera.target = Vec3(0.1 + 0.2, -1e-300, 5e20);
    a.camera.distance = 1.0 / 7.0;
    a.camera.yawDegrees = -725.125;
    a.camera.pitchDegrees = 89.9;
    a.camera.nearPlane = a.camera.distance / 200;
    a.camera.farPlane = a.camera.distance * 200;
    ViewportView b;
    b.mode = ViewportMode::PerShape;
    b.projection = ProjectionKind::Parallel;
    b.camera.fovYDegrees = 30.000000000000004;
    ViewportView c;
    c.mode = ViewportMode::Both;
    c.shown = false;
    c.camera.pitchDegrees = -90;
    views.viewports = {a, b, c};
    return views;
}

/// A scene with one of everything and awkward numbers: random keys of every tangent type,
/// random rotors, names that need escaping, and both kinds of imported mesh.
void buildRichScene(Scene &scene) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const NodeId group =
        add(scene, new AddNodeCommand(scene, NodeType::Group, "rig \"main\"\n\ttab ünï"));
    const NodeId cube = add(scene, new AddNodeCommand(scene, NodeType::Shape4, "cube", group,
                                                      {"hypercube", {{"size", 1.0 / 3.0}}}));
    const NodeId ball =
        add(scene, new AddNodeCommand(scene, NodeType::Shape4, "ball", group,
                                      {"hypersphere", {{"radius", 0.1}, {"segments", 2}}}));
    const NodeId imported =
        add(scene, new ImportMeshCommand(scene, shapes::makeHexadecachoron(0.7), "imp"));
    TriMesh3 tri;
    tri.positions = {Vec3(0.1, 0.2, 0.3), Vec3(1e-300, -0.0, 5e20), Vec3(0, 1, 0), Vec3(2, 2, 2)};
    tri.triangles = {{0, 1, 2}, {1, 3, 2}};
    tri.normals = {Vec3(0, 0, 1), Vec3(0.6, 0.8, 0)};
    tri.triangleNormals = {{0, 0, 1}, {1, 1, 0}};
    tri.texcoords = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0.5)};
    tri.segments = {{0, 3}};
    tri.triangleGroup = {-1, 7};
    const NodeId floor = add(scene, new ImportMeshCommand(scene, tri, "floor"));
    const NodeId camera = add(scene, new AddNodeCommand(scene, NodeType::Camera4, "cam"));

    push(scene,
         new SetAttributeCommand(scene,
                                 {{cube, Channel::Tx},
                                  {cube, Channel::Rxw},
                                  {cube, Channel::Hyw},
                                  {cube, Channel::ColorG},
                                  {cube, Channel::DisplayMode},
                                  {cube, Channel::Marker},
                                  {floor, Channel::Sz},
                                  {camera, Channel::EyeDistance},
                                  {group, Channel::Visibility}},
                                 {0.1 + 0.2, -1e-7, 1.0 / 7.0, 0.3, 2.0, 0.0, 3.5, 4.25, 0.0}));
    const Channel channels[] = {Channel::Tw, Channel::Ryz, Channel::Sx, Channel::ColorA};
    for (NodeId node : {cube, ball, imported}) {
        for (Channel c : channels) {
            std::vector<KeySpec> keys;
            for (int k = 0; k < 5; ++k)
                keys.push_back({node, c, k * 7.3 + u(rng),
                                c == Channel::ColorA ? 0.5 + 0.5 * u(rng) : 10 * u(rng)});
            push(scene, new SetKeysCommand(scene, keys, node != ball));
        }
    }
    const anim::Curve *tw = scene.node(cube)->curve(Channel::Tw);
    for (std::size_t k = 0; k < tw->size(); ++k) {
        TangentChange change;
        change.inType = anim::TangentType(k % 6);
        change.outType = anim::TangentType((k + 3) % 6);
        push(scene, new SetTangentsCommand(scene, {{cube, Channel::Tw, tw->key(k).frame}}, change));
    }
    push(scene,
         new SetTangentsCommand(
             scene, {{cube, Channel::Ryz, scene.node(cube)->curve(Channel::Ryz)->key(2).frame}},
             {std::nullopt, std::nullopt, std::array<double, 2>{2.5, u(rng)},
              std::array<double, 2>{0.3, u(rng)}, std::nullopt}));
    push(scene, new SetCurveWeightedCommand(scene, {{cube, Channel::Ryz}}, true));
    TangentChange broken;
    broken.broken = true;
    push(scene,
         new SetTangentsCommand(
             scene, {{cube, Channel::Ryz, scene.node(cube)->curve(Channel::Ryz)->key(2).frame}},
             broken));
    push(scene,
         new SetInfinityCommand(scene, {{ball, Channel::Sx}}, anim::InfinityType::CycleWithOffset,
                                anim::InfinityType::Oscillate));
    push(scene, new SetKeysCommand(scene, {{floor, Channel::Visibility, 3, 1},
                                           {floor, Channel::Visibility, 9, 0}}));
    push(scene, new SetRotationModeCommand(scene, ball, RotationMode::Rotor));
    for (int k = 0; k < 6; ++k) {
        PlaneAngles a;
        for (double &x : a)
            x = 3 * u(rng);
        push(scene,
             new SetRotorKeyCommand(scene, ball, k * 5.5, Rotor4::fromPlaneAngles(a), false));
    }
    push(scene, new SetRotorKeyCommand(scene, imported, 2, Rotor4::fromPlaneAngle(Plane::YW, 0.3)));
    Camera4 eye;
    eye.from = Vec4(0.3, 1.7, -2.2, 4.1);
    eye.to = Vec4(0.1, 0.0, 0.2, -0.3);
    push(scene, new CameraLookAtCommand(scene, camera, eye));
    push(scene, new SetTimeSettingsCommand(scene, {-12.5, 250, 29.97}));
    // Locks last: every edit above changes a channel locked here.
    push(scene,
         new SetChannelLocksCommand(
             scene, {{cube, Channel::Tx}, {cube, Channel::Rxw}, {floor, Channel::Sz}}, true));
    scene.setCurrentFrame(17.25);
    scene.setViews(richViews());
}

std::string readText(const std::string &path) {
    std::string text, error;
    if (!readFile(path, text, &error))
        qFatal("%s", error.c_str());
    return text;
}

QJsonValue readJson(const QString &path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot open %s", qPrintable(path));
    return QJsonDocument::fromJson(file.readAll()).object();
}

} // namespace

class TestDocumentFile : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    std::string path(const char *name) const { return (m_dir.path() + "/" + name).toStdString(); }

    void write(const std::string &file, const std::string &text) {
        std::string error;
        QVERIFY2(writeFileAtomically(file, text, &error), error.c_str());
    }

private slots:
    void saveLoadSaveGivesByteIdenticalFiles() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        buildRichScene(scene);
        const std::string first = path("rich.fourveo");
        std::string error;
        QVERIFY2(saveScene(scene, first, &error), error.c_str());

        Scene loaded;
        loaded.setShapeSource(&test::shapeSource());
        QVERIFY2(loadScene(loaded, first, &error), error.c_str());
        const std::string second = path("rich2.fourveo");
        QVERIFY2(saveScene(loaded, second, &error), error.c_str());
        QCOMPARE(readText(second), readText(first));
        QCOMPARE(serializeScene(loaded), serializeScene(scene));
        // The loaded scene is the same scene, not only the same text.
        QCOMPARE(loaded.nodeCount(), scene.nodeCount());
        for (double frame : {-20.0, 0.0, 3.3, 17.25, 40.0}) {
            const EvaluatedScene a = evaluate(scene, frame);
            const EvaluatedScene b = evaluate(loaded, frame);
            QCOMPARE(a.nodes.size(), b.nodes.size());
            for (std::size_t i = 0; i < a.nodes.size(); ++i)
                QVERIFY(a.nodes[i].world == b.nodes[i].world);
            QVERIFY(a.view == b.view);
            QCOMPARE(a.shapes.size(), b.shapes.size());
            for (std::size_t i = 0; i < a.shapes.size(); ++i)
                QCOMPARE(a.shapes[i].mesh->mesh().tetCount(), b.shapes[i].mesh->mesh().tetCount());
        }
        const Node *floor = nullptr;
        for (const Node *n : loaded.nodes())
            if (n->type() == NodeType::Object3)
                floor = n;
        QVERIFY(floor);
        QCOMPARE(floor->mesh3()->triangleGroup, (std::vector<std::int32_t>{-1, 7}));
        QCOMPARE(floor->mesh3()->positions[1].z(), 5e20);
    }

    void aRotorKeyOffTheUnitSphereIsWrittenOnceAndThenKept() {
        // The scene fuzz target's finding: a key 2e-9 off the unit sphere is normalised when
        // read; the written file, read again, must write the same bytes (normalising the written
        // quaternion again moved its last digits: ...475, ...474 became ...477, ...475).
        const std::string text = R"({"format": "fourveo-scene", "version": 1,
          "time": {"start": 1, "end": 48, "fps": 24}, "nodes": [
            {"id": 1, "name": "s", "type": "shape4", "parent": null,
             "rotation": {"mode": "rotor", "keys": [
               {"time": 1, "left": [1, 0, 0, 0], "right": [1, 0, 0, 0]},
               {"time": 25, "left": [0.7071067811865476, -0.7071067811865475, 0, 0],
                "right": [0.7071067831865476, -0.7071067811865475, 0, 0]}]},
             "shape": {"generator": "hypercube", "parameters": {"size": 2}}}]})";
        std::string error;
        Scene first;
        first.setShapeSource(&test::shapeSource());
        QVERIFY2(parseScene(text, "drift.fourveo", first, &error), error.c_str());
        const std::string written = serializeScene(first);
        Scene second;
        second.setShapeSource(&test::shapeSource());
        QVERIFY2(parseScene(written, "drift.fourveo", second, &error), error.c_str());
        QCOMPARE(serializeScene(second), written);
        QVERIFY(written.find("0.7071067831865476") == std::string::npos); // normalised once
    }

    void savedFilesAndTheFixtureMatchTheSchema() {
        const QJsonObject schema = readJson(kSchema).toObject();
        QVERIFY(!schema.isEmpty());
        const QJsonObject fixture = readJson(QString::fromStdString(kFixture)).toObject();
        // The schema's required keys are present in the fixture, at the top and on every node.
        for (const QJsonValue &key : schema.value("required").toArray())
            QVERIFY2(fixture.contains(key.toString()), qPrintable(key.toString()));
        const QJsonArray nodeRequired =
            schema.value("$defs").toObject().value("node").toObject().value("required").toArray();
        QVERIFY(!nodeRequired.isEmpty());
        for (const QJsonValue &node : fixture.value("nodes").toArray())
            for (const QJsonValue &key : nodeRequired)
                QVERIFY2(node.toObject().contains(key.toString()), qPrintable(key.toString()));
        // And everything else matches too, for the fixture and for what we write.
        const test::SchemaCheck check(schema);
        QCOMPARE(check.check(fixture), QString());
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        buildRichScene(scene);
        const std::string text = serializeScene(scene);
        const QJsonObject written =
            QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
        QCOMPARE(check.check(written), QString());
        // The checker does fail.
        QJsonObject broken = written;
        broken.insert("version", "one");
        QVERIFY(!check.check(broken).isEmpty());
    }

    void saveIsAtomicAndMarksTheSceneClean() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        push(scene, new AddNodeCommand(scene, NodeType::Group, "g"));
        QVERIFY(scene.isModified());
        QSignalSpy modified(&scene, &Scene::modifiedChanged);
        const std::string file = path("atomic.fourveo");
        write(file, "old contents");
        std::string error;
        QVERIFY2(saveScene(scene, file, &error), error.c_str());
        QVERIFY(!scene.isModified());
        QCOMPARE(modified.count(), 1);
        QVERIFY(!QFile::exists(QString::fromStdString(file + ".tmp")));
        QCOMPARE(readText(file), serializeScene(scene));
        // A save that cannot write leaves the scene modified.
        push(scene, new AddNodeCommand(scene, NodeType::Group, "h"));
        QVERIFY(!saveScene(scene, path("no/such/dir/x.fourveo"), &error));
        QVERIFY(scene.isModified());
    }

    void aNumberThatIsNotFiniteIsRefusedWithItsNodeAndChannel() {
        // Issue 16: the writer turned inf and NaN into 0 silently. Values set through commands
        // are checked, but a mesh can bring one in: the save is refused, naming the node and
        // what holds the number, and the file on disk stays as it was.
        const double inf = std::numeric_limits<double>::infinity();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        {
            Scene scene;
            scene.setShapeSource(&test::shapeSource());
            TriMesh3 tri;
            tri.positions = {Vec3(0, 0, 0), Vec3(1, nan, 0), Vec3(0, 1, 0)};
            tri.triangles = {{0, 1, 2}};
            push(scene, new ImportMeshCommand(scene, tri, "floor"));
            const std::string file = path("nan.fourveo");
            write(file, "old contents");
            std::string error;
            QVERIFY(!saveScene(scene, file, &error));
            QCOMPARE(error, file + ": node 'floor', mesh3: nan, which is not a finite "
                                   "number; a scene file holds finite numbers only, so nothing "
                                   "was written");
            QCOMPARE(readText(file), std::string("old contents"));
            QVERIFY(!QFile::exists(QString::fromStdString(file + ".tmp")));
            QVERIFY(scene.isModified());
            QVERIFY(serializeScene(scene, &error).empty());
        }
        {
            Scene scene;
            scene.setShapeSource(&test::shapeSource());
            TetMesh4 mesh = shapes::makeHypercube(2.0);
            mesh.positions[3].w() = -inf;
            push(scene, new ImportMeshCommand(scene, mesh, "imported"));
            std::string error;
            QVERIFY(serializeScene(scene, &error).empty());
            QCOMPARE(error, std::string("node 'imported', mesh4: vertex 4 has w = -inf, which is "
                                        "not a finite number; a scene file holds finite numbers "
                                        "only, so nothing was written"));
        }
    }

    void saveKeepsTheFilesPermissionsAndWritesThroughALink() {
        Scene scene;
        push(scene, new AddNodeCommand(scene, NodeType::Group, "g"));
        // A scene its owner keeps private stays private (the temporary file was made 0666 less
        // the umask, and the rename gave the scene that mode).
        const std::string file = path("private.fourveo");
        write(file, "old contents");
        QVERIFY(::chmod(file.c_str(), 0600) == 0);
        std::string error;
        QVERIFY2(saveScene(scene, file, &error), error.c_str());
        struct stat info {};
        QVERIFY(::stat(file.c_str(), &info) == 0);
        QCOMPARE(info.st_mode & 07777, mode_t(0600));
        QCOMPARE(readText(file), serializeScene(scene));
        // Saving to a symbolic link replaces the file it points to; the link stays a link.
        const std::string real = path("real.fourveo");
        const std::string link = path("link.fourveo");
        write(real, "old contents");
        QVERIFY(::symlink(real.c_str(), link.c_str()) == 0);
        QVERIFY2(saveScene(scene, link, &error), error.c_str());
        QVERIFY(QFileInfo(QString::fromStdString(link)).isSymLink());
        QCOMPARE(readText(real), serializeScene(scene));
        QVERIFY(!QFile::exists(QString::fromStdString(real + ".tmp")));
    }

    void loadReplacesTheDocumentWithACleanEmptyStack() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        SelectionModel selection(scene);
        const NodeId g = add(scene, new AddNodeCommand(scene, NodeType::Group, "old"));
        selection.setSelection({g});
        QSignalSpy changed(&scene, &Scene::changed);
        std::string error;
        QVERIFY2(loadScene(scene, kFixture, &error), error.c_str());
        QCOMPARE(scene.undoStack()->count(), 0);
        QVERIFY(scene.undoStack()->isClean());
        QVERIFY(!scene.isModified());
        QVERIFY(selection.selected().empty());
        QCOMPARE(changed.count(), 1);
        QCOMPARE(changed.at(0).at(0).value<ChangeEvent>().kind, ChangeEvent::Kind::SceneReset);
        QCOMPARE(scene.nodeCount(), std::size_t(6));
        // New nodes get ids after the file's.
        auto *cmd = new AddNodeCommand(scene, NodeType::Group, "new");
        QCOMPARE(cmd->nodeId(), NodeId(7));
        push(scene, cmd);
    }

    void badFilesGetTheirOwnMessageAndLeaveTheDocumentUnchanged_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("message"); // after "<file>"
        const QString head =
            R"({"format": "fourveo-scene", "version": 1, "time": {"start": 1, "end": 10, "fps": 24}, )";
        QTest::newRow("syntax error, with its line")
            << QString("{\n  \"format\": \"fourveo-scene\",\n  \"version\": 1,,\n}\n") << ":3: ";
        QTest::newRow("not an object") << "[1, 2]"
                                       << ":1: /: expected an object (not a Fourveo scene)";
        QTest::newRow("wrong format tag")
            << R"({"format": "blender", "version": 1})"
            << ":1: /format: expected \"fourveo-scene\" (not a Fourveo scene)";
        QTest::newRow("newer version")
            << R"({"format": "fourveo-scene", "version": 3, "time": {}, "nodes": []})"
            << ":1: /version: version 3 is newer than this program reads (up to 2)";
        QTest::newRow("wrong type of value")
            << head +
                   R"("nodes": [{"id": 1, "name": "a", "type": "group", "parent": null, "attributes": {"tx": "far"}}]})"
            << ":1: /nodes/0/attributes/tx: expected a number, got a string";
        QTest::newRow("wrong type of flag")
            << head +
                   R"("nodes": [{"id": 1, "name": "a", "type": "group", "parent": null, "attributes": {"visibility": 1}}]})"
            << ":1: /nodes/0/attributes/visibility: expected true or false, got a number";
        QTest::newRow("attribute the type lacks")
            << head +
                   R"("nodes": [{"id": 1, "name": "a", "type": "group", "parent": null, "attributes": {"colorR": 1}}]})"
            << ":1: /nodes/0/attributes/colorR: a group has no attribute colorR";
        QTest::newRow("unknown parent id")
            << head + R"("nodes": [{"id": 1, "name": "a", "type": "group", "parent": null},
                                   {"id": 2, "name": "b", "type": "group", "parent": 9}]})"
            << ":2: /nodes/1/parent: unknown parent id 9";
        QTest::newRow("duplicate ids")
            << head + R"("nodes": [{"id": 1, "name": "a", "type": "group", "parent": null},
                                   {"id": 1, "name": "b", "type": "group", "parent": null}]})"
            << ":2: /nodes/1/id: duplicate id 1 (also /nodes/0)";
        QTest::newRow("cyclic parents")
            << head + R"("nodes": [{"id": 1, "name": "a", "type": "group", "parent": 2},
                                   {"id": 2, "name": "b", "type": "group", "parent": 1}]})"
            << ":1: /nodes/0/parent: cyclic parents (node 1 ends up under itself)";
        QTest::newRow("missing nodes") << head.chopped(2) + "}"
                                       << ":1: /nodes: missing";
        QTest::newRow("bad id")
            << head + R"("nodes": [{"id": -3, "name": "a", "type": "group", "parent": null}]})"
            << ":1: /nodes/0/id: expected a node id (a positive integer)";
        QTest::newRow("unknown node type")
            << head + R"("nodes": [{"id": 1, "name": "a", "type": "light", "parent": null}]})"
            << ":1: /nodes/0/type: unknown node type \"light\"";
        QTest::newRow("two keys on one frame")
            << head +
                   R"("nodes": [{"id": 1, "name": "a", "type": "group", "parent": null, "attributes": {"tx": {"curve": {"keys": [
                  {"time": 1, "value": 0, "in": {"type": "auto", "x": 1, "y": 0}, "out": {"type": "auto", "x": 1, "y": 0}},
                  {"time": 1, "value": 2, "in": {"type": "auto", "x": 1, "y": 0}, "out": {"type": "auto", "x": 1, "y": 0}}]}}}}]})"
            << ":1: /nodes/0/attributes/tx/curve/keys: ";
        QTest::newRow("bad embedded 4DO")
            << head +
                   R"("nodes": [{"id": 1, "name": "a", "type": "shape4", "parent": null, "mesh4": "4DO 1\nv 0 0 0\n"}]})"
            << ":1: /nodes/0/mesh4: 4DO:2: ";
        QTest::newRow("empty embedded 4DO")
            << head +
                   R"("nodes": [{"id": 1, "name": "a", "type": "shape4", "parent": null, "mesh4": ""}]})"
            << ":1: /nodes/0/mesh4: 4DO:1: the file has no 4DO header: it is empty or only "
               "comments";
        QTest::newRow("NUL byte") << QString::fromLatin1(
                                         "{\n  \"format\": \"fourveo-scene\",\0\n}\n", 34)
                                  << ":2: the file contains a NUL byte (not a text file?)";
        QTest::newRow("3D object under a 4D group")
            << head + R"("nodes": [{"id": 1, "name": "a", "type": "group", "parent": null},
                                   {"id": 2, "name": "b", "type": "object3", "parent": 1, "mesh3": {"positions": [], "triangles": []}}]})"
            << ":2: /nodes/1/parent: a object3 cannot go under a group";
        QTest::newRow("index out of range")
            << head +
                   R"("nodes": [{"id": 1, "name": "a", "type": "object3", "parent": null, "mesh3": {"positions": [0, 0, 0], "triangles": [0, 0, 1]}}]})"
            << ":1: /nodes/0/mesh3/triangles/2: expected an index below 1";
        QTest::newRow("active camera that is no camera")
            << head +
                   R"("activeCamera": 1, "nodes": [{"id": 1, "name": "a", "type": "group", "parent": null}]})"
            << ":1: /activeCamera: no camera with id 1";
        QTest::newRow("unknown key") << head + R"("nodes": [], "colour": 3})"
                                     << ":1: /colour: unknown key";
    }

    void badFilesGetTheirOwnMessageAndLeaveTheDocumentUnchanged() {
        QFETCH(QString, text);
        QFETCH(QString, message);
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        std::string error;
        QVERIFY2(loadScene(scene, kFixture, &error), error.c_str());
        push(scene, new SetAttributeCommand(scene, 1, Channel::Tx, 4.0)); // an unsaved edit
        const std::string before = serializeScene(scene);
        const std::string file = path("bad.fourveo");
        write(file, text.toStdString());
        QVERIFY(!loadScene(scene, file, &error));
        QVERIFY2(QString::fromStdString(error).startsWith(QString::fromStdString(file) + message),
                 error.c_str());
        QCOMPARE(serializeScene(scene), before);
        QCOMPARE(scene.undoStack()->count(), 1);
        QVERIFY(scene.isModified());
    }

    void aSceneThatIsNoRegularFileOrHugeZerosIsRefusedAtOnce() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        std::string error;
        // A FIFO without a writer would block the open forever.
        const std::string fifo = path("pipe.fourveo");
        QCOMPARE(::mkfifo(fifo.c_str(), 0644), 0);
        QVERIFY(!loadScene(scene, fifo, &error));
        QCOMPARE(error, fifo + ": is not a regular file");
        QVERIFY(!loadScene(scene, "/dev/zero", &error));
        QCOMPARE(error, std::string("/dev/zero: is not a regular file"));
        // 400 MB of NUL bytes with 64 MB of address space to spare: refused at its first piece,
        // where reading it whole first died of std::bad_alloc (exit 134).
        const std::string zeros = path("zeros.fourveo");
        const int fd = ::open(zeros.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        QVERIFY(fd >= 0);
        QCOMPARE(::ftruncate(fd, 400'000'000), 0);
        ::close(fd);
        const test_support::ChildOutcome outcome =
            test_support::runWithAddressSpaceHeadroom(64u << 20, [&]() -> std::string {
                Scene other;
                std::string message;
                return loadScene(other, zeros, &message) ? "read" : message;
            });
        QVERIFY(outcome.exitedNormally);
        QCOMPARE(outcome.output, zeros + ":1: the file contains a NUL byte (not a text file?)");
        QFile::remove(QString::fromStdString(zeros));
    }

    void theViewsRoundTripExactlyAndAreNoEdit() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        QVERIFY(!scene.views());
        // A scene without views writes none (the CLI's, an older program's).
        QVERIFY(serializeScene(scene).find("\"views\"") == std::string::npos);
        QSignalSpy changed(&scene, &Scene::changed);
        QSignalSpy modified(&scene, &Scene::modifiedChanged);
        scene.setViews(richViews());
        // View state, as the current frame: no undo step, not modified, no change to redraw.
        QCOMPARE(scene.undoStack()->count(), 0);
        QVERIFY(!scene.isModified());
        QCOMPARE(changed.count(), 0);
        QCOMPARE(modified.count(), 0);
        const std::string file = path("views.fourveo");
        std::string error;
        QVERIFY2(saveScene(scene, file, &error), error.c_str());
        Scene loaded;
        loaded.setShapeSource(&test::shapeSource());
        QVERIFY2(loadScene(loaded, file, &error), error.c_str());
        QVERIFY(loaded.views());
        QVERIFY(*loaded.views() == richViews()); // every number exactly
        QCOMPARE(loaded.views()->viewports[0].camera.target.z(), 5e20);
        QCOMPARE(loaded.views()->viewports[2].shown, false);
        QCOMPARE(serializeScene(loaded), readText(file));
        // Loading a file without views drops the ones the scene had: the studio's default view.
        QVERIFY2(loadScene(loaded, kFixture, &error), error.c_str());
        QVERIFY(!loaded.views());
        // New empties them too.
        scene.setViews(richViews());
        resetScene(scene);
        QVERIFY(!scene.views());
    }

    void aKeyGivenTwiceIsAnErrorWithItsPointerAndLineAndNothingIsRead() {
        const std::string twice = R"({
  "format": "fourveo-scene",
  "version": 1,
  "nodes": [{"id": 1, "name": "a", "type": "group", "parent": null,
             "attributes": {"tx": 1,
                            "tx": 2}}]
})";
        // A second "nodes" would have dropped every node without a word.
        const std::string nodesTwice = R"({"format": "fourveo-scene", "version": 1,
  "nodes": [{"id": 1, "name": "a", "type": "group", "parent": null}],
  "nodes": []})";
        // An escaped key is the same key: "t\u0078" is "tx".
        const std::string escaped =
            R"({"format": "fourveo-scene", "version": 1, "nodes": [{"id": 1, "name": "a",
  "type": "group", "parent": null, "attributes": {"tx": 1, "t\u0078": 2}}]})";
        const struct {
            const std::string &text;
            std::string message;
        } cases[] = {
            {twice,
             "twice.fourveo:6: /nodes/0/attributes/tx: given twice (each key may appear once)"},
            {nodesTwice, "twice.fourveo:3: /nodes: given twice (each key may appear once)"},
            {escaped,
             "twice.fourveo:2: /nodes/0/attributes/tx: given twice (each key may appear once)"},
        };
        for (const auto &c : cases) {
            Scene scene;
            scene.setShapeSource(&test::shapeSource());
            const doc::NodeId kept = test::addHypercube(scene);
            std::string error;
            QVERIFY(!parseScene(c.text, "twice.fourveo", scene, &error));
            QCOMPARE(QString::fromStdString(error), QString::fromStdString(c.message));
            QCOMPARE(scene.nodeCount(), std::size_t(1)); // the open scene stays as it was
            QVERIFY(scene.node(kept));
        }
    }

    // A broken scene's huge key or value is quoted cut, as a mesh file's token is: the message
    // stays a line a person reads and still names the line and what is wrong.
    void hugeKeysAndValuesAreCutInTheMessage() {
        const std::string huge(1000000, 'x');
        // Plain strings: moc reads this file too, and loses its way in raw strings that end in
        // a quote.
        const std::string header = "{\"format\": \"fourveo-scene\", \"version\": 1, "
                                   "\"time\": {\"start\": 1, \"end\": 10, \"fps\": 24}, ";
        const std::string node =
            "\"nodes\": [{\"id\": 1, \"name\": \"a\", \"parent\": null, \"type\": ";
        const std::string quotedHuge = "\"" + huge + "\"";
        const struct {
            std::string text;
            std::string start; // the message up to the cut
            std::string end;   // after it
        } cases[] = {
            {header + quotedHuge + ": 1, \"nodes\": []}", "huge.fourveo:1: /xxx",
             "\xE2\x80\xA6: unknown key"},
            {header + "\"nodes\": [], " + quotedHuge + ": 1, " + quotedHuge + ": 2}",
             "huge.fourveo:1: /xxx", "\xE2\x80\xA6: given twice (each key may appear once)"},
            {header + node + quotedHuge + "}]}",
             "huge.fourveo:1: /nodes/0/type: unknown node type \"xxx", "x\xE2\x80\xA6\""},
        };
        for (const auto &c : cases) {
            Scene scene;
            std::string error;
            QVERIFY(!parseScene(c.text, "huge.fourveo", scene, &error));
            QVERIFY2(error.size() < 400, error.substr(0, 400).c_str());
            QVERIFY2(error.rfind(c.start, 0) == 0, error.c_str());
            QVERIFY2(error.size() >= c.end.size() &&
                         error.compare(error.size() - c.end.size(), c.end.size(), c.end) == 0,
                     error.c_str());
            QCOMPARE(scene.nodeCount(), std::size_t(0));
        }
    }

    void aVersionBeyondAnyIntegerIsReportedAsWritten() {
        Scene scene;
        std::string error;
        QVERIFY(!parseScene(R"({"format": "fourveo-scene", "version": 1e19, "nodes": []})",
                            "big.fourveo", scene, &error));
        QVERIFY2(error.find("version 10000000000000000000 is newer") != std::string::npos,
                 error.c_str());
    }

    void badViewsSayTheirLineAndChangeNothing_data() {
        QTest::addColumn<QString>("from");
        QTest::addColumn<QString>("to");
        QTest::addColumn<QString>("message"); // after "<file>"
        QTest::newRow("unknown mode") << R"("mode": "both")"
                                      << R"("mode": "wireframe")"
                                      << ":10: /views/viewports/1/mode: unknown viewport mode "
                                         "\"wireframe\" (slice, projection, both, per-shape)";
        QTest::newRow("projection not a name")
            << R"("projection": "parallel")"
            << R"("projection": 2)"
            << ":10: /views/viewports/1/projection: expected a string, got a number";
        QTest::newRow("zero distance") << R"("distance": 5)"
                                       << R"("distance": 0)"
                                       << ":11: /views/viewports/1/camera/distance: expected a "
                                          "number > 0";
        QTest::newRow("pitch past the pole")
            << R"("pitch": -30)"
            << R"("pitch": 95)"
            << ":11: /views/viewports/1/camera/pitch: expected degrees from -90 to 90";
        QTest::newRow("far before near")
            << R"("far": 500)"
            << R"("far": 0.05)"
            << ":11: /views/viewports/1/camera/far: expected a number greater than near";
        QTest::newRow("target of two numbers")
            << "[1, 2, 3]"
            << "[1, 2]"
            << ":11: /views/viewports/1/camera/target: expected [x, y, z]";
        QTest::newRow("unknown camera key") << R"("fieldOfView": 60)"
                                            << R"("fov": 60)"
                                            << ":11: /views/viewports/1/camera/fov: unknown key";
        QTest::newRow("camera missing") << kSecondCamera << R"("shown": true)"
                                        << ":10: /views/viewports/1/camera: missing";
        QTest::newRow("split out of range") << R"("split": 0.25)"
                                            << R"("split": 1.5)"
                                            << ":7: /views/split: expected a number from 0 to 1";
        QTest::newRow("first viewport closed")
            << R"({"mode": "slice",)"
            << R"({"mode": "slice", "shown": false,)"
            << ":9: /views/viewports/0/shown: the first two viewports are always shown (see "
               "split)";
    }

    void badViewsSayTheirLineAndChangeNothing() {
        QFETCH(QString, from);
        QFETCH(QString, to);
        QFETCH(QString, message);
        const QString good = QString(R"({
  "format": "fourveo-scene",
  "version": 1,
  "time": {"start": 1, "end": 10, "fps": 24},
  "nodes": [{"id": 1, "name": "a", "type": "group", "parent": null}],
  "views": {
    "split": 0.25,
    "viewports": [
      {"mode": "slice", "projection": "perspective", "camera": {"target": [0, 0, 0], "distance": 8, "yaw": 35, "pitch": 25, "fieldOfView": 45, "near": 0.04, "far": 1600}},
      {"mode": "both", "projection": "parallel",
       %1}
    ]
  }
}
)")
                                 .arg(kSecondCamera);
        // The good file reads, with its views.
        const std::string goodFile = path("good-views.fourveo");
        write(goodFile, good.toStdString());
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        std::string error;
        QVERIFY2(loadScene(scene, goodFile, &error), error.c_str());
        QVERIFY(scene.views());
        QCOMPARE(scene.views()->split, 0.25);
        QCOMPARE(scene.views()->viewports.size(), std::size_t(2));
        QCOMPARE(scene.views()->viewports[1].projection, ProjectionKind::Parallel);
        QCOMPARE(scene.views()->viewports[1].camera.target, Vec3(1, 2, 3));
        push(scene, new SetAttributeCommand(scene, 1, Channel::Tx, 4.0)); // an unsaved edit
        const std::string before = serializeScene(scene);
        const SceneViews viewsBefore = *scene.views();

        QVERIFY2(good.contains(from), qPrintable(from));
        const std::string file = path("bad-views.fourveo");
        write(file, QString(good).replace(from, to).toStdString());
        QVERIFY(!loadScene(scene, file, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(file) + message);
        QCOMPARE(serializeScene(scene), before);
        QVERIFY(scene.views() && *scene.views() == viewsBefore);
        QCOMPARE(scene.undoStack()->count(), 1);
        QVERIFY(scene.isModified());
    }

    void aContentErrorNamesTheLineItsValueIsOn() {
        // Bad values deep in a file as the program writes it: each message names the line of
        // the value, found by its JSON pointer (the reader reads values, not text).
        Scene rich;
        rich.setShapeSource(&test::shapeSource());
        buildRichScene(rich);
        const std::string good = serializeScene(rich);
        struct Case {
            std::string from, to, pointer;
        };
        const Case cases[] = {
            {"\"sz\": 3.5", "\"sz\": \"big\"", "/nodes/4/attributes/sz"},
            // A key written with an escape is found by what it says.
            {"\"sz\": 3.5", "\"\\u0073z\": \"big\"", "/nodes/4/attributes/sz"},
            {"\"fieldOfView\": 30.000000000000004", "\"fieldOfView\": 0",
             "/views/viewports/1/camera/fieldOfView"},
            {"\"mode\": \"both\"", "\"mode\": \"all\"", "/views/viewports/2/mode"},
            {"\"name\": \"floor\"", "\"name\": \"\"", "/nodes/4/name"},
        };
        for (const Case &c : cases) {
            const std::size_t at = good.find(c.from);
            QVERIFY2(at != std::string::npos, c.from.c_str());
            const int line = int(std::count(good.begin(), good.begin() + long(at), '\n')) + 1;
            std::string text = good;
            text.replace(at, c.from.size(), c.to);
            Scene scene;
            scene.setShapeSource(&test::shapeSource());
            std::string error;
            QVERIFY(!parseScene(text, "rich.fourveo", scene, &error));
            const std::string want =
                "rich.fourveo:" + std::to_string(line) + ": " + c.pointer + ": ";
            QVERIFY2(error.rfind(want, 0) == 0, (error + " (want " + want + ")").c_str());
        }
    }

    void corruptedFilesGiveAMessageAndNeverCrash() {
        Scene rich;
        rich.setShapeSource(&test::shapeSource());
        buildRichScene(rich);
        const std::string good = serializeScene(rich);
        std::mt19937 rng(3);
        const std::string alphabet = "{}[]\",:.-+e0123456789truefalsnl \n\\";
        int failures = 0;
        for (int i = 0; i < 400; ++i) {
            std::string text = good;
            const std::size_t at =
                std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
            switch (i % 4) {
            case 0:
                text.resize(at);
                break;
            case 1:
                text.erase(at, 1 + at % 7);
                break;
            case 2:
                text[at] = alphabet[at % alphabet.size()];
                break;
            default:
                text.insert(at, std::string(1, alphabet[(at / 3) % alphabet.size()]));
            }
            Scene scene;
            scene.setShapeSource(&test::shapeSource());
            std::string error;
            if (!parseScene(text, "corrupt.fourveo", scene, &error)) {
                ++failures;
                QVERIFY2(error.rfind("corrupt.fourveo:", 0) == 0, error.c_str());
            }
        }
        QVERIFY(failures > 200); // most mutations break the file, and each one says where
    }

    void aMissingFileIsAnError() {
        Scene scene;
        std::string error;
        QVERIFY(!loadScene(scene, path("absent.fourveo"), &error));
        QVERIFY2(error.find("absent.fourveo: cannot open") != std::string::npos, error.c_str());
    }

    void unknownGeneratorsLoadWithAWarning() {
        const std::string file = path("plugin-missing.fourveo");
        write(
            file,
            R"({"format": "fourveo-scene", "version": 1, "time": {"start": 1, "end": 10, "fps": 24},
            "nodes": [{"id": 4, "name": "knot", "type": "shape4", "parent": null, "shape": {"generator": "torus", "parameters": {"r": 1}}}]})");
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        std::string error;
        std::vector<std::string> warnings;
        QVERIFY2(loadScene(scene, file, &error, &warnings), error.c_str());
        QCOMPARE(warnings.size(), std::size_t(1));
        QVERIFY2(warnings[0].find("/nodes/0/shape: torus: unknown generator") != std::string::npos,
                 warnings[0].c_str());
        QVERIFY(!scene.node(4)->mesh4());
        QCOMPARE(scene.node(4)->shape().generatorId, std::string("torus"));
        QVERIFY(evaluate(scene, 1).shapes.empty());
        // It is kept as it was, so saving does not lose it.
        QVERIFY(serializeScene(scene).find("\"torus\"") != std::string::npos);
    }

    void versionOneFixtureLoads() {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        std::string error;
        std::vector<std::string> warnings;
        QVERIFY2(loadScene(scene, kFixture, &error, &warnings), error.c_str());
        QVERIFY(warnings.empty());
        QCOMPARE(scene.timeSettings(), (TimeSettings{1, 48, 24}));
        QCOMPARE(scene.currentFrame(), 12.0);
        QCOMPARE(scene.activeCamera(), NodeId(5));

        const Node *rig = scene.node(1);
        const Node *tesseract = scene.node(2);
        const Node *ball = scene.node(6);
        const Node *simplex = scene.node(3);
        const Node *floor = scene.node(4);
        QVERIFY(rig && tesseract && ball && simplex && floor);
        QCOMPARE(rig->name(), std::string("rig"));
        QCOMPARE(tesseract->parentId(), NodeId(1));
        QCOMPARE(rig->child(0)->id(), NodeId(2));
        QCOMPARE(rig->child(1)->id(), NodeId(6));
        QCOMPARE(tesseract->mesh4()->mesh().tetCount(), std::size_t(48));
        QCOMPARE(ball->mesh4()->mesh().tetCount(), std::size_t(48 * 8));
        QCOMPARE(simplex->mesh4()->mesh().tetCount(), std::size_t(5));
        QVERIFY(simplex->shape().isImported());
        QCOMPARE(floor->mesh3()->triangles.size(), std::size_t(2));

        // tw runs linearly from −2 at 1 to 2 at 25, then oscillates back.
        QCOMPARE(tesseract->valueAt(Channel::Tw, 13), 0.0);
        QVERIFY(std::abs(tesseract->valueAt(Channel::Tw, 31) - 1.0) < 1e-12);
        const EvaluatedScene e = evaluate(scene, 13);
        TransformComponents rigTransform;
        rigTransform.translate = Vec4(0, 0, 0, 1);
        rigTransform.rotate[int(Plane::XW)] = degToRad(30);
        FOURVEO_COMPARE_MAT5(e.find(2)->world, composeTransform(rigTransform), 1e-12);
        QCOMPARE(e.shapes.size(), std::size_t(3));
        QCOMPARE(e.shapes[0].displayMode, DisplayMode::Both);
        QCOMPARE(e.shapes[0].marker, false);
        QCOMPARE(e.shapes[0].color, (Color4{1, 0.25, 0, 1}));
        // The simplex turns by rotor keys: halfway, 45° in xw.
        FOURVEO_COMPARE_MAT5(e.find(3)->world, affineFromLinear(planeRotation(Plane::XW, kPi / 4)),
                             1e-12);
        // The weighted sx curve on the ball: fixed tangents, stepped out of the last key.
        QCOMPARE(ball->curve(Channel::Sx)->isWeighted(), true);
        QCOMPARE(ball->curve(Channel::Sx)->key(0).out.type, anim::TangentType::Fixed);
        QCOMPARE(ball->curve(Channel::Sx)->preInfinity(), anim::InfinityType::Cycle);
        QCOMPARE(ball->valueAt(Channel::Sx, 12), 2.0);
        // The camera sits at w = 3 looking down −w: the view moves w by −3.
        FOURVEO_COMPARE_MAT5(e.view, translationMatrix(Vec4(0, 0, 0, -3)), 1e-15);
        QCOMPARE(e.perspectiveDistance, 3.0);
        QCOMPARE(e.objects.size(), std::size_t(1));
        QCOMPARE(e.objects[0].transform(1, 3), -1.0);
        QCOMPARE(e.objects[0].transform(0, 0), 4.0);
        QCOMPARE(e.objects[0].color[3], 0.5);
    }
};

QTEST_GUILESS_MAIN(TestDocumentFile)
#include "test_document_file.moc"
