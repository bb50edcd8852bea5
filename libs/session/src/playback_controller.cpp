#include <fourveo/session/playback_controller.h>

#include <fourveo/document/key_frames.h>

#include <fourveo/document/change_event.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>

#include <QTimer>

#include <algorithm>
#include <cmath>

namespace fourveo::session {

namespace {

// Frames a hair's breadth off a whole frame (floating-point sums of 1000/fps) count as on it.
constexpr double kFrameEpsilon = 1e-9;

/// The whole frames playback shows: ceil(start) … floor(end); empty when last < first.
struct WholeRange {
    double first;
    double last;
    bool empty() const { return last < first; }
    double length() const { return last - first + 1.0; }
};

WholeRange wholeRange(const doc::TimeSettings &t) {
    return {std::ceil(t.start - kFrameEpsilon), std::floor(t.end + kFrameEpsilon)};
}

} // namespace

PlaybackController::PlaybackController(doc::Scene &scene, doc::SelectionModel &selection,
                                       QObject *parent)
    : QObject(parent)
    , m_scene(scene)
    , m_selection(selection)
    , m_timer(new QTimer(this)) {
    m_elapsed.start();
    m_timer->setSingleShot(true);
    // A coarse timer may fire 5% late every frame; the clock would absorb it, but as skipped
    // frames.
    m_timer->setTimerType(Qt::PreciseTimer);
    connect(m_timer, &QTimer::timeout, this, &PlaybackController::tick);
    connect(&m_scene, &doc::Scene::changed, this, &PlaybackController::onSceneChanged);
    connect(&m_scene, &doc::Scene::currentFrameChanged, this,
            &PlaybackController::onCurrentFrameChanged);
}

PlaybackController::~PlaybackController() = default;

void PlaybackController::setTimeSource(std::function<double()> nowMs) {
    m_timeSource = std::move(nowMs);
    if (m_playing)
        restartClock(false);
}

double PlaybackController::nowMs() const {
    return m_timeSource ? m_timeSource() : double(m_elapsed.nsecsElapsed()) / 1e6;
}

std::vector<double> PlaybackController::keyFrames() const {
    return doc::keyFramesOf(m_scene, m_selection.selected());
}

void PlaybackController::play() {
    setPlaying(true);
}

void PlaybackController::pause() {
    setPlaying(false);
}

void PlaybackController::togglePlaying() {
    setPlaying(!m_playing);
}

void PlaybackController::setPlaying(bool playing) {
    if (playing == m_playing)
        return;
    if (playing && wholeRange(m_scene.timeSettings()).empty())
        return; // a range without a whole frame has nothing to play
    m_playing = playing;
    if (playing) {
        restartClock(true);
    } else {
        m_timer->stop();
        m_scheduledDelayMs = -1;
    }
    emit playingChanged(playing);
    if (playing)
        tick(); // shows the first frame now and schedules the next
}

void PlaybackController::setLooping(bool looping) {
    if (looping == m_looping)
        return;
    m_looping = looping;
    emit loopingChanged(looping);
}

void PlaybackController::restartClock(bool fromPlay) {
    const WholeRange range = wholeRange(m_scene.timeSettings());
    double frame = std::floor(m_scene.currentFrame() + kFrameEpsilon);
    // Play at the range end without looping replays the range, as Maya's "play once" does.
    if (frame < range.first || frame > range.last ||
        (fromPlay && !m_looping && frame >= range.last))
        frame = range.first;
    m_startFrame = frame;
    m_startMs = nowMs();
}

void PlaybackController::tick() {
    if (!m_playing)
        return;
    const doc::TimeSettings &t = m_scene.timeSettings();
    const WholeRange range = wholeRange(t);
    if (range.empty()) {
        pause();
        return;
    }
    const double now = nowMs();
    const double elapsed = std::max(0.0, now - m_startMs);
    const double ticks = std::floor(elapsed * t.fps / 1000.0 + kFrameEpsilon);
    double frame = m_startFrame + ticks;
    if (frame > range.last) {
        if (!m_looping) {
            setFrame(range.last);
            pause();
            return;
        }
        // Wrap by moving the clock's start frame, so later ticks keep counting from one origin.
        m_startFrame -= std::floor((frame - range.first) / range.length()) * range.length();
        frame = m_startFrame + ticks;
    }
    setFrame(frame);
    const double due = m_startMs + (ticks + 1.0) * 1000.0 / t.fps;
    // A scene's fps may be tiny (1e-300 is valid): the delay is clamped to a day before the
    // conversion to int, which is undefined beyond its range; the timer re-arms each frame.
    m_scheduledDelayMs = int(std::clamp(std::ceil(due - now), 0.0, 86400000.0));
    m_timer->start(m_scheduledDelayMs);
}

void PlaybackController::setFrame(double frame) {
    m_settingFrame = true;
    m_scene.setCurrentFrame(frame);
    m_settingFrame = false;
}

void PlaybackController::stepForward() {
    const WholeRange range = wholeRange(m_scene.timeSettings());
    if (range.empty())
        return;
    double frame = std::floor(m_scene.currentFrame() + kFrameEpsilon) + 1.0;
    if (frame < range.first || frame > range.last)
        frame = range.first;
    m_scene.setCurrentFrame(frame);
}

void PlaybackController::stepBack() {
    const WholeRange range = wholeRange(m_scene.timeSettings());
    if (range.empty())
        return;
    double frame = std::ceil(m_scene.currentFrame() - kFrameEpsilon) - 1.0;
    if (frame < range.first || frame > range.last)
        frame = range.last;
    m_scene.setCurrentFrame(frame);
}

void PlaybackController::nextKey() {
    const std::vector<double> frames = keyFrames();
    const double current = m_scene.currentFrame();
    const auto it = std::upper_bound(frames.begin(), frames.end(), current + kFrameEpsilon);
    if (it != frames.end())
        m_scene.setCurrentFrame(*it);
}

void PlaybackController::previousKey() {
    const std::vector<double> frames = keyFrames();
    const double current = m_scene.currentFrame();
    const auto it = std::lower_bound(frames.begin(), frames.end(), current - kFrameEpsilon);
    if (it != frames.begin())
        m_scene.setCurrentFrame(*std::prev(it));
}

void PlaybackController::goToStart() {
    m_scene.setCurrentFrame(m_scene.timeSettings().start);
}

void PlaybackController::goToEnd() {
    m_scene.setCurrentFrame(m_scene.timeSettings().end);
}

void PlaybackController::onSceneChanged(const doc::ChangeEvent &event) {
    // A new rate or range (or a loaded file) starts the clock again where playback stands.
    using Kind = doc::ChangeEvent::Kind;
    if (m_playing && (event.kind == Kind::TimeSettingsChanged || event.kind == Kind::SceneReset))
        restartClock(false);
}

void PlaybackController::onCurrentFrameChanged(double) {
    // Someone else moved the frame (a step, a key jump, the frame field): play on from there.
    if (m_playing && !m_settingFrame)
        restartClock(false);
}

} // namespace fourveo::session
