// Skin > Create IK Handle (ik_handle_tool.h): two selected joints make the handle at once, else
// the start and the end joint are picked by selecting them; one undo step, the goal at the end
// joint and the chain where it was; refusals change nothing. The channel box shows and keys the
// handle's goal, pole vector and blend.
#include "ui_test_util.h"

#include <fourveo/anim/curve.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/ui/channel_box.h>
#include <fourveo/ui/channel_style.h>
#include <fourveo/ui/ik_handle_tool.h>
#include <fourveo/ui/rigging.h>

#include <QAction>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

using namespace fourveo;
using namespace fourveo::doc;

#define CHECK_COUNT_AND_INDEX(stack, expectedCount, expectedIndex)                                 \
    do {                                                                                           \
        QCOMPARE((stack)->count(), (expectedCount));                                               \
        QCOMPARE((stack)->index(), (expectedIndex));                                               \
    } while (false)

namespace {

/// A bent leg placed with the Joint Tool: hip (0, −1) → knee (0.5, 0) → ankle (0, 1) → toe
/// (0, 1.5, 0, 0.5), and a second chain, arm → hand, on its own.
struct Rig {
    NodeId hip = kNoNode, knee = kNoNode, ankle = kNoNode, toe = kNoNode;
    NodeId arm = kNoNode, hand = kNoNode;
};

Rig makeRig(Scene &scene, SelectionModel &selection) {
    Rig rig;
    ui::JointTool tool(scene, selection);
    std::vector<NodeId> made;
    auto chain = [&](const std::vector<Vec4> &points) {
        tool.start();
        for (const Vec4 &p : points) {
            if (!tool.place(p))
                qFatal("joint tool");
            made.push_back(selection.current());
        }
        tool.finish();
    };
    chain({Vec4(0, -1, 0, 0), Vec4(0.5, 0, 0, 0), Vec4(0, 1, 0, 0), Vec4(0, 1.5, 0, 0.5)});
    chain({Vec4(2, 0, 0, 0), Vec4(3, 0, 0, 0)});
    rig.hip = made[0];
    rig.knee = made[1];
    rig.ankle = made[2];
    rig.toe = made[3];
    rig.arm = made[4];
    rig.hand = made[5];
    return rig;
}

Vec4 position(const EvaluatedScene &e, NodeId id) {
    return e.find(id)->world.topRightCorner<4, 1>();
}

Vec4 goalOf(const Node &handle) {
    return {handle.value(Channel::Tx), handle.value(Channel::Ty), handle.value(Channel::Tz),
            handle.value(Channel::Tw)};
}

std::vector<NodeId> handlesOf(const Scene &scene) {
    std::vector<NodeId> out;
    for (const Node *node : scene.nodes())
        if (node->type() == NodeType::IkHandle4)
            out.push_back(node->id());
    return out;
}

/// Every node of `a` has, within 1e-12, the world matrix it has in `b`.
bool samePose(const EvaluatedScene &a, const EvaluatedScene &b) {
    for (const EvaluatedNode &n : a.nodes)
        if (!b.find(n.id) || !(n.world - b.find(n.id)->world).isZero(1e-12))
            return false;
    return true;
}

} // namespace

class TestUiIkHandleTool : public QObject {
    Q_OBJECT
private slots:
    void twoSelectedJointsMakeTheHandleAtOnceAsOneUndoStep() {
        Scene scene;
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        QUndoStack *stack = scene.undoStack();
        const int base = stack->count();
        const EvaluatedScene before = evaluate(scene, scene.currentFrame());
        ui::IkHandleTool tool(scene, selection);
        QSignalSpy created(&tool, &ui::IkHandleTool::created);
        // The end first: the order of the selection does not matter.
        selection.setSelection({rig.ankle, rig.hip});
        QVERIFY(tool.start());
        QVERIFY(!tool.isActive());
        CHECK_COUNT_AND_INDEX(stack, base + 1, base + 1);
        QCOMPARE(stack->text(base), QStringLiteral("Create IK Handle"));
        const std::vector<NodeId> handles = handlesOf(scene);
        QCOMPARE(handles.size(), std::size_t(1));
        QCOMPARE(created.count(), 1);
        const Node &handle = *scene.node(handles[0]);
        QCOMPARE(handle.ikHandle(), (IkHandleAttributes{rig.hip, rig.ankle}));
        // The goal is where the end joint is and nothing moved: the chain is as it was.
        QVERIFY((goalOf(handle) - position(before, rig.ankle)).norm() < 1e-12);
        const EvaluatedScene after = evaluate(scene, scene.currentFrame());
        QVERIFY(samePose(before, after));
        // The pole lies in the chain's bending plane: along the knee's side of hip → ankle.
        const Vec4 pole(handle.value(Channel::PoleVectorX), handle.value(Channel::PoleVectorY),
                        handle.value(Channel::PoleVectorZ), handle.value(Channel::PoleVectorW));
        QVERIFY((pole - Vec4(1, 0, 0, 0)).norm() < 1e-12);
        // The handle is the selection, ready for the move tool.
        QCOMPARE(selection.selected(), std::vector<NodeId>{handles[0]});

        stack->undo();
        CHECK_COUNT_AND_INDEX(stack, base + 1, base);
        QVERIFY(handlesOf(scene).empty());
        stack->redo();
        CHECK_COUNT_AND_INDEX(stack, base + 1, base + 1);
        QCOMPARE(handlesOf(scene), handles);
    }

    void clickingTheStartThenTheEndJointMakesTheHandle() {
        Scene scene;
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        QUndoStack *stack = scene.undoStack();
        selection.clear();
        const int base = stack->count();
        ui::IkHandleTool tool(scene, selection);
        QSignalSpy status(&tool, &ui::IkHandleTool::statusChanged);
        QVERIFY(!tool.start());
        QVERIFY(tool.isActive());
        QVERIFY(status.last().at(0).toString().contains("click the start joint"));
        // A click on a joint selects it: that is the pick (a shape or empty space is not).
        selection.setSelection({rig.knee});
        QCOMPARE(tool.startJoint(), rig.knee);
        QVERIFY(status.last().at(0).toString().contains(
            QString::fromStdString(scene.node(rig.knee)->name())));
        CHECK_COUNT_AND_INDEX(stack, base, base);
        selection.setSelection({rig.toe});
        QVERIFY(!tool.isActive());
        CHECK_COUNT_AND_INDEX(stack, base + 1, base + 1);
        const std::vector<NodeId> handles = handlesOf(scene);
        QCOMPARE(handles.size(), std::size_t(1));
        QCOMPARE(scene.node(handles[0])->ikHandle(), (IkHandleAttributes{rig.knee, rig.toe}));
        // The handle is the selection and the current node (what the move tool and the channel
        // box take), though the pick came from inside the click's own selection change.
        QCOMPARE(selection.selected(), std::vector<NodeId>{handles[0]});
        QCOMPARE(selection.current(), handles[0]);
        QVERIFY((goalOf(*scene.node(handles[0])) -
                 position(evaluate(scene, scene.currentFrame()), rig.toe))
                    .norm() < 1e-12);
        // Further selections once the handle is made pick nothing.
        selection.setSelection({rig.hip});
        selection.setSelection({rig.ankle});
        CHECK_COUNT_AND_INDEX(stack, base + 1, base + 1);
    }

    void oneSelectedJointIsTheStartAndShiftClickAddsTheEnd() {
        Scene scene;
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        const int base = scene.undoStack()->count();
        selection.setSelection({rig.hip});
        ui::IkHandleTool tool(scene, selection);
        QVERIFY(!tool.start());
        QCOMPARE(tool.startJoint(), rig.hip);
        selection.toggle(rig.ankle); // Shift+click: the newest selected joint is the pick
        CHECK_COUNT_AND_INDEX(scene.undoStack(), base + 1, base + 1);
        QCOMPARE(scene.node(handlesOf(scene).at(0))->ikHandle(),
                 (IkHandleAttributes{rig.hip, rig.ankle}));
    }

    void whatIsNotATwoBoneChainIsRefusedAndChangesNothing_data() {
        QTest::addColumn<QString>("first");
        QTest::addColumn<QString>("second");
        QTest::newRow("one bone") << "hip"
                                  << "knee";
        QTest::newRow("three bones") << "hip"
                                     << "toe";
        QTest::newRow("not one chain") << "knee"
                                       << "hand";
        QTest::newRow("two roots") << "hip"
                                   << "arm";
    }
    void whatIsNotATwoBoneChainIsRefusedAndChangesNothing() {
        QFETCH(QString, first);
        QFETCH(QString, second);
        Scene scene;
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        const std::map<QString, NodeId> joints{{"hip", rig.hip},
                                               {"knee", rig.knee},
                                               {"toe", rig.toe},
                                               {"hand", rig.hand},
                                               {"arm", rig.arm}};
        QUndoStack *stack = scene.undoStack();
        const int base = stack->count();
        const EvaluatedScene before = evaluate(scene, scene.currentFrame());

        // Selected together: refused at once, the tool stays off.
        ui::IkHandleTool tool(scene, selection);
        QSignalSpy refused(&tool, &ui::IkHandleTool::editRefused);
        selection.setSelection({joints.at(first), joints.at(second)});
        QVERIFY(!tool.start());
        QVERIFY(!tool.isActive());
        QCOMPARE(refused.count(), 1);
        QVERIFY2(refused.last().at(0).toString().contains("not a two-bone chain"),
                 qPrintable(refused.last().at(0).toString()));
        CHECK_COUNT_AND_INDEX(stack, base, base);

        // Clicked one after the other: refused, and the tool waits for a new start joint.
        selection.clear();
        QVERIFY(!tool.start());
        selection.setSelection({joints.at(first)});
        selection.setSelection({joints.at(second)});
        QCOMPARE(refused.count(), 2);
        QVERIFY2(refused.last().at(0).toString().contains("is not two bones below"),
                 qPrintable(refused.last().at(0).toString()));
        QVERIFY(tool.isActive());
        QCOMPARE(tool.startJoint(), kNoNode);
        CHECK_COUNT_AND_INDEX(stack, base, base);
        QVERIFY(handlesOf(scene).empty());
        QVERIFY(samePose(before, evaluate(scene, scene.currentFrame())));
    }

    void createIkHandleRefusesWhatTheDocumentRefuses() {
        Scene scene;
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        const int base = scene.undoStack()->count();
        QString error;
        QVERIFY(!ui::createIkHandle(scene, selection, rig.hip, rig.toe, &error));
        QVERIFY2(error.startsWith("create IK handle:"), qPrintable(error));
        CHECK_COUNT_AND_INDEX(scene.undoStack(), base, base);
        QVERIFY(handlesOf(scene).empty());
    }

    void finishEndsTheToolWithoutAHandle() {
        Scene scene;
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        selection.clear();
        const int base = scene.undoStack()->count();
        ui::IkHandleTool tool(scene, selection);
        QSignalSpy active(&tool, &ui::IkHandleTool::activeChanged);
        tool.start();
        selection.setSelection({rig.hip});
        tool.finish();
        QVERIFY(!tool.isActive());
        QCOMPARE(active.count(), 2);
        selection.setSelection({rig.ankle});
        CHECK_COUNT_AND_INDEX(scene.undoStack(), base, base);
    }

    // What already worked for any node works for the handle: the channel box lists its goal,
    // pole vector and blend, an edit there is one undo step and Set Key keys the channel.
    void theChannelBoxShowsAndKeysTheGoalPoleVectorAndBlend() {
        Scene scene;
        SelectionModel selection(scene);
        const Rig rig = makeRig(scene, selection);
        NodeId handle = kNoNode;
        QString error;
        QVERIFY(ui::createIkHandle(scene, selection, rig.hip, rig.ankle, &error, &handle));
        ui::ChannelBox box(scene, selection);
        box.show();
        auto *table = box.findChild<QTableWidget *>("channels");
        QVERIFY(table);
        QStringList names;
        for (int r = 0; r < table->rowCount(); ++r)
            names << table->item(r, 0)->toolTip();
        for (const char *channel : {"tx", "ty", "tz", "tw", "poleVectorX", "poleVectorY",
                                    "poleVectorZ", "poleVectorW", "ikBlend"})
            QVERIFY2(names.contains(channel), qPrintable(names.join(' ')));
        auto *blend = box.findChild<QLineEdit *>("ikBlend");
        QVERIFY(blend);
        QCOMPARE(blend->text(), QStringLiteral("1"));
        const int steps = scene.undoStack()->count();
        blend->selectAll();
        QTest::keyClicks(blend, "0.25");
        QTest::keyClick(blend, Qt::Key_Return);
        QCOMPARE(scene.node(handle)->value(Channel::IkBlend), 0.25);
        QCOMPARE(scene.undoStack()->count(), steps + 1);
        // Set Key on the blend row keys it at the current frame.
        int row = -1;
        for (int r = 0; r < table->rowCount(); ++r)
            if (table->item(r, 0)->text() == ui::channelLabel(Channel::IkBlend))
                row = r;
        QVERIFY(row >= 0);
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {},
                          table->visualItemRect(table->item(row, 0)).center());
        box.findChild<QAction *>("setKeyAction")->trigger();
        QVERIFY(scene.node(handle)->curve(Channel::IkBlend));
        QCOMPARE(scene.node(handle)->curve(Channel::IkBlend)->size(), std::size_t(1));
        QCOMPARE(scene.node(handle)->valueAt(Channel::IkBlend, scene.currentFrame()), 0.25);
    }
};

QTEST_MAIN(TestUiIkHandleTool)
#include "test_ui_ik_handle_tool.moc"
