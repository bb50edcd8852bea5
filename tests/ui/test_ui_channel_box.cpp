// The channel box driven as a user would: typing values, the virtual slider, the channel menu,
// check box, combo box and colour dialog, several selected nodes, and the shape parameters. Each
// step is checked in the document, and again after undoing it.
#include "ui_test_util.h"

#include <fourveo/anim/curve.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/registry_shape_source.h>
#include <fourveo/ui/channel_box.h>
#include <fourveo/ui/channel_style.h>

#include <QAction>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSpinBox>
#include <QTableWidget>
#include <QToolButton>
#include <QUndoStack>

#include <memory>

using namespace fourveo;
using doc::Channel;
using doc::NodeId;

namespace {

/// The shapes plugin's hypersphere as a built-in generator: declared, ranged parameters.
class HypersphereGenerator : public sdk::ShapeGenerator {
public:
    std::string id() const override { return "hypersphere"; }
    std::string label() const override { return "Hypersphere"; }
    std::string description() const override { return "A tessellated 3-sphere"; }
    std::vector<sdk::ParameterSpec> parameters() const override {
        auto number = [](const char *id, const char *label, sdk::ParameterType type, double value,
                         double minimum, double maximum) {
            sdk::ParameterSpec spec;
            spec.id = id;
            spec.label = label;
            spec.type = type;
            spec.defaultValue = value;
            spec.minimum = minimum;
            spec.maximum = maximum;
            return spec;
        };
        const auto radius = number("radius", "Radius", sdk::ParameterType::Double, 1.0, 1e-3, 1e3);
        const auto segments = number("segments", "Segments", sdk::ParameterType::Int, 2, 1, 64);
        return {radius, segments};
    }
    bool generate(const sdk::ResolvedParameters &p, TetMesh4 &out, std::string *) const override {
        out = shapes::makeHypersphere(p.number("radius"), p.integer("segments"));
        return true;
    }
};

/// A scene with a real shape source, a selection and a shown channel box.
struct Studio {
    doc::Scene scene;
    doc::SelectionModel selection{scene};
    std::unique_ptr<ui::ChannelBox> box;

    Studio() { scene.setShapeSource(&doc::test::shapeSource()); }

    NodeId add(doc::NodeType type, const std::string &name, const doc::ShapeSpec &shape = {}) {
        auto *command = new doc::AddNodeCommand(scene, type, name, doc::kNoNode, shape);
        const NodeId id = command->nodeId();
        std::string error;
        if (!scene.push(command, &error))
            qFatal("add: %s", error.c_str());
        return id;
    }
    NodeId cube(const std::string &name = "cube") {
        return add(doc::NodeType::Shape4, name, {"hypercube", {{"size", 2.0}}});
    }
    /// Shows the box for `ids` selected (the last one current); the stack starts empty.
    void show(const std::vector<NodeId> &ids) {
        scene.undoStack()->clear();
        selection.setSelection(ids);
        box = std::make_unique<ui::ChannelBox>(scene, selection);
        box->resize(360, 900);
        box->show();
        QVERIFY(QTest::qWaitForWindowExposed(box.get()));
    }
    const doc::Node &node(NodeId id) const { return *scene.node(id); }
    int steps() const { return scene.undoStack()->count(); }
    void undo() { scene.undoStack()->undo(); }
    void redo() { scene.undoStack()->redo(); }

    QTableWidget *table() const { return box->findChild<QTableWidget *>("channels"); }
    QLineEdit *edit(Channel c) const {
        const auto name = doc::channelInfo(c).name;
        return box->findChild<QLineEdit *>(
            QString::fromLatin1(name.data(), qsizetype(name.size())));
    }
    int row(const QString &label) const {
        for (int r = 0; r < table()->rowCount(); ++r)
            if (table()->item(r, 0)->text() == label)
                return r;
        return -1;
    }
    int row(Channel c) const { return row(ui::channelLabel(c)); }
    QPoint nameCell(Channel c) const {
        return table()->visualItemRect(table()->item(row(c), 0)).center();
    }
    QColor tint(Channel c) const { return table()->item(row(c), 0)->background().color(); }
    bool tinted(Channel c) const {
        return table()->item(row(c), 0)->data(Qt::BackgroundRole).isValid();
    }
    /// Clicks the name cells (Ctrl adds to the channel selection).
    void selectChannels(const std::vector<Channel> &channels) {
        for (std::size_t i = 0; i < channels.size(); ++i)
            QTest::mouseClick(table()->viewport(), Qt::LeftButton,
                              i == 0 ? Qt::KeyboardModifiers() : Qt::ControlModifier,
                              nameCell(channels[i]));
    }
    QAction *action(const char *name) const { return box->findChild<QAction *>(name); }
    QLabel *error() const { return box->findChild<QLabel *>("error"); }

    /// Types `text` over the field's contents and presses Return.
    static void type(QLineEdit *edit, const QString &text) {
        edit->selectAll();
        QTest::keyClicks(edit, text);
        QTest::keyClick(edit, Qt::Key_Return);
    }
    /// A middle-button drag on a channel's name by `dx` pixels in steps of 10.
    void drag(Channel c, int dx, Qt::KeyboardModifiers modifiers = {}) {
        QWidget *viewport = table()->viewport();
        const QPoint start = nameCell(c);
        QTest::mousePress(viewport, Qt::MiddleButton, modifiers, start);
        const int steps = std::abs(dx) / 10;
        for (int i = 1; i <= steps; ++i) {
            const QPoint at = start + QPoint(dx * i / steps, 0);
            // QTest::mouseMove sends no modifiers: send the move as the window system would.
            QMouseEvent move(QEvent::MouseMove, QPointF(at), viewport->mapToGlobal(QPointF(at)),
                             Qt::NoButton, Qt::MiddleButton, modifiers);
            QApplication::sendEvent(viewport, &move);
        }
        QTest::mouseRelease(viewport, Qt::MiddleButton, modifiers, start + QPoint(dx, 0));
    }
    void key(NodeId id, Channel c, double frame, double value) {
        QVERIFY(scene.push(new doc::SetKeysCommand(scene, {{id, c, frame, value}})));
    }
};

} // namespace

class ChannelBoxTest : public QObject {
    Q_OBJECT
private slots:
    void showsTheCurrentNodesNameAndEveryChannelItHas() {
        Studio s;
        const NodeId cube = s.cube();
        const NodeId camera = s.add(doc::NodeType::Camera4, "cam");
        s.show({cube});
        QCOMPARE(s.box->findChild<QLineEdit *>("nodeName")->text(), QString("cube"));
        for (int i = 0; i < doc::kChannelCount; ++i) {
            const Channel c = doc::channelAt(i);
            QCOMPARE(s.row(c) >= 0, doc::nodeHasChannel(doc::NodeType::Shape4, c));
        }
        QCOMPARE(s.edit(Channel::Sx)->text(), QString("1"));
        QVERIFY(s.box->findChild<QCheckBox *>("visibility")->isChecked());
        QCOMPARE(s.box->findChild<QComboBox *>("displayMode")->currentIndex(), 0);
        QVERIFY(s.box->findChild<QToolButton *>("color"));

        s.selection.setSelection({camera});
        QCOMPARE(s.box->findChild<QLineEdit *>("nodeName")->text(), QString("cam"));
        QVERIFY(s.row(Channel::EyeDistance) >= 0);
        QCOMPARE(s.row(Channel::ColorR), -1);
        QCOMPARE(s.edit(Channel::EyeDistance)->text(), QString("2"));
        QVERIFY(!s.box->findChild<QWidget *>("shapeParameters")->isVisible());
    }

    void typingANameRenamesTheCurrentNodeAndAnEmptyNameIsRefused() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        auto *name = s.box->findChild<QLineEdit *>("nodeName");
        Studio::type(name, "box");
        QCOMPARE(s.node(cube).name(), std::string("box"));
        QCOMPARE(s.steps(), 1);
        Studio::type(name, " ");
        QCOMPARE(s.steps(), 1);
        QCOMPARE(name->text(), QString("box"));
        QVERIFY(s.error()->isVisible());
        s.undo();
        QCOMPARE(s.node(cube).name(), std::string("cube"));
        QCOMPARE(name->text(), QString("cube"));
    }

    void movingTheFocusCommitsTypingAndClosingTheBoxDropsIt() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.box->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(s.box.get()));
        auto *name = s.box->findChild<QLineEdit *>("nodeName");
        name->setFocus();
        name->selectAll();
        QTest::keyClicks(name, "ball");
        s.edit(Channel::Tx)->setFocus(); // the name field loses focus: the rename is done
        QCOMPARE(s.node(cube).name(), std::string("ball"));
        QCOMPARE(s.steps(), 1);
        s.edit(Channel::Tx)->selectAll();
        QTest::keyClicks(s.edit(Channel::Tx), "7");
        s.box.reset(); // the Tx field loses focus as it goes: nothing is pushed
        QCOMPARE(s.steps(), 1);
        QCOMPARE(s.node(cube).value(Channel::Tx), 0.0);
    }

    void typingTranslateWSetsTheStaticValueAndUndoRestoresIt() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        Studio::type(s.edit(Channel::Tw), "1.5");
        QCOMPARE(s.node(cube).value(Channel::Tw), 1.5);
        QVERIFY(!s.node(cube).curve(Channel::Tw));
        QCOMPARE(s.steps(), 1);
        QCOMPARE(s.edit(Channel::Tw)->text(), QString("1.5"));
        s.undo();
        QCOMPARE(s.node(cube).value(Channel::Tw), 0.0);
        QCOMPARE(s.edit(Channel::Tw)->text(), QString("0"));
        s.redo();
        QCOMPARE(s.edit(Channel::Tw)->text(), QString("1.5"));
    }

    void withAutoKeyTypingIntoAnAnimatedChannelKeysItAtTheCurrentFrame() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.box->setAutoKey(true);
        s.key(cube, Channel::Tx, 1, 0);
        s.scene.setCurrentFrame(10);
        const int before = s.steps();
        Studio::type(s.edit(Channel::Tx), "3");
        QCOMPARE(s.steps(), before + 1);
        const anim::Curve *tx = s.node(cube).curve(Channel::Tx);
        QVERIFY(tx);
        QCOMPARE(tx->size(), std::size_t(2));
        QCOMPARE(tx->key(1).frame, 10.0);
        QCOMPARE(tx->key(1).value, 3.0);
        QCOMPARE(s.node(cube).valueAt(Channel::Tx, 10), 3.0);
        QCOMPARE(s.node(cube).value(Channel::Tx), 0.0); // the static value is not the target
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::keyOnFrameColor());
        // A channel without keys takes the value, unkeyed (Maya's auto key).
        Studio::type(s.edit(Channel::Ty), "2");
        QVERIFY(!s.node(cube).curve(Channel::Ty));
        QCOMPARE(s.node(cube).value(Channel::Ty), 2.0);
        QVERIFY(!s.tinted(Channel::Ty));
        s.undo();
        s.undo();
        QCOMPARE(s.node(cube).curve(Channel::Tx)->size(), std::size_t(1));
        QCOMPARE(s.node(cube).valueAt(Channel::Tx, 10), 0.0);
        QCOMPARE(s.edit(Channel::Tx)->text(), QString("0"));
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::keyedColor());
    }

    void withoutAutoKeyATypedAnimatedChannelShowsChangedNotKeyedUntilTheFrameChanges() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.key(cube, Channel::Tx, 1, 0);
        s.scene.setCurrentFrame(10);
        const int before = s.steps();
        Studio::type(s.edit(Channel::Tx), "3");
        QCOMPARE(s.steps(), before + 1);
        QCOMPARE(s.node(cube).curve(Channel::Tx)->size(), std::size_t(1)); // no key
        QCOMPARE(s.node(cube).valueAt(Channel::Tx, 10), 3.0);
        QCOMPARE(s.edit(Channel::Tx)->text(), QString("3"));
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::unkeyedColor());
        // Set Key on the channel keys the value shown.
        s.selectChannels({Channel::Tx});
        s.action("setKeyAction")->trigger();
        QCOMPARE(s.node(cube).curve(Channel::Tx)->size(), std::size_t(2));
        QCOMPARE(s.node(cube).curve(Channel::Tx)->key(1).value, 3.0);
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::keyOnFrameColor());
        // Unkeyed again, then another frame: back to the curve and its tint.
        Studio::type(s.edit(Channel::Tx), "5");
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::unkeyedColor());
        s.scene.setCurrentFrame(11);
        QCOMPARE(s.edit(Channel::Tx)->text(), QString("3"));
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::keyedColor());
    }

    void invalidTextIsRefusedShowingTheOldValueAndPushingNothing() {
        Studio s;
        const NodeId cube = s.cube();
        const NodeId camera = s.add(doc::NodeType::Camera4, "cam");
        s.show({cube});
        Studio::type(s.edit(Channel::Tx), "abc");
        QCOMPARE(s.steps(), 0);
        QCOMPARE(s.edit(Channel::Tx)->text(), QString("0"));
        QVERIFY(s.error()->isVisible());
        QVERIFY(s.error()->text().contains("abc"));
        Studio::type(s.edit(Channel::ColorR), "1.5"); // outside 0..1
        QCOMPARE(s.steps(), 0);
        QCOMPARE(s.edit(Channel::ColorR)->text(), QString("0.8"));
        QCOMPARE(s.node(cube).value(Channel::ColorR), 0.8);
        Studio::type(s.edit(Channel::Tx), "inf");
        QCOMPARE(s.steps(), 0);
        // A valid edit clears the message.
        Studio::type(s.edit(Channel::Tx), "2");
        QCOMPARE(s.steps(), 1);
        QVERIFY(!s.error()->isVisible());

        s.selection.setSelection({camera});
        Studio::type(s.edit(Channel::EyeDistance), "0"); // the eye must stay in front
        QCOMPARE(s.steps(), 1);
        QCOMPARE(s.node(camera).value(Channel::EyeDistance), 2.0);
        QCOMPARE(s.edit(Channel::EyeDistance)->text(), QString("2"));
    }

    void middleDragOfHundredPixelsMovesByTheKindsStepInOneUndoStep() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.drag(Channel::Tx, 100);
        QCOMPARE(s.steps(), 1);
        QVERIFY(qAbs(s.node(cube).value(Channel::Tx) - 1.0) < 1e-12); // 100 × 0.01
        QCOMPARE(s.edit(Channel::Tx)->text(), QString("1"));
        s.undo();
        QCOMPARE(s.node(cube).value(Channel::Tx), 0.0);
        QCOMPARE(s.steps(), 1);

        s.drag(Channel::Rxw, 100); // angles: 0.5 degrees a pixel (drops the undone step)
        QCOMPARE(s.steps(), 1);
        QVERIFY(qAbs(s.node(cube).value(Channel::Rxw) - 50.0) < 1e-9);
        s.drag(Channel::Sy, -100); // factors: 0.01 a pixel
        QCOMPARE(s.steps(), 2);
        QVERIFY(qAbs(s.node(cube).value(Channel::Sy) - 0.0) < 1e-9);
        s.undo();
        QCOMPARE(s.node(cube).value(Channel::Sy), 1.0);
        QVERIFY(qAbs(s.node(cube).value(Channel::Rxw) - 50.0) < 1e-9);
        s.undo();
        QCOMPARE(s.node(cube).value(Channel::Rxw), 0.0);
    }

    void ctrlDragsTenTimesFinerAndShiftTenTimesCoarser() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        QCOMPARE(ui::virtualSliderStep(doc::ValueKind::Distance, Qt::ControlModifier), 0.001);
        s.drag(Channel::Tx, 100, Qt::ControlModifier);
        QVERIFY(qAbs(s.node(cube).value(Channel::Tx) - 0.1) < 1e-12);
        s.drag(Channel::Ty, 100, Qt::ShiftModifier);
        QVERIFY(qAbs(s.node(cube).value(Channel::Ty) - 10.0) < 1e-9);
        QCOMPARE(s.steps(), 2);
        s.undo();
        QCOMPARE(s.node(cube).value(Channel::Ty), 0.0);
        QVERIFY(qAbs(s.node(cube).value(Channel::Tx) - 0.1) < 1e-12);
    }

    void consecutiveDragsAreSeparateStepsAndADragBackToTheStartLeavesNone() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.drag(Channel::Tx, 100);
        s.drag(Channel::Tx, 100);
        QCOMPARE(s.steps(), 2);
        QVERIFY(qAbs(s.node(cube).value(Channel::Tx) - 2.0) < 1e-12);
        s.undo();
        QVERIFY(qAbs(s.node(cube).value(Channel::Tx) - 1.0) < 1e-12);
        s.redo();

        // Out and back in one drag: the step disappears, and what follows in the same drag
        // starts a new step instead of merging into the earlier drag's step.
        QWidget *viewport = s.table()->viewport();
        const QPoint start = s.nameCell(Channel::Tx);
        QTest::mousePress(viewport, Qt::MiddleButton, {}, start);
        QTest::mouseMove(viewport, start + QPoint(50, 0));
        QTest::mouseMove(viewport, start);
        QCOMPARE(s.steps(), 2);
        QTest::mouseMove(viewport, start + QPoint(30, 0));
        QTest::mouseRelease(viewport, Qt::MiddleButton, {}, start + QPoint(30, 0));
        QCOMPARE(s.steps(), 3);
        QVERIFY(qAbs(s.node(cube).value(Channel::Tx) - 2.3) < 1e-12);
        s.undo();
        QVERIFY(qAbs(s.node(cube).value(Channel::Tx) - 2.0) < 1e-12);
    }

    void withAutoKeyADragOnAnAnimatedChannelKeysTheCurrentFrameInOneStep() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.box->setAutoKey(true);
        s.key(cube, Channel::Tz, 1, 0.5);
        s.scene.setCurrentFrame(12);
        const int before = s.steps();
        s.drag(Channel::Tz, 100);
        QCOMPARE(s.steps(), before + 1);
        const anim::Curve *tz = s.node(cube).curve(Channel::Tz);
        QCOMPARE(tz->size(), std::size_t(2));
        QCOMPARE(tz->key(1).frame, 12.0);
        QVERIFY(qAbs(tz->key(1).value - 1.5) < 1e-12);
        s.undo();
        QCOMPARE(s.node(cube).curve(Channel::Tz)->size(), std::size_t(1));
    }

    void withoutAutoKeyADragOnAnAnimatedChannelSetsNoKey() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.key(cube, Channel::Tz, 1, 0.5);
        s.scene.setCurrentFrame(12);
        const int before = s.steps();
        s.drag(Channel::Tz, 100);
        QCOMPARE(s.steps(), before + 1);
        QCOMPARE(s.node(cube).curve(Channel::Tz)->size(), std::size_t(1));
        QVERIFY(qAbs(s.node(cube).valueAt(Channel::Tz, 12) - 1.5) < 1e-12);
        QCOMPARE(s.tint(Channel::Tz), ui::ChannelBox::unkeyedColor());
    }

    void setKeyFromTheMenuKeysTheSelectedChannelsAtTheirCurrentValues() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        Studio::type(s.edit(Channel::Ty), "4");
        s.scene.setCurrentFrame(7);
        s.selectChannels({Channel::Tx, Channel::Ty});
        QVERIFY(!s.tinted(Channel::Tx));
        s.action("setKeyAction")->trigger();
        QCOMPARE(s.steps(), 2);
        for (Channel c : {Channel::Tx, Channel::Ty}) {
            const anim::Curve *curve = s.node(cube).curve(c);
            QVERIFY(curve);
            QCOMPARE(curve->size(), std::size_t(1));
            QCOMPARE(curve->key(0).frame, 7.0);
            QCOMPARE(s.tint(c), ui::ChannelBox::keyOnFrameColor());
        }
        QCOMPARE(s.node(cube).curve(Channel::Ty)->key(0).value, 4.0);
        QVERIFY(!s.node(cube).curve(Channel::Tz));
        s.scene.setCurrentFrame(8); // keyed, but no key at this frame
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::keyedColor());
        s.undo();
        QVERIFY(!s.node(cube).curve(Channel::Tx));
        QVERIFY(!s.node(cube).curve(Channel::Ty));
        QCOMPARE(s.node(cube).value(Channel::Ty), 4.0);
        QVERIFY(!s.tinted(Channel::Tx));
    }

    void deleteKeyFromTheMenuRemovesOnlyTheKeyAtTheCurrentFrame() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.key(cube, Channel::Tx, 1, 0);
        s.key(cube, Channel::Tx, 10, 5);
        s.scene.setCurrentFrame(10);
        s.selectChannels({Channel::Tx});
        const int before = s.steps();
        QVERIFY(s.action("deleteKeyAction")->isEnabled());
        s.action("deleteKeyAction")->trigger();
        QCOMPARE(s.steps(), before + 1);
        QCOMPARE(s.node(cube).curve(Channel::Tx)->size(), std::size_t(1));
        QCOMPARE(s.node(cube).curve(Channel::Tx)->key(0).frame, 1.0);
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::keyedColor());
        QVERIFY(!s.action("deleteKeyAction")->isEnabled()); // no key left at frame 10
        s.undo();
        QCOMPARE(s.node(cube).curve(Channel::Tx)->size(), std::size_t(2));
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::keyOnFrameColor());
    }

    void breakConnectionRemovesTheCurveKeepingTheCurrentValue() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.key(cube, Channel::Rxy, 1, 0);
        s.key(cube, Channel::Rxy, 11, 90);
        s.scene.setCurrentFrame(6);
        const double at6 = s.node(cube).valueAt(Channel::Rxy, 6);
        s.selectChannels({Channel::Rxy});
        const int before = s.steps();
        s.action("breakConnectionAction")->trigger();
        QCOMPARE(s.steps(), before + 1);
        QVERIFY(!s.node(cube).curve(Channel::Rxy));
        QCOMPARE(s.node(cube).value(Channel::Rxy), at6);
        QVERIFY(!s.tinted(Channel::Rxy));
        s.undo();
        QCOMPARE(s.node(cube).curve(Channel::Rxy)->size(), std::size_t(2));
        QCOMPARE(s.tint(Channel::Rxy), ui::ChannelBox::keyedColor());
    }

    void lockedChannelsRefuseEditsUntilUnlocked() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.selectChannels({Channel::Tx});
        s.action("lockAction")->trigger();
        QCOMPARE(s.steps(), 1); // locking is a document edit, saved with the scene
        QVERIFY(s.node(cube).isLocked(Channel::Tx));
        QVERIFY(s.box->isLocked(cube, Channel::Tx));
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::lockedColor());
        QVERIFY(s.edit(Channel::Tx)->isReadOnly());
        Studio::type(s.edit(Channel::Tx), "5");
        s.drag(Channel::Tx, 100);
        s.action("setKeyAction")->trigger();
        QCOMPARE(s.steps(), 1);
        QCOMPARE(s.node(cube).value(Channel::Tx), 0.0);
        QVERIFY(!s.node(cube).curve(Channel::Tx));
        s.action("unlockAction")->trigger();
        QCOMPARE(s.steps(), 2);
        QVERIFY(!s.box->isLocked(cube, Channel::Tx));
        QVERIFY(!s.tinted(Channel::Tx));
        Studio::type(s.edit(Channel::Tx), "5");
        QCOMPARE(s.node(cube).value(Channel::Tx), 5.0);
        QCOMPARE(s.steps(), 3);
        // Undoing the edit and the unlock locks the channel again and shows it.
        s.undo();
        s.undo();
        QVERIFY(s.node(cube).isLocked(Channel::Tx));
        QCOMPARE(s.tint(Channel::Tx), ui::ChannelBox::lockedColor());
    }

    void typingIntoASelectedChannelSetsEverySelectedChannelInOneStep() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.selectChannels({Channel::Sx, Channel::Sy, Channel::Sz});
        Studio::type(s.edit(Channel::Sx), "2");
        QCOMPARE(s.steps(), 1);
        for (Channel c : {Channel::Sx, Channel::Sy, Channel::Sz})
            QCOMPARE(s.node(cube).value(c), 2.0);
        QCOMPARE(s.node(cube).value(Channel::Sw), 1.0);
        QCOMPARE(s.edit(Channel::Sz)->text(), QString("2"));
        s.undo();
        for (Channel c : {Channel::Sx, Channel::Sy, Channel::Sz})
            QCOMPARE(s.node(cube).value(c), 1.0);
    }

    void rotationsTurnedByARotorTrackAreReadOnly() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        QVERIFY(s.scene.push(new doc::SetRotorKeyCommand(s.scene, cube, 1, Rotor4())));
        QVERIFY(
            s.scene.push(new doc::SetRotationModeCommand(s.scene, cube, doc::RotationMode::Rotor)));
        const int before = s.steps();
        QVERIFY(s.edit(Channel::Rxy)->isReadOnly());
        QCOMPARE(s.tint(Channel::Rxy), ui::ChannelBox::lockedColor());
        Studio::type(s.edit(Channel::Rxy), "10");
        s.drag(Channel::Rxy, 100);
        QCOMPARE(s.steps(), before);
        QCOMPARE(s.node(cube).value(Channel::Rxy), 0.0);
        QVERIFY(!s.edit(Channel::Tx)->isReadOnly());
        s.undo(); // back to Euler: the channels turn the node again
        QVERIFY(!s.edit(Channel::Rxy)->isReadOnly());
        QVERIFY(!s.tinted(Channel::Rxy));
        Studio::type(s.edit(Channel::Rxy), "10");
        QCOMPARE(s.node(cube).value(Channel::Rxy), 10.0);
    }

    void rightClickOnTheChannelsOpensTheChannelMenu() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.key(cube, Channel::Tx, 1, 0);
        s.selectChannels({Channel::Tx});
        QWidget *viewport = s.table()->viewport();
        const QPoint at = s.nameCell(Channel::Tx);
        QContextMenuEvent event(QContextMenuEvent::Mouse, at, viewport->mapToGlobal(at));
        QApplication::sendEvent(viewport, &event);
        auto *menu = s.box->findChild<QMenu *>();
        QVERIFY(menu->isVisible());
        QStringList enabled;
        for (QAction *action : menu->actions())
            if (!action->isSeparator() && action->isEnabled())
                enabled << action->objectName();
        // Frame 1 has the key; tx is unlocked.
        QCOMPARE(enabled, QStringList({"setKeyAction", "deleteKeyAction", "breakConnectionAction",
                                       "lockAction"}));
        menu->close();
    }

    void editingTwoSelectedNodesIsOneStepChangingBoth() {
        Studio s;
        const NodeId a = s.cube("a");
        const NodeId b = s.cube("b");
        s.show({a, b}); // b is current
        QCOMPARE(s.box->findChild<QLineEdit *>("nodeName")->text(), QString("b"));
        QCOMPARE(s.box->findChild<QLabel *>("otherNodes")->text(), QString("and 1 more"));
        Studio::type(s.edit(Channel::Tw), "2");
        QCOMPARE(s.steps(), 1);
        QCOMPARE(s.node(a).value(Channel::Tw), 2.0);
        QCOMPARE(s.node(b).value(Channel::Tw), 2.0);
        s.undo();
        QCOMPARE(s.node(a).value(Channel::Tw), 0.0);
        QCOMPARE(s.node(b).value(Channel::Tw), 0.0);
        s.redo();

        // A current node outside the selection is edited alone.
        const NodeId c = s.cube("c");
        s.selection.setCurrent(c);
        QVERIFY(!s.box->findChild<QLabel *>("otherNodes")->isVisible());
        Studio::type(s.edit(Channel::Tw), "4");
        QCOMPARE(s.node(c).value(Channel::Tw), 4.0);
        QCOMPARE(s.node(a).value(Channel::Tw), 2.0);
        s.undo();
        QCOMPARE(s.node(c).value(Channel::Tw), 0.0);
        s.selection.setCurrent(b);

        // One node animates the channel, the other does not: still one step (auto key on keys
        // the animated one).
        s.box->setAutoKey(true);
        s.key(a, Channel::Tz, 1, 0);
        s.scene.setCurrentFrame(5);
        const int before = s.steps();
        Studio::type(s.edit(Channel::Tz), "3");
        QCOMPARE(s.steps(), before + 1);
        QCOMPARE(s.node(b).value(Channel::Tz), 3.0);
        QVERIFY(!s.node(b).curve(Channel::Tz));
        QCOMPARE(s.node(a).curve(Channel::Tz)->size(), std::size_t(2));
        QCOMPARE(s.node(a).valueAt(Channel::Tz, 5), 3.0);
        s.undo();
        QCOMPARE(s.node(b).value(Channel::Tz), 0.0);
        QCOMPARE(s.node(a).curve(Channel::Tz)->size(), std::size_t(1));
    }

    void dragWithTwoSelectedNodesMovesEachByTheSameAmountInOneStep() {
        Studio s;
        const NodeId a = s.cube("a");
        const NodeId b = s.cube("b");
        s.show({a, b});
        s.key(a, Channel::Tx, 1, 1.0); // a animated at 1, b static at 0
        const int before = s.steps();
        s.drag(Channel::Tx, 100);
        s.drag(Channel::Ty, 50);
        QCOMPARE(s.steps(), before + 2);
        QVERIFY(qAbs(s.node(a).valueAt(Channel::Tx, 1) - 2.0) < 1e-12);
        QVERIFY(qAbs(s.node(b).value(Channel::Tx) - 1.0) < 1e-12);
        QVERIFY(qAbs(s.node(a).value(Channel::Ty) - 0.5) < 1e-12);
        QVERIFY(qAbs(s.node(b).value(Channel::Ty) - 0.5) < 1e-12);
        s.undo();
        QCOMPARE(s.node(a).value(Channel::Ty), 0.0);
        QCOMPARE(s.node(b).value(Channel::Ty), 0.0);
        s.undo();
        QCOMPARE(s.node(a).valueAt(Channel::Tx, 1), 1.0);
        QCOMPARE(s.node(b).value(Channel::Tx), 0.0);
    }

    void checkBoxAndComboBoxSetFlagAndDisplayMode() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        auto *visibility = s.box->findChild<QCheckBox *>("visibility");
        QTest::keyClick(visibility, Qt::Key_Space);
        QCOMPARE(s.node(cube).value(Channel::Visibility), 0.0);
        QCOMPARE(s.steps(), 1);
        auto *mode = s.box->findChild<QComboBox *>("displayMode");
        mode->setFocus();
        QTest::keyClick(mode, Qt::Key_Down); // Projection
        QCOMPARE(s.node(cube).value(Channel::DisplayMode), double(doc::DisplayMode::Projection));
        QCOMPARE(s.steps(), 2);
        s.undo();
        QCOMPARE(s.node(cube).value(Channel::DisplayMode), 0.0);
        QCOMPARE(mode->currentIndex(), 0);
        s.undo();
        QCOMPARE(s.node(cube).value(Channel::Visibility), 1.0);
        QVERIFY(visibility->isChecked());
    }

    void colourSwatchSetsTheFourColourChannelsInOneStep() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        QTest::mouseClick(s.box->findChild<QToolButton *>("color"), Qt::LeftButton);
        auto *dialog = s.box->findChild<QColorDialog *>("colorDialog");
        QVERIFY(dialog);
        QVERIFY(dialog->isVisible());
        QVERIFY(qAbs(dialog->currentColor().redF() - 0.8) < 1e-3);
        dialog->setCurrentColor(QColor(51, 102, 153, 204));
        dialog->accept();
        QCOMPARE(s.steps(), 1);
        const double expected[4] = {0.2, 0.4, 0.6, 0.8};
        const Channel channels[4] = {Channel::ColorR, Channel::ColorG, Channel::ColorB,
                                     Channel::ColorA};
        for (int i = 0; i < 4; ++i)
            QCOMPARE(s.node(cube).value(channels[i]), expected[i]);
        QCOMPARE(s.edit(Channel::ColorR)->text(), QString("0.2"));
        s.undo();
        for (int i = 0; i < 3; ++i)
            QCOMPARE(s.node(cube).value(channels[i]), 0.8);
        QCOMPARE(s.node(cube).value(Channel::ColorA), 1.0);
    }

    void hypercubeSizeChangeRegeneratesTheMeshAndUndoRestoresIt() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        auto *size = s.box->findChild<QDoubleSpinBox *>("param_size");
        QVERIFY(size);
        QVERIFY(size->isVisible());
        QCOMPARE(size->value(), 2.0);
        const doc::Mesh4Ptr before = s.node(cube).mesh4();
        size->selectAll();
        QTest::keyClicks(size, "3");
        QTest::keyClick(size, Qt::Key_Return);
        QCOMPARE(s.steps(), 1);
        QCOMPARE(s.node(cube).shape().parameters.at("size"), 3.0);
        QVERIFY(s.node(cube).mesh4() != before);
        // The tesseract [-1.5, 1.5]^4.
        QCOMPARE(s.node(cube).mesh4()->mesh().positions.front().cwiseAbs().maxCoeff(), 1.5);
        s.undo();
        QCOMPARE(s.node(cube).shape().parameters.at("size"), 2.0);
        QCOMPARE(s.node(cube).mesh4(), before);
        QCOMPARE(size->value(), 2.0);
    }

    void refusedShapeParameterShowsTheErrorAndChangesNothing() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        auto *size = s.box->findChild<QDoubleSpinBox *>("param_size");
        const doc::Mesh4Ptr before = s.node(cube).mesh4();
        size->selectAll();
        QTest::keyClicks(size, "-1");
        QTest::keyClick(size, Qt::Key_Return);
        QCOMPARE(s.steps(), 0);
        QCOMPARE(s.node(cube).mesh4(), before);
        QCOMPARE(s.node(cube).shape().parameters.at("size"), 2.0);
        QCOMPARE(size->value(), 2.0);
        QVERIFY(s.error()->isVisible());
        QVERIFY(s.error()->text().contains("size"));
    }

    void declaredParametersGiveLabelsRangesAndIntegerFields() {
        sdk::PluginRegistry registry;
        QVERIFY(registry.addShapeGenerator(std::make_unique<HypersphereGenerator>()));
        const session::RegistryShapeSource source(registry);
        Studio s;
        s.scene.setShapeSource(&source);
        const NodeId ball =
            s.add(doc::NodeType::Shape4, "ball", {"hypersphere", {{"radius", 1.5}}});
        s.show({ball});
        s.box->setPluginRegistry(&registry);
        auto *group = s.box->findChild<QGroupBox *>("shapeParameters");
        QCOMPARE(group->title(), QString("Shape: Hypersphere"));
        auto *radius = s.box->findChild<QDoubleSpinBox *>("param_radius");
        auto *segments = s.box->findChild<QSpinBox *>("param_segments");
        QVERIFY(radius && segments);
        QCOMPARE(radius->value(), 1.5);
        QCOMPARE(radius->minimum(), 1e-3);
        QCOMPARE(radius->maximum(), 1e3);
        QCOMPARE(segments->value(), 2); // not stored: the declared default
        QCOMPARE(segments->minimum(), 1);
        QCOMPARE(segments->maximum(), 64);
        auto *form = qobject_cast<QFormLayout *>(segments->parentWidget()->layout());
        QCOMPARE(qobject_cast<QLabel *>(form->labelForField(segments))->text(),
                 QString("Segments"));

        segments->selectAll();
        QTest::keyClicks(segments, "3");
        QTest::keyClick(segments, Qt::Key_Return);
        QCOMPARE(s.steps(), 1);
        QCOMPARE(s.node(ball).shape().parameters.at("segments"), 3.0);
        QCOMPARE(s.node(ball).mesh4()->mesh().tetCount(), std::size_t(48 * 27));
        s.undo();
        QCOMPARE(s.node(ball).shape().parameters.count("segments"), std::size_t(0));
        QCOMPARE(s.node(ball).mesh4()->mesh().tetCount(), std::size_t(48 * 8));
        QCOMPARE(segments->value(), 2);
    }

    void aShapeWhosePluginIsMissingSaysSoAndKeepsItsParametersUnedited() {
        sdk::PluginRegistry registry;
        QVERIFY(registry.addShapeGenerator(std::make_unique<HypersphereGenerator>()));
        const session::RegistryShapeSource source(registry);
        Studio s;
        s.scene.setShapeSource(&source);
        std::string error;
        std::vector<std::string> warnings;
        QVERIFY2(doc::parseScene(
                     R"({"format": "fourveo-scene", "version": 1,
                         "time": {"start": 1, "end": 10, "fps": 24},
                         "nodes": [{"id": 3, "name": "knot", "type": "shape4", "parent": null,
                                    "shape": {"generator": "torus",
                                              "parameters": {"tube": 0.25, "segments": 24}}}]})",
                     "knot.fourveo", s.scene, &error, &warnings),
                 error.c_str());
        QCOMPARE(warnings.size(), std::size_t(1));
        s.show({3});
        s.box->setPluginRegistry(&registry);
        auto *group = s.box->findChild<QGroupBox *>("shapeParameters");
        QVERIFY(group->isVisible());
        QCOMPARE(group->title(), QString("Shape: torus"));
        auto *note = s.box->findChild<QLabel *>("missingGenerator");
        QVERIFY(note);
        QTRY_VERIFY(note->isVisible());
        QCOMPARE(note->text(), QString("No loaded plug-in provides the generator \"torus\": the "
                                       "shape is not drawn, and its parameters are kept and saved "
                                       "as they are."));
        auto *tube = s.box->findChild<QDoubleSpinBox *>("param_tube");
        QVERIFY(tube);
        QCOMPARE(tube->value(), 0.25);
        QVERIFY(!tube->isEnabled()); // nothing could make its mesh: no edit may change it
        // Without the generator's specs a whole number is taken for a count: 24, not 24.0000.
        auto *segments = s.box->findChild<QSpinBox *>("param_segments");
        QVERIFY(segments);
        QCOMPARE(segments->value(), 24);
        QVERIFY(!segments->isEnabled());
        QCOMPARE(s.steps(), 0);
        // A shape whose generator is there has no such note.
        const NodeId ball = s.add(doc::NodeType::Shape4, "ball", {"hypersphere", {}});
        s.show({ball});
        s.box->setPluginRegistry(&registry);
        QVERIFY(!s.box->findChild<QLabel *>("missingGenerator"));
        QVERIFY(s.box->findChild<QDoubleSpinBox *>("param_radius")->isEnabled());
    }

    void rowsFollowTheFrameAndEditsFromElsewhere() {
        Studio s;
        const NodeId cube = s.cube();
        s.show({cube});
        s.key(cube, Channel::Tx, 1, 0);
        s.key(cube, Channel::Tx, 11, 10);
        s.scene.setCurrentFrame(11);
        QCOMPARE(s.edit(Channel::Tx)->text(), QString("10"));
        s.scene.setCurrentFrame(1);
        QCOMPARE(s.edit(Channel::Tx)->text(), QString("0"));
        QVERIFY(s.scene.push(new doc::SetAttributeCommand(s.scene, cube, Channel::Sw, 2.5)));
        QCOMPARE(s.edit(Channel::Sw)->text(), QString("2.5"));
        QVERIFY(s.scene.push(new doc::RenameNodeCommand(s.scene, cube, "box")));
        QCOMPARE(s.box->findChild<QLineEdit *>("nodeName")->text(), QString("box"));
        s.selection.clear();
        QCOMPARE(s.table()->rowCount(), 0);
    }
};

QTEST_MAIN(ChannelBoxTest)
#include "test_ui_channel_box.moc"
