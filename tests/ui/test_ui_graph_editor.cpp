// The graph editor: its view transform and curve sampling checked against analytic values and
// anim::evaluateCurve, then the widget driven with QTest mouse and key events at pixels the view
// transform gives. Every edit is checked in the document, as one undo step, and after undo.
#include "ui_test_util.h"

#include <fourveo/ui/channel_style.h>
#include <fourveo/ui/graph_editor.h>
#include <fourveo/ui/graph_editor_sampling.h>
#include <fourveo/ui/graph_editor_view.h>

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/keying.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/selection_model.h>

#include <fourveo/anim/curve.h>

#include <QAction>
#include <QDoubleSpinBox>
#include <QFontMetrics>
#include <QLineEdit>
#include <QListWidget>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStyle>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <fstream>

#include <cmath>
#include <vector>

using namespace fourveo;
using anim::InfinityType;
using anim::TangentType;
using doc::Channel;
using doc::KeyRef;
using doc::NodeId;

namespace {

// Group A keyed on Tx (0 at 1, 5 at 10, 2 at 20) and Ty (1 at 5, 3 at 15); group B keyed on
// Tz; A selected; the editor shown at a known size and framed on all its curves.
struct Fixture {
    doc::Scene scene;
    doc::SelectionModel selection{scene};
    NodeId a = doc::kNoNode;
    NodeId b = doc::kNoNode;
    std::unique_ptr<ui::GraphEditor> editor;

    Fixture() {
        scene.setShapeSource(&doc::test::shapeSource());
        a = addGroup("A");
        b = addGroup("B");
        push(new doc::SetKeysCommand(scene, {{a, Channel::Tx, 1.0, 0.0},
                                             {a, Channel::Tx, 10.0, 5.0},
                                             {a, Channel::Tx, 20.0, 2.0},
                                             {a, Channel::Ty, 5.0, 1.0},
                                             {a, Channel::Ty, 15.0, 3.0},
                                             {b, Channel::Tz, 8.0, 4.0}}));
        selection.setSelection({a});
        editor = std::make_unique<ui::GraphEditor>(scene, selection);
        editor->resize(900, 500);
        editor->show();
        if (!QTest::qWaitForWindowExposed(editor.get()))
            qFatal("fixture: the graph editor was not exposed");
        editor->frameAll();
    }
    NodeId addGroup(const char *name) {
        auto *command = new doc::AddNodeCommand(scene, doc::NodeType::Group, name);
        const NodeId id = command->nodeId();
        push(command);
        return id;
    }
    void push(doc::SceneCommand *command) {
        std::string error;
        if (!scene.push(command, &error))
            qFatal("fixture: %s", error.c_str());
    }
    const anim::Curve &curve(Channel channel, NodeId node = doc::kNoNode) const {
        const anim::Curve *c = scene.node(node == doc::kNoNode ? a : node)->curve(channel);
        if (!c)
            qFatal("fixture: no curve");
        return *c;
    }
    const anim::Key &key(Channel channel, double frame) const {
        const anim::Curve &c = curve(channel);
        const auto index = c.findKey(frame);
        if (!index)
            qFatal("fixture: no key at %g", frame);
        return c.key(*index);
    }
    bool hasKey(Channel channel, double frame) const {
        const anim::Curve *c = scene.node(a)->curve(channel);
        return c && c->findKey(frame).has_value();
    }
    QWidget *canvas() const { return editor->canvas(); }
    /// The pixel of a graph point, as the user would aim at it.
    QPoint pixel(double frame, double value) const {
        return editor->view().toPixel(frame, value).toPoint();
    }
    int steps() const { return scene.undoStack()->count(); }
    void undo() { scene.undoStack()->undo(); }
    void drag(QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
        QTest::mousePress(canvas(), Qt::LeftButton, modifiers, from);
        QTest::mouseMove(canvas(), (from + to) / 2);
        QTest::mouseMove(canvas(), to);
        QTest::mouseRelease(canvas(), Qt::LeftButton, modifiers, to);
    }
    QListWidgetItem *item(const QString &label) const {
        const auto items = editor->channelList()->findItems(label, Qt::MatchExactly);
        return items.size() == 1 ? items.front() : nullptr;
    }
};

ui::GraphView testView() {
    ui::GraphView view;
    view.pixels = QRectF(10.0, 20.0, 400.0, 200.0);
    view.frameMin = 0.0;
    view.frameMax = 100.0;
    view.valueMin = -5.0;
    view.valueMax = 5.0;
    return view;
}

bool near(double a, double b, double tolerance = 1e-9) {
    return std::abs(a - b) <= tolerance;
}

} // namespace

class TestGraphEditor : public QObject {
    Q_OBJECT
private slots:
    void theCurveListShowsWholeNames();
    void openingAnotherSceneFramesItsRange();
    void pickingCurvesInTheListShowsOnlyThose();
    void theGridsNumbersNeverLieOverOneAnother();
    void viewMapsFramesAndValuesToPixelsAndBack();
    void zoomAboutAPointKeepsThatPointUnderIt();
    void panMovesTheGraphWithTheMouse();
    void framingFitsTheRectangleInsideTheMargins();
    void normalisingMapsTheKeyRangeToMinusOneOne();
    void sampledPointsAreTheCurvesValuesAndInfinityIsFlagged();
    void channelListShowsTheSelectedNodesAnimatedChannels();
    void channelListFollowsRenamesAndNewCurves();
    void framingAllFitsEveryShownKey();
    void fFramesTheSelectedKeys();
    void wheelAndAltRightDragZoomAboutTheCursorAndMiddleDragPans();
    void clickSelectsAKeyAndShiftClickAdds();
    void draggingAKeyMovesItToTheWholeFrameInOneUndoStep();
    void draggingAKeyInTheNormalisedViewScalesTheValueByTheCurveRange();
    void boxSelectionSelectsExactlyTheKeysInsideShiftAddsCtrlRemoves();
    void draggingATangentHandleSetsThatTangentInOneUndoStep();
    void tangentActionsSetTheSelectedKeysTangentsInOneStep();
    void postInfinityCycleRepeatsTheCurveAfterTheLastKey();
    void preInfinityLinearContinuesBeforeTheFirstKey();
    void weightedActionMakesTheSelectedCurvesWeighted();
    void deleteRemovesTheSelectedKeysInOneStep();
    void uncheckingAChannelHidesItsCurve();
    void actionsNeedSelectedKeys();
    void curvesArePaintedInTheirColoursWithDashedInfinity();
    void aKeyDraggedOntoAnotherStopsAndSaysSoOnce();
    void canvasKeysWinOverWindowShortcuts();
    void weightedHandlesAreTheControlPointsAndDragToTheMouse();
    void flagKeysMoveInWholeValues();
    void deletingTheSelectedNodeEmptiesTheEditor();
    void keyFieldsShowAndSetTheSharedFrameAndValue();
    void aKeyUnderItsOwnShortWeightedHandleIsStillDragged();
    void shiftDragKeepsKeysOnTheirValuesAndSnapOffKeepsFractionalFrames();
};

void TestGraphEditor::viewMapsFramesAndValuesToPixelsAndBack() {
    const ui::GraphView view = testView();
    // Frame 0 at the left edge, value −5 at the bottom, 4 pixels a frame, 20 pixels a value.
    QCOMPARE(view.toPixel(0.0, -5.0), QPointF(10.0, 220.0));
    QCOMPARE(view.toPixel(100.0, 5.0), QPointF(410.0, 20.0));
    QCOMPARE(view.toPixel(25.0, 0.0), QPointF(110.0, 120.0));
    for (const QPointF graph : {QPointF(-3.25, 7.5), QPointF(42.0, -1.125), QPointF(1e3, 0.0)}) {
        const QPointF back = view.toGraph(view.toPixel(graph.x(), graph.y()));
        QVERIFY(near(back.x(), graph.x()));
        QVERIFY(near(back.y(), graph.y()));
    }
}

void TestGraphEditor::zoomAboutAPointKeepsThatPointUnderIt() {
    ui::GraphView view = testView();
    const QPointF cursor(137.0, 61.0);
    const QPointF fixed = view.toGraph(cursor);
    view.zoomAbout(cursor, 2.0, 4.0);
    QVERIFY(near(view.frameMax - view.frameMin, 50.0));
    QVERIFY(near(view.valueMax - view.valueMin, 2.5));
    const QPointF after = view.toPixel(fixed.x(), fixed.y());
    QVERIFY(near(after.x(), cursor.x()));
    QVERIFY(near(after.y(), cursor.y()));
    // Bad factors leave the view alone.
    const ui::GraphView before = view;
    view.zoomAbout(cursor, 0.0, std::nan(""));
    QCOMPARE(view.frameMin, before.frameMin);
    QCOMPARE(view.valueMax, before.valueMax);
}

void TestGraphEditor::panMovesTheGraphWithTheMouse() {
    ui::GraphView view = testView();
    const QPointF grabbed = view.toGraph(QPointF(200.0, 100.0));
    view.pan(QPointF(40.0, -20.0));
    // The graph point under the mouse moved with it.
    const QPointF now = view.toPixel(grabbed.x(), grabbed.y());
    QVERIFY(near(now.x(), 240.0));
    QVERIFY(near(now.y(), 80.0));
    QVERIFY(near(view.frameMin, -10.0)); // 40 px at 4 px a frame
}

void TestGraphEditor::framingFitsTheRectangleInsideTheMargins() {
    ui::GraphView view = testView();
    view.frameRect(QRectF(QPointF(10.0, -2.0), QPointF(30.0, 6.0)), 20.0);
    QVERIFY(near(view.frameToPixel(10.0), 30.0));  // left + margin
    QVERIFY(near(view.frameToPixel(30.0), 390.0)); // right − margin
    QVERIFY(near(view.valueToPixel(6.0), 40.0));   // top + margin
    QVERIFY(near(view.valueToPixel(-2.0), 200.0)); // bottom − margin
    // A single point is padded by one unit each way and lands in the middle.
    view.frameRect(QRectF(QPointF(7.0, 3.0), QPointF(7.0, 3.0)), 20.0);
    QVERIFY(near(view.frameToPixel(7.0), 210.0));
    QVERIFY(near(view.valueToPixel(3.0), 120.0));
    QVERIFY(near(view.frameToPixel(8.0), 390.0));
}

void TestGraphEditor::normalisingMapsTheKeyRangeToMinusOneOne() {
    anim::Curve curve;
    curve.setKey(1.0, -4.0);
    curve.setKey(5.0, 8.0);
    curve.setKey(9.0, 2.0);
    const ui::ValueMapping m = ui::ValueMapping::normalising(curve);
    QVERIFY(near(m.toDisplay(-4.0), -1.0));
    QVERIFY(near(m.toDisplay(8.0), 1.0));
    QVERIFY(near(m.toDisplay(2.0), 0.0));
    QVERIFY(near(m.fromDisplay(0.5), 5.0));
    anim::Curve flat;
    flat.setKey(1.0, 3.0);
    flat.setKey(4.0, 3.0);
    const ui::ValueMapping f = ui::ValueMapping::normalising(flat);
    QVERIFY(near(f.toDisplay(3.0), 0.0));
    QVERIFY(near(f.scale, 1.0));
}

void TestGraphEditor::sampledPointsAreTheCurvesValuesAndInfinityIsFlagged() {
    anim::Curve curve;
    curve.setKey(10.0, 0.0);
    curve.setKey(20.0, 4.0, TangentType::Stepped, TangentType::Stepped);
    curve.setKey(30.0, 1.0);
    curve.setPostInfinity(InfinityType::Cycle);
    const auto parts = ui::sampleCurve(curve, 0.0, 50.0, 0.5);
    QCOMPARE(parts.size(), std::size_t(3));
    QVERIFY(parts[0].infinity);
    QVERIFY(!parts[1].infinity);
    QVERIFY(parts[2].infinity);
    QCOMPARE(parts[0].points.front().x(), 0.0);
    QCOMPARE(parts[0].points.back().x(), 10.0);
    QCOMPARE(parts[1].points.front().x(), 10.0);
    QCOMPARE(parts[1].points.back().x(), 30.0);
    QCOMPARE(parts[2].points.back().x(), 50.0);
    bool keyFramesSampled = false;
    for (const auto &part : parts) {
        for (std::size_t i = 0; i < part.points.size(); ++i) {
            const QPointF p = part.points[i];
            QCOMPARE(p.y(), anim::evaluateCurve(curve, p.x()));
            if (i > 0)
                QVERIFY(p.x() > part.points[i - 1].x());
            keyFramesSampled = keyFramesSampled || p.x() == 20.0;
        }
    }
    QVERIFY(keyFramesSampled);
    // The stepped span holds 4 up to just before 30, then jumps: both ends are sampled.
    bool heldBeforeJump = false;
    for (const QPointF p : parts[1].points)
        heldBeforeJump = heldBeforeJump || (p.x() > 29.99 && p.x() < 30.0 && p.y() == 4.0);
    QVERIFY(heldBeforeJump);
    QVERIFY(ui::sampleCurve(curve, 5.0, 5.0, 1.0).empty());
    QVERIFY(ui::sampleCurve(anim::Curve(), 0.0, 10.0, 1.0).empty());
    QVERIFY(ui::sampleCurve(curve, 0.0, std::nan(""), 1.0).empty());
}

void TestGraphEditor::channelListShowsTheSelectedNodesAnimatedChannels() {
    Fixture f;
    QListWidget *list = f.editor->channelList();
    QCOMPARE(list->count(), 2);
    QCOMPARE(list->item(0)->text(), QStringLiteral("A.") + ui::channelLabel(Channel::Tx));
    QCOMPARE(list->item(1)->text(), QStringLiteral("A.") + ui::channelLabel(Channel::Ty));
    QCOMPARE(list->item(0)->foreground().color(), ui::channelColor(Channel::Tx));
    QCOMPARE(list->item(1)->checkState(), Qt::Checked);
    QCOMPARE(f.editor->shownCurves().size(), std::size_t(2));

    f.selection.setSelection({f.b, f.a});
    QCOMPARE(list->count(), 3);
    QCOMPARE(list->item(0)->text(), QStringLiteral("B.") + ui::channelLabel(Channel::Tz));
    f.selection.clear();
    QCOMPARE(list->count(), 0);
    QVERIFY(f.editor->shownCurves().empty());
}

void TestGraphEditor::channelListFollowsRenamesAndNewCurves() {
    Fixture f;
    f.push(new doc::RenameNodeCommand(f.scene, f.a, "Arm"));
    QVERIFY(f.item(QStringLiteral("Arm.") + ui::channelLabel(Channel::Tx)));
    f.push(new doc::SetKeysCommand(f.scene, {{f.a, Channel::Rxw, 3.0, 45.0}}));
    QVERIFY(f.item(QStringLiteral("Arm.") + ui::channelLabel(Channel::Rxw)));
    QCOMPARE(f.editor->channelList()->count(), 3);
    f.undo();
    QCOMPARE(f.editor->channelList()->count(), 2);
}

void TestGraphEditor::framingAllFitsEveryShownKey() {
    Fixture f;
    const ui::GraphView &view = f.editor->view();
    const QRect area = f.canvas()->rect();
    // Keys span frames 1..20 and values 0..5: the extreme keys sit inside the canvas.
    for (const QPointF key : {QPointF(1.0, 0.0), QPointF(20.0, 2.0), QPointF(10.0, 5.0)})
        QVERIFY(area.contains(view.toPixel(key.x(), key.y()).toPoint()));
    QVERIFY(near(view.frameToPixel(1.0), 30.0));
    QVERIFY(near(view.frameToPixel(20.0), area.width() - 30.0));
    QVERIFY(near(view.valueToPixel(5.0), 30.0));
    QVERIFY(near(view.valueToPixel(0.0), area.height() - 30.0));
}

void TestGraphEditor::fFramesTheSelectedKeys() {
    Fixture f;
    f.editor->setSelectedKeys({{f.a, Channel::Ty, 5.0}, {f.a, Channel::Ty, 15.0}});
    QTest::keyClick(f.canvas(), Qt::Key_F);
    const ui::GraphView &view = f.editor->view();
    QVERIFY(near(view.frameToPixel(5.0), 30.0));
    QVERIFY(near(view.frameToPixel(15.0), f.canvas()->width() - 30.0));
    QVERIFY(near(view.valueToPixel(3.0), 30.0));
    QVERIFY(near(view.valueToPixel(1.0), f.canvas()->height() - 30.0));
    QTest::keyClick(f.canvas(), Qt::Key_A);
    QVERIFY(near(view.frameToPixel(1.0), 30.0));
    QVERIFY(near(view.frameToPixel(20.0), f.canvas()->width() - 30.0));
}

void TestGraphEditor::wheelAndAltRightDragZoomAboutTheCursorAndMiddleDragPans() {
    Fixture f;
    const ui::GraphView &view = f.editor->view();
    const QPoint cursor(200, 150);
    const QPointF fixed = view.toGraph(cursor);
    const double span = view.frameMax - view.frameMin;
    QWheelEvent wheel(cursor, f.canvas()->mapToGlobal(cursor), QPoint(), QPoint(0, 120),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(f.canvas(), &wheel);
    QVERIFY(near(view.frameMax - view.frameMin, span / 1.2));
    QVERIFY(near(view.toPixel(fixed.x(), fixed.y()).x(), cursor.x(), 1e-6));
    QVERIFY(near(view.toPixel(fixed.x(), fixed.y()).y(), cursor.y(), 1e-6));

    const QPointF grabbed = view.toGraph(QPointF(300, 200));
    QTest::mousePress(f.canvas(), Qt::MiddleButton, Qt::AltModifier, QPoint(300, 200));
    QTest::mouseMove(f.canvas(), QPoint(330, 180));
    QTest::mouseMove(f.canvas(), QPoint(350, 170));
    QTest::mouseRelease(f.canvas(), Qt::MiddleButton, Qt::AltModifier, QPoint(350, 170));
    QVERIFY(near(view.toPixel(grabbed.x(), grabbed.y()).x(), 350.0, 1e-6));
    QVERIFY(near(view.toPixel(grabbed.x(), grabbed.y()).y(), 170.0, 1e-6));

    // Alt+right drag: right zooms the frames in, up the values, about the press point.
    const QPoint press(250, 250);
    const QPointF under = view.toGraph(press);
    const double frames = view.frameMax - view.frameMin;
    const double values = view.valueMax - view.valueMin;
    QTest::mousePress(f.canvas(), Qt::RightButton, Qt::AltModifier, press);
    QTest::mouseMove(f.canvas(), press + QPoint(50, 0));
    QTest::mouseMove(f.canvas(), press + QPoint(100, -100));
    QTest::mouseRelease(f.canvas(), Qt::RightButton, Qt::AltModifier, press + QPoint(100, -100));
    QVERIFY(near(view.frameMax - view.frameMin, frames / std::exp(1.0), 1e-6));
    QVERIFY(near(view.valueMax - view.valueMin, values / std::exp(1.0), 1e-6));
    QVERIFY(near(view.toPixel(under.x(), under.y()).x(), press.x(), 1e-6));
    QVERIFY(near(view.toPixel(under.x(), under.y()).y(), press.y(), 1e-6));
    QCOMPARE(f.steps(), 3); // the view is no undo step
}

void TestGraphEditor::clickSelectsAKeyAndShiftClickAdds() {
    Fixture f;
    QSignalSpy changed(f.editor.get(), &ui::GraphEditor::selectedKeysChanged);
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::NoModifier, f.pixel(10.0, 5.0));
    QCOMPARE(f.editor->selectedKeys(), (std::vector<KeyRef>{{f.a, Channel::Tx, 10.0}}));
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::ShiftModifier, f.pixel(15.0, 3.0));
    QCOMPARE(f.editor->selectedKeys(),
             (std::vector<KeyRef>{{f.a, Channel::Tx, 10.0}, {f.a, Channel::Ty, 15.0}}));
    // A plain click on another key selects only that one; on empty space, none.
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::NoModifier, f.pixel(1.0, 0.0));
    QCOMPARE(f.editor->selectedKeys(), (std::vector<KeyRef>{{f.a, Channel::Tx, 1.0}}));
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::NoModifier, f.pixel(15.0, 0.5));
    QVERIFY(f.editor->selectedKeys().empty());
    QCOMPARE(changed.count(), 4);
    QCOMPARE(f.steps(), 3); // selecting keys is no undo step
}

void TestGraphEditor::draggingAKeyMovesItToTheWholeFrameInOneUndoStep() {
    Fixture f;
    const ui::GraphView &view = f.editor->view();
    const int before = f.steps();
    const int dx = int(std::lround(3.0 / view.framesPerPixel())); // three frames later
    const int dy = -40;                                           // up
    const QPoint from = f.pixel(10.0, 5.0);
    f.drag(from, from + QPoint(dx, dy));
    const double value = 5.0 + 40.0 * view.valuesPerPixel();
    QVERIFY(!f.hasKey(Channel::Tx, 10.0));
    QVERIFY(near(f.key(Channel::Tx, 13.0).value, value));
    QCOMPARE(f.curve(Channel::Tx).size(), std::size_t(3));
    QCOMPARE(f.steps(), before + 1);
    // The moved key stays selected, at its new frame.
    QCOMPARE(f.editor->selectedKeys(), (std::vector<KeyRef>{{f.a, Channel::Tx, 13.0}}));
    f.undo();
    QCOMPARE(f.key(Channel::Tx, 10.0).value, 5.0);
    QVERIFY(!f.hasKey(Channel::Tx, 13.0));
    QCOMPARE(f.steps(), before + 1);
    QCOMPARE(f.scene.undoStack()->index(), before);
    // The selection follows the key back and forth.
    QCOMPARE(f.editor->selectedKeys(), (std::vector<KeyRef>{{f.a, Channel::Tx, 10.0}}));
    f.scene.undoStack()->redo();
    QVERIFY(near(f.key(Channel::Tx, 13.0).value, value));
    QCOMPARE(f.editor->selectedKeys(), (std::vector<KeyRef>{{f.a, Channel::Tx, 13.0}}));
}

void TestGraphEditor::draggingAKeyInTheNormalisedViewScalesTheValueByTheCurveRange() {
    Fixture f;
    f.editor->setNormalised(true);
    QVERIFY(f.editor->normaliseAction()->isChecked());
    // Tx's keys 0..5 and Ty's 1..3 both show as −1..1, and the view frames −1..1.
    const ui::GraphView &view = f.editor->view();
    QVERIFY(near(view.valueToPixel(1.0), 30.0));
    QVERIFY(near(view.valueToPixel(-1.0), f.canvas()->height() - 30.0));
    const QPoint from = f.pixel(10.0, 1.0);
    f.drag(from, from + QPoint(0, -20));
    const double value = 5.0 + 20.0 * view.valuesPerPixel() * 2.5; // half range 2.5
    QVERIFY(near(f.key(Channel::Tx, 10.0).value, value, 1e-9));
    QCOMPARE(f.steps(), 4);

    // Keys of two curves dragged together each move by their own curve's scale, so both follow
    // the mouse on screen: Tx (half range 2.5, now a little more) and Ty (half range 1).
    f.undo();
    f.editor->setSelectedKeys({{f.a, Channel::Tx, 10.0}, {f.a, Channel::Ty, 15.0}});
    QCOMPARE(f.editor->selectedKeys().size(), std::size_t(2));
    f.drag(from, from + QPoint(0, -20));
    const double display = 20.0 * view.valuesPerPixel();
    QVERIFY(near(f.key(Channel::Tx, 10.0).value, 5.0 + display * 2.5, 1e-9));
    QVERIFY(near(f.key(Channel::Ty, 15.0).value, 3.0 + display * 1.0, 1e-9));
    QCOMPARE(f.steps(), 4);
}

void TestGraphEditor::boxSelectionSelectsExactlyTheKeysInsideShiftAddsCtrlRemoves() {
    Fixture f;
    const int before = f.steps();
    // Frames 9..21, values 1.5..5.5: Tx at 10 and 20 and Ty at 15, not Tx at 1 nor Ty at 5.
    f.drag(f.pixel(9.0, 5.5), f.pixel(21.0, 1.5));
    std::vector<KeyRef> expected{
        {f.a, Channel::Tx, 10.0}, {f.a, Channel::Tx, 20.0}, {f.a, Channel::Ty, 15.0}};
    QCOMPARE(f.editor->selectedKeys(), expected);
    // Shift adds a second box: around Tx at 1 only.
    f.drag(f.pixel(0.0, 0.5), f.pixel(2.0, -0.5), Qt::ShiftModifier);
    expected.push_back({f.a, Channel::Tx, 1.0});
    QCOMPARE(f.editor->selectedKeys(), expected);
    // Ctrl takes keys out: a box around Tx at 20, then a click on Tx at 1.
    f.drag(f.pixel(19.0, 2.5), f.pixel(21.0, 1.5), Qt::ControlModifier);
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::ControlModifier, f.pixel(1.0, 0.0));
    expected = {{f.a, Channel::Tx, 10.0}, {f.a, Channel::Ty, 15.0}};
    QCOMPARE(f.editor->selectedKeys(), expected);
    // A box around nothing clears the selection.
    f.drag(f.pixel(2.0, 4.5), f.pixel(4.0, 3.5));
    QVERIFY(f.editor->selectedKeys().empty());
    QCOMPARE(f.steps(), before);
}

void TestGraphEditor::draggingATangentHandleSetsThatTangentInOneUndoStep() {
    Fixture f;
    const ui::GraphView &view = f.editor->view();
    // Tx at 10 is a peak: its clamped auto tangents are flat, the out vector (10, 0).
    const anim::Key original = f.key(Channel::Tx, 10.0);
    QCOMPARE(original.out.y, 0.0);
    QCOMPARE(original.out.x, 10.0);
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::NoModifier, f.pixel(10.0, 5.0));
    const int before = f.steps();
    // The non-weighted out handle is drawn 40 pixels right of the key; drag it 40 pixels up.
    const QPoint handle = f.pixel(10.0, 5.0) + QPoint(40, 0);
    f.drag(handle, handle + QPoint(0, -40));
    const QPointF key = view.toPixel(10.0, 5.0);
    const QPointF to = view.toGraph(QPointF(handle + QPoint(0, -40)));
    const double slope = (to.y() - 5.0) / (to.x() - 10.0);
    const anim::Key &changed = f.key(Channel::Tx, 10.0);
    QCOMPARE(changed.out.type, TangentType::Fixed);
    QVERIFY(near(changed.out.x, 10.0));
    QVERIFY(near(changed.out.y, slope * 10.0, 1e-9));
    QVERIFY(slope > 0.0);
    // Unified (Maya's default): the in handle turns with it, keeping the curve smooth.
    QCOMPARE(changed.in.type, TangentType::Fixed);
    QVERIFY(near(changed.in.y / changed.in.x, slope, 1e-9));
    QVERIFY(near(std::hypot(changed.in.x, changed.in.y), std::hypot(original.in.x, 0.0), 1e-9));
    QCOMPARE(f.steps(), before + 1);
    Q_UNUSED(key);
    f.undo();
    QCOMPARE(f.key(Channel::Tx, 10.0).out.type, TangentType::Auto);
    QCOMPARE(f.key(Channel::Tx, 10.0).out.y, 0.0);
    QCOMPARE(f.key(Channel::Tx, 10.0).in.type, TangentType::Auto);

    // Broken, the same drag sets the dragged side only.
    f.editor->breakTangentsAction()->trigger();
    QVERIFY(f.key(Channel::Tx, 10.0).broken);
    f.drag(handle, handle + QPoint(0, -40));
    QCOMPARE(f.key(Channel::Tx, 10.0).out.type, TangentType::Fixed);
    QVERIFY(near(f.key(Channel::Tx, 10.0).out.y, slope * 10.0, 1e-9));
    QCOMPARE(f.key(Channel::Tx, 10.0).in.type, TangentType::Auto);
    QCOMPARE(f.key(Channel::Tx, 10.0).in.y, 0.0);

    // Unify turns both to the mean direction: equal slopes, each handle keeps its length.
    const int beforeUnify = f.steps();
    const anim::Key kinked = f.key(Channel::Tx, 10.0);
    f.editor->unifyTangentsAction()->trigger();
    QCOMPARE(f.steps(), beforeUnify + 1);
    const anim::Key &unified = f.key(Channel::Tx, 10.0);
    QVERIFY(!unified.broken);
    const double mean =
        0.5 * (std::atan2(kinked.in.y, kinked.in.x) + std::atan2(kinked.out.y, kinked.out.x));
    QVERIFY(near(unified.in.y / unified.in.x, std::tan(mean), 1e-9));
    QVERIFY(near(unified.out.y / unified.out.x, std::tan(mean), 1e-9));
    QVERIFY(near(std::hypot(unified.out.x, unified.out.y), std::hypot(kinked.out.x, kinked.out.y),
                 1e-9));
    f.undo();
    QVERIFY(f.key(Channel::Tx, 10.0).broken);
}

void TestGraphEditor::tangentActionsSetTheSelectedKeysTangentsInOneStep() {
    Fixture f;
    f.editor->setSelectedKeys({{f.a, Channel::Tx, 1.0}, {f.a, Channel::Tx, 10.0}});
    const int before = f.steps();
    f.editor->tangentAction(TangentType::Linear)->trigger();
    QCOMPARE(f.steps(), before + 1);
    for (const double frame : {1.0, 10.0}) {
        QCOMPARE(f.key(Channel::Tx, frame).in.type, TangentType::Linear);
        QCOMPARE(f.key(Channel::Tx, frame).out.type, TangentType::Linear);
    }
    QCOMPARE(f.key(Channel::Tx, 20.0).in.type, TangentType::Auto);
    // The span from 0 at 1 to 5 at 10 is now a straight line.
    QVERIFY(near(anim::evaluateCurve(f.curve(Channel::Tx), 5.5), 2.5));

    f.editor->setSelectedKeys({{f.a, Channel::Tx, 10.0}});
    f.editor->tangentAction(TangentType::Stepped)->trigger();
    QCOMPARE(f.steps(), before + 2);
    QCOMPARE(f.key(Channel::Tx, 10.0).out.type, TangentType::Stepped);
    QCOMPARE(f.key(Channel::Tx, 10.0).in.type, TangentType::Linear); // stepping is the out side
    QCOMPARE(anim::evaluateCurve(f.curve(Channel::Tx), 15.0), 5.0);  // holds until 20

    f.undo();
    QCOMPARE(f.key(Channel::Tx, 10.0).out.type, TangentType::Linear);
    f.undo();
    QCOMPARE(f.key(Channel::Tx, 1.0).out.type, TangentType::Auto);
    QCOMPARE(f.key(Channel::Tx, 10.0).in.type, TangentType::Auto);
}

void TestGraphEditor::postInfinityCycleRepeatsTheCurveAfterTheLastKey() {
    Fixture f;
    QCOMPARE(anim::evaluateCurve(f.curve(Channel::Tx), 29.0), 2.0); // constant
    f.editor->setSelectedKeys({{f.a, Channel::Tx, 20.0}});
    const int before = f.steps();
    f.editor->postInfinityAction(InfinityType::Cycle)->trigger();
    QCOMPARE(f.steps(), before + 1);
    QCOMPARE(f.curve(Channel::Tx).postInfinity(), InfinityType::Cycle);
    QCOMPARE(f.curve(Channel::Tx).preInfinity(), InfinityType::Constant);
    // The keyed range is 19 frames: 29 repeats frame 10.
    QVERIFY(near(anim::evaluateCurve(f.curve(Channel::Tx), 29.0), 5.0));
    QCOMPARE(f.curve(Channel::Ty).postInfinity(), InfinityType::Constant); // not selected
    f.undo();
    QCOMPARE(f.curve(Channel::Tx).postInfinity(), InfinityType::Constant);
    QCOMPARE(anim::evaluateCurve(f.curve(Channel::Tx), 29.0), 2.0);
}

void TestGraphEditor::preInfinityLinearContinuesBeforeTheFirstKey() {
    Fixture f;
    f.editor->setSelectedKeys({{f.a, Channel::Ty, 5.0}});
    f.editor->tangentAction(TangentType::Linear)->trigger();
    f.editor->preInfinityAction(InfinityType::Linear)->trigger();
    QCOMPARE(f.steps(), 5);
    QCOMPARE(f.curve(Channel::Ty).preInfinity(), InfinityType::Linear);
    // Ty runs 1 at 5 to 3 at 15 with linear tangents: 0.2 a frame, so 0 at frame 0.
    QVERIFY(near(anim::evaluateCurve(f.curve(Channel::Ty), 0.0), 0.0, 1e-9));
}

void TestGraphEditor::weightedActionMakesTheSelectedCurvesWeighted() {
    Fixture f;
    f.editor->setSelectedKeys({{f.a, Channel::Ty, 5.0}});
    QVERIFY(!f.editor->weightedAction()->isChecked());
    f.editor->weightedAction()->trigger();
    QVERIFY(f.curve(Channel::Ty).isWeighted());
    QVERIFY(!f.curve(Channel::Tx).isWeighted());
    QVERIFY(f.editor->weightedAction()->isChecked());
    QCOMPARE(f.steps(), 4);
    f.undo();
    QVERIFY(!f.curve(Channel::Ty).isWeighted());
    QVERIFY(!f.editor->weightedAction()->isChecked());
}

void TestGraphEditor::deleteRemovesTheSelectedKeysInOneStep() {
    Fixture f;
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::NoModifier, f.pixel(10.0, 5.0));
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::ShiftModifier, f.pixel(5.0, 1.0));
    const int before = f.steps();
    QTest::keyClick(f.canvas(), Qt::Key_Delete);
    QCOMPARE(f.steps(), before + 1);
    QVERIFY(!f.hasKey(Channel::Tx, 10.0));
    QVERIFY(!f.hasKey(Channel::Ty, 5.0));
    QCOMPARE(f.curve(Channel::Tx).size(), std::size_t(2));
    QCOMPARE(f.curve(Channel::Ty).size(), std::size_t(1));
    QVERIFY(f.editor->selectedKeys().empty());
    f.undo();
    QCOMPARE(f.key(Channel::Tx, 10.0).value, 5.0);
    QCOMPARE(f.key(Channel::Ty, 5.0).value, 1.0);
}

void TestGraphEditor::uncheckingAChannelHidesItsCurve() {
    Fixture f;
    QListWidget *list = f.editor->channelList();
    const QModelIndex ty = list->model()->index(1, 0);
    QVERIFY(list->model()->setData(ty, Qt::Unchecked, Qt::CheckStateRole));
    QVERIFY(!f.editor->isShown({f.a, Channel::Ty}));
    QVERIFY(f.editor->isShown({f.a, Channel::Tx}));
    QCOMPARE(f.editor->shownCurves(), (std::vector<doc::ChannelRef>{{f.a, Channel::Tx}}));
    // Its keys can no longer be picked, nor boxed.
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::NoModifier, f.pixel(15.0, 3.0));
    QVERIFY(f.editor->selectedKeys().empty());
    f.drag(f.pixel(0.0, 5.5), f.pixel(21.0, -0.5));
    QCOMPARE(f.editor->selectedKeys().size(), std::size_t(3));
    for (const KeyRef &key : f.editor->selectedKeys())
        QCOMPARE(key.channel, Channel::Tx);
    // Checking it again brings it back; the choice survives a selection round trip.
    QVERIFY(list->model()->setData(ty, Qt::Checked, Qt::CheckStateRole));
    QVERIFY(f.editor->isShown({f.a, Channel::Ty}));
    QVERIFY(list->model()->setData(ty, Qt::Unchecked, Qt::CheckStateRole));
    f.selection.clear();
    f.selection.setSelection({f.a});
    QCOMPARE(f.editor->channelList()->item(1)->checkState(), Qt::Unchecked);
    QCOMPARE(f.steps(), 3);
}

void TestGraphEditor::actionsNeedSelectedKeys() {
    Fixture f;
    QVERIFY(!f.editor->tangentAction(TangentType::Flat)->isEnabled());
    QVERIFY(!f.editor->postInfinityAction(InfinityType::Oscillate)->isEnabled());
    QVERIFY(!f.editor->deleteKeysAction()->isEnabled());
    f.editor->setSelectedKeys({{f.a, Channel::Tx, 20.0}});
    QVERIFY(f.editor->tangentAction(TangentType::Flat)->isEnabled());
    QVERIFY(f.editor->deleteKeysAction()->isEnabled());
    // Keys that do not exist are not selected.
    f.editor->setSelectedKeys({{f.a, Channel::Tx, 21.0}});
    QVERIFY(f.editor->selectedKeys().empty());
}

namespace {
/// The channel red of Tx (230, 70, 70) or the current-frame line, even blended half with the
/// grey background; the grey grid and Ty's green never pass.
bool isRed(QRgb pixel) {
    return qRed(pixel) - qGreen(pixel) > 60;
}
bool redNear(const QImage &image, int x, double y) {
    for (int dy = -2; dy <= 2; ++dy) {
        const int row = int(std::lround(y)) + dy;
        if (row >= 0 && row < image.height() && isRed(image.pixel(x, row)))
            return true;
    }
    return false;
}
} // namespace

void TestGraphEditor::curvesArePaintedInTheirColoursWithDashedInfinity() {
    Fixture f;
    const ui::GraphView &view = f.editor->view();
    const anim::Curve &tx = f.curve(Channel::Tx);
    QImage image = f.canvas()->grab().toImage();
    QCOMPARE(image.width(), f.canvas()->width()); // one image pixel per widget pixel
    // Between its keys, Tx is a solid red line through its values.
    const int from = int(std::ceil(view.frameToPixel(11.0)));
    const int to = int(std::floor(view.frameToPixel(19.0)));
    for (int x = from; x <= to; ++x) {
        const double frame = view.pixelToFrame(x + 0.5);
        QVERIFY2(redNear(image, x, view.valueToPixel(anim::evaluateCurve(tx, frame)) - 0.5),
                 qPrintable(QStringLiteral("no curve at column %1").arg(x)));
    }
    // After its last key (constant infinity at 2) it is dashed: drawn and gap columns alternate.
    int drawn = 0, gaps = 0;
    const double y = view.valueToPixel(2.0) - 0.5;
    for (int x = int(view.frameToPixel(20.0)) + 6; x < image.width() - 1; ++x)
        (redNear(image, x, y) ? drawn : gaps) += 1;
    QVERIFY(drawn > 0);
    QVERIFY(gaps > 0);
    // The current frame is a red vertical line, and follows the scene's frame.
    const int x12 = int(view.frameToPixel(12.0));
    const int row = int(view.valueToPixel(0.5));
    QVERIFY(!isRed(image.pixel(x12, row)));
    f.scene.setCurrentFrame(12.0);
    image = f.canvas()->grab().toImage();
    QVERIFY(isRed(image.pixel(x12, row)) || isRed(image.pixel(x12 + 1, row)));
}

void TestGraphEditor::aKeyDraggedOntoAnotherStopsAndSaysSoOnce() {
    Fixture f;
    QSignalSpy refused(f.editor.get(), &ui::GraphEditor::editRefused);
    // Tx at 10 dragged to frame 20 through 15: it stops at 15, next to Tx's key at 20.
    f.drag(f.pixel(10.0, 5.0), f.pixel(20.0, 5.0));
    QVERIFY(f.hasKey(Channel::Tx, 15.0));
    QVERIFY(!f.hasKey(Channel::Tx, 10.0));
    QCOMPARE(f.key(Channel::Tx, 20.0).value, 2.0);
    QCOMPARE(refused.count(), 1);
    QCOMPARE(f.steps(), 4);
    f.undo();
    QVERIFY(f.hasKey(Channel::Tx, 10.0));
}

void TestGraphEditor::theCurveListShowsWholeNames() {
    Fixture f;
    auto *list = f.editor->findChild<QListWidget *>();
    QVERIFY(list);
    auto showsWholeNames = [&] {
        QApplication::processEvents();
        for (int row = 0; row < list->count(); ++row) {
            const QString text = list->item(row)->text();
            const int needed = list->fontMetrics().horizontalAdvance(text) +
                               list->style()->pixelMetric(QStyle::PM_IndicatorWidth);
            if (needed >= list->viewport()->width() ||
                list->visualItemRect(list->item(row)).width() > list->viewport()->width()) {
                qWarning("%s needs %d px of %d", qPrintable(text), needed,
                         list->viewport()->width());
                return false;
            }
        }
        // Whole, margins and all: nothing to scroll to sideways.
        return list->horizontalScrollBar()->maximum() == 0;
    };
    // Set Key on every transform channel of "hypercube" in an editor as high as the studio's at
    // 1440x900: more names than rows, so the list scrolls up and down and its scroll bar takes
    // width from the names.
    QVERIFY(f.scene.push(new doc::RenameNodeCommand(f.scene, f.a, "hypercube")));
    f.editor->resize(f.editor->width(), 260);
    QApplication::processEvents();
    QVERIFY(doc::setTransformKeys(f.scene, {f.a}, 1.0));
    QCOMPARE(list->count(), 20);
    QVERIFY(showsWholeNames());
    QVERIFY(list->verticalScrollBar()->maximum() > 0);
    // A longer name widens it again (up to a third of the editor).
    QVERIFY(f.scene.push(new doc::RenameNodeCommand(f.scene, f.a, "a_long_hypercube")));
    QVERIFY(showsWholeNames());
}

void TestGraphEditor::openingAnotherSceneFramesItsRange() {
    Fixture f;
    const std::string text =
        R"({"format": "fourveo-scene", "version": 1, "time": {"start": 1, "end": 240, "fps": 24,)"
        R"( "current": 1}, "activeCamera": null, "nodes": []})";
    QTemporaryDir dir;
    const std::string path = dir.filePath("other.fourveo").toStdString();
    {
        std::ofstream file(path);
        file << text;
    }
    std::string error;
    QVERIFY2(doc::loadScene(f.scene, path, &error), error.c_str());
    QCOMPARE(f.scene.nodeCount(), std::size_t(0));
    const ui::GraphView &view = f.editor->view();
    QVERIFY2(view.frameMin <= 1.0 && view.frameMax >= 240.0,
             qPrintable(QString("%1 to %2").arg(view.frameMin).arg(view.frameMax)));
}

void TestGraphEditor::pickingCurvesInTheListShowsOnlyThose() {
    Fixture f;
    auto *list = f.editor->findChild<QListWidget *>();
    QCOMPARE(f.editor->shownCurves().size(), std::size_t(2)); // A.tx and A.ty
    QListWidgetItem *ty = nullptr;
    for (int row = 0; row < list->count(); ++row)
        if (list->item(row)->text().endsWith("Translate Y"))
            ty = list->item(row);
    QVERIFY(ty);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(ty).center());
    QCOMPARE(f.editor->shownCurves().size(), std::size_t(1));
    QCOMPARE(f.editor->shownCurves().front().channel, Channel::Ty);
    // Its keys are the ones the canvas offers: frames 5 and 15, not x's 1, 10 and 20.
    QVERIFY(!f.editor->isShown({f.a, Channel::Tx}));
    list->clearSelection(); // nothing picked: every checked curve again
    QCOMPARE(f.editor->shownCurves().size(), std::size_t(2));
}

void TestGraphEditor::theGridsNumbersNeverLieOverOneAnother() {
    const QFontMetrics metrics(QApplication::font());
    // The view of the demo's rotate curve ("400" at the top met the frame "0") and others:
    // zoomed in and out, panned so that the grid lines fall anywhere near the corner.
    int checked = 0;
    for (const double valueMax : {1.0, 3.7, 42.0, 400.0, 1e5})
        for (const double frameMin : {-2.0, -0.4, 0.0, 3.0, 997.0})
            for (const double height : {120.0, 200.0, 480.0}) {
                ui::GraphView view;
                view.pixels = QRectF(0, 0, 1200, height);
                view.frameMin = frameMin;
                view.frameMax = frameMin + 127.0;
                view.valueMin = -0.05 * valueMax;
                view.valueMax = valueMax;
                const auto labels = ui::axisLabels(view, metrics);
                QVERIFY(!labels.empty());
                for (std::size_t i = 0; i < labels.size(); ++i)
                    for (std::size_t j = i + 1; j < labels.size(); ++j)
                        QVERIFY2(!labels[i].rect.intersects(labels[j].rect),
                                 qPrintable(QString("%1 and %2 (frames from %3, values to %4)")
                                                .arg(labels[i].text, labels[j].text)
                                                .arg(frameMin)
                                                .arg(valueMax)));
                ++checked;
            }
    QCOMPARE(checked, 75);
}

void TestGraphEditor::canvasKeysWinOverWindowShortcuts() {
    QWidget window;
    Fixture f;
    f.editor->setParent(&window);
    auto *deleteNodes = new QAction(&window);
    deleteNodes->setShortcut(QKeySequence::Delete);
    window.addAction(deleteNodes);
    QSignalSpy triggered(deleteNodes, &QAction::triggered);
    window.resize(900, 500);
    window.show();
    QApplication::setActiveWindow(&window);
    QVERIFY(QTest::qWaitForWindowActive(&window));
    f.editor->frameAll();
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::NoModifier, f.pixel(10.0, 5.0));
    QTest::keyClick(f.canvas(), Qt::Key_Delete);
    QCOMPARE(triggered.count(), 0);
    QVERIFY(!f.hasKey(Channel::Tx, 10.0));
    f.editor->setParent(nullptr); // the fixture owns it
}

void TestGraphEditor::weightedHandlesAreTheControlPointsAndDragToTheMouse() {
    Fixture f;
    const ui::GraphView &view = f.editor->view();
    f.editor->setSelectedKeys({{f.a, Channel::Ty, 5.0}});
    f.editor->weightedAction()->trigger();
    // Ty's first key: flat auto out tangent (10, 0), so the control point is 10/3 frames on.
    const anim::Key original = f.key(Channel::Ty, 5.0);
    QCOMPARE(original.out.x, 10.0);
    const QPoint handle = view.toPixel(5.0 + original.out.x / 3.0, 1.0).toPoint();
    const QPoint to = handle + QPoint(25, -30);
    const int before = f.steps();
    f.drag(handle, to);
    const QPointF mouse = view.toGraph(QPointF(to));
    const anim::Key &changed = f.key(Channel::Ty, 5.0);
    QCOMPARE(changed.out.type, TangentType::Fixed);
    QVERIFY(near(changed.out.x, 3.0 * (mouse.x() - 5.0)));
    QVERIFY(near(changed.out.y, 3.0 * (mouse.y() - 1.0)));
    QCOMPARE(f.steps(), before + 1);
    f.undo();
    QCOMPARE(f.key(Channel::Ty, 5.0).out.type, TangentType::Auto);
}

void TestGraphEditor::flagKeysMoveInWholeValues() {
    Fixture f;
    f.push(new doc::SetKeysCommand(
        f.scene, {{f.a, Channel::Visibility, 4.0, 1.0}, {f.a, Channel::Visibility, 12.0, 1.0}}));
    QVERIFY(f.item(QStringLiteral("A.") + ui::channelLabel(Channel::Visibility)));
    f.editor->frameAll();
    const ui::GraphView &view = f.editor->view();
    // Dragged down by a little more than one value unit: the flag key goes to 0, not below.
    const QPoint from = f.pixel(12.0, 1.0);
    const int dy = int(std::lround(1.2 / view.valuesPerPixel()));
    f.drag(from, from + QPoint(0, dy));
    const anim::Curve &visibility = *f.scene.node(f.a)->curve(Channel::Visibility);
    QCOMPARE(visibility.key(*visibility.findKey(12.0)).value, 0.0);
    QCOMPARE(f.steps(), 5);
}

void TestGraphEditor::deletingTheSelectedNodeEmptiesTheEditor() {
    Fixture f;
    f.editor->setSelectedKeys({{f.a, Channel::Tx, 10.0}});
    f.push(new doc::DeleteNodesCommand(f.scene, {f.a}));
    QCOMPARE(f.editor->channelList()->count(), 0);
    QVERIFY(f.editor->selectedKeys().empty());
    QVERIFY(!f.editor->tangentAction(TangentType::Flat)->isEnabled());
    f.canvas()->grab(); // paints the empty view
    f.undo();
    f.selection.setSelection({f.a});
    QCOMPARE(f.editor->channelList()->count(), 2);
}

namespace {
void typeInto(QDoubleSpinBox *field, const QString &text) {
    field->setFocus();
    field->selectAll();
    QTest::keyClicks(field, text);
    QTest::keyClick(field, Qt::Key_Return);
}
} // namespace

void TestGraphEditor::keyFieldsShowAndSetTheSharedFrameAndValue() {
    Fixture f;
    QDoubleSpinBox *frame = f.editor->frameField();
    QDoubleSpinBox *value = f.editor->valueField();
    QVERIFY(!frame->isEnabled());
    QCOMPARE(frame->text().trimmed(), QString());
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::NoModifier, f.pixel(10.0, 5.0));
    QVERIFY(frame->isEnabled());
    QCOMPARE(frame->value(), 10.0);
    QCOMPARE(value->value(), 5.0);
    typeInto(frame, QStringLiteral("12"));
    QVERIFY(f.hasKey(Channel::Tx, 12.0));
    QCOMPARE(f.key(Channel::Tx, 12.0).value, 5.0);
    QCOMPARE(f.steps(), 4);
    typeInto(value, QStringLiteral("4.5"));
    QCOMPARE(f.key(Channel::Tx, 12.0).value, 4.5);
    QCOMPARE(f.steps(), 5);
    // Leaving a field unchanged is no edit.
    typeInto(value, QStringLiteral("4.5"));
    QCOMPARE(f.steps(), 5);
    // Undo shows the keys' numbers again.
    f.undo();
    QCOMPARE(value->value(), 5.0);
    f.undo();
    QCOMPARE(frame->value(), 10.0);
    // Keys on different frames with different values share neither number.
    f.editor->setSelectedKeys({{f.a, Channel::Tx, 10.0}, {f.a, Channel::Ty, 15.0}});
    QVERIFY(!value->isEnabled());
    QVERIFY(!frame->isEnabled());
    f.editor->setSelectedKeys({{f.a, Channel::Tx, 1.0}, {f.a, Channel::Ty, 5.0}});
    QVERIFY(!frame->isEnabled());
    f.push(new doc::SetKeysCommand(f.scene, {{f.a, Channel::Ty, 10.0, 7.0}}));
    f.editor->setSelectedKeys({{f.a, Channel::Tx, 10.0}, {f.a, Channel::Ty, 10.0}});
    QVERIFY(frame->isEnabled());
    QVERIFY(!value->isEnabled());
    typeInto(frame, QStringLiteral("11"));
    QVERIFY(f.hasKey(Channel::Tx, 11.0));
    QVERIFY(f.hasKey(Channel::Ty, 11.0));
    QCOMPARE(f.editor->selectedKeys(),
             (std::vector<KeyRef>{{f.a, Channel::Tx, 11.0}, {f.a, Channel::Ty, 11.0}}));
}

void TestGraphEditor::aKeyUnderItsOwnShortWeightedHandleIsStillDragged() {
    Fixture f;
    f.editor->setSelectedKeys({{f.a, Channel::Ty, 5.0}});
    f.editor->weightedAction()->trigger();
    // Zoomed out about 38 times: Ty's control point, 10/3 frames on, is 3 pixels from its key.
    const QPoint centre = f.canvas()->rect().center();
    for (int notch = 0; notch < 20; ++notch) {
        QWheelEvent wheel(centre, f.canvas()->mapToGlobal(centre), QPoint(), QPoint(0, -120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(f.canvas(), &wheel);
    }
    const ui::GraphView &view = f.editor->view();
    QVERIFY(10.0 / 3.0 / view.framesPerPixel() < 4.0);
    const int dx = int(std::lround(5.0 / view.framesPerPixel()));
    const QPoint from = f.pixel(5.0, 1.0);
    f.drag(from, from + QPoint(dx, 0));
    QVERIFY(f.hasKey(Channel::Ty, 10.0));
    QCOMPARE(f.key(Channel::Ty, 10.0).out.type, TangentType::Auto);
}

void TestGraphEditor::shiftDragKeepsKeysOnTheirValuesAndSnapOffKeepsFractionalFrames() {
    Fixture f;
    const ui::GraphView &view = f.editor->view();
    // Mostly to the right with Shift: only the frame changes.
    const int dx = int(std::lround(3.0 / view.framesPerPixel()));
    const QPoint from = f.pixel(10.0, 5.0);
    QTest::mouseClick(f.canvas(), Qt::LeftButton, Qt::NoModifier, from);
    f.drag(from, from + QPoint(dx, -dx / 4), Qt::ShiftModifier);
    QCOMPARE(f.key(Channel::Tx, 13.0).value, 5.0);
    QCOMPARE(f.steps(), 4);
    // Without snapping the key lands where the mouse goes, between frames.
    f.editor->snapAction()->trigger();
    QVERIFY(!f.editor->snapsToFrames());
    const QPoint at = f.pixel(13.0, 5.0);
    f.drag(at, at + QPoint(7, 0));
    const double frame = 13.0 + 7.0 * view.framesPerPixel();
    QVERIFY(f.hasKey(Channel::Tx, frame));
    QVERIFY(frame != std::round(frame));
    // The selection holds the key's own frame (each move adds its offset to it).
    QCOMPARE(f.editor->selectedKeys().size(), std::size_t(1));
    const double selected = f.editor->selectedKeys().front().frame;
    QVERIFY(near(selected, frame));
    QCOMPARE(f.curve(Channel::Tx).key(1).frame, selected);
    QCOMPARE(f.steps(), 5);
}

QTEST_MAIN(TestGraphEditor)
#include "test_ui_graph_editor.moc"
