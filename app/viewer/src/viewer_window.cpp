#include "viewer_window.h"

#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/session/playback_controller.h>
#include <fourveo/viewport/viewport.h>
#include <fourveo/viewport/viewport_pane.h>

#include <QAction>
#include <QActionGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPainter>
#include <QSlider>
#include <QSplitter>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QWindow>

#include <cmath>
#include <ctime>

namespace fourveo::viewer {

ViewerWindow::ViewerWindow(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent)
    : QMainWindow(parent)
    , m_scene(scene)
    , m_selection(selection) {
    setWindowTitle(QStringLiteral("Fourveo viewer"));

    auto *splitter = new QSplitter(Qt::Horizontal);
    splitter->addWidget(makeViewportPane(0));
    splitter->addWidget(makeViewportPane(1));

    // Frame slider and playback.
    auto *timeline = new QWidget;
    auto *timeLayout = new QHBoxLayout(timeline);
    timeLayout->setContentsMargins(6, 2, 6, 2);
    m_play = new QToolButton;
    m_play->setText(QStringLiteral("Play"));
    m_play->setCheckable(true);
    m_play->setToolTip(QStringLiteral("Play / pause (Space, Alt+V)"));
    m_slider = new QSlider(Qt::Horizontal);
    m_frameLabel = new QLabel;
    m_frameLabel->setMinimumWidth(90);
    timeLayout->addWidget(m_play);
    timeLayout->addWidget(m_slider, 1);
    timeLayout->addWidget(m_frameLabel);
    // The studio's playback clock (real-time, frames skipped when drawing falls behind).
    m_playback = new session::PlaybackController(m_scene, m_selection, this);
    connect(m_play, &QToolButton::toggled, m_playback, &session::PlaybackController::setPlaying);
    connect(m_playback, &session::PlaybackController::playingChanged, this, [this](bool playing) {
        const QSignalBlocker block(m_play);
        m_play->setChecked(playing);
        m_play->setText(playing ? QStringLiteral("Pause") : QStringLiteral("Play"));
    });
    connect(m_slider, &QSlider::valueChanged, this, [this](int frame) {
        if (frame != int(std::lround(m_scene.currentFrame())))
            m_scene.setCurrentFrame(frame);
    });
    connect(&m_scene, &doc::Scene::currentFrameChanged, this, [this](double frame) {
        updateFrameControls();
        countShownFrame(frame);
    });
    connect(&m_scene, &doc::Scene::changed, this, [this](const doc::ChangeEvent &e) {
        if (e.kind == doc::ChangeEvent::Kind::TimeSettingsChanged ||
            e.kind == doc::ChangeEvent::Kind::SceneReset)
            updateFrameControls();
    });
    auto *central = new QWidget;
    auto *layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(splitter, 1);
    layout->addWidget(timeline);
    setCentralWidget(central);

    // Toolbar: undo/redo, tools (for both viewports), auto-key, markers, keymap, help.
    QToolBar *bar = addToolBar(QStringLiteral("Main"));
    QAction *undo = m_scene.undoStack()->createUndoAction(this);
    undo->setShortcut(QKeySequence::Undo);
    QAction *redo = m_scene.undoStack()->createRedoAction(this);
    redo->setShortcuts(
        {QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y"))});
    bar->addAction(undo);
    bar->addAction(redo);
    bar->addSeparator();
    auto *tools = new QActionGroup(this);
    std::vector<std::pair<QAction *, viz::Tool>> toolActions;
    const std::pair<const char *, viz::Tool> toolList[] = {{"Select (Q)", viz::Tool::Select},
                                                           {"Move (W)", viz::Tool::Translate},
                                                           {"Rotate (E)", viz::Tool::Rotate},
                                                           {"Scale (R)", viz::Tool::Scale}};
    for (const auto &[name, tool] : toolList) {
        QAction *a = bar->addAction(QString::fromLatin1(name));
        a->setCheckable(true);
        a->setChecked(tool == viz::Tool::Select);
        tools->addAction(a);
        toolActions.emplace_back(a, tool);
        connect(a, &QAction::triggered, this, [this, t = tool] {
            for (auto *v : m_viewports)
                v->setTool(t);
        });
    }
    // The tool is global, as in Maya: a key (Q W E R) in one viewport sets it everywhere.
    for (auto *source : m_viewports)
        connect(source, &viewport::Viewport::headsUpChanged, this, [this, source, toolActions] {
            const viz::Tool t = source->tool();
            for (auto *v : m_viewports)
                if (v->tool() != t)
                    v->setTool(t);
            for (const auto &[action, tool] : toolActions)
                if (tool == t)
                    action->setChecked(true);
        });
    bar->addSeparator();
    auto *autoKey = new QCheckBox(QStringLiteral("Auto-key"));
    connect(autoKey, &QCheckBox::toggled, this, [this](bool on) {
        for (auto *v : m_viewports)
            v->setAutoKey(on);
    });
    bar->addWidget(autoKey);
    auto *markers = new QCheckBox(QStringLiteral("Markers"));
    markers->setChecked(true);
    connect(markers, &QCheckBox::toggled, this, [this](bool on) {
        for (auto *v : m_viewports)
            v->setMarkersVisible(on);
    });
    bar->addWidget(markers);
    auto *keymap = new QComboBox;
    keymap->addItems({QStringLiteral("Maya"), QStringLiteral("Blender")});
    connect(keymap, &QComboBox::currentIndexChanged, this, [this](int index) {
        for (auto *v : m_viewports)
            v->setKeymap(index == 0 ? viz::KeymapPreset::Maya : viz::KeymapPreset::Blender);
    });
    bar->addWidget(keymap);
    QAction *help = bar->addAction(QStringLiteral("Help"));
    help->setShortcut(QKeySequence::HelpContents);
    connect(help, &QAction::triggered, this, [this] {
        QMessageBox::information(this, QStringLiteral("Viewport bindings"),
                                 m_viewports[0]->helpText());
    });

    auto *playAction = new QAction(this);
    playAction->setShortcuts({QKeySequence(Qt::Key_Space), QKeySequence(QStringLiteral("Alt+V"))});
    playAction->setShortcutContext(Qt::ApplicationShortcut);
    connect(playAction, &QAction::triggered, m_playback,
            &session::PlaybackController::togglePlaying);
    addAction(playAction);

    updateFrameControls();
}

QWidget *ViewerWindow::makeViewportPane(int index) {
    auto *pane =
        new viewport::ViewportPane(m_scene, m_selection, index + 1,
                                   index == 0 ? viz::GeometryMode::Slice : viz::GeometryMode::Both);
    m_viewports[std::size_t(index)] = pane->viewport();
    return pane;
}

void ViewerWindow::updateFrameControls() {
    const doc::TimeSettings &t = m_scene.timeSettings();
    const QSignalBlocker block(m_slider);
    m_slider->setRange(int(std::ceil(t.start)), int(std::floor(t.end)));
    m_slider->setValue(int(std::lround(m_scene.currentFrame())));
    m_frameLabel->setText(QStringLiteral("frame %1 / %2")
                              .arg(m_scene.currentFrame(), 0, 'f', 0)
                              .arg(t.end, 0, 'f', 0));
}

void ViewerWindow::setPlaying(bool playing) {
    m_playback->setPlaying(playing);
}

void ViewerWindow::countShownFrame(double frame) {
    if (!m_counting)
        return;
    // Frames the clock passed without showing them; a wrap counts from the range end on.
    const doc::TimeSettings &t = m_scene.timeSettings();
    const double length = std::floor(t.end) - std::ceil(t.start) + 1;
    double moved = frame - m_lastFrame;
    if (moved <= 0 && length > 0)
        moved += length;
    ++m_advanced;
    m_skipped += int(std::max(0.0, std::round(moved) - 1));
    m_lastFrame = frame;
    for (auto *v : m_viewports) {
        v->syncNow();
        v->requestRenderedSignal();
    }
}

namespace {
double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + t.tv_nsec / 1e9;
}
} // namespace

double ViewerWindow::measureRealtime(double seconds, double *advanced, double *cpuMsPerFrame,
                                     int *skipped) {
    m_rendered = {};
    m_advanced = 0;
    m_skipped = 0;
    m_counting = true;
    m_lastFrame = m_scene.currentFrame();
    std::array<QMetaObject::Connection, 2> connections;
    for (std::size_t i = 0; i < 2; ++i)
        connections[i] = connect(m_viewports[i], &viewport::Viewport::rendered, this,
                                 [this, i] { ++m_rendered[i]; });
    QElapsedTimer clock;
    clock.start();
    const double cpuStart = processCpuSeconds();
    setPlaying(true);
    QEventLoop loop;
    QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    setPlaying(false);
    const double elapsed = clock.nsecsElapsed() / 1e9;
    m_counting = false;
    for (auto &c : connections)
        disconnect(c);
    if (advanced)
        *advanced = m_advanced / elapsed;
    if (skipped)
        *skipped = m_skipped;
    if (cpuMsPerFrame)
        *cpuMsPerFrame = (processCpuSeconds() - cpuStart) * 1000.0 / std::max(1, m_advanced);
    return std::min(m_rendered[0], m_rendered[1]) / elapsed;
}

QImage ViewerWindow::screenshot() {
    QImage image = grab().toImage().convertToFormat(QImage::Format_RGB32);
    QPainter painter(&image);
    for (auto *v : m_viewports) {
        const QImage view = v->captureShowingChanges();
        const QPoint at = v->mapTo(this, QPoint(0, 0));
        const QPoint viewAt = at + QPoint(0, v->height() - view.height());
        painter.drawImage(viewAt, view);
    }
    return image;
}

double ViewerWindow::measurePlayback(int frames, bool render) {
    const doc::TimeSettings &t = m_scene.timeSettings();
    const int start = int(std::ceil(t.start));
    const int count = std::max(1, frames);
    QElapsedTimer clock;
    clock.start();
    for (int i = 0; i < count; ++i) {
        m_scene.setCurrentFrame(start + i % std::max(1, int(std::floor(t.end)) - start + 1));
        for (auto *v : m_viewports)
            v->syncNow();
        // One pixel read back: the wait covers the whole frame's rendering, the copy nothing.
        if (render)
            for (auto *v : m_viewports)
                v->capture(5000, QRect(0, 0, 1, 1));
    }
    return count / (clock.nsecsElapsed() / 1e9);
}

} // namespace fourveo::viewer
