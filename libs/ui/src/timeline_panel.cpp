#include <fourveo/ui/timeline_panel.h>

#include "key_text.h"
#include "timeline_number_field.h"

#include <fourveo/session/playback_controller.h>
#include <fourveo/ui/timeline_range_slider.h>
#include <fourveo/ui/timeline_time_slider.h>

#include <fourveo/document/change_event.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/value_commands.h>

#include <QAction>
#include <QBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QToolButton>

namespace fourveo::ui {

namespace {
constexpr double kFrameLimit = 1e7;
constexpr double kMaxFps = 1000.0;
constexpr int kFrameDecimals = 2;
constexpr int kFpsDecimals = 3; // 23.976, 29.97
} // namespace

TimelinePanel::TimelinePanel(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent)
    : QWidget(parent)
    , m_scene(scene)
    , m_controller(new session::PlaybackController(scene, selection, this))
    , m_timeSlider(new TimeSlider(scene, selection, this))
    , m_rangeSlider(new RangeSlider(scene, this))
    , m_currentFrame(new TimelineNumberField(-kFrameLimit, kFrameLimit, kFrameDecimals, this))
    , m_fps(new TimelineNumberField(0.0, kMaxFps, kFpsDecimals, this)) {
    setObjectName(QStringLiteral("timelinePanel"));
    m_currentFrame->setObjectName(QStringLiteral("currentFrame"));
    m_currentFrame->setToolTip(tr("Current frame"));
    m_fps->setObjectName(QStringLiteral("fps"));
    m_fps->setToolTip(tr("Playback rate in frames per second"));

    m_goToStart = makeAction(tr("Go to Start"), tr("Go to the start of the playback range"),
                             QStyle::SP_MediaSkipBackward);
    m_previousKey = makeAction(tr("Previous Key"), tr("Go to the previous key of the selection"),
                               QStyle::SP_ArrowLeft);
    m_stepBack =
        makeAction(tr("Step Back"), tr("Step back one frame"), QStyle::SP_MediaSeekBackward);
    m_play = makeAction(tr("Play"), tr("Play / pause"), QStyle::SP_MediaPlay);
    m_play->setCheckable(true);
    m_stepForward =
        makeAction(tr("Step Forward"), tr("Step forward one frame"), QStyle::SP_MediaSeekForward);
    m_nextKey = makeAction(tr("Next Key"), tr("Go to the next key of the selection"),
                           QStyle::SP_ArrowRight);
    m_goToEnd = makeAction(tr("Go to End"), tr("Go to the end of the playback range"),
                           QStyle::SP_MediaSkipForward);
    m_loop = makeAction(tr("Loop"), tr("Loop playback (off: playback stops at the range end)"),
                        QStyle::SP_BrowserReload);
    m_loop->setCheckable(true);
    m_loop->setChecked(m_controller->isLooping());

    connect(m_goToStart, &QAction::triggered, m_controller,
            &session::PlaybackController::goToStart);
    connect(m_previousKey, &QAction::triggered, m_controller,
            &session::PlaybackController::previousKey);
    connect(m_stepBack, &QAction::triggered, m_controller, &session::PlaybackController::stepBack);
    connect(m_stepForward, &QAction::triggered, m_controller,
            &session::PlaybackController::stepForward);
    connect(m_nextKey, &QAction::triggered, m_controller, &session::PlaybackController::nextKey);
    connect(m_goToEnd, &QAction::triggered, m_controller, &session::PlaybackController::goToEnd);
    connect(m_play, &QAction::triggered, this, [this](bool checked) {
        m_controller->setPlaying(checked);
        showPlaying(m_controller->isPlaying()); // a range without whole frames does not play
    });
    connect(m_controller, &session::PlaybackController::playingChanged, this,
            &TimelinePanel::showPlaying);
    connect(m_loop, &QAction::triggered, m_controller, &session::PlaybackController::setLooping);
    connect(m_controller, &session::PlaybackController::loopingChanged, m_loop,
            &QAction::setChecked);
    // Scrubbing takes the frame from playback, as in Maya.
    connect(m_timeSlider, &TimeSlider::scrubStarted, m_controller,
            &session::PlaybackController::pause);
    connect(m_rangeSlider, &RangeSlider::editRefused, this, &TimelinePanel::editRefused);

    m_currentFrame->showValue(m_scene.currentFrame());
    connect(m_currentFrame, &QAbstractSpinBox::editingFinished, this, [this] {
        m_scene.setCurrentFrame(m_currentFrame->value());
        m_currentFrame->showValue(m_scene.currentFrame());
    });
    connect(&m_scene, &doc::Scene::currentFrameChanged, m_currentFrame,
            &TimelineNumberField::showValue);
    m_fps->showValue(m_scene.timeSettings().fps);
    m_shownFps = m_fps->value();
    connect(m_fps, &QAbstractSpinBox::editingFinished, this, &TimelinePanel::commitFps);
    connect(&m_scene, &doc::Scene::changed, this, &TimelinePanel::onSceneChanged);

    auto *buttons = new QHBoxLayout;
    buttons->setSpacing(0);
    for (QAction *action : {m_goToStart, m_previousKey, m_stepBack, m_play, m_stepForward,
                            m_nextKey, m_goToEnd, m_loop}) {
        auto *button = new QToolButton(this);
        button->setDefaultAction(action);
        button->setAutoRaise(true);
        buttons->addWidget(button);
    }
    auto *top = new QHBoxLayout;
    top->addWidget(m_timeSlider, 1);
    top->addWidget(m_currentFrame);
    top->addLayout(buttons);
    auto *bottom = new QHBoxLayout;
    bottom->addWidget(m_rangeSlider);
    bottom->addStretch(1);
    auto *fpsLabel = new QLabel(tr("FPS"), this);
    fpsLabel->setBuddy(m_fps);
    bottom->addWidget(fpsLabel);
    bottom->addWidget(m_fps);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->setSpacing(2);
    layout->addLayout(top);
    layout->addLayout(bottom);
}

QDoubleSpinBox *TimelinePanel::currentFrameField() const {
    return m_currentFrame;
}

QDoubleSpinBox *TimelinePanel::fpsField() const {
    return m_fps;
}

QAction *TimelinePanel::makeAction(const QString &text, const QString &toolTip, int icon) {
    auto *action = new QAction(style()->standardIcon(QStyle::StandardPixmap(icon)), text, this);
    // The tips name the keys the keymap gives the action (the main window sets them).
    showShortcutsInTips(action, toolTip);
    return action;
}

void TimelinePanel::showPlaying(bool playing) {
    m_play->setChecked(playing);
    m_play->setText(playing ? tr("Pause") : tr("Play"));
    m_play->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

void TimelinePanel::commitFps() {
    if (m_fps->value() == m_shownFps)
        return;
    doc::TimeSettings settings = m_scene.timeSettings();
    settings.fps = m_fps->value();
    if (!m_scene.push(new doc::SetTimeSettingsCommand(m_scene, settings))) {
        m_fps->showValue(m_scene.timeSettings().fps);
        m_shownFps = m_fps->value();
        emit editRefused(tr("The frame rate must be above 0."));
    }
}

void TimelinePanel::onSceneChanged(const doc::ChangeEvent &event) {
    using Kind = doc::ChangeEvent::Kind;
    if (event.kind == Kind::TimeSettingsChanged || event.kind == Kind::SceneReset) {
        m_fps->showValue(m_scene.timeSettings().fps);
        m_shownFps = m_fps->value();
    }
}

} // namespace fourveo::ui
