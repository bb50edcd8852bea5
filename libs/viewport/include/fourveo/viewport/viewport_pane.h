#pragma once
// A viewport with its header row: "Viewport N", the display mode (slice, projection, both, or
// each shape's own) and the projection (perspective, parallel). The studio and the viewer both
// lay their viewports out as panes.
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

signals:
    void modeChanged();

private:
    Viewport *m_viewport;
    QComboBox *m_modes;
};

} // namespace fourveo::viewport
