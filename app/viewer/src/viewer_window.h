#pragma once
// The viewer's window: two viewports on one scene (each with its own mode and camera), a
// toolbar (undo, redo, tools, auto-key, markers, keymap, help) and a frame slider with play.
#include <QMainWindow>

#include <array>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

namespace fourveo::session {
class PlaybackController;
}
namespace fourveo::viewport {
class Viewport;
}

namespace fourveo::viewer {

class ViewerWindow : public QMainWindow {
    Q_OBJECT
public:
    ViewerWindow(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent = nullptr);

    viewport::Viewport *viewport(int index) const { return m_viewports[std::size_t(index)]; }
    void setPlaying(bool playing);
    /// The whole window as it looks, Qt3D views included (they are read back from the GPU).
    QImage screenshot();
    /// Plays `frames` frames from the start of the range, each synced (evaluated, sliced or
    /// projected, uploaded) and, with `render`, rendered and waited for; frames per second.
    double measurePlayback(int frames, bool render = true);
    /// Real-time playback for `seconds`, as the Play button runs it; returns the frames drawn
    /// per second by the slower viewport (counted with one-pixel captures) and, in `advanced`,
    /// the scene frames shown per second, and in `cpuMsPerFrame` the process's CPU time (every
    /// thread, software GL's included) per scene frame shown, and in `skipped` how many frames the
    /// clock passed without showing them.
    double measureRealtime(double seconds, double *advanced, double *cpuMsPerFrame, int *skipped);

private:
    QWidget *makeViewportPane(int index);
    /// While measuring: counts a frame that playback showed, and the ones it skipped.
    void countShownFrame(double frame);
    void updateFrameControls();

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    std::array<viewport::Viewport *, 2> m_viewports{};
    QSlider *m_slider = nullptr;
    QLabel *m_frameLabel = nullptr;
    QToolButton *m_play = nullptr;
    session::PlaybackController *m_playback = nullptr;
    bool m_counting = false;
    std::array<int, 2> m_rendered{};
    int m_advanced = 0;
    int m_skipped = 0;
    double m_lastFrame = 0; ///< the frame shown last while measuring
};

} // namespace fourveo::viewer
