#pragma once
// The timeline dock: the time slider with the current-frame field and Maya's playback buttons on
// one row, the range fields, the frame rate and the loop toggle on the next. The actions carry the
// studio's shortcuts (docs/architecture.md) in their tooltips but no shortcuts: the main window
// owns those and puts these actions in its menus.
#include <QWidget>

class QAction;
class QDoubleSpinBox;

namespace fourveo::doc {
class Scene;
class SelectionModel;
struct ChangeEvent;
} // namespace fourveo::doc

namespace fourveo::session {
class PlaybackController;
}

namespace fourveo::ui {

class RangeSlider;
class TimeSlider;
class TimelineNumberField;

class TimelinePanel : public QWidget {
    Q_OBJECT
public:
    TimelinePanel(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent = nullptr);

    session::PlaybackController *controller() const { return m_controller; }
    TimeSlider *timeSlider() const { return m_timeSlider; }
    RangeSlider *rangeSlider() const { return m_rangeSlider; }
    QDoubleSpinBox *currentFrameField() const;
    QDoubleSpinBox *fpsField() const;

    QAction *goToStartAction() const { return m_goToStart; }
    QAction *previousKeyAction() const { return m_previousKey; }
    QAction *stepBackAction() const { return m_stepBack; }
    /// Checkable: checked while playing.
    QAction *playAction() const { return m_play; }
    QAction *stepForwardAction() const { return m_stepForward; }
    QAction *nextKeyAction() const { return m_nextKey; }
    QAction *goToEndAction() const { return m_goToEnd; }
    /// Checkable: checked while playback loops.
    QAction *loopAction() const { return m_loop; }

signals:
    /// An edit was refused; `message` says why (translated), for the status bar.
    void editRefused(const QString &message);

private:
    QAction *makeAction(const QString &text, const QString &toolTip, int icon);
    void showPlaying(bool playing);
    void commitFps();
    void onSceneChanged(const doc::ChangeEvent &event);

    doc::Scene &m_scene;
    session::PlaybackController *m_controller = nullptr;
    TimeSlider *m_timeSlider = nullptr;
    RangeSlider *m_rangeSlider = nullptr;
    TimelineNumberField *m_currentFrame = nullptr;
    TimelineNumberField *m_fps = nullptr;
    double m_shownFps = 0.0;
    QAction *m_goToStart = nullptr;
    QAction *m_previousKey = nullptr;
    QAction *m_stepBack = nullptr;
    QAction *m_play = nullptr;
    QAction *m_stepForward = nullptr;
    QAction *m_nextKey = nullptr;
    QAction *m_goToEnd = nullptr;
    QAction *m_loop = nullptr;
};

} // namespace fourveo::ui
