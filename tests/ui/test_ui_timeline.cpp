// The timeline: real-time playback on a fake clock (frame = start + floor(elapsed · fps), late
// ticks skip frames, loop or stop at the range end), steps and key jumps, scrubbing the time
// slider at known pixels, the key ticks, and the range and fps fields as undo steps. Playback
// and scrubbing never leave an undo step.
#include "ui_test_util.h"

#include <fourveo/session/playback_controller.h>
#include <fourveo/ui/keymap_shortcuts.h>
#include <fourveo/ui/timeline_panel.h>
#include <fourveo/ui/timeline_range_slider.h>
#include <fourveo/ui/timeline_time_slider.h>

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>

#include <QAction>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalSpy>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <vector>

using namespace fourveo;
using doc::Channel;
using doc::NodeId;

namespace {

// A scene with two groups, A keyed (Tx at 5 and 20, Ty at 12, a rotor key at 30) and B keyed at
// 8, a playback range and a fake clock the controller reads.
struct Fixture {
    doc::Scene scene;
    doc::SelectionModel selection{scene};
    double now = 0.0;
    NodeId a = doc::kNoNode;
    NodeId b = doc::kNoNode;

    explicit Fixture(double start = 1.0, double end = 1000.0, double fps = 24.0) {
        scene.setShapeSource(&doc::test::shapeSource());
        a = addGroup("A");
        b = addGroup("B");
        push(new doc::SetKeysCommand(scene, {{a, Channel::Tx, 5.0, 1.0},
                                             {a, Channel::Tx, 20.0, 2.0},
                                             {a, Channel::Ty, 12.0, 3.0},
                                             {b, Channel::Tz, 8.0, 4.0}}));
        push(new doc::SetRotorKeyCommand(scene, a, 30.0, Rotor4()));
        push(new doc::SetTimeSettingsCommand(scene, {start, end, fps}));
        scene.setCurrentFrame(start);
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
    void useFakeClock(session::PlaybackController &controller) {
        controller.setTimeSource([this] { return now; });
    }
    /// Moves the fake clock to `ms` and runs the tick the timer would run then.
    void tickAt(session::PlaybackController &controller, double ms) {
        now = ms;
        controller.tick();
    }
    int steps() const { return scene.undoStack()->count(); }
};

QToolButton *buttonFor(QWidget &panel, QAction *action) {
    for (auto *button : panel.findChildren<QToolButton *>())
        if (button->defaultAction() == action)
            return button;
    return nullptr;
}

/// Types `text` into a spin box as a user would: select what is there, type, press Enter.
void typeInto(QAbstractSpinBox *field, const QString &text) {
    field->selectAll();
    QTest::keyClicks(field, text);
    QTest::keyClick(field, Qt::Key_Return);
}

} // namespace

class TimelineTest : public QObject {
    Q_OBJECT
private slots:
    // --- PlaybackController ----------------------------------------------------------------

    void playbackAt24FpsShowsStartPlusFloorOfElapsedTimesFps() {
        Fixture f;
        session::PlaybackController controller(f.scene, f.selection);
        f.useFakeClock(controller);
        const int steps = f.steps();
        QSignalSpy playing(&controller, &session::PlaybackController::playingChanged);
        controller.play();
        QVERIFY(controller.isPlaying());
        QCOMPARE(playing.count(), 1);
        QCOMPARE(playing.at(0).at(0).toBool(), true);
        QCOMPARE(f.scene.currentFrame(), 1.0);
        // Integer milliseconds: floor(t · 24 / 1000) is exact integer division.
        for (const int ms : {1, 41, 42, 83, 84, 500, 999, 1000, 2500, 10000, 41000}) {
            f.tickAt(controller, ms);
            QCOMPARE(f.scene.currentFrame(), 1.0 + double(ms * 24 / 1000));
        }
        QVERIFY(controller.isPlaying());
        QCOMPARE(f.steps(), steps);
    }

    void lateTicksSkipTheFramesTheClockPassed() {
        Fixture f;
        session::PlaybackController controller(f.scene, f.selection);
        f.useFakeClock(controller);
        controller.play();
        QSignalSpy frames(&f.scene, &doc::Scene::currentFrameChanged);
        f.tickAt(controller, 200.0); // 4.8 frames late: 2, 3 and 4 are never shown
        f.tickAt(controller, 205.0); // 4.92 frames: still frame 5, no change
        QCOMPARE(frames.count(), 1);
        QCOMPARE(frames.at(0).at(0).toDouble(), 5.0);
        f.tickAt(controller, 1000.0);
        QCOMPARE(frames.count(), 2);
        QCOMPARE(frames.at(1).at(0).toDouble(), 25.0);
    }

    void theNextTickIsScheduledAtTheNextFramesDueTime() {
        Fixture f;
        session::PlaybackController controller(f.scene, f.selection);
        f.useFakeClock(controller);
        QCOMPARE(controller.scheduledDelayMs(), -1);
        controller.play();
        QCOMPARE(controller.scheduledDelayMs(), 42); // frame 2 due at 41.67 ms
        f.tickAt(controller, 50.0);                  // frame 2; frame 3 due at 83.33 ms
        QCOMPARE(f.scene.currentFrame(), 2.0);
        QCOMPARE(controller.scheduledDelayMs(), 34);
        f.tickAt(controller, 130.0); // frame 4 (125 ms); frame 5 due at 166.67 ms
        QCOMPARE(f.scene.currentFrame(), 4.0);
        QCOMPARE(controller.scheduledDelayMs(), 37);
        controller.pause();
        QCOMPARE(controller.scheduledDelayMs(), -1);
    }

    void aTinyFrameRateSchedulesAtMostADayAhead() {
        // Issue 16: fps 1e-300 is a valid scene; the next frame is due 1e303 ms ahead, which
        // was converted to int out of range. The timer waits a day and looks again.
        Fixture f(1.0, 1000.0, 1e-300);
        session::PlaybackController controller(f.scene, f.selection);
        f.useFakeClock(controller);
        controller.play();
        QCOMPARE(controller.scheduledDelayMs(), 86400000);
        f.tickAt(controller, 1e9);
        QCOMPARE(f.scene.currentFrame(), 1.0);
        QCOMPARE(controller.scheduledDelayMs(), 86400000);
        controller.pause();
    }

    void loopingPlaybackWrapsFromTheRangeEndToItsStart() {
        Fixture f(1.0, 10.0);
        session::PlaybackController controller(f.scene, f.selection);
        f.useFakeClock(controller);
        QVERIFY(controller.isLooping());
        controller.play();
        f.tickAt(controller, 375.0); // 9 frames on: the last one
        QCOMPARE(f.scene.currentFrame(), 10.0);
        f.tickAt(controller, 417.0); // 10 frames on: back to the first
        QCOMPARE(f.scene.currentFrame(), 1.0);
        f.tickAt(controller, 1000.0); // 24 frames on: 1 + 24 mod 10
        QCOMPARE(f.scene.currentFrame(), 5.0);
        f.tickAt(controller, 10000.0); // 240 frames on: 1 + 240 mod 10
        QCOMPARE(f.scene.currentFrame(), 1.0);
        QVERIFY(controller.isPlaying());
    }

    void playbackWithoutLoopStopsAtTheRangeEnd() {
        Fixture f(1.0, 10.0);
        session::PlaybackController controller(f.scene, f.selection);
        f.useFakeClock(controller);
        const int steps = f.steps();
        controller.setLooping(false);
        controller.play();
        QSignalSpy playing(&controller, &session::PlaybackController::playingChanged);
        f.tickAt(controller, 375.0);
        QCOMPARE(f.scene.currentFrame(), 10.0);
        QVERIFY(controller.isPlaying());
        f.tickAt(controller, 1000.0);
        QCOMPARE(f.scene.currentFrame(), 10.0);
        QVERIFY(!controller.isPlaying());
        QCOMPARE(playing.count(), 1);
        QCOMPARE(playing.at(0).at(0).toBool(), false);
        // Play at the end replays the range from its start.
        f.now = 2000.0;
        controller.play();
        QCOMPARE(f.scene.currentFrame(), 1.0);
        QCOMPARE(f.steps(), steps);
    }

    void theRateComesFromTheTimeSettingsAndANewRatePlaysOnFromTheCurrentFrame() {
        Fixture f(1.0, 1000.0, 30.0);
        session::PlaybackController controller(f.scene, f.selection);
        f.useFakeClock(controller);
        controller.play();
        f.tickAt(controller, 1000.0);
        QCOMPARE(f.scene.currentFrame(), 31.0);
        f.push(new doc::SetTimeSettingsCommand(f.scene, {1.0, 1000.0, 60.0}));
        f.tickAt(controller, 1500.0); // 0.5 s at 60 fps from frame 31
        QCOMPARE(f.scene.currentFrame(), 61.0);
    }

    void aFrameSetDuringPlaybackPlaysOnFromThere() {
        Fixture f;
        session::PlaybackController controller(f.scene, f.selection);
        f.useFakeClock(controller);
        controller.play();
        f.tickAt(controller, 100.0);
        QCOMPARE(f.scene.currentFrame(), 3.0);
        controller.stepForward();
        QCOMPARE(f.scene.currentFrame(), 4.0);
        f.tickAt(controller, 142.0); // one frame after the step
        QCOMPARE(f.scene.currentFrame(), 5.0);
    }

    void stepsMoveOneWholeFrameAndWrapAroundTheRange() {
        Fixture f(1.0, 10.0);
        session::PlaybackController controller(f.scene, f.selection);
        const int steps = f.steps();
        f.scene.setCurrentFrame(5.0);
        controller.stepForward();
        QCOMPARE(f.scene.currentFrame(), 6.0);
        controller.stepBack();
        controller.stepBack();
        QCOMPARE(f.scene.currentFrame(), 4.0);
        f.scene.setCurrentFrame(5.5);
        controller.stepForward();
        QCOMPARE(f.scene.currentFrame(), 6.0);
        f.scene.setCurrentFrame(5.5);
        controller.stepBack();
        QCOMPARE(f.scene.currentFrame(), 5.0);
        f.scene.setCurrentFrame(10.0);
        controller.stepForward();
        QCOMPARE(f.scene.currentFrame(), 1.0);
        controller.stepBack();
        QCOMPARE(f.scene.currentFrame(), 10.0);
        controller.goToStart();
        QCOMPARE(f.scene.currentFrame(), 1.0);
        controller.goToEnd();
        QCOMPARE(f.scene.currentFrame(), 10.0);
        QCOMPARE(f.steps(), steps);
    }

    void keyJumpsVisitTheSelectedNodesCurveAndRotorKeys() {
        Fixture f;
        session::PlaybackController controller(f.scene, f.selection);
        const int steps = f.steps();
        f.selection.setSelection({f.a});
        QCOMPARE(controller.keyFrames(), (std::vector<double>{5.0, 12.0, 20.0, 30.0}));
        for (const double expected : {5.0, 12.0, 20.0, 30.0}) {
            controller.nextKey();
            QCOMPARE(f.scene.currentFrame(), expected);
        }
        controller.nextKey(); // beyond the last key: nothing
        QCOMPARE(f.scene.currentFrame(), 30.0);
        for (const double expected : {20.0, 12.0, 5.0}) {
            controller.previousKey();
            QCOMPARE(f.scene.currentFrame(), expected);
        }
        controller.previousKey(); // before the first key: nothing
        QCOMPARE(f.scene.currentFrame(), 5.0);
        // B's key at 8 counts once B is selected too.
        f.selection.setSelection({f.a, f.b});
        controller.nextKey();
        QCOMPARE(f.scene.currentFrame(), 8.0);
        // Between keys: the nearest one on either side.
        f.scene.setCurrentFrame(15.5);
        controller.previousKey();
        QCOMPARE(f.scene.currentFrame(), 12.0);
        QCOMPARE(f.steps(), steps);
    }

    void keyJumpsDoNothingWithoutASelection() {
        Fixture f;
        session::PlaybackController controller(f.scene, f.selection);
        f.scene.setCurrentFrame(10.0);
        controller.nextKey();
        controller.previousKey();
        QCOMPARE(f.scene.currentFrame(), 10.0);
        QVERIFY(controller.keyFrames().empty());
    }

    // --- TimeSlider --------------------------------------------------------------------------

    void theRangeFieldsAreNamedStartAndEnd() {
        Fixture f(1.0, 120.0);
        ui::RangeSlider range(f.scene);
        QStringList names;
        for (const QLabel *label : range.findChildren<QLabel *>()) {
            if (label->buddy() == range.startField())
                names << label->text();
            if (label->buddy() == range.endField())
                names << label->text();
        }
        QCOMPARE(names, QStringList({"Start", "End"}));
    }

    void theTimeSlidersFrameNumbersNeverRunTogetherAndTheLastFrameKeepsItsNumber() {
        Fixture f(1.0, 120.0);
        ui::TimeSlider slider(f.scene, f.selection);
        slider.show();
        QVERIFY(QTest::qWaitForWindowExposed(&slider));
        // Every width from a narrow dock to a wide screen, the studio's 1100 or so among them
        // (where "115" and a flipped "120" used to meet as "115120").
        for (int width = 240; width <= 1800; width += 3) {
            slider.resize(width, 40);
            const auto labels = slider.frameLabels();
            QVERIFY2(!labels.empty(), qPrintable(QString("no numbers at width %1").arg(width)));
            for (std::size_t i = 1; i < labels.size(); ++i)
                QVERIFY2(labels[i - 1].rect.right() + 2 < labels[i].rect.left(),
                         qPrintable(QString("width %1: %2 runs into %3")
                                        .arg(width)
                                        .arg(labels[i - 1].text, labels[i].text)));
            for (const auto &label : labels)
                QVERIFY(label.rect.left() >= 0 && label.rect.right() < width);
            // When the numbering reaches the range's end, the end keeps its number.
            const double step = labels.size() > 1 ? labels[1].frame - labels[0].frame : 1.0;
            if (std::fmod(120.0, step) == 0.0)
                QCOMPARE(labels.back().frame, 120.0);
        }
    }

    void aRangeBeyondAnyIntegerIsNumberedAndPaintedWithoutOverflow_data() {
        QTest::addColumn<double>("start");
        QTest::addColumn<double>("end");
        QTest::addColumn<QString>("lastLabel"); // a part of the last number
        // Issue 16: a scene's end of 1e20 is valid; the ruler converted frames to qlonglong
        // (undefined beyond 9.2e18) and stopped its steps at 1e12, 1e8 labels a paint.
        QTest::newRow("0 to 1e20") << 0.0 << 1e20 << "e+";
        QTest::newRow("-1e300 to 1e300") << -1e300 << 1e300 << "e+";
        // A range where one frame is below the spacing of doubles: the steps cannot advance.
        QTest::newRow("1e17 to 1e17 + 64") << 1e17 << 1e17 + 64 << "";
    }
    void aRangeBeyondAnyIntegerIsNumberedAndPaintedWithoutOverflow() {
        QFETCH(double, start);
        QFETCH(double, end);
        QFETCH(QString, lastLabel);
        Fixture f(start, end);
        ui::TimeSlider slider(f.scene, f.selection);
        slider.resize(800, 40);
        slider.show();
        QVERIFY(QTest::qWaitForWindowExposed(&slider));
        const auto labels = slider.frameLabels();
        QVERIFY(labels.size() < 800); // a handful of numbers, not one per step of 1e12
        for (std::size_t i = 1; i < labels.size(); ++i)
            QVERIFY(labels[i - 1].frame < labels[i].frame);
        if (!lastLabel.isEmpty()) {
            QVERIFY(!labels.empty());
            QVERIFY2(labels.back().text.contains(lastLabel), qPrintable(labels.back().text));
        }
        slider.repaint(); // paints ticks, numbers and the current frame's number
        const QImage shot = slider.grab().toImage();
        QCOMPARE(shot.width(), slider.width() * int(shot.devicePixelRatio()));
    }

    void clickingTheTimeSliderAtAKnownXSetsThatFrame() {
        Fixture f(1.0, 120.0);
        ui::TimeSlider slider(f.scene, f.selection);
        slider.resize(2 * ui::TimeSlider::kMargin + 1200, 40); // 120 frames, 10 pixels each
        slider.show();
        QVERIFY(QTest::qWaitForWindowExposed(&slider));
        QCOMPARE(slider.pixelsPerFrame(), 10.0);
        QCOMPARE(slider.xForFrame(50.0), ui::TimeSlider::kMargin + 495.0);
        const int steps = f.steps();
        const int y = slider.height() / 2;
        // Frame 50's cell is [kMargin + 490, kMargin + 500).
        QTest::mouseClick(&slider, Qt::LeftButton, {}, QPoint(ui::TimeSlider::kMargin + 490, y));
        QCOMPARE(f.scene.currentFrame(), 50.0);
        QTest::mouseClick(&slider, Qt::LeftButton, {}, QPoint(ui::TimeSlider::kMargin + 499, y));
        QCOMPARE(f.scene.currentFrame(), 50.0);
        QTest::mouseClick(&slider, Qt::LeftButton, {}, QPoint(ui::TimeSlider::kMargin + 500, y));
        QCOMPARE(f.scene.currentFrame(), 51.0);
        // Outside the ruler the frame clamps to the range.
        QTest::mouseClick(&slider, Qt::LeftButton, {}, QPoint(0, y));
        QCOMPARE(f.scene.currentFrame(), 1.0);
        QTest::mouseClick(&slider, Qt::LeftButton, {}, QPoint(slider.width() - 1, y));
        QCOMPARE(f.scene.currentFrame(), 120.0);
        QCOMPARE(f.steps(), steps);
    }

    void draggingTheTimeSliderScrubsWholeFramesWithoutUndoSteps() {
        Fixture f(1.0, 120.0);
        ui::TimeSlider slider(f.scene, f.selection);
        slider.resize(2 * ui::TimeSlider::kMargin + 1200, 40);
        slider.show();
        QVERIFY(QTest::qWaitForWindowExposed(&slider));
        const int steps = f.steps();
        const int y = slider.height() / 2;
        QSignalSpy scrub(&slider, &ui::TimeSlider::scrubStarted);
        QTest::mousePress(&slider, Qt::LeftButton, {}, QPoint(ui::TimeSlider::kMargin + 93, y));
        QCOMPARE(f.scene.currentFrame(), 10.0);
        QCOMPARE(scrub.count(), 1);
        QTest::mouseMove(&slider, QPoint(ui::TimeSlider::kMargin + 297, y));
        QCOMPARE(f.scene.currentFrame(), 30.0);
        QTest::mouseMove(&slider, QPoint(ui::TimeSlider::kMargin + 651, y));
        QCOMPARE(f.scene.currentFrame(), 66.0);
        QTest::mouseRelease(&slider, Qt::LeftButton, {}, QPoint(ui::TimeSlider::kMargin + 651, y));
        // After the release, moving does not scrub.
        QTest::mouseMove(&slider, QPoint(ui::TimeSlider::kMargin + 15, y));
        QCOMPARE(f.scene.currentFrame(), 66.0);
        QCOMPARE(f.steps(), steps);
    }

    void keyTicksShowTheSelectedNodesKeysAndFollowEdits() {
        Fixture f(1.0, 120.0);
        ui::TimeSlider slider(f.scene, f.selection);
        QVERIFY(slider.keyFrames().empty());
        f.selection.setSelection({f.a});
        QCOMPARE(slider.keyFrames(), (std::vector<double>{5.0, 12.0, 20.0, 30.0}));
        f.push(new doc::SetKeysCommand(f.scene, {{f.a, Channel::Sw, 40.0, 2.0}}));
        QCOMPARE(slider.keyFrames(), (std::vector<double>{5.0, 12.0, 20.0, 30.0, 40.0}));
        f.scene.undoStack()->undo();
        QCOMPARE(slider.keyFrames(), (std::vector<double>{5.0, 12.0, 20.0, 30.0}));
        f.scene.undoStack()->redo();
        QCOMPARE(slider.keyFrames(), (std::vector<double>{5.0, 12.0, 20.0, 30.0, 40.0}));
        // A key on an unselected node is not shown.
        f.push(new doc::SetKeysCommand(f.scene, {{f.b, Channel::Tx, 50.0, 2.0}}));
        QCOMPARE(slider.keyFrames(), (std::vector<double>{5.0, 12.0, 20.0, 30.0, 40.0}));
        f.selection.setSelection({f.b});
        QCOMPARE(slider.keyFrames(), (std::vector<double>{8.0, 50.0}));
        f.push(new doc::DeleteNodesCommand(f.scene, {f.b}));
        QVERIFY(slider.keyFrames().empty());
        f.selection.clear();
        QVERIFY(slider.keyFrames().empty());
    }

    void keyTicksArePaintedRedAtTheirFrames() {
        Fixture f(1.0, 120.0);
        ui::TimeSlider slider(f.scene, f.selection);
        slider.resize(2 * ui::TimeSlider::kMargin + 1200, 40);
        f.selection.setSelection({f.a});
        f.scene.setCurrentFrame(60.0);
        const QImage image = slider.grab().toImage();
        const int y = image.height() - 3;
        auto isRed = [&](double frame) {
            const QColor c = image.pixelColor(int(std::lround(slider.xForFrame(frame))), y);
            return c.red() > 180 && c.green() < 90 && c.blue() < 90;
        };
        for (const double key : {5.0, 12.0, 20.0, 30.0})
            QVERIFY2(isRed(key), QByteArray::number(key));
        for (const double other : {8.0, 25.0, 60.0, 100.0})
            QVERIFY2(!isRed(other), QByteArray::number(other));
    }

    // --- RangeSlider ---------------------------------------------------------------------------

    void editingTheRangeEndPushesOneUndoStepAndUndoRestoresIt() {
        Fixture f(1.0, 120.0);
        ui::RangeSlider range(f.scene);
        range.show();
        QCOMPARE(range.startField()->text(), QStringLiteral("1"));
        QCOMPARE(range.endField()->text(), QStringLiteral("120"));
        const int steps = f.steps();
        typeInto(range.endField(), QStringLiteral("200"));
        QCOMPARE(f.scene.timeSettings(), (doc::TimeSettings{1.0, 200.0, 24.0}));
        QCOMPARE(f.steps(), steps + 1);
        f.scene.undoStack()->undo();
        QCOMPARE(f.scene.timeSettings(), (doc::TimeSettings{1.0, 120.0, 24.0}));
        QCOMPARE(range.endField()->text(), QStringLiteral("120"));
        f.scene.undoStack()->redo();
        QCOMPARE(range.endField()->text(), QStringLiteral("200"));
    }

    void editingTheRangeStartKeepsTheEnd() {
        Fixture f(1.0, 120.0);
        ui::RangeSlider range(f.scene);
        range.show();
        const int steps = f.steps();
        typeInto(range.startField(), QStringLiteral("10"));
        QCOMPARE(f.scene.timeSettings(), (doc::TimeSettings{10.0, 120.0, 24.0}));
        QCOMPARE(f.steps(), steps + 1);
        f.scene.undoStack()->undo();
        QCOMPARE(f.scene.timeSettings(), (doc::TimeSettings{1.0, 120.0, 24.0}));
        QCOMPARE(range.startField()->text(), QStringLiteral("1"));
    }

    void aRangeEndingBeforeItsStartPushesNothingAndShowsTheOldEnd() {
        Fixture f(1.0, 120.0);
        ui::RangeSlider range(f.scene);
        range.show();
        QSignalSpy refused(&range, &ui::RangeSlider::editRefused);
        const int steps = f.steps();
        typeInto(range.endField(), QStringLiteral("0"));
        QCOMPARE(f.steps(), steps);
        QCOMPARE(f.scene.timeSettings(), (doc::TimeSettings{1.0, 120.0, 24.0}));
        QCOMPARE(range.endField()->text(), QStringLiteral("120"));
        QCOMPARE(refused.count(), 1);
        typeInto(range.startField(), QStringLiteral("121"));
        QCOMPARE(f.steps(), steps);
        QCOMPARE(range.startField()->text(), QStringLiteral("1"));
        QCOMPARE(refused.count(), 2);
    }

    // --- TimelinePanel -------------------------------------------------------------------------

    void theButtonsTooltipsNameTheShortcutsOfTheKeymap() {
        Fixture f;
        ui::TimelinePanel panel(f.scene, f.selection);
        const std::vector<std::pair<QAction *, ui::StudioAction>> keyed{
            {panel.playAction(), ui::StudioAction::Play},
            {panel.stepForwardAction(), ui::StudioAction::StepForward},
            {panel.stepBackAction(), ui::StudioAction::StepBack}};
        // The main window owns the shortcuts: without them the tips name no keys.
        for (QAction *action :
             {panel.goToStartAction(), panel.previousKeyAction(), panel.stepBackAction(),
              panel.playAction(), panel.stepForwardAction(), panel.nextKeyAction(),
              panel.goToEndAction(), panel.loopAction()}) {
            QVERIFY(action->shortcut().isEmpty());
            QVERIFY(buttonFor(panel, action));
        }
        QCOMPARE(panel.playAction()->toolTip(), QStringLiteral("Play / pause"));
        for (const auto &[action, which] : keyed)
            action->setShortcuts(ui::shortcutsFor(ui::KeymapChoice::Maya, which));
        QCOMPARE(panel.playAction()->toolTip(), QStringLiteral("Play / pause (Alt+V or Space)"));
        QCOMPARE(panel.playAction()->statusTip(), panel.playAction()->toolTip());
        QCOMPARE(panel.stepForwardAction()->toolTip(),
                 QStringLiteral("Step forward one frame (Alt+.)"));
        QCOMPARE(panel.stepBackAction()->toolTip(), QStringLiteral("Step back one frame (Alt+,)"));
        // Another keymap, other keys in the tips; playing (which renames the button) keeps them.
        for (const auto &[action, which] : keyed)
            action->setShortcuts(ui::shortcutsFor(ui::KeymapChoice::Blender, which));
        QCOMPARE(panel.playAction()->toolTip(), QStringLiteral("Play / pause (Space)"));
        panel.playAction()->trigger();
        QCOMPARE(panel.playAction()->text(), QStringLiteral("Pause"));
        QCOMPARE(panel.playAction()->toolTip(), QStringLiteral("Play / pause (Space)"));
        panel.playAction()->trigger();
        QCOMPARE(panel.stepForwardAction()->toolTip(),
                 QStringLiteral("Step forward one frame (Right)"));
    }

    void thePanelsButtonsDriveThePlaybackWithoutUndoSteps() {
        Fixture f(1.0, 120.0);
        ui::TimelinePanel panel(f.scene, f.selection);
        f.useFakeClock(*panel.controller());
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        f.selection.setSelection({f.a});
        const int steps = f.steps();
        QTest::mouseClick(buttonFor(panel, panel.stepForwardAction()), Qt::LeftButton);
        QCOMPARE(f.scene.currentFrame(), 2.0);
        QCOMPARE(panel.currentFrameField()->text(), QStringLiteral("2"));
        QTest::mouseClick(buttonFor(panel, panel.nextKeyAction()), Qt::LeftButton);
        QCOMPARE(f.scene.currentFrame(), 5.0);
        QTest::mouseClick(buttonFor(panel, panel.nextKeyAction()), Qt::LeftButton);
        QCOMPARE(f.scene.currentFrame(), 12.0);
        QTest::mouseClick(buttonFor(panel, panel.previousKeyAction()), Qt::LeftButton);
        QCOMPARE(f.scene.currentFrame(), 5.0);
        QTest::mouseClick(buttonFor(panel, panel.stepBackAction()), Qt::LeftButton);
        QCOMPARE(f.scene.currentFrame(), 4.0);
        QTest::mouseClick(buttonFor(panel, panel.goToEndAction()), Qt::LeftButton);
        QCOMPARE(f.scene.currentFrame(), 120.0);
        QTest::mouseClick(buttonFor(panel, panel.goToStartAction()), Qt::LeftButton);
        QCOMPARE(f.scene.currentFrame(), 1.0);

        QTest::mouseClick(buttonFor(panel, panel.playAction()), Qt::LeftButton);
        QVERIFY(panel.controller()->isPlaying());
        QVERIFY(panel.playAction()->isChecked());
        f.tickAt(*panel.controller(), 500.0);
        QCOMPARE(f.scene.currentFrame(), 13.0);
        QTest::mouseClick(buttonFor(panel, panel.playAction()), Qt::LeftButton);
        QVERIFY(!panel.controller()->isPlaying());
        QVERIFY(!panel.playAction()->isChecked());

        // The loop toggle: off, playback stops at the end.
        QVERIFY(panel.loopAction()->isChecked());
        QTest::mouseClick(buttonFor(panel, panel.loopAction()), Qt::LeftButton);
        QVERIFY(!panel.controller()->isLooping());
        f.scene.setCurrentFrame(119.0);
        panel.playAction()->trigger();
        f.tickAt(*panel.controller(), 5000.0);
        QCOMPARE(f.scene.currentFrame(), 120.0);
        QVERIFY(!panel.playAction()->isChecked());
        QCOMPARE(f.steps(), steps);
    }

    void scrubbingThePanelsTimeSliderPausesPlayback() {
        Fixture f(1.0, 120.0);
        ui::TimelinePanel panel(f.scene, f.selection);
        f.useFakeClock(*panel.controller());
        panel.resize(900, 80);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const int steps = f.steps();
        panel.controller()->play();
        ui::TimeSlider *slider = panel.timeSlider();
        const QPoint at(int(slider->xForFrame(60.0)), slider->height() / 2);
        QTest::mouseClick(slider, Qt::LeftButton, {}, at);
        QVERIFY(!panel.controller()->isPlaying());
        QVERIFY(!panel.playAction()->isChecked());
        QCOMPARE(f.scene.currentFrame(), 60.0);
        QCOMPARE(f.steps(), steps);
    }

    void theCurrentFrameFieldSetsTheFrameWithoutAnUndoStep() {
        Fixture f(1.0, 120.0);
        ui::TimelinePanel panel(f.scene, f.selection);
        panel.show();
        const int steps = f.steps();
        typeInto(panel.currentFrameField(), QStringLiteral("42"));
        QCOMPARE(f.scene.currentFrame(), 42.0);
        QCOMPARE(f.steps(), steps);
        f.scene.setCurrentFrame(7.5);
        QCOMPARE(panel.currentFrameField()->text(), QStringLiteral("7.5"));
    }

    void theFpsFieldPushesOneUndoStepAndRefusesZero() {
        Fixture f(1.0, 120.0);
        ui::TimelinePanel panel(f.scene, f.selection);
        panel.show();
        QSignalSpy refused(&panel, &ui::TimelinePanel::editRefused);
        QCOMPARE(panel.fpsField()->text(), QStringLiteral("24"));
        const int steps = f.steps();
        typeInto(panel.fpsField(), QStringLiteral("29.97"));
        QCOMPARE(f.scene.timeSettings(), (doc::TimeSettings{1.0, 120.0, 29.97}));
        QCOMPARE(f.steps(), steps + 1);
        f.scene.undoStack()->undo();
        QCOMPARE(f.scene.timeSettings().fps, 24.0);
        QCOMPARE(panel.fpsField()->text(), QStringLiteral("24"));
        const int index = f.scene.undoStack()->index();
        typeInto(panel.fpsField(), QStringLiteral("0"));
        QCOMPARE(f.scene.undoStack()->index(), index);
        QCOMPARE(f.steps(), steps + 1); // the undone step is still there to redo
        QCOMPARE(f.scene.timeSettings().fps, 24.0);
        QCOMPARE(panel.fpsField()->text(), QStringLiteral("24"));
        QCOMPARE(refused.count(), 1);
    }
};

QTEST_MAIN(TimelineTest)
#include "test_ui_timeline.moc"
