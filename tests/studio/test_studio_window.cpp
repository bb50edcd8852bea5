// The studio as an artist uses it: create from the Create menu, key at two frames, undo each
// step, save and reopen, import a malformed file, export through the dialog, recover after a
// crash. Dialogs are answered by a watcher, as a user would click them.
#include "main_window.h"
#include "studio_test_util.h"
#include "translations.h"

#include <fourveo/anim/curve.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/scene_views.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/document_session.h>
#include <fourveo/session/registry_shape_source.h>
#include <fourveo/ui/channel_box.h>
#include <fourveo/ui/export_dialog.h>
#include <fourveo/ui/graph_editor.h>
#include <fourveo/ui/graph_editor_view.h>
#include <fourveo/ui/outliner_model.h>
#include <fourveo/ui/outliner_panel.h>
#include <fourveo/ui/plugin_manager_dialog.h>
#include <fourveo/ui/preferences.h>
#include <fourveo/ui/shortcuts_dialog.h>
#include <fourveo/ui/timeline_panel.h>
#include <fourveo/viewport/viewport.h>
#include <fourveo/viewport/viewport_pane.h>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollBar>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVector3D>
#include <QWindow>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

using namespace fourveo;
using namespace fourveo::studio::test;

namespace {

/// View > Display Mode > Viewport `number` > `label` (the submenus are made when it opens).
bool chooseDisplayMode(QMainWindow &window, int number, const QString &label) {
    QAction *modes = menuAction(window, "View", "Display Mode");
    if (!modes || !modes->menu())
        return false;
    emit modes->menu()->aboutToShow();
    for (QAction *a : modes->menu()->actions())
        if (plain(a->text()) == QStringLiteral("Viewport %1").arg(number) && a->menu())
            for (QAction *entry : a->menu()->actions())
                if (plain(entry->text()) == label) {
                    entry->trigger();
                    return true;
                }
    return false;
}

viewport::ViewportPane *paneOf(viewport::Viewport *v) {
    return qobject_cast<viewport::ViewportPane *>(v->parentWidget());
}

/// The pane's mode and projection choosers, as they read.
QStringList choosersOf(viewport::Viewport *v) {
    QStringList texts;
    for (const QComboBox *box : paneOf(v)->findChildren<QComboBox *>())
        texts << box->currentText();
    return texts;
}

/// A mouse drag on a viewport's window with `button` and `modifiers` held, in five moves.
void dragIn(viewport::Viewport *v, Qt::MouseButton button, QPointF by,
            Qt::KeyboardModifiers modifiers) {
    QWindow *window = v->renderWindow();
    const QPointF from(window->width() / 2.0, window->height() / 2.0);
    QTest::mousePress(window, button, modifiers, from.toPoint());
    for (int i = 1; i <= 5; ++i) {
        const QPointF at = from + by * (i / 5.0);
        QMouseEvent move(QEvent::MouseMove, at, window->mapToGlobal(at), Qt::NoButton, button,
                         modifiers);
        QCoreApplication::sendEvent(window, &move);
    }
    QTest::mouseRelease(window, button, modifiers, (from + by).toPoint());
}

void wheelIn(viewport::Viewport *v, int angleDelta) {
    QWindow *window = v->renderWindow();
    const QPointF at(window->width() / 2.0, window->height() / 2.0);
    QWheelEvent event(at, window->mapToGlobal(at), QPoint(), QPoint(0, angleDelta), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(window, &event);
}

/// Every number of two cameras, exactly (the file writes each in full).
bool sameCamera(const viz::Camera3 &a, const viz::Camera3 &b) {
    return a.target == b.target && a.distance == b.distance && a.yawDegrees == b.yawDegrees &&
           a.pitchDegrees == b.pitchDegrees && a.fovYDegrees == b.fovYDegrees &&
           a.nearPlane == b.nearPlane && a.farPlane == b.farPlane;
}

QString describe(const viz::Camera3 &c) {
    return QStringLiteral("target (%1, %2, %3) distance %4 yaw %5 pitch %6 fov %7 near %8 far %9")
        .arg(c.target.x(), 0, 'g', 17)
        .arg(c.target.y(), 0, 'g', 17)
        .arg(c.target.z(), 0, 'g', 17)
        .arg(c.distance, 0, 'g', 17)
        .arg(c.yawDegrees, 0, 'g', 17)
        .arg(c.pitchDegrees, 0, 'g', 17)
        .arg(c.fovYDegrees, 0, 'g', 17)
        .arg(c.nearPlane, 0, 'g', 17)
        .arg(c.farPlane, 0, 'g', 17);
}

/// The splitter that holds viewports 1 and 2.
QSplitter *splitOf(studio::MainWindow &window) {
    return qobject_cast<QSplitter *>(paneOf(window.viewport(0))->parentWidget());
}

/// A second studio on a document of its own, as the next start of the program would be.
struct SecondStudio {
    SecondStudio(const sdk::PluginRegistry &registry, const doc::ShapeSource *source,
                 QSettings &settings, const QString &recovery)
        : session(scene, &settings, recovery)
        , window(scene, selection, session, registry, settings) {
        scene.setShapeSource(source);
    }
    doc::Scene scene;
    doc::SelectionModel selection{scene};
    session::DocumentSession session;
    studio::MainWindow window;
};

} // namespace

class StudioWindowTest : public QObject, StudioUnderTest {
    Q_OBJECT
private slots:
    void init() { QVERIFY(openStudio()); }
    void cleanup() { closeStudio(); }

    void createMenuMakesAHypercubeAndUndoTakesItAway() {
        QAction *create = menuAction(*m_window, "Create", "Hypercube");
        QVERIFY(create);
        create->trigger();
        QCOMPARE(m_scene->nodeCount(), std::size_t(1));
        const doc::Node *cube = m_scene->nodes().front();
        QCOMPARE(cube->type(), doc::NodeType::Shape4);
        QVERIFY(cube->mesh4());
        QCOMPARE(m_selection->selected(), std::vector<doc::NodeId>{cube->id()});
        QCOMPARE(m_scene->undoStack()->count(), 1);
        QVERIFY(m_window->isWindowModified());
        menuAction(*m_window, "Edit", "Undo")->trigger();
        QCOMPARE(m_scene->nodeCount(), std::size_t(0));
        QVERIFY(!m_window->isWindowModified());
    }

    void settingKeysAtTwoFramesAnimatesAndEachUndoes() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const doc::NodeId cube = m_scene->nodes().front()->id();
        auto *timeline = m_window->findChild<ui::TimelinePanel *>();
        QVERIFY(timeline);
        QAction *setKey = menuAction(*m_window, "Animate", "Set Key");
        QVERIFY(setKey);
        setKey->trigger(); // frame 1, tw 0
        // Frame 10 through the timeline's frame field, tw 1, key again.
        QDoubleSpinBox *frame = timeline->currentFrameField();
        frame->selectAll();
        QTest::keyClicks(frame, "10");
        QTest::keyClick(frame, Qt::Key_Return);
        QCOMPARE(m_scene->currentFrame(), 10.0);
        QVERIFY(
            m_scene->push(new doc::SetKeysCommand(*m_scene, {{cube, doc::Channel::Tw, 10, 1}})));
        setKey->trigger();
        const anim::Curve *tw = m_scene->node(cube)->curve(doc::Channel::Tw);
        QVERIFY(tw);
        QCOMPARE(tw->size(), std::size_t(2));
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 1), 0.0);
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 10), 1.0);
        const int steps = m_scene->undoStack()->count();
        QCOMPARE(steps, 4); // create, key, key tw, key
        m_scene->undoStack()->undo();
        m_scene->undoStack()->undo();
        QCOMPARE(m_scene->node(cube)->curve(doc::Channel::Tw)->size(), std::size_t(1));
        m_scene->undoStack()->undo();
        QVERIFY(!m_scene->node(cube)->curve(doc::Channel::Tw));
        QCOMPARE(m_scene->currentFrame(), 10.0); // the frame is no undo step
    }

    void everyTransformChannelOfAHypercubeShowsWholeAt1440x900() {
        m_window->resize(1440, 900);
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        QCoreApplication::processEvents();
        auto *box = m_window->findChild<ui::ChannelBox *>();
        QVERIFY(box->isVisible());
        auto *table = box->findChild<QTableWidget *>("channels");
        QCOMPARE(table->verticalScrollBar()->value(), 0);
        for (int i = doc::channelIndex(doc::Channel::Tx); i <= doc::channelIndex(doc::Channel::Hzw);
             ++i) {
            const auto name = doc::channelInfo(doc::channelAt(i)).name;
            auto *field =
                box->findChild<QLineEdit *>(QString::fromLatin1(name.data(), name.size()));
            QVERIFY2(field, name.data());
            // Shown whole: no scrolling needed to reach it.
            QVERIFY2(field->isVisible(), name.data());
            QCOMPARE(field->visibleRegion().boundingRect(), field->rect());
        }
    }

    void keysAppearOnlyBySOrWithAutoKeyOnChannelsThatHaveCurves() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const doc::NodeId cube = m_scene->nodes().front()->id();
        QVERIFY(
            m_scene->push(new doc::SetKeysCommand(*m_scene, {{cube, doc::Channel::Rxw, 1, 0}})));
        auto *box = m_window->findChild<ui::ChannelBox *>();
        auto *timeline = m_window->findChild<ui::TimelinePanel *>();
        QDoubleSpinBox *frame = timeline->currentFrameField();
        auto type = [](QLineEdit *field, const char *text) {
            field->setFocus();
            field->selectAll();
            QTest::keyClicks(field, text);
            QTest::keyClick(field, Qt::Key_Return);
        };
        auto goTo = [&](const char *at) { type(frame->findChild<QLineEdit *>(), at); };
        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        goTo("48");
        QCOMPARE(m_scene->currentFrame(), 48.0);
        const doc::Node *node = m_scene->node(cube);
        auto *rxw = box->findChild<QLineEdit *>("rxw");
        auto *tx = box->findChild<QLineEdit *>("tx");

        // Auto Key off: the animated channel changes, unkeyed and tinted; the other is static.
        QAction *autoKey = menuAction(*m_window, "Animate", "Auto Key");
        QVERIFY(autoKey && !autoKey->isChecked());
        type(rxw, "90");
        type(tx, "1");
        QCOMPARE(node->curve(doc::Channel::Rxw)->size(), std::size_t(1));
        QVERIFY(!node->curve(doc::Channel::Tx));
        QCOMPARE(node->valueAt(doc::Channel::Rxw, 48), 90.0);
        QVERIFY(doc::isUnkeyed(*m_scene, *node, doc::Channel::Rxw));
        QCOMPARE(m_scene->undoStack()->undoText(),
                 QStringLiteral("Set %1.tx").arg(QString::fromStdString(node->name())));
        // S keys what the channels show.
        QTest::keyClick(rxw, Qt::Key_S);
        QCOMPARE(node->curve(doc::Channel::Rxw)->size(), std::size_t(2));
        QCOMPARE(node->curve(doc::Channel::Rxw)->key(1).value, 90.0);
        QVERIFY(!doc::isUnkeyed(*m_scene, *node, doc::Channel::Rxw));
        m_scene->undoStack()->undo(); // the S: unkeyed again
        QVERIFY(doc::isUnkeyed(*m_scene, *node, doc::Channel::Rxw));
        // Another frame: the channel returns to its curve.
        goTo("30");
        QCOMPARE(node->valueAt(doc::Channel::Rxw, 30), 0.0);
        QCOMPARE(rxw->text(), QStringLiteral("0"));

        // Auto Key on: only channels with curves are keyed (Maya's default), no new curve.
        autoKey->trigger();
        QVERIFY(autoKey->isChecked());
        const int steps = m_scene->undoStack()->index();
        type(rxw, "45");
        QCOMPARE(node->curve(doc::Channel::Rxw)->size(), std::size_t(2));
        QCOMPARE(node->valueAt(doc::Channel::Rxw, 30), 45.0);
        QVERIFY(node->curve(doc::Channel::Rxw)->findKey(30).has_value());
        type(tx, "2"); // S was undone: tx has no curve
        QVERIFY(!node->curve(doc::Channel::Tx));
        QCOMPARE(node->value(doc::Channel::Tx), 2.0);
        QCOMPARE(m_scene->undoStack()->index(), steps + 2);
        autoKey->trigger();
    }

    void sKeysWithTheFocusInAnAttributeFieldAndNoLetterLandsInIt() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const doc::NodeId cube = m_scene->nodes().front()->id();
        auto *box = m_window->findChild<ui::ChannelBox *>();
        QVERIFY(box);
        auto *rxw = box->findChild<QLineEdit *>("rxw");
        QVERIFY(rxw);
        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        rxw->setFocus();
        rxw->selectAll();
        QTest::keyClicks(rxw, "30");
        QTest::keyClick(rxw, Qt::Key_Return);
        QCOMPARE(m_scene->node(cube)->value(doc::Channel::Rxw), 30.0);
        QVERIFY(rxw->hasFocus());
        // S with the focus still in the field: the window's Set Key, not an "s" in the cell.
        QTest::keyClick(rxw, Qt::Key_S);
        const anim::Curve *curve = m_scene->node(cube)->curve(doc::Channel::Rxw);
        QVERIFY(curve);
        QCOMPARE(curve->key(0).value, 30.0);
        QCOMPARE(rxw->text(), QStringLiteral("30"));
        // Ctrl+Z there undoes the document's last step (the key), not the field's typing.
        QTest::keyClick(rxw, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(!m_scene->node(cube)->curve(doc::Channel::Rxw));
        QCOMPARE(rxw->text(), QStringLiteral("30"));
        // Esc gives up what is typed: the field shows the value again and nothing is refused
        // when the focus moves on.
        const int steps = m_scene->undoStack()->count();
        rxw->selectAll();
        QTest::keyClicks(rxw, "45");
        QTest::keyClick(rxw, Qt::Key_Escape);
        QCOMPARE(rxw->text(), QStringLiteral("30"));
        box->findChild<QLineEdit *>("rxy")->setFocus();
        QCOMPARE(m_scene->undoStack()->count(), steps);
        QCOMPARE(m_scene->node(cube)->value(doc::Channel::Rxw), 30.0);
        QVERIFY(!box->findChild<QLabel *>("error")->isVisible());
        // Nor does confirming an unchanged field throw the redo away.
        QVERIFY(m_scene->undoStack()->canRedo());

        // The same in the timeline's frame field.
        auto *timeline = m_window->findChild<ui::TimelinePanel *>();
        QDoubleSpinBox *frame = timeline->currentFrameField();
        frame->setFocus();
        frame->selectAll();
        QTest::keyClicks(frame, "12");
        QTest::keyClick(frame, Qt::Key_Return);
        QCOMPARE(m_scene->currentFrame(), 12.0);
        QTest::keyClick(frame, Qt::Key_S);
        QVERIFY(m_scene->node(cube)->curve(doc::Channel::Rxw));
        QCOMPARE(m_scene->node(cube)->curve(doc::Channel::Rxw)->key(0).frame, 12.0);
        QCOMPARE(frame->text(), QStringLiteral("12"));

        // And with the focus in the outliner and in the graph editor.
        auto keyAt = [&](QWidget *focus, double at) {
            m_scene->setCurrentFrame(at);
            focus->setFocus();
            QTest::keyClick(focus, Qt::Key_S);
            const anim::Curve *c = m_scene->node(cube)->curve(doc::Channel::Rxw);
            return c && c->findKey(at).has_value();
        };
        QVERIFY(keyAt(m_window->findChild<ui::OutlinerPanel *>()->view(), 20));
        QVERIFY(keyAt(m_window->findChild<ui::GraphEditor *>()->canvas(), 30));
    }

    void keyboardShortcutsListsEveryBindingAndSearchNarrowsIt() {
        // F1 with the focus in a viewport (a window of its own inside the main window).
        m_window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        QTest::keyClick(m_window->viewport(0)->renderWindow(), Qt::Key_F1);
        auto *dialog = m_window->findChild<ui::ShortcutsDialog *>();
        QVERIFY(dialog);
        QVERIFY(dialog->isVisible());
        const QStringList all = dialog->shownRows();
        for (const char *row :
             {"Set Key: S", "Delete: Del", "Undo: Ctrl+Z", "Move tool: W",
              "Move tool's axis orientation: Object or World (a menu): W held + click",
              "Tumble: Alt+LMB drag", "[ / ]", "End the chain (the tool ends): Return or Esc"})
            QVERIFY2(all.join('\n').contains(row), row);
        QTest::keyClicks(dialog->searchField(), "key");
        const QStringList found = dialog->shownRows();
        QVERIFY(found.size() < all.size());
        QVERIFY(found.contains("Set Key: S"));
        for (const QString &row : found)
            QVERIFY2(row.contains("key", Qt::CaseInsensitive) || row.contains("Key"),
                     qPrintable(row));
        // F1 again brings the same list up, not a second one.
        menuAction(*m_window, "Help", "Keyboard Shortcuts")->trigger();
        QCOMPARE(m_window->findChildren<ui::ShortcutsDialog *>().size(), qsizetype(1));
        dialog->close();
    }

    void eachShapeRowInTheOutlinerShowsItsCreateMenuIcon() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        menuAction(*m_window, "Create", "Hypersphere")->trigger();
        auto *model = m_window->findChild<ui::OutlinerPanel *>()->model();
        QCOMPARE(model->rowCount(), 2);
        auto rowImage = [model](int row) {
            const QIcon icon = model->data(model->index(row, 0), Qt::DecorationRole).value<QIcon>();
            return icon.pixmap(16, 16).toImage();
        };
        auto menuImage = [this](const char *item) {
            return menuAction(*m_window, "Create", item)->icon().pixmap(16, 16).toImage();
        };
        QVERIFY(!rowImage(0).isNull());
        QCOMPARE(rowImage(0), menuImage("Hypercube"));
        QCOMPARE(rowImage(1), menuImage("Hypersphere"));
        QVERIFY(rowImage(0) != rowImage(1));
    }

    void theFourDCameraThatNavigationCreatesIsAnnounced() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        QCOMPARE(m_scene->activeCamera(), doc::kNoNode);
        QWindow *view = m_window->viewport(0)->renderWindow();
        QTest::keyClick(view, Qt::Key_BracketRight);
        QVERIFY(m_scene->activeCamera() != doc::kNoNode);
        const QString message = m_window->statusBar()->currentMessage();
        QVERIFY2(message.contains("Created the 4D camera camera4d"), qPrintable(message));
        QCOMPARE(m_scene->undoStack()->undoText(), QStringLiteral("Move camera4d along w"));
    }

    void aRefusalLeavesTheStatusBarWhenTheNextEditGoesThrough() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        // Nothing is keyed yet: Delete Keys is refused, and the status bar says why.
        menuAction(*m_window, "Animate", "Delete Keys")->trigger();
        const QString refusal = m_window->statusBar()->currentMessage();
        QVERIFY2(refusal.contains("no key"), qPrintable(refusal));
        // Something else that does not change the document keeps it.
        m_scene->setCurrentFrame(5);
        QCOMPARE(m_window->statusBar()->currentMessage(), refusal);
        // The next edit that goes through drops it.
        menuAction(*m_window, "Animate", "Set Key")->trigger();
        QCOMPARE(m_window->statusBar()->currentMessage(), QString());
    }

    void setKeyOnSelectedChannelsKeysOnlyThoseChannels() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const doc::NodeId cube = m_scene->nodes().front()->id();
        QAction *keySelected = menuAction(*m_window, "Animate", "Set Key on Selected Channels");
        QVERIFY(keySelected);
        QVERIFY(!keySelected->isEnabled()); // no channel picked in the attribute editor yet
        auto *box = m_window->findChild<ui::ChannelBox *>();
        QVERIFY(box);
        auto *table = box->findChild<QTableView *>();
        QVERIFY(table);
        const QAbstractItemModel *model = table->model();
        int row = -1;
        for (int r = 0; r < model->rowCount(); ++r)
            if (model->index(r, 0).data().toString() == "Translate W")
                row = r;
        QVERIFY(row >= 0);
        table->selectionModel()->select(model->index(row, 0), QItemSelectionModel::ClearAndSelect |
                                                                  QItemSelectionModel::Rows);
        QVERIFY(keySelected->isEnabled());
        const int steps = m_scene->undoStack()->count();
        keySelected->trigger();
        QCOMPARE(m_scene->undoStack()->count(), steps + 1);
        QVERIFY(m_scene->node(cube)->curve(doc::Channel::Tw));
        QVERIFY(!m_scene->node(cube)->curve(doc::Channel::Tx));
    }

    void anArtistsShotThroughThePanelsAndEachStepUndoes() {
        // Create a hypercube from the Create menu.
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const doc::NodeId cube = m_scene->nodes().front()->id();
        // Rename it in the outliner (the editor a double-click or F2 opens).
        auto *outliner = m_window->findChild<ui::OutlinerPanel *>();
        QVERIFY(outliner);
        const QModelIndex row = outliner->model()->indexOf(cube);
        QVERIFY(outliner->model()->setData(row, "spinner", Qt::EditRole));
        QCOMPARE(m_scene->node(cube)->name(), std::string("spinner"));
        // Type translate w in the attribute editor.
        auto *box = m_window->findChild<ui::ChannelBox *>();
        auto *tw = box->findChild<QLineEdit *>("tw");
        QVERIFY(tw);
        tw->selectAll();
        QTest::keyClicks(tw, "0.5");
        QTest::keyClick(tw, Qt::Key_Return);
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 1), 0.5);
        // Keys at frames 1 and 10 (S), tw 1.5 at frame 10 typed in the attribute editor.
        QAction *setKey = menuAction(*m_window, "Animate", "Set Key");
        setKey->trigger();
        m_scene->setCurrentFrame(10);
        setKey->trigger();
        tw->selectAll();
        QTest::keyClicks(tw, "1.5");
        QTest::keyClick(tw, Qt::Key_Return); // keyed channel, auto key off: changed, not keyed
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 10), 1.5);
        setKey->trigger(); // S keys it at frame 10
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 1), 0.5);
        // Move the frame-10 key to frame 20 in the graph editor: shown alone, framed, dragged.
        auto *graph = m_window->findChild<ui::GraphEditor *>();
        QVERIFY(graph);
        for (int i = 0; i < graph->channelList()->count(); ++i) {
            QListWidgetItem *item = graph->channelList()->item(i);
            item->setCheckState(item->text().endsWith("Translate W") ? Qt::Checked : Qt::Unchecked);
        }
        graph->frameAll();
        const ui::GraphView &view = graph->view();
        const QPoint from = view.toPixel(10, 1.5).toPoint();
        const QPoint to = view.toPixel(20, 1.5).toPoint();
        QWidget *canvas = graph->canvas();
        QTest::mousePress(canvas, Qt::LeftButton, {}, from);
        QTest::mouseMove(canvas, (from + to) / 2);
        QTest::mouseMove(canvas, to);
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, to);
        const anim::Curve *curve = m_scene->node(cube)->curve(doc::Channel::Tw);
        QVERIFY(curve->findKey(20));
        QVERIFY(!curve->findKey(10));
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 20), 1.5);

        // Undo each step, checking the document after each.
        const auto undo = [this] { m_scene->undoStack()->undo(); };
        undo(); // the key move
        QVERIFY(m_scene->node(cube)->curve(doc::Channel::Tw)->findKey(10));
        undo(); // S on the typed value
        QCOMPARE(m_scene->node(cube)->curve(doc::Channel::Tw)->key(1).value, 0.5);
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 10), 1.5); // unkeyed again
        undo();                                                            // the typed value
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 10), 0.5);
        undo(); // S at frame 10
        QVERIFY(!m_scene->node(cube)->curve(doc::Channel::Tw)->findKey(10));
        undo(); // S at frame 1
        QVERIFY(!m_scene->node(cube)->curve(doc::Channel::Tw));
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 1), 0.5);
        undo(); // the typed translate w
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 1), 0.0);
        undo(); // the rename
        QCOMPARE(m_scene->node(cube)->name(), std::string("hypercube"));
        undo(); // the create
        QCOMPARE(m_scene->nodeCount(), std::size_t(0));
        QCOMPARE(m_scene->undoStack()->index(), 0);
    }

    void saveThenReopenGivesTheSameScene() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const QString path = m_dir->filePath("shot.fourveo");
        QString error;
        QVERIFY(m_session->saveAs(path, &error));
        QVERIFY(m_window->windowTitle().startsWith("shot.fourveo"));
        const doc::NodeId cube = m_scene->nodes().front()->id();
        QVERIFY(m_scene->push(new doc::SetAttributeCommand(*m_scene, cube, doc::Channel::Tw, 0.5)));
        QVERIFY(m_window->isWindowModified());
        menuAction(*m_window, "File", "Save")->trigger(); // the file has a name: no dialog
        QVERIFY(!m_window->isWindowModified());
        const std::string saved = doc::serializeScene(*m_scene);
        menuAction(*m_window, "File", "New")->trigger();
        QCOMPARE(m_scene->nodeCount(), std::size_t(0));
        QVERIFY(m_window->openFile(path));
        QCOMPARE(doc::serializeScene(*m_scene), saved);
        QCOMPARE(m_scene->node(cube)->valueAt(doc::Channel::Tw, 1), 0.5);
    }

    void theDemoSceneOpensWithBothShapesInTheSliceView() {
        // What `./studio.sh` opens: the hypercube (orange) and the hypersphere (blue) must both be
        // in the slice viewport's first picture, not only the ground.
        QVERIFY(m_window->openFile(FOURVEO_SOURCE_DIR "/resources/scenes/passing-through.fourveo"));
        viewport::Viewport *slice = m_window->viewport(0);
        QCOMPARE(slice->mode(), std::optional<viz::GeometryMode>(viz::GeometryMode::Slice));
        QVERIFY(QTest::qWaitForWindowExposed(slice->renderWindow()));
        slice->syncNow();
        const QImage image = slice->captureShowingChanges();
        QVERIFY(!image.isNull());
        auto pixelsOfHue = [&image](const QColor &colour) {
            const QVector3D want =
                QVector3D(float(colour.redF()), float(colour.greenF()), float(colour.blueF()))
                    .normalized();
            int count = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QRgb p = image.pixel(x, y);
                    const QVector3D rgb(float(qRed(p)), float(qGreen(p)), float(qBlue(p)));
                    if (rgb.length() > 40.0f && (rgb.normalized() - want).length() < 0.12f)
                        ++count;
                }
            return count;
        };
        const int hypercube = pixelsOfHue(QColor::fromRgbF(1.0f, 0.45f, 0.1f));
        const int hypersphere = pixelsOfHue(QColor::fromRgbF(0.2f, 0.5f, 1.0f));
        // A shape seen is hundreds of pixels even in this small viewport; hidden (the sphere in
        // the cube, or under the ground) it is a few dozen edge pixels at most.
        QVERIFY2(hypercube > 150, qPrintable(QString("hypercube pixels: %1").arg(hypercube)));
        QVERIFY2(hypersphere > 150, qPrintable(QString("hypersphere pixels: %1").arg(hypersphere)));
    }

    void importingAMalformedFileShowsTheErrorAndChangesNothing() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const std::string before = doc::serializeScene(*m_scene);
        const int steps = m_scene->undoStack()->count();
        const QString bad = m_dir->filePath("broken.4do");
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("this is not a 4DO file\n1 2 3\n");
        }
        QString shown;
        const auto answering = whenModal([&shown](QWidget *modal) {
            auto *box = qobject_cast<QMessageBox *>(modal);
            shown = box ? box->text() : QString();
            modal->close();
        });
        const sdk::MeshImporter *importer = m_registry->importer("4do");
        QVERIFY(importer);
        QVERIFY(!m_window->importFile(*importer, bad));
        QVERIFY2(shown.startsWith(bad + ":"), qPrintable(shown));
        QCOMPARE(doc::serializeScene(*m_scene), before);
        QCOMPARE(m_scene->undoStack()->count(), steps);
    }

    void exportingThroughTheDialogWritesTheFrames() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        const QString folder = m_dir->filePath("out");
        bool finished = false;
        const auto answering = whenModal([&](QWidget *modal) {
            auto *dialog = qobject_cast<ui::ExportDialog *>(modal);
            QVERIFY(dialog);
            dialog->patternEdit()->setText(folder + "/cube.####.obj");
            dialog->startBox()->setValue(1);
            dialog->endBox()->setValue(3);
            QObject::connect(dialog, &ui::ExportDialog::exportFinished, dialog, [&, dialog] {
                finished = true;
                dialog->close();
            });
            QTest::mouseClick(dialog->exportButton(), Qt::LeftButton);
        });
        menuAction(*m_window, "File", "Export")->trigger(); // returns when closed
        QVERIFY(finished);
        QCOMPARE(QDir(folder).entryList({"*.obj"}, QDir::Files, QDir::Name),
                 QStringList({"cube.0001.obj", "cube.0002.obj", "cube.0003.obj"}));
    }

    void pluginManagerOpensFromTheWindowsMenuAndListsThePlugins() {
        int rows = -1;
        QString title;
        QString formatsStatus;
        const auto answering = whenModal([&](QWidget *modal) {
            auto *dialog = qobject_cast<ui::PluginManagerDialog *>(modal);
            QVERIFY(dialog);
            title = dialog->windowTitle();
            rows = dialog->pluginList()->topLevelItemCount();
            for (int row = 0; row < rows; ++row) {
                const QTreeWidgetItem *item = dialog->pluginList()->topLevelItem(row);
                if (item->text(ui::PluginManagerDialog::IdColumn) == "formats")
                    formatsStatus = item->text(ui::PluginManagerDialog::StatusColumn);
            }
            dialog->close();
        });
        QAction *open = menuAction(*m_window, "Windows", "Plug-in Manager");
        QVERIFY(open);
        open->trigger(); // returns when closed
        QCOMPARE(title, QString("Plug-in Manager"));
        QCOMPARE(rows, int(m_registry->plugins().size()));
        QVERIFY(rows >= 2); // the shapes and formats plugins of this build
        QCOMPARE(formatsStatus, QString("Loaded"));
    }

    void theAutosaveOfACrashedSessionIsOfferedAndRecovered() {
        // What a crashed session leaves: its autosave, from a process that is gone.
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        QVERIFY(m_session->autosaveNow());
        const std::string edited = doc::serializeScene(*m_scene);
        const QString crashed = m_dir->filePath("crashed");
        QVERIFY(QDir().mkpath(crashed));
        QVERIFY(QFile::copy(m_session->autosavePath(), crashed + "/autosave-999999.fourveo"));
        QFile sidecar(crashed + "/autosave-999999.json");
        QVERIFY(sidecar.open(QIODevice::WriteOnly));
        sidecar.write(R"({"original":"","savedAt":"2026-12-12T10:00:00"})");
        sidecar.close();
        m_session->newScene();                                // the next start: an empty studio
        const auto answering = whenModal([](QWidget *modal) { // the next start offers it
            QVERIFY(modal->isVisible());
            auto *box = qobject_cast<QMessageBox *>(modal);
            QVERIFY(box && box->text().contains("autosaved"));
            box->button(QMessageBox::Yes)->click();
        });
        QVERIFY(m_window->offerRecovery(crashed));
        QCOMPARE(doc::serializeScene(*m_scene), edited);
        QVERIFY(m_window->isWindowModified());
        QVERIFY(QDir(crashed).entryList(QDir::Files).isEmpty());
    }

    void aNewViewportShowsTheSceneAndFollowsTheToolAndItsMode() {
        QCOMPARE(m_window->viewportCount(), 2);
        menuAction(*m_window, "View", "New Viewport")->trigger();
        QCOMPARE(m_window->viewportCount(), 3);
        viewport::Viewport *third = m_window->viewport(2);
        QCOMPARE(third->mode(), std::optional(viz::GeometryMode::Projection));
        // In a window of its own, on screen (floating a dock hides it until it is shown again).
        QVERIFY(third->isVisible());
        QVERIFY(third->window() != m_window.get());
        // W in the first viewport: the tool is the studio's, every viewport follows.
        m_window->viewport(0)->setTool(viz::Tool::Translate);
        QCOMPARE(third->tool(), viz::Tool::Translate);
        QVERIFY(chooseDisplayMode(*m_window, 3, "Slice"));
        QCOMPARE(third->mode(), std::optional(viz::GeometryMode::Slice));
    }

    void aReopenedSceneShowsTheViewsItWasSavedWith() {
        QVERIFY(m_window->openFile(FOURVEO_SOURCE_DIR "/resources/scenes/passing-through.fourveo"));
        // The layout: a third viewport (View > New Viewport) in Both, and the bar between the
        // first two dragged 80 pixels to the left (in a window wide enough for that).
        m_window->resize(1800, 800);
        menuAction(*m_window, "View", "New Viewport")->trigger();
        QCOMPARE(m_window->viewportCount(), 3);
        QVERIFY(chooseDisplayMode(*m_window, 3, "Both"));
        QSplitter *split = splitOf(*m_window);
        QVERIFY(split);
        const int before = split->sizes().value(0);
        QSplitterHandle *bar = split->handle(1);
        const QPoint grip(bar->width() / 2, bar->height() / 2);
        QTest::mousePress(bar, Qt::LeftButton, Qt::NoModifier, grip);
        QTest::mouseMove(bar, grip - QPoint(80, 0));
        QTest::mouseRelease(bar, Qt::LeftButton, Qt::NoModifier, grip - QPoint(80, 0));
        const QList<int> sizes = split->sizes();
        QVERIFY2(sizes.value(0) < before - 40,
                 qPrintable(QString("%1, before %2").arg(sizes.value(0)).arg(before)));
        // The modes: viewport 1 each shape's own (View > Display Mode), viewport 2 projection and
        // parallel by its keys (2, P); the choosers follow the keys.
        QVERIFY(chooseDisplayMode(*m_window, 1, "As set per shape"));
        viewport::Viewport *first = m_window->viewport(0);
        viewport::Viewport *second = m_window->viewport(1);
        QTest::keyClick(second->renderWindow(), Qt::Key_2);
        QTest::keyClick(second->renderWindow(), Qt::Key_P);
        second->syncNow();
        QCOMPARE(choosersOf(second), QStringList({"Projection", "Parallel"}));
        // The cameras: viewport 1 tumbled (Alt+left drag), viewport 2 dollied (the wheel),
        // viewport 3 tracked (Alt+middle drag).
        const viz::Camera3 framed = first->camera();
        dragIn(first, Qt::LeftButton, QPointF(70, -30), Qt::AltModifier);
        QVERIFY(!sameCamera(first->camera(), framed));
        const viz::Camera3 secondFramed = second->camera();
        wheelIn(second, 360);
        QVERIFY(!sameCamera(second->camera(), secondFramed));
        viewport::Viewport *third = m_window->viewport(2);
        const viz::Camera3 thirdFramed = third->camera();
        dragIn(third, Qt::MiddleButton, QPointF(-25, 40), Qt::AltModifier);
        QVERIFY(!sameCamera(third->camera(), thirdFramed));
        // None of it is an edit: no undo step, nothing unsaved.
        QCOMPARE(m_scene->undoStack()->count(), 0);
        QVERIFY(!m_window->isWindowModified());

        const QString path = m_dir->filePath("views.fourveo");
        QString error;
        QVERIFY2(m_session->saveAs(path, &error), qPrintable(error));
        std::vector<viz::Camera3> cameras;
        std::vector<std::optional<viz::GeometryMode>> modes;
        std::vector<ProjectionKind> projections;
        for (int i = 0; i < 3; ++i) {
            cameras.push_back(m_window->viewport(i)->camera());
            modes.push_back(m_window->viewport(i)->mode());
            projections.push_back(m_window->viewport(i)->projection());
        }
        QCOMPARE(modes, (std::vector<std::optional<viz::GeometryMode>>{
                            std::nullopt, viz::GeometryMode::Projection, viz::GeometryMode::Both}));
        QCOMPARE(projections,
                 (std::vector<ProjectionKind>{ProjectionKind::Perspective, ProjectionKind::Parallel,
                                              ProjectionKind::Perspective}));

        // The next start: a window of its own, with four viewports before it opens the file.
        SecondStudio next(*m_registry, m_source.get(), *m_settings, m_dir->filePath("next"));
        next.window.resize(m_window->size());
        next.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&next.window));
        menuAction(next.window, "View", "New Viewport")->trigger();
        menuAction(next.window, "View", "New Viewport")->trigger();
        QCOMPARE(next.window.viewportCount(), 4);
        QVERIFY(next.window.openFile(path));
        QCOMPARE(next.window.viewportCount(), 3);
        // Drawn, and the window's events handled: nothing framed the view over the saved one.
        for (int i = 0; i < 3; ++i)
            QVERIFY(!next.window.viewport(i)->captureShowingChanges().isNull());
        QTest::qWait(50);
        for (int i = 0; i < 3; ++i) {
            viewport::Viewport *v = next.window.viewport(i);
            QVERIFY2(
                sameCamera(v->camera(), cameras[std::size_t(i)]),
                qPrintable(QString("viewport %1: %2, saved %3")
                               .arg(i + 1)
                               .arg(describe(v->camera()), describe(cameras[std::size_t(i)]))));
            QCOMPARE(v->mode(), modes[std::size_t(i)]);
            QCOMPARE(v->projection(), projections[std::size_t(i)]);
            QCOMPARE(choosersOf(v), choosersOf(m_window->viewport(i)));
        }
        const QList<int> reopened = splitOf(next.window)->sizes();
        QVERIFY2(std::abs(reopened.value(0) - sizes.value(0)) <= 1,
                 qPrintable(QString("%1, saved %2").arg(reopened.value(0)).arg(sizes.value(0))));
        QVERIFY(!next.window.isWindowModified());
        QCOMPARE(next.scene.undoStack()->count(), 0);
        // The same picture in the first viewport of both windows (same size, same camera): a few
        // pixels may differ where a marker and an edge tie in depth, no more.
        const QImage saved = first->captureShowingChanges();
        const QImage shown = next.window.viewport(0)->captureShowingChanges();
        QCOMPARE(shown.size(), saved.size());
        int differing = 0;
        for (int y = 0; y < shown.height(); ++y)
            for (int x = 0; x < shown.width(); ++x) {
                const QRgb a = shown.pixel(x, y), b = saved.pixel(x, y);
                differing += std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                                       std::abs(qBlue(a) - qBlue(b))}) > 24;
            }
        QVERIFY2(differing <= shown.width() * shown.height() / 1000,
                 qPrintable(QString("%1 pixels differ").arg(differing)));

        // Orbiting after the save is not kept: opening the file again shows the saved view.
        dragIn(first, Qt::LeftButton, QPointF(-40, 20), Qt::AltModifier);
        QVERIFY(!sameCamera(first->camera(), cameras[0]));
        QVERIFY(!m_window->isWindowModified()); // Open asks nothing
        QVERIFY(m_window->openFile(path));
        QVERIFY2(sameCamera(first->camera(), cameras[0]), qPrintable(describe(first->camera())));
    }

    void aClosedViewportWindowStaysClosedAndRecoveryShowsTheAutosavedViews() {
        menuAction(*m_window, "Create", "Hypercube")->trigger();
        menuAction(*m_window, "View", "New Viewport")->trigger();
        menuAction(*m_window, "View", "New Viewport")->trigger();
        QCOMPARE(m_window->viewportCount(), 4);
        auto dockOf = [](viewport::Viewport *v) {
            QWidget *w = v;
            while (w && !qobject_cast<QDockWidget *>(w))
                w = w->parentWidget();
            return qobject_cast<QDockWidget *>(w);
        };
        QDockWidget *third = dockOf(m_window->viewport(2));
        QVERIFY(third && third->isVisible());
        third->close(); // its window's close button
        dragIn(m_window->viewport(3), Qt::LeftButton, QPointF(30, 30), Qt::AltModifier);
        QTest::keyClick(m_window->viewport(0)->renderWindow(), Qt::Key_3);
        m_window->viewport(0)->syncNow();
        std::vector<viz::Camera3> cameras;
        for (int i = 0; i < 4; ++i)
            cameras.push_back(m_window->viewport(i)->camera());
        QVERIFY(m_session->autosaveNow()); // unsaved: the hypercube
        const QString crashed = m_dir->filePath("crashed");
        QVERIFY(QDir().mkpath(crashed));
        QVERIFY(QFile::copy(m_session->autosavePath(), crashed + "/autosave-999999.fourveo"));
        QFile sidecar(crashed + "/autosave-999999.json");
        QVERIFY(sidecar.open(QIODevice::WriteOnly));
        sidecar.write(R"({"original":"","savedAt":"2026-12-12T10:00:00"})");
        sidecar.close();

        // The next start: two viewports, framed as by default.
        SecondStudio next(*m_registry, m_source.get(), *m_settings, m_dir->filePath("next"));
        next.window.resize(m_window->size());
        next.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&next.window));
        const auto answering = whenModal([](QWidget *modal) {
            auto *box = qobject_cast<QMessageBox *>(modal);
            QVERIFY(box);
            box->button(QMessageBox::Yes)->click();
        });
        QVERIFY(next.window.offerRecovery(crashed));
        QVERIFY(next.window.isWindowModified());
        QCOMPARE(next.window.viewportCount(), 4);
        QDockWidget *closed = dockOf(next.window.viewport(2));
        QDockWidget *open = dockOf(next.window.viewport(3));
        QVERIFY(closed && open);
        QVERIFY(closed->isHidden());
        QVERIFY(!open->isHidden());
        QCOMPARE(next.window.viewport(0)->mode(), std::optional(viz::GeometryMode::Both));
        for (int i = 0; i < 4; ++i)
            QVERIFY2(sameCamera(next.window.viewport(i)->camera(), cameras[std::size_t(i)]),
                     qPrintable(QString("viewport %1: %2")
                                    .arg(i + 1)
                                    .arg(describe(next.window.viewport(i)->camera()))));
        // Saving it keeps the closed window closed (and the views in the file).
        const QString path = m_dir->filePath("recovered.fourveo");
        QString error;
        QVERIFY2(next.session.saveAs(path, &error), qPrintable(error));
        QVERIFY(next.scene.views());
        QCOMPARE(next.scene.views()->viewports.size(), std::size_t(4));
        QCOMPARE(next.scene.views()->viewports[2].shown, false);
        QCOMPARE(next.scene.views()->viewports[3].shown, true);
    }

    void aSceneSavedWithoutViewsOpensFramedInTheViewportsThereAre() {
        // A file the CLI or an older program wrote: no views. The viewports stay, with their
        // modes, and each frames everything (the view it had is no help for another scene).
        menuAction(*m_window, "View", "New Viewport")->trigger();
        QVERIFY(chooseDisplayMode(*m_window, 2, "Projection"));
        QVERIFY(m_window->openFile(FOURVEO_SOURCE_DIR "/resources/scenes/passing-through.fourveo"));
        QVERIFY(!m_scene->views());
        QCOMPARE(m_window->viewportCount(), 3);
        QCOMPARE(m_window->viewport(1)->mode(), std::optional(viz::GeometryMode::Projection));
        // Tumbled and dollied away: not framed.
        viewport::Viewport *first = m_window->viewport(0);
        dragIn(first, Qt::LeftButton, QPointF(50, 0), Qt::AltModifier);
        wheelIn(first, -600);
        const viz::Camera3 away = first->camera();
        QVERIFY(m_window->openFile(FOURVEO_SOURCE_DIR "/resources/scenes/passing-through.fourveo"));
        const viz::Camera3 reopened = first->camera();
        QVERIFY(!sameCamera(reopened, away));
        // Framed: Frame All (A) moves it no further.
        first->frameAll();
        QVERIFY2(sameCamera(first->camera(), reopened), qPrintable(describe(first->camera())));
        QCOMPARE(first->camera().yawDegrees, away.yawDegrees); // framed from where it looked
    }

    void theKeymapPresetChangesTheMenuShortcutsAndTheViewports() {
        QCOMPARE(menuAction(*m_window, "Edit", "Duplicate")->shortcut(), QKeySequence("Ctrl+D"));
        ui::Preferences blender;
        blender.keymap = ui::KeymapChoice::Blender;
        m_window->applyPreferences(blender);
        QCOMPARE(menuAction(*m_window, "Edit", "Duplicate")->shortcut(), QKeySequence("Shift+D"));
        QCOMPARE(menuAction(*m_window, "Edit", "Select All")->shortcut(), QKeySequence("A"));
        QCOMPARE(m_window->viewport(0)->keymap(), viz::KeymapPreset::Blender);
        m_window->applyPreferences(ui::Preferences{});
        QCOMPARE(menuAction(*m_window, "Edit", "Select All")->shortcut(), QKeySequence("Ctrl+A"));
        QCOMPARE(m_window->viewport(1)->keymap(), viz::KeymapPreset::Maya);
    }

    void theMoveAxisIsOneForAllViewportsAndIsKeptForTheNextStart() {
        auto *chooser = m_window->findChild<QComboBox *>("moveAxisChooser");
        QVERIFY(chooser);
        QCOMPARE(chooser->currentText(), QStringLiteral("Object"));
        // Picked in the tools bar: every viewport's move tool takes the world's axes.
        chooser->setFocus();
        QTest::keyClick(chooser, Qt::Key_Down);
        QCOMPARE(chooser->currentText(), QStringLiteral("World"));
        for (int i = 0; i < m_window->viewportCount(); ++i)
            QCOMPARE(m_window->viewport(i)->moveAxis(), viz::AxisOrientation::World);
        m_window->newViewport();
        QCOMPARE(m_window->viewport(2)->moveAxis(), viz::AxisOrientation::World);
        QCOMPARE(m_settings->value("tools/moveAxisOrientation").toString(),
                 QStringLiteral("world"));

        // The next start begins with it.
        m_window.reset();
        m_window = std::make_unique<studio::MainWindow>(*m_scene, *m_selection, *m_session,
                                                        *m_registry, *m_settings);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        chooser = m_window->findChild<QComboBox *>("moveAxisChooser");
        QCOMPARE(chooser->currentText(), QStringLiteral("World"));
        QCOMPARE(m_window->viewport(0)->moveAxis(), viz::AxisOrientation::World);
        QVERIFY2(m_window->viewport(0)->headsUpText().startsWith("select · "),
                 qPrintable(m_window->viewport(0)->headsUpText()));

        // W held with a click in the second viewport, Object from its menu: all follow.
        QWindow *second = m_window->viewport(1)->renderWindow();
        QTest::keyPress(second, Qt::Key_W);
        QTest::mousePress(second, Qt::LeftButton, Qt::NoModifier, QPoint(20, 20));
        auto *menu = qobject_cast<QMenu *>(QApplication::activePopupWidget());
        QVERIFY(menu);
        QAction *object = nullptr;
        for (QAction *a : menu->actions())
            if (a->text() == QStringLiteral("Object"))
                object = a;
        QVERIFY(object);
        QTest::mouseClick(menu, Qt::LeftButton, Qt::NoModifier,
                          menu->actionGeometry(object).center());
        QTest::keyRelease(second, Qt::Key_W);
        QCOMPARE(chooser->currentText(), QStringLiteral("Object"));
        QCOMPARE(m_window->viewport(0)->moveAxis(), viz::AxisOrientation::Object);
        QVERIFY2(m_window->viewport(0)->headsUpText().startsWith("move (object) · "),
                 qPrintable(m_window->viewport(0)->headsUpText()));
        QCOMPARE(m_settings->value("tools/moveAxisOrientation").toString(),
                 QStringLiteral("object"));
    }

    void theGermanTranslationLoadsAndRenamesTheMenus() {
        QVERIFY(QFile::exists(":/i18n/fourveo_de.qm"));
        QCOMPARE(studio::languageFor("de"), QStringLiteral("de"));
        QVERIFY(!studio::installTranslations(*qApp, "xx")); // no such translation: English
        QVERIFY(studio::installTranslations(*qApp, "de"));
        studio::MainWindow german(*m_scene, *m_selection, *m_session, *m_registry, *m_settings);
        QStringList titles;
        for (QAction *top : german.menuBar()->actions())
            titles << plain(top->text());
        QCOMPARE(titles, QStringList({"Datei", "Bearbeiten", "Erstellen", "Animieren", "Skin",
                                      "Ansicht", "Fenster", "Hilfe"}));
        QVERIFY(menuAction(german, "Datei", "Speichern"));
        // The document's undo-step names and refusals are German too.
        menuAction(german, "Erstellen", "Hypercube")->trigger();
        QVERIFY2(m_scene->undoStack()->text(0).endsWith("hinzufügen"),
                 qPrintable(m_scene->undoStack()->text(0)));
        std::string error;
        QVERIFY(!m_scene->push(
            new doc::RenameNodeCommand(*m_scene, m_scene->nodes().front()->id(), ""), &error));
        QVERIFY2(error.rfind("Umbenennen:", 0) == 0, error.c_str());
        // The English window made before the translator keeps its English texts.
        QVERIFY(menuAction(*m_window, "File", "Save"));
    }

private:
};

QTEST_MAIN(StudioWindowTest)
#include "test_studio_window.moc"
