#pragma once
// A viewport with its header row: "Viewport N", the display mode (slice, projection, both, or
// each shape's own) and the projection (perspective, parallel). The studio and the viewer both
// lay their viewports out as panes.
#include <fourveo/document/scene_views.h>
#include <fourveo/viz/frame_geometry.h>

#include <QWidget>

#include <optional>

class QComboBox;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

namespace fourveo::viewport {

class Viewport;

class ViewportPane : public QWidget {
    Q_OBJECT
public:
    /// `number` is shown as "Viewport <number>"; `mode` is the starting display mode (nullopt:
    /// each shape's own).
    ViewportPane(doc::Scene &scene, doc::SelectionModel &selection, int number,
                 std::optional<viz::GeometryMode> mode, QWidget *parent = nullptr);

    Viewport *viewport() const { return m_viewport; }
    /// The display mode, as the pane's chooser shows it (nullopt: each shape's own).
    std::optional<viz::GeometryMode> mode() const;
    void setMode(std::optional<viz::GeometryMode> mode);

    /// What a scene file keeps of this viewport: its mode, projection and 3D camera, exactly
    /// (`shown` is the window's to set).
    doc::ViewportView view() const;
    /// Shows `view`'s mode, projection (the choosers follow) and camera, exactly as given.
    void setView(const doc::ViewportView &view);

signals:
    void modeChanged();

private:
    /// The choosers show what the viewport does, also after its keys (1 to 4, P) changed it.
    void showViewportSettings();

    Viewport *m_viewport;
    QComboBox *m_modes;
    QComboBox *m_projection;
};

} // namespace fourveo::viewport
