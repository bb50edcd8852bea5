#pragma once
// A 4D viewport (paper sections 2.3, 4.2, 4.3): a Qt3D window inside a widget that shows a
// document's scene at its current frame as cross-sections, projections or both, with projected
// markers, the transform handles of the current node, a ground grid, a 4D axis indicator and a
// heads-up line. Mouse and keys navigate its own 3D camera, move through 4D (edits of the
// scene's 4D camera), select, and drag handles; every edit is a command on the scene's undo
// stack, one step per drag.
//
// Several viewports may show one scene; each has its own mode, tool, keymap and 3D camera.
#include <fourveo/document/types.h>
#include <fourveo/mesh/projection.h>
#include <fourveo/viz/camera3.h>
#include <fourveo/viz/edge_on_ring.h>
#include <fourveo/viz/frame_geometry.h>
#include <fourveo/viz/handles.h>
#include <fourveo/viz/ik_handles.h>
#include <fourveo/viz/joints.h>
#include <fourveo/viz/markers.h>
#include <fourveo/viz/navigation.h>
#include <fourveo/viz/weight_heat.h>

#include <QImage>
#include <QWidget>

#include <vector>

#include <memory>
#include <optional>

class QWindow;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

namespace fourveo::viewport {

struct ViewportPrivate;

class Viewport : public QWidget {
    Q_OBJECT
public:
    Viewport(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent = nullptr);
    ~Viewport() override;

    /// Every 4D shape drawn this way; nullopt: each as its own display mode says.
    void setMode(std::optional<viz::GeometryMode> mode);
    std::optional<viz::GeometryMode> mode() const;
    void setProjection(ProjectionKind kind);
    ProjectionKind projection() const;
    void setTool(viz::Tool tool);
    viz::Tool tool() const;
    /// The move handle's axes: the node's own (Object, the default) or the world's (Maya's Move
    /// Tool "Axis Orientation"; W held + click in the viewport offers both).
    void setMoveAxis(viz::AxisOrientation orientation);
    viz::AxisOrientation moveAxis() const;
    /// Projected markers on or off (paper 4.2: "he can hide these markers").
    void setMarkersVisible(bool visible);
    bool markersVisible() const;
    /// The ground grid on or off (G).
    void setGridVisible(bool visible);
    bool gridVisible() const;
    /// With auto-key on, a drag keys the channels it changes at the current frame.
    void setAutoKey(bool on);
    bool autoKey() const;
    void setKeymap(viz::KeymapPreset preset);
    viz::KeymapPreset keymap() const;
    /// Handle length on screen, in pixels (+ and − multiply it by 1.25).
    void setHandlePixels(double pixels);
    double handlePixels() const;

    /// Placing points, the Joint Tool's mode (Create > Joint Tool): a left click without
    /// modifiers places instead of selecting, emitting pointPlaced with the world point under the
    /// cursor on the view's hyperplane (viz::hyperplanePoint); Alt navigates as always. Enter
    /// or Esc in the viewport, and choosing a tool (Q W E R, setTool), end it: placingEnded.
    void setPlacing(bool on);
    bool placing() const;
    /// Vertex selection (Maya's component mode; F9 on, F8 toggles, W E R and the Joint Tool
    /// end it): a click on a 4D shape's cross-section selects the vertex of the cut tetrahedron
    /// under the cursor nearest in 4D to the hit point (viz::pickSectionVertex), Shift+click
    /// toggles it, Ctrl+click deselects it, a click on nothing clears the vertices; a drag
    /// rectangle selects the vertices of every cut tetrahedron whose cross-section lies in it
    /// (Shift adds, Ctrl removes). The selection is the SelectionModel's vertex selection, drawn
    /// as small orange markers at the vertices' projected positions. Handles are hidden.
    void setVertexMode(bool on);
    bool vertexMode() const;
    /// The selected vertices' markers drawn at the last sync (vertex_pick.h).
    const std::vector<viz::Marker> &vertexMarkers() const;
    /// The point a click at `pos` (render window pixels) would place.
    std::optional<Vec4> hyperplanePoint(const QPointF &pos) const;
    /// The joints and bones drawn at the last sync (joints.h).
    const viz::JointDrawing &joints() const;
    /// The IK handles drawn at the last sync (ik_handles.h).
    const std::vector<viz::IkHandleMarker> &ikHandles() const;

    /// Painting, the Paint Skin Weights Tool's mode: with a radius, a left press without
    /// modifiers over a 4D shape's cross-section starts a stroke and emits brushDab at the 4D
    /// world point under the cursor (viz::brushHit), each move of the drag over it another, and
    /// the release brushStrokeEnded. The brush outline (the ball's section by the hyperplane, a
    /// circle of that radius facing the camera) follows the cursor over cross-sections. Alt still
    /// navigates. Esc in the viewport and choosing a tool end it: brushEnded. Nullopt: off.
    void setBrush(std::optional<double> radius);
    std::optional<double> brush() const;
    /// Heat colours on one shape (FrameGeometryOptions::heat); null for none.
    void setVertexHeat(std::shared_ptr<const viz::VertexHeat> heat);
    /// Where the brush outline is drawn now (the 3D world), nullopt when it is hidden.
    std::optional<Vec3> brushOutline() const;
    /// A dab at `pos` (render window pixels), as a press there does; false when it meets no
    /// cross-section.
    bool brushDabAt(const QPointF &pos, bool strokeStart);

    viz::Camera3 camera() const;
    void setCamera(const viz::Camera3 &camera);
    void frameSelected();
    void frameAll();

    /// Moves the slicing hyperplane along view w / turns the 4D view in the plane (axis, w),
    /// axis 0..2 for xw, yw, zw. One undo step each; `merge` joins it to the previous one (the
    /// moves of one drag). Creates and activates a 4D camera first when the scene has none.
    bool shiftHyperplane(double distance, bool merge = false);
    bool turn4D(int axis, double degrees, bool merge = false);

    /// "move (object) · frame 12 · slice (persp) · hyperplane w 0.00", as the heads-up line shows
    /// it; while a ring is dragged the tool has the turn so far ("rotate xw +23.0° · frame 12").
    QString headsUpText() const;
    /// One mouse or key binding of the viewport: its group ("Camera", "Tools", ...), the keys
    /// or mouse buttons, and what they do; all translated.
    struct Binding {
        QString group;
        QString keys;
        QString action;
    };
    /// The bindings of the current keymap: camera, selection, tools, 4D navigation, display.
    std::vector<Binding> bindings() const;
    /// The same as text, a line a binding (the viewer's help box).
    QString helpText() const;

    /// The Qt3D window (input goes to it; tests send events there).
    QWindow *renderWindow() const;
    /// Brings the drawn scene up to date with the document now (normally done on the next turn
    /// of the event loop after a change).
    void syncNow();
    /// Renders and reads back the current image, or only `region` of it (waits for the render
    /// thread, at most timeoutMs); a null image on failure.
    QImage capture(int timeoutMs = 5000, const QRect &region = {});
    /// The image once every change to the document so far is drawn. Qt3D draws a change in the
    /// frame after the one in which it reached the renderer, so a capture() right after a change
    /// may read the frame before it: this waits for one frame rendered after the change, then
    /// captures. For screenshots and tests (each timeoutMs at most).
    QImage captureShowingChanges(int timeoutMs = 5000);
    /// Asks the render thread to signal rendered() once the next frame is drawn (a one-pixel
    /// capture; for measuring the frame rate of playback without waiting).
    void requestRenderedSignal();
    /// Window pixel coordinates of a point of the 3D world (nullopt behind the camera).
    std::optional<QPointF> toWindow(const Vec3 &world) const;
    /// What was drawn at the last sync: the geometry picking uses.
    const viz::FrameGeometry &frameGeometry() const;
    /// The handles drawn at the last sync (valid only when a node is current and a transform
    /// tool is active).
    const viz::HandleSet &handles() const;
    /// What shows which way a ring seen edge-on turns while it is dragged (pixels of the render
    /// window); nullopt when no such drag is under way.
    std::optional<viz::TurnIndicator> turnIndicator() const;
    /// The rotation ring of `plane` as a line on screen, when it shows as one now.
    std::optional<viz::EdgeOnRing> edgeOnRing(Plane plane) const;

signals:
    /// Mode, tool, camera or anything else the heads-up line shows changed.
    void headsUpChanged(const QString &text);
    /// A frame asked for by requestRenderedSignal() was drawn.
    void rendered();
    /// Something an edit did that the picture does not show: the 4D camera that 4D navigation
    /// created in a scene without one. For the status bar.
    void announced(const QString &message);
    /// Placing (setPlacing): a click placed this world point.
    void pointPlaced(const fourveo::Vec4 &world);
    /// Placing ended in this viewport (Enter, Esc, a tool chosen, setPlacing(false)).
    void placingEnded();
    /// Painting (setBrush): a dab on `shape` at this world point; strokeStart for the press.
    void brushDab(fourveo::doc::NodeId shape, const fourveo::Vec4 &world, bool strokeStart);
    /// Painting: the button was released (the stroke is over).
    void brushStrokeEnded();
    /// Painting ended in this viewport (Esc, a tool chosen, setBrush(nullopt)).
    void brushEnded();

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    friend class RenderWindow;
    std::unique_ptr<ViewportPrivate> d;
};

} // namespace fourveo::viewport
