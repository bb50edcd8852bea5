#pragma once
// The viewer's window: two viewports on one scene (each with its own mode and camera), a
// toolbar (undo, redo, tools, auto-key, markers, keymap, help) and a frame slider with play.
#include <QElapsedTimer>
#include <QMainWindow>

#include <array>

class QComboBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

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
    /// Plays every frame of the range once, each rendered and read back; frames per second.
    double measurePlayback(int frames);

private:
    QWidget *makeViewportPane(int index);
    void step();
    void updateFrameControls();

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    std::array<viewport::Viewport *, 2> m_viewports{};
    QSlider *m_slider = nullptr;
    QLabel *m_frameLabel = nullptr;
    QToolButton *m_play = nullptr;
    QTimer *m_timer = nullptr;
    QElapsedTimer m_clock;
    double m_playStartFrame = 0;
};

} // namespace fourveo::viewer
