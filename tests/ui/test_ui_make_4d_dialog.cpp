// Create > 4D Shape from 3D: the option box builds the operator's solid from a 3D object as it
// sits in the world, or from a 3D mesh file through the importer plugins, as one undo step; a
// refused input leaves the document as it was and says why.
#include "ui_test_util.h"

#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/mesh/validate.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/ui/make_4d_dialog.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QRadioButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

using namespace fourveo;
using doc::Channel;

namespace {

/// The cube [0, side]³, outward.
TriMesh3 cube(double side) {
    TriMesh3 m;
    for (int i = 0; i < 8; ++i)
        m.positions.emplace_back(side * (i & 1), side * ((i >> 1) & 1), side * ((i >> 2) & 1));
    const Index quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                               {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto &q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    return m;
}

/// The same cube without its top: not closed.
TriMesh3 openBox(double side) {
    TriMesh3 m = cube(side);
    m.triangles.erase(m.triangles.begin() + 2, m.triangles.begin() + 4);
    return m;
}

doc::NodeId addObject(doc::Scene &scene, TriMesh3 mesh, const std::string &name) {
    auto *command = new doc::ImportMeshCommand(scene, std::move(mesh), name);
    if (!scene.push(command))
        return doc::kNoNode;
    return command->nodeId();
}

void chooseOperator(ui::Make4dDialog &dialog, const QString &id) {
    dialog.operatorBox()->setCurrentIndex(dialog.operatorBox()->findData(id));
}

Vec4 vertexCentroid(const TetMesh4 &mesh) {
    Vec4 sum = Vec4::Zero();
    for (const Vec4 &p : mesh.positions)
        sum += p;
    return sum / double(mesh.positions.size());
}

} // namespace

class TestMake4dDialog : public QObject {
    Q_OBJECT
private slots:
    void prismOfAPlacedCubeIsOneUndoStepWithTheCubesVolumeTimesTheHeightWhereTheCubeIs();
    void anOpenMeshIsRefusedWithTheReasonAndTheDocumentUnchanged();
    void aMeshFileIsReadThroughTheImporterPlugins();
    void theParameterFieldsFollowTheOperator();
    void theNameFollowsSourceAndOperatorUntilTheUserTypesOne();
};

void TestMake4dDialog::
    prismOfAPlacedCubeIsOneUndoStepWithTheCubesVolumeTimesTheHeightWhereTheCubeIs() {
    doc::Scene scene;
    doc::SelectionModel selection(scene);
    sdk::PluginRegistry plugins;
    const doc::NodeId box = addObject(scene, cube(2.0), "box");
    QVERIFY(box != doc::kNoNode);
    QVERIFY(scene.push(new doc::SetAttributeCommand(scene, box, Channel::Tx, 3.0)));
    const int steps = scene.undoStack()->count();
    const std::size_t nodes = scene.nodeCount();

    ui::Make4dDialog dialog(scene, selection, plugins, box);
    chooseOperator(dialog, QStringLiteral("prism"));
    QVERIFY(dialog.objectSourceButton()->isChecked());
    QCOMPARE(dialog.objectBox()->currentText(), QStringLiteral("box"));
    auto *height = qobject_cast<QDoubleSpinBox *>(dialog.parameterField(QStringLiteral("height")));
    QVERIFY(height);
    height->setValue(1.5);
    QVERIFY2(dialog.create(), qPrintable(dialog.errorText()));

    QCOMPARE(scene.undoStack()->count(), steps + 1);
    QCOMPARE(scene.nodeCount(), nodes + 1);
    const doc::Node *shape = scene.node(dialog.createdNode());
    QVERIFY(shape);
    QCOMPARE(shape->type(), doc::NodeType::Shape4);
    QVERIFY(shape->shape().isImported());
    QCOMPARE(selection.selected(), std::vector<doc::NodeId>{dialog.createdNode()});
    const TetMesh4 &mesh = *doc::sharedTetMesh(shape->mesh4());
    const MeshReport report = validateMesh(mesh);
    QVERIFY(report.valid());
    QVERIFY(std::abs(report.volume - 8.0 * 1.5) < 1e-9);
    // The cube was moved to x = 3..5: the prism is made where it is seen.
    QVERIFY(std::abs(report.boundsMin.x() - 3.0) < 1e-12);
    QVERIFY(std::abs(report.boundsMax.x() - 5.0) < 1e-12);
    QVERIFY(std::abs(report.boundsMax.w() - report.boundsMin.w() - 1.5) < 1e-12);
    QVERIFY(vertexCentroid(mesh).x() > 3.0);

    scene.undoStack()->undo();
    QCOMPARE(scene.nodeCount(), nodes);
    QCOMPARE(scene.undoStack()->index(), steps);
}

void TestMake4dDialog::anOpenMeshIsRefusedWithTheReasonAndTheDocumentUnchanged() {
    doc::Scene scene;
    doc::SelectionModel selection(scene);
    sdk::PluginRegistry plugins;
    const doc::NodeId box = addObject(scene, openBox(1.0), "open");
    const int steps = scene.undoStack()->count();
    const std::size_t nodes = scene.nodeCount();

    ui::Make4dDialog dialog(scene, selection, plugins, box);
    for (const char *id : {"prism", "pyramid", "spin", "circle_product"}) {
        chooseOperator(dialog, QString::fromLatin1(id));
        QVERIFY(!dialog.create());
        QVERIFY2(dialog.errorText().contains(QStringLiteral("not closed")),
                 qPrintable(dialog.errorText()));
        QCOMPARE(scene.undoStack()->count(), steps);
        QCOMPARE(scene.nodeCount(), nodes);
        QCOMPARE(dialog.createdNode(), doc::kNoNode);
    }
}

void TestMake4dDialog::aMeshFileIsReadThroughTheImporterPlugins() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("cube.obj"));
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        const TriMesh3 c = cube(1.0);
        QByteArray text;
        for (const Vec3 &p : c.positions)
            text += QByteArray("v ") + QByteArray::number(p.x()) + ' ' + QByteArray::number(p.y()) +
                    ' ' + QByteArray::number(p.z()) + '\n';
        for (const auto &t : c.triangles)
            text += QByteArray("f ") + QByteArray::number(t[0] + 1) + ' ' +
                    QByteArray::number(t[1] + 1) + ' ' + QByteArray::number(t[2] + 1) + '\n';
        file.write(text);
    }
    doc::Scene scene;
    doc::SelectionModel selection(scene);
    sdk::PluginRegistry plugins;
    plugins.loadDefault();
    QVERIFY2(plugins.importerForPath("x.obj"), "the formats plugin is not in the build tree");

    // No 3D object in the scene: the dialog starts on a file.
    ui::Make4dDialog dialog(scene, selection, plugins, doc::kNoNode);
    QVERIFY(!dialog.objectSourceButton()->isEnabled());
    QVERIFY(dialog.fileSourceButton()->isChecked());
    chooseOperator(dialog, QStringLiteral("pyramid"));
    QVERIFY(!dialog.create()); // no file chosen yet
    QVERIFY(!dialog.errorText().isEmpty());
    dialog.fileEdit()->setText(dir.filePath(QStringLiteral("missing.obj")));
    QVERIFY(!dialog.create());
    QVERIFY2(dialog.errorText().contains(QStringLiteral("missing.obj")),
             qPrintable(dialog.errorText()));
    QCOMPARE(scene.nodeCount(), std::size_t(0));

    dialog.fileEdit()->setText(path);
    QVERIFY2(dialog.create(), qPrintable(dialog.errorText()));
    const doc::Node *shape = scene.node(dialog.createdNode());
    QVERIFY(shape);
    QCOMPARE(shape->name(), std::string("cube_pyramid"));
    const MeshReport report = validateMesh(*doc::sharedTetMesh(shape->mesh4()));
    QVERIFY(report.valid());
    QVERIFY(std::abs(report.volume - 1.0 / 4.0) < 1e-9); // base volume · height / 4
}

void TestMake4dDialog::theParameterFieldsFollowTheOperator() {
    doc::Scene scene;
    doc::SelectionModel selection(scene);
    sdk::PluginRegistry plugins;
    addObject(scene, cube(1.0), "box");
    ui::Make4dDialog dialog(scene, selection, plugins, doc::kNoNode);
    chooseOperator(dialog, QStringLiteral("prism"));
    QVERIFY(dialog.parameterField(QStringLiteral("height")));
    QVERIFY(!dialog.parameterField(QStringLiteral("segments")));
    chooseOperator(dialog, QStringLiteral("spin"));
    QVERIFY(!dialog.parameterField(QStringLiteral("height")));
    auto *segments = qobject_cast<QSpinBox *>(dialog.parameterField(QStringLiteral("segments")));
    QVERIFY(segments);
    QCOMPARE(segments->value(), 32); // the operator's declared default
    QVERIFY(qobject_cast<QComboBox *>(dialog.parameterField(QStringLiteral("plane"))));
}

void TestMake4dDialog::theNameFollowsSourceAndOperatorUntilTheUserTypesOne() {
    doc::Scene scene;
    doc::SelectionModel selection(scene);
    sdk::PluginRegistry plugins;
    addObject(scene, cube(1.0), "crate");
    ui::Make4dDialog dialog(scene, selection, plugins, doc::kNoNode);
    chooseOperator(dialog, QStringLiteral("prism"));
    QCOMPARE(dialog.nameEdit()->text(), QStringLiteral("crate_prism"));
    chooseOperator(dialog, QStringLiteral("spin"));
    QCOMPARE(dialog.nameEdit()->text(), QStringLiteral("crate_spin"));
    QTest::keyClicks(dialog.nameEdit(), QStringLiteral("X"));
    chooseOperator(dialog, QStringLiteral("prism"));
    QCOMPARE(dialog.nameEdit()->text(), QStringLiteral("crate_spinX"));
}

QTEST_MAIN(TestMake4dDialog)
#include "test_ui_make_4d_dialog.moc"
