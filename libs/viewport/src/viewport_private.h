#pragma once
// The inside of a Viewport: the Qt3D entities it keeps in step with the document, the caches
// that let a sync redo only what changed, and the state of the drag in progress.
#include "frame_graph.h"
#include "gpu_mesh.h"
#include "marker_batch.h"
#include "materials.h"
#include "object_batch.h"

#include <fourveo/viewport/viewport.h>

#include <fourveo/document/drag_step.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/math/rotor4.h>
#include <fourveo/viz/handle_drag.h>
#include <fourveo/viz/joints.h>
#include <fourveo/viz/markers.h>
#include <fourveo/viz/render_buffers.h>

#include <Qt3DExtras/Qt3DWindow>

#include <QPointF>

#include <map>
#include <memory>
#include <vector>

class QLabel;

namespace Qt3DCore {
class QEntity;
class QTransform;
} // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
}
namespace fourveo::doc {
class Node;
}

namespace fourveo::viewport {

/// The Qt3D window; hands its input to the viewport.
class RenderWindow : public Qt3DExtras::Qt3DWindow {
public:
    explicit RenderWindow(ViewportPrivate &d);

protected:
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void keyReleaseEvent(QKeyEvent *event) override;
    void focusOutEvent(QFocusEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    ViewportPrivate &d;
};

/// One object of the frame: its cached geometry inputs and its buffers. Objects are drawn
/// merged (object_batch.h): the unselected in one batch, the selected in another.
struct ObjectView {
    viz::ObjectBuffers buffers;

    // What the cached geometry was computed from (a change recomputes it).
    doc::Mesh4Ptr mesh4;
    doc::Mesh3Ptr mesh3;
    Mat5 world = Mat5::Zero();
    Eigen::Matrix4d transform = Eigen::Matrix4d::Zero();
    viz::GeometryMode mode = viz::GeometryMode::Slice;
    doc::Color4 color{-1, -1, -1, -1};
    const viz::VertexHeat *heat = nullptr; ///< the heat its geometry was computed with
    std::size_t frameIndex = 0;            ///< where its geometry is in ViewportPrivate::frame
    bool seen = false;
    bool selected = false; ///< in which batch it is drawn
};

/// A cone (translate) and a cube (scale) per axis; one is shown.
struct HandleTip {
    Qt3DCore::QEntity *cone;
    Qt3DCore::QEntity *cube;
    Qt3DCore::QTransform *coneTransform;
    Qt3DCore::QTransform *cubeTransform;
    Material material;
};

/// What the mouse is over or dragging among the handles.
struct HandlePick {
    enum class Kind { None, Axis, Circle } kind = Kind::None;
    int index = 0;  ///< axis 0..3 or plane 0..5
    int vertex = 0; ///< circle vertex nearest the press
    bool operator==(const HandlePick &o) const {
        return kind == o.kind && (kind == Kind::None || index == o.index);
    }
};

struct ViewportPrivate {
    ViewportPrivate(Viewport &q, doc::Scene &scene, doc::SelectionModel &selection);
    ~ViewportPrivate();

    // ---- drawing (scene_view.cpp) ----
    void buildScene();
    void scheduleSync();
    void sync();
    void syncObjects();
    void syncMarkers();
    /// The joints and bones (joints.h), drawn on top of the objects as the handles are.
    void syncJoints();
    /// The IK handles' goals, root lines and pole vectors (ik_handles.h), on top as joints are.
    void syncIkHandles();
    void syncHandles();
    /// The brush outline of painting at brushCentre (or none).
    void syncBrush();
    /// Painting: the outline follows `pos`; a dab there when `dab`.
    bool brushAt(const QPointF &pos, bool dab, bool strokeStart);
    void setBrush(std::optional<double> radius);
    /// The lines of the turn indicator (edge_on_ring.h) into lineScratch.
    void pushTurnIndicator();
    void syncIndicator();
    void updateCamera();
    void updateHeadsUp();
    double handleSize(const Vec3 &origin) const;

    // ---- input (viewport_input.cpp) ----
    void mousePress(QMouseEvent *event);
    void mouseMove(QMouseEvent *event);
    void mouseRelease(QMouseEvent *event);
    void wheel(QWheelEvent *event);
    bool key(QKeyEvent *event);
    void keyRelease(QKeyEvent *event);
    /// Maya's W marking menu: the move tool's axis orientation, at `pos` of the render window.
    void showMoveAxisMenu(const QPointF &pos);
    std::optional<viz::EdgeOnRing> edgeOnRing(int plane) const;
    HandlePick pickHandle(const QPointF &pos) const;
    void clickSelect(const QPointF &pos, Qt::KeyboardModifiers modifiers);
    // ---- vertex selection (vertex_select.cpp) ----
    void setVertexMode(bool on);
    void vertexClick(const QPointF &pos, Qt::KeyboardModifiers modifiers);
    void vertexRectangle(const QPointF &from, const QPointF &to, Qt::KeyboardModifiers modifiers);
    /// The drag rectangle on screen while a vertex-mode drag is under way, or hidden.
    void showVertexRectangle(const QPointF &from, const QPointF &to, bool shown);
    /// Its four sides into lineScratch, just behind the near plane (drawn on top).
    void pushVertexRectangle();
    void syncVertexMarkers();
    void startHandleDrag(const HandlePick &pick, const QPointF &pos);
    void moveHandleDrag(const QPointF &pos, Qt::KeyboardModifiers modifiers);
    viz::Ray3 ray3(const QPointF &pos) const;
    double windowWidth() const;
    double windowHeight() const;
    void setTool(viz::Tool tool);
    void setPlacing(bool on);

    // ---- 4D navigation (navigation4d.cpp) ----
    doc::NodeId ensureCamera();
    bool editCamera(int kind, double amount, doc::DragStep &step);
    /// Undo names: "Move hypercube", "Rotate hypercube (xw)", "Turn camera4d (yw)".
    QString handleDragText(const doc::Node &node) const;
    /// "xw" for Plane::XW.
    static QString planeName(int plane);
    /// The turn of the ring drag so far, in the heads-up line and, for a ring seen as a line,
    /// its indicator; `pos` is where the mouse is.
    void showTurn(double radians, const QPointF &pos);
    QString cameraEditText(int kind, const doc::Node &camera) const;
    double hyperplaneOffset() const;

    Viewport &q;
    doc::Scene &scene;
    doc::SelectionModel &selection;

    // Settings.
    std::optional<viz::GeometryMode> mode;
    ProjectionKind projection = ProjectionKind::Perspective;
    viz::Tool tool = viz::Tool::Select;
    viz::AxisOrientation moveAxis = viz::AxisOrientation::Object;
    bool markersVisible = true;
    bool placing = false;              ///< the Joint Tool's mode (Viewport::setPlacing)
    std::optional<double> brushRadius; ///< Paint Skin Weights' mode (Viewport::setBrush)
    std::shared_ptr<const viz::VertexHeat> heat;
    std::optional<Vec3> brushCentre; ///< where the outline is drawn
    bool vertexMode = false;         ///< vertex selection (Viewport::setVertexMode)
    bool autoKey = false;
    viz::KeymapPreset keymapPreset = viz::KeymapPreset::Maya;
    double handlePixels = 110.0;
    viz::Camera3 camera;
    viz::RenderBufferOptions bufferOptions;

    // Widgets and Qt3D.
    RenderWindow *window = nullptr;
    QWidget *container = nullptr;
    QLabel *headsUp = nullptr;
    Qt3DCore::QEntity *root = nullptr;
    FrameGraph graph;
    std::unique_ptr<Effects> effects;
    Qt3DRender::QGeometryRenderer *coneMesh = nullptr;
    Qt3DRender::QGeometryRenderer *cubeMesh = nullptr;

    // What is drawn, and the caches.
    doc::EvaluatedScene evaluated;
    doc::EvaluatedScene stale; ///< the shapes and objects whose geometry must be recomputed
    viz::FrameGeometry computed;
    viz::FrameGeometry frame;    ///< every object's geometry, in evaluation order (picking)
    viz::FrameGeometry previous; ///< last sync's, swapped from (its storage is reused)
    std::map<doc::NodeId, std::unique_ptr<ObjectView>> objects;
    /// Unselected objects [0] and selected ones [1], each batch drawn as three entities.
    std::unique_ptr<ObjectBatch> batches[2];
    std::vector<const ObjectView *> drawOrder; ///< last sync's objects, in evaluation order
    std::vector<const viz::ObjectBuffers *> batchScratch;
    Mat5 lastView = Mat5::Zero();
    double lastPerspective = -1;
    std::optional<viz::GeometryMode> lastMode;
    ProjectionKind lastProjection = ProjectionKind::Perspective;
    bool forceRecompute = true;

    std::vector<viz::Marker> markers;
    std::unique_ptr<MarkerBatch> markerBatch;
    std::vector<viz::Marker> vertexMarkers; ///< the selected vertices, drawn on top
    std::unique_ptr<MarkerBatch> vertexMarkerBatch;
    /// A vertex-mode drag's rectangle (render window pixels), drawn with the handle lines: a
    /// widget over the native render window would not show.
    std::optional<std::pair<QPointF, QPointF>> vertexRect;

    viz::JointDrawing joints;
    std::unique_ptr<VertexBuffer> jointVertices;
    std::unique_ptr<GpuMesh> jointMesh;
    Material jointMaterial;
    std::vector<float> jointScratch;

    std::vector<viz::IkHandleMarker> ikHandles;
    std::unique_ptr<VertexBuffer> ikVertices;
    std::unique_ptr<GpuMesh> ikLines;
    Material ikMaterial;
    std::vector<float> ikScratch;

    viz::HandleSet handles;
    std::optional<viz::NodeAxes> handleAxes;
    doc::NodeId handleNode = doc::kNoNode;
    std::unique_ptr<VertexBuffer> handleLineVertices;
    std::unique_ptr<GpuMesh> handleLines;
    Material handleLineMaterial;
    std::vector<std::unique_ptr<HandleTip>> tips;
    std::vector<float> lineScratch;

    std::unique_ptr<VertexBuffer> brushVertices;
    std::unique_ptr<GpuMesh> brushLines;
    Material brushMaterial;

    std::unique_ptr<VertexBuffer> gridVertices;
    std::unique_ptr<GpuMesh> grid;
    Material gridMaterial;
    std::unique_ptr<VertexBuffer> indicatorVertices;
    std::unique_ptr<GpuMesh> indicatorLines;
    Material indicatorMaterial;
    std::vector<std::unique_ptr<HandleTip>> indicatorTips;

    bool syncPending = false;

    // The gesture in progress.
    enum class Gesture { None, Click, Navigate, Handle, Navigate4D, Paint };
    Gesture gesture = Gesture::None;
    Qt::MouseButton gestureButton = Qt::NoButton;
    viz::NavAction navAction = viz::NavAction::None;
    int nav4DButton = 0;
    QPointF pressPos, lastPos;
    bool wHeld = false; ///< W is down (not a repeat): a click opens the move tool's menu
    HandlePick hover, active;
    doc::DragStep drag;
    int lastCameraKey = 0; ///< the camera key pressed last (0: another key or a click came since)
    double lastCameraKeyFrame = 0.0;
    doc::NodeId dragNode = doc::kNoNode;
    viz::NodeAxes dragAxes;
    viz::HandleSet dragHandles;
    viz::Ray3 dragStartRay;
    Vec4 startTranslate = Vec4::Zero(), startScale = Vec4::Ones();
    PlaneAngles startRotate{};
    /// A rotate drag of a node whose rotation is a rotor track (or becomes one: rotor mode with
    /// auto-key) keys its orientation, startRotor turned in the dragged plane.
    bool rotorDrag = false;
    Rotor4 startRotor;
    /// A ring drag on a ring that shows as a line: turned by dragging across it.
    std::optional<viz::EdgeOnRing> dragEdgeOn;
    std::optional<viz::TurnIndicator> turnIndicator;
    QString dragReadout; ///< the turn of a ring drag, for the heads-up line ("xw +23.0°")
    QString message;     ///< the last refusal, shown on the heads-up line until the next gesture
};

/// The modifiers of a 4D navigation drag (the same in both keymaps): Shift+Alt.
constexpr Qt::KeyboardModifiers k4DModifiers = Qt::ShiftModifier | Qt::AltModifier;

/// Camera edit kinds for editCamera: shift the hyperplane along view w, or turn in xw/yw/zw.
enum CameraEdit { ShiftW = -1, TurnXW = 0, TurnYW = 1, TurnZW = 2 };

QColor toQColor(const doc::Color4 &c);

} // namespace fourveo::viewport
