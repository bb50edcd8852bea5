// IK in the studio as a rigger meets it: a chain built with the Joint Tool, Skin > Create IK
// Handle and clicks on its start and end joints in a viewport make the handle (one undo step,
// drawn, listed in the outliner with its own icon); the move tool drags its goal and the chain
// follows; two joints that are no two-bone chain are refused in the status bar.
#include "main_window.h"
#include "studio_test_util.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/ui/outliner_model.h>
#include <fourveo/ui/outliner_panel.h>
#include <fourveo/viewport/viewport.h>

#include <QAction>
#include <QStatusBar>
#include <QUndoStack>
#include <QWindow>
#include <QtTest>

using namespace fourveo;
using namespace fourveo::studio::test;

namespace {

std::vector<doc::NodeId> nodesOf(const doc::Scene &scene, doc::NodeType type) {
    std::vector<doc::NodeId> out;
    for (const doc::Node *node : scene.nodes())
        if (node->type() == type)
            out.push_back(node->id());
    return out;
}

Vec4 position(const doc::EvaluatedScene &e, doc::NodeId id) {
    return e.find(id)->world.topRightCorner<4, 1>();
}

QImage iconImage(const QModelIndex &index) {
    return index.data(Qt::DecorationRole).value<QIcon>().pixmap(16, 16).toImage();
}

} // namespace

class StudioIkTest : public QObject, public StudioUnderTest {
    Q_OBJECT

private slots:
    void init() { QVERIFY(openStudio()); }
    void cleanup() { closeStudio(); }

    void createIkHandleByClickingTheJointsThenDragTheGoal() {
        viewport::Viewport *v = m_window->viewport(0);
        QWindow *window = v->renderWindow();
        // Three joints with the Joint Tool, bent at the middle one.
        menuAction(*m_window, "Create", "Joint Tool")->trigger();
        v->syncNow();
        const QPoint centre(window->width() / 2, window->height() / 2);
        for (const QPoint &at :
             {centre + QPoint(-40, 70), centre + QPoint(-50, -10), centre + QPoint(30, -50)})
            QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier, at);
        QTest::keyClick(window, Qt::Key_Return);
        const std::vector<doc::NodeId> joints = nodesOf(*m_scene, doc::NodeType::Joint4);
        QCOMPARE(joints.size(), std::size_t(3));
        QUndoStack *stack = m_scene->undoStack();
        const int base = stack->count();
        const doc::EvaluatedScene before = doc::evaluate(*m_scene, m_scene->currentFrame());

        QAction *create = menuAction(*m_window, "Skin", "Create IK Handle");
        QVERIFY(create && create->isCheckable());
        create->trigger(); // the last joint placed is selected: it is taken as the start joint
        QVERIFY(create->isChecked());
        m_selection->clear();
        create->trigger(); // off again, no handle
        QVERIFY(!create->isChecked());
        create->trigger();
        QVERIFY(create->isChecked());
        QVERIFY2(m_window->statusBar()->currentMessage().contains("click the start joint"),
                 qPrintable(m_window->statusBar()->currentMessage()));
        QCOMPARE(v->tool(), viz::Tool::Select);
        v->syncNow();
        auto jointPixel = [&](std::size_t i) {
            const auto at = v->toWindow(v->joints().joints.at(i).position);
            if (!at)
                qFatal("joint %zu is not on screen", i);
            return at->toPoint();
        };
        QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier, jointPixel(0));
        QVERIFY2(m_window->statusBar()->currentMessage().contains("click the end joint"),
                 qPrintable(m_window->statusBar()->currentMessage()));
        QCOMPARE(stack->count(), base);
        QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier, jointPixel(2));

        // One undo step; the handle at the end joint, selected, drawn; nothing moved.
        QCOMPARE(stack->count(), base + 1);
        QCOMPARE(stack->index(), base + 1);
        QVERIFY(!create->isChecked());
        const std::vector<doc::NodeId> handles = nodesOf(*m_scene, doc::NodeType::IkHandle4);
        QCOMPARE(handles.size(), std::size_t(1));
        const doc::NodeId handle = handles[0];
        QCOMPARE(m_scene->node(handle)->ikHandle(),
                 (doc::IkHandleAttributes{joints[0], joints[2]}));
        QCOMPARE(m_selection->selected(), std::vector<doc::NodeId>{handle});
        QVERIFY(m_window->statusBar()->currentMessage().startsWith("Created"));
        const doc::EvaluatedScene made = doc::evaluate(*m_scene, m_scene->currentFrame());
        QVERIFY((position(made, handle) - position(before, joints[2])).norm() < 1e-12);
        for (const doc::NodeId j : joints)
            QVERIFY((position(made, j) - position(before, j)).norm() < 1e-12);
        v->syncNow();
        QCOMPARE(v->ikHandles().size(), std::size_t(1));

        // The outliner lists it with its own icon, not the joint's or a group's.
        auto *outliner = m_window->findChild<ui::OutlinerPanel *>();
        QVERIFY(outliner);
        QModelIndex handleRow, jointRow;
        for (int r = 0; r < outliner->model()->rowCount(); ++r) {
            const QModelIndex index = outliner->model()->index(r, 0);
            const auto id = index.data(ui::OutlinerModel::NodeIdRole).toULongLong();
            if (id == handle)
                handleRow = index;
            if (id == joints[0])
                jointRow = index;
        }
        QVERIFY(handleRow.isValid() && jointRow.isValid());
        QVERIFY(!iconImage(handleRow).isNull());
        QVERIFY(iconImage(handleRow) != iconImage(jointRow));

        // The move tool (the tool bar's Move), then drag the goal's y arrow down: one undo
        // step, the end joint at the goal.
        QAction *move = nullptr;
        for (QAction *a : m_window->findChildren<QAction *>())
            if (a->text() == QStringLiteral("Move (W)"))
                move = a;
        QVERIFY(move);
        move->trigger();
        QCOMPARE(v->tool(), viz::Tool::Translate);
        v->syncNow();
        const viz::HandleSet &arrows = v->handles();
        QVERIFY(arrows.valid);
        const viz::AxisHandle &y = arrows.axes[1];
        const double grab = 0.7 * arrows.size * y.length;
        const auto from = v->toWindow(arrows.origin + grab * y.direction);
        const auto to = v->toWindow(arrows.origin + (grab - 0.3) * y.direction);
        QVERIFY(from && to);
        QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, from->toPoint());
        for (int i = 1; i <= 5; ++i) {
            const QPointF at = *from + (*to - *from) * (i / 5.0);
            QMouseEvent move(QEvent::MouseMove, at, window->mapToGlobal(at), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QCoreApplication::sendEvent(window, &move);
        }
        QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, to->toPoint());
        QCOMPARE(stack->count(), base + 2);
        const doc::EvaluatedScene dragged = doc::evaluate(*m_scene, m_scene->currentFrame());
        const Vec4 goal = position(dragged, handle);
        QVERIFY((goal - position(made, handle)).norm() > 0.1);
        QVERIFY2((position(dragged, joints[2]) - goal).norm() < 1e-9,
                 qPrintable(QString::number((position(dragged, joints[2]) - goal).norm())));
        stack->undo();
        stack->undo();
        QVERIFY(nodesOf(*m_scene, doc::NodeType::IkHandle4).empty());
    }

    void twoJointsThatAreNoTwoBoneChainAreRefusedInTheStatusBar() {
        menuAction(*m_window, "Create", "Joint Tool")->trigger();
        viewport::Viewport *v = m_window->viewport(0);
        QWindow *window = v->renderWindow();
        v->syncNow();
        const QPoint centre(window->width() / 2, window->height() / 2);
        for (const QPoint &at : {centre + QPoint(0, 60), centre})
            QTest::mouseClick(window, Qt::LeftButton, Qt::NoModifier, at);
        QTest::keyClick(window, Qt::Key_Return);
        const std::vector<doc::NodeId> joints = nodesOf(*m_scene, doc::NodeType::Joint4);
        QCOMPARE(joints.size(), std::size_t(2));
        m_selection->setSelection(joints);
        const int steps = m_scene->undoStack()->count();
        QAction *create = menuAction(*m_window, "Skin", "Create IK Handle");
        create->trigger();
        QVERIFY2(m_window->statusBar()->currentMessage().contains("not a two-bone chain"),
                 qPrintable(m_window->statusBar()->currentMessage()));
        QVERIFY(!create->isChecked());
        QCOMPARE(m_scene->undoStack()->count(), steps);
        QVERIFY(nodesOf(*m_scene, doc::NodeType::IkHandle4).empty());
    }
};

QTEST_MAIN(StudioIkTest)
#include "test_studio_ik.moc"
