#pragma once
// The playback clock: play and pause, frame steps, key jumps and Maya's real-time playback.
// It only moves Scene::currentFrame (playback state, never an undo step); the widgets and the
// main window's shortcuts drive it through its slots.
#include <fourveo/document/types.h>

#include <QElapsedTimer>
#include <QObject>

#include <functional>
#include <vector>

class QTimer;

namespace fourveo::doc {
class Scene;
class SelectionModel;
struct ChangeEvent;
} // namespace fourveo::doc

namespace fourveo::session {

class PlaybackController : public QObject {
    Q_OBJECT
public:
    PlaybackController(doc::Scene &scene, doc::SelectionModel &selection,
                       QObject *parent = nullptr);
    ~PlaybackController() override;

    bool isPlaying() const { return m_playing; }
    /// On: playback wraps from the range end to its start. Off: it stops at the range end.
    bool isLooping() const { return m_looping; }

    /// Milliseconds on a monotonic clock. Playback reads the time only through this, so a test
    /// can drive it with a fake clock; unset (empty function), it is a QElapsedTimer.
    void setTimeSource(std::function<double()> nowMs);
    double nowMs() const;

    /// The delay of the single-shot timer the last tick scheduled: the time until the next
    /// frame is due, rounded up to whole milliseconds (−1 when not playing).
    int scheduledDelayMs() const { return m_scheduledDelayMs; }

    /// The selected nodes' key frames (all their curves' keys and rotor keys), ascending.
    std::vector<double> keyFrames() const;

public slots:
    void play();
    void pause();
    void setPlaying(bool playing);
    void togglePlaying();
    void setLooping(bool looping);
    /// One whole frame on or back; past either end of the playback range it wraps around, as
    /// Maya's Alt+. and Alt+, do.
    void stepForward();
    void stepBack();
    /// The nearest key frame of the selected nodes after (before) the current frame; nothing
    /// happens when there is none.
    void nextKey();
    void previousKey();
    void goToStart();
    void goToEnd();
    /// Real-time playback's step, run by the timer: shows the frame the clock has reached,
    /// start + floor(elapsed · fps) (frames are skipped when a tick comes late), and schedules
    /// the next tick at the next frame's due time. Does nothing when not playing.
    void tick();

signals:
    void playingChanged(bool playing);
    void loopingChanged(bool looping);

private:
    /// Starts the clock again at the current frame (the range start when that is outside the
    /// range or, for play without looping, at its end).
    void restartClock(bool fromPlay);
    void setFrame(double frame);
    void onSceneChanged(const doc::ChangeEvent &event);
    void onCurrentFrameChanged(double frame);

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    QTimer *m_timer = nullptr;
    QElapsedTimer m_elapsed;
    std::function<double()> m_timeSource;
    bool m_playing = false;
    bool m_looping = true;
    double m_startMs = 0.0;    ///< the clock's time when the frame m_startFrame was shown
    double m_startFrame = 0.0; ///< moved back a range length on each wrap, so ticks stay exact
    bool m_settingFrame = false;
    int m_scheduledDelayMs = -1;
};

} // namespace fourveo::session
