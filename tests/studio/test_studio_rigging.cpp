// Rigging in the studio as a rigger meets it: Create > Joint Tool and clicks in a viewport build
// a chain (Enter ends it, each joint one undo step); the outliner shows joints with the joint
// icon; Skin > Bind Skin on the chain and a 4D shape binds it (one step), rotating a joint then
// moves the mesh, Go to Bind Pose and Unbind Skin undo that; refusals go to the status bar;
// Skin > Paint Skin Weights Tool paints a mouse stroke as one undo step, Esc ends it.
#include "main_window.h"
#include "studio_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/ui/graph_editor.h>
#include <fourveo/ui/outliner_model.h>
#include <fourveo/ui/outliner_panel.h>
#include <fourveo/ui/paint_skin_weights.h>
#include <fourveo/viewport/viewport.h>

#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QStatusBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QWindow>
#include <QtTest>

using namespace fourveo;
using namespace fourveo::studio::test;

namespace {

std::vector<doc::NodeId> jointsOf(const doc::Scene &scene) {
    std::vector<doc::NodeId> out;
    for (const doc::Node *node : scene.nodes())
        if (node->type() == doc::NodeType::Joint4)
            out.push_back(node->id());
    return out;
}

Vec4 worldOrigin(const doc::Scene &scene, doc::NodeId id) {
    return scene.worldMatrix(id, scene.currentFrame()).topRightCorner<4, 1>();
}

} // namespace

class StudioRiggingTest : public QObject, public StudioUnderTest {
    Q_OBJECT

private slots:
    void init() { QVERIFY(openStudio()); }
    void cleanup() { closeStudio(); }

    void theJointToolBuildsAChainFromClicksAndEnterEndsIt() {
        QAction *tool = menuAction(*m_window, "Create", "Joint Tool");
        QVERIFY(tool && tool->isCheckable());
        tool->trigger();
        viewport::Viewport *v = m_window->viewport(0);
        QVERIFY(v->placing() && m_window->viewport(1)->placing());
        QVERIFY(m_window->statusBar()->currentMessage().startsWith("Joint Tool: click"));
        v->syncNow();
        QWindow *window = v->renderWindow();
        const QPoint centre(window->width() / 2, window->height() / 2);
        const QPoint clicks[] = {centre + QPoint(0, 60), centre, centre + QPoint(60, -40)};
        std::vector<Vec4> expected;
        for (const QPoint &at : clicks) {
            const auto point = v->hyperplanePoint(at);
            QVERIFY(point);
            expected.push_back(*point);
            QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier, at);
        }
        const std::vector<doc::NodeId> joints = jointsOf(*m_scene);
        QCOMPARE(joints.size(), std::size_t(3));
        QCOMPARE(m_scene->node(joints[0])->parent(), &m_scene->root());
        QCOMPARE(m_scene->node(joints[1])->parent()->id(), joints[0]);
        QCOMPARE(m_scene->node(joints[2])->parent()->id(), joints[1]);
        for (std::size_t i = 0; i < 3; ++i)
            QVERIFY((worldOrigin(*m_scene, joints[i]) - expected[i]).norm() < 1e-9);
        QCOMPARE(m_scene->undoStack()->count(), 3);
        QVERIFY(m_window->statusBar()->currentMessage().contains("placed"));
        // Drawn: three joints, two bones, the last one selected.
        v->syncNow();
        QCOMPARE(v->joints().joints.size(), std::size_t(3));
        QCOMPARE(v->joints().bones.size(), std::size_t(2));
        QCOMPARE(m_selection->selected(), std::vector<doc::NodeId>{joints[2]});

        QTest::keyClick(window, Qt::Key_Return);
        QVERIFY(!v->placing() && !m_window->viewport(1)->placing());
        QVERIFY(!tool->isChecked());
        // A click on the first joint now selects it.
        QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier, clicks[0]);
        QCOMPARE(m_selection->selected(), std::vector<doc::NodeId>{joints[0]});
        // The outliner lists them under one another with the joint icon.
        auto *outliner = m_window->findChild<ui::OutlinerPanel *>();
        QVERIFY(outliner);
        const QModelIndex first = outliner->model()->index(0, 0);
        QCOMPARE(first.data(ui::OutlinerModel::NodeIdRole).toULongLong(), joints[0]);
        QVERIFY(!first.data(Qt::DecorationRole).value<QIcon>().isNull());
        QCOMPARE(outliner->model()->rowCount(first), 1);

        for (int i = 0; i < 3; ++i)
            m_scene->undoStack()->undo();
        QVERIFY(jointsOf(*m_scene).empty());
    }

    void bindSkinFromTheSkinMenuThenAJointMovesTheMesh() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const doc::NodeId shape = m_selection->current();
        QVERIFY(m_scene->node(shape)->type() == doc::NodeType::Shape4);
        // Refused without joints: the status bar says why and nothing changes.
        const int before = m_scene->undoStack()->count();
        menuAction(*m_window, "Skin", "Bind Skin")->trigger();
        QVERIFY2(m_window->statusBar()->currentMessage().startsWith("Bind Skin:"),
                 qPrintable(m_window->statusBar()->currentMessage()));
        menuAction(*m_window, "Skin", "Unbind Skin")->trigger();
        QVERIFY(m_window->statusBar()->currentMessage().startsWith("Unbind Skin:"));
        menuAction(*m_window, "Skin", "Go to Bind Pose")->trigger();
        QVERIFY(m_window->statusBar()->currentMessage().startsWith("Go to Bind Pose:"));
        QCOMPARE(m_scene->undoStack()->count(), before);

        // A chain through the cube with the Joint Tool (points given as a click gives them).
        menuAction(*m_window, "Create", "Joint Tool")->trigger();
        viewport::Viewport *v = m_window->viewport(0);
        for (double y : {-0.9, 0.0, 0.9})
            emit v->pointPlaced(Vec4(0, y, 0, 0));
        QTest::keyClick(v->renderWindow(), Qt::Key_Escape);
        QVERIFY(!v->placing());
        const std::vector<doc::NodeId> joints = jointsOf(*m_scene);
        QCOMPARE(joints.size(), std::size_t(3));

        m_selection->setSelection({joints[0], shape});
        const int steps = m_scene->undoStack()->count();
        menuAction(*m_window, "Skin", "Bind Skin")->trigger();
        QVERIFY(m_scene->node(shape)->skin());
        QCOMPARE(m_scene->node(shape)->skin()->data().joints, joints);
        QCOMPARE(m_scene->undoStack()->count(), steps + 1);
        QVERIFY2(!m_window->statusBar()->currentMessage().isEmpty(), "Bind Skin says what it did");

        m_scene->undoStack()->undo();
        QVERIFY(!m_scene->node(shape)->skin());
        m_scene->undoStack()->redo();
        QVERIFY(m_scene->node(shape)->skin());

        // Rotate the middle joint: the evaluated mesh moves.
        const doc::EvaluatedScene rest = doc::evaluate(*m_scene, m_scene->currentFrame());
        std::string error;
        QVERIFY(m_scene->push(
            new doc::SetAttributeCommand(*m_scene, joints[1], doc::Channel::Rxy, 40.0), &error));
        const doc::EvaluatedScene bent = doc::evaluate(*m_scene, m_scene->currentFrame());
        QCOMPARE(rest.shapes.size(), std::size_t(1));
        QVERIFY(bent.shapes[0].skinned);
        QVERIFY(rest.shapes[0].mesh->mesh().positions != bent.shapes[0].mesh->mesh().positions);

        // Go to Bind Pose with a joint selected; Unbind with the shape selected.
        m_selection->setSelection({joints[2]});
        menuAction(*m_window, "Skin", "Go to Bind Pose")->trigger();
        QCOMPARE(m_scene->node(joints[1])->valueAt(doc::Channel::Rxy, m_scene->currentFrame()),
                 0.0);
        m_selection->setSelection({shape});
        menuAction(*m_window, "Skin", "Unbind Skin")->trigger();
        QVERIFY(!m_scene->node(shape)->skin());
        m_scene->undoStack()->undo();
        QVERIFY(m_scene->node(shape)->skin());
    }

    void paintSkinWeightsToolPaintsAStrokeAsOneUndoStepAndEscEndsIt() {
        // A cube bound to a chain along y.
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const doc::NodeId shape = m_selection->current();
        menuAction(*m_window, "Create", "Joint Tool")->trigger();
        viewport::Viewport *v = m_window->viewport(0); // slice mode
        for (double y : {-0.9, 0.0, 0.9})
            emit v->pointPlaced(Vec4(0, y, 0, 0));
        QTest::keyClick(v->renderWindow(), Qt::Key_Escape);
        const std::vector<doc::NodeId> joints = jointsOf(*m_scene);
        m_selection->setSelection({joints[0], shape});
        menuAction(*m_window, "Skin", "Bind Skin")->trigger();
        QVERIFY(m_scene->node(shape)->skin());
        const rig::SkinWeights before = m_scene->node(shape)->skin()->data().weights;

        // Without a skinned shape selected: refused in the status bar, no brush.
        m_selection->clear();
        menuAction(*m_window, "Skin", "Paint Skin Weights Tool")->trigger();
        QVERIFY2(m_window->statusBar()->currentMessage().startsWith("Paint Skin Weights:"),
                 qPrintable(m_window->statusBar()->currentMessage()));
        QVERIFY(!v->brush());

        m_selection->setSelection({shape});
        menuAction(*m_window, "Skin", "Paint Skin Weights Tool")->trigger();
        QVERIFY(v->brush());
        QVERIFY(m_window->viewport(1)->brush());
        QVERIFY(m_window->statusBar()->currentMessage().startsWith("Paint Skin Weights on"));
        auto *dock = m_window->findChild<QDockWidget *>("toolSettings");
        QVERIFY(dock && dock->isVisible());
        auto *panel = m_window->findChild<ui::PaintSkinWeightsPanel *>();
        QVERIFY(panel && panel->isEnabled());
        QCOMPARE(panel->jointList()->count(), 3);
        // Selecting an influence (as in the outliner) chooses it.
        m_selection->select(joints[1]);
        QCOMPARE(panel->jointList()->currentRow(), 1);
        // The cube's vertices are its corners: a radius that reaches them from a face's middle.
        panel->radiusField()->setValue(2.0);
        QCOMPARE(*v->brush(), 2.0);

        // The heat of the chosen joint is on the slice.
        v->syncNow();
        QCOMPARE(v->frameGeometry().objects.size(), std::size_t(1));
        QVERIFY(!v->frameGeometry().objects[0].colors.empty());

        // A stroke with the mouse over the middle of the cube: one undo step.
        const auto centre = v->toWindow(Vec3(0, 0, 0));
        QVERIFY(centre);
        const QPoint at = centre->toPoint();
        const int steps = m_scene->undoStack()->count();
        QTest::mouseMove(v->renderWindow(), at);
        QVERIFY(v->brushOutline());
        QTest::mousePress(v->renderWindow(), Qt::LeftButton, {}, at);
        QTest::mouseMove(v->renderWindow(), at + QPoint(6, 4));
        QTest::mouseMove(v->renderWindow(), at + QPoint(12, 8));
        QCOMPARE(m_scene->undoStack()->count(), steps); // not before the release
        QTest::mouseRelease(v->renderWindow(), Qt::LeftButton, {}, at + QPoint(12, 8));
        QCOMPARE(m_scene->undoStack()->count(), steps + 1);
        QCOMPARE(m_scene->undoStack()->undoText(), QString("Paint Skin Weights"));
        const rig::SkinWeights painted = m_scene->node(shape)->skin()->data().weights;
        QVERIFY(painted != before);
        QVERIFY(painted.validate(painted.vertexCount(), joints.size()));

        // Esc in the viewport ends the tool everywhere: no brush, no heat.
        QTest::keyClick(v->renderWindow(), Qt::Key_Escape);
        QVERIFY(!v->brush());
        QVERIFY(!m_window->viewport(1)->brush());
        QVERIFY(!panel->isEnabled());
        v->syncNow();
        QVERIFY(v->frameGeometry().objects[0].colors.empty());
        m_scene->undoStack()->undo();
        QCOMPARE(m_scene->node(shape)->skin()->data().weights, before);
    }
};

QTEST_MAIN(StudioRiggingTest)
#include "test_studio_rigging.moc"
