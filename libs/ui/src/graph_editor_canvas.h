#pragma once
// The graph editor's curve view: draws the shown curves, keys and tangent handles through a
// GraphView, and turns mouse and key input into selections, view changes and commands pushed
// through its GraphEditor. Private to the library: the editor is the public face.
#include <fourveo/ui/graph_editor_view.h>

#include <fourveo/document/channels.h>
#include <fourveo/document/drag_step.h>

#include <QColor>
#include <QWidget>

#include <map>
#include <optional>
#include <utility>
#include <vector>

class QPainter;

namespace fourveo::anim {
class Curve;
}
namespace fourveo::doc {
class SceneCommand;
}

namespace fourveo::ui {

class GraphEditor;

class GraphCanvas : public QWidget {
public:
    explicit GraphCanvas(GraphEditor &editor);

    GraphView &view() { return m_view; }
    const GraphView &view() const { return m_view; }

    struct Shown {
        doc::ChannelRef ref;
        const anim::Curve *curve;
        ValueMapping mapping;
        QColor colour;
    };
    /// The checked curves with their current display mappings.
    std::vector<Shown> shownCurves() const;
    /// The rectangle (x frames, y display values) around `keys`, or nothing without keys.
    std::optional<QRectF> keyBounds(const std::vector<doc::KeyRef> &keys) const;
    /// Every key of the shown curves.
    std::vector<doc::KeyRef> allShownKeys() const;

protected:
    bool event(QEvent *event) override;
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;

private:
    enum class Drag { None, Keys, Tangent, Box, Pan, Zoom };
    struct Handle {
        doc::KeyRef key;
        bool out = false;
        QPointF pixel;
        QPointF keyPixel;
    };

    ValueMapping mappingFor(const doc::ChannelRef &ref, const anim::Curve &curve) const;
    QPointF keyPixel(const Shown &shown, double frame, double value) const;
    std::vector<Handle> handles() const;
    std::optional<doc::KeyRef> keyAt(const QPointF &pixel) const;
    std::optional<Handle> handleAt(const QPointF &pixel) const;

    void drawGrid(QPainter &painter) const;
    void drawCurves(QPainter &painter) const;

    void startDrag(Drag drag, Qt::MouseButton button, const QPointF &pos);
    void dragKeys(const QPointF &pos, Qt::KeyboardModifiers modifiers);
    void dragTangent(const QPointF &pos);
    void finishBox(const QPointF &pos);
    /// Pushes one command of a drag: the first push starts an undo step, the others merge.
    bool pushDragStep(doc::SceneCommand *command);

    GraphEditor &m_editor;
    GraphView m_view;

    Drag m_drag = Drag::None;
    Qt::MouseButton m_dragButton = Qt::NoButton;
    QPointF m_pressPos;
    QPointF m_lastPos;
    enum class BoxMode { Replace, Add, Remove };
    BoxMode m_boxMode = BoxMode::Replace; ///< what a click or box does to the key selection
    /// Mappings frozen at the start of a drag (normalised view only).
    std::map<std::pair<doc::NodeId, int>, ValueMapping> m_frozen;
    /// Key drag: where the keys are now, and the whole-frame and value offsets applied so far.
    std::vector<doc::KeyRef> m_dragKeys;
    double m_appliedFrames = 0.0;
    /// Per dragged key: its curve's value units per display unit (normalised view) and the
    /// value offset already applied.
    std::vector<double> m_dragValueScales;
    std::vector<double> m_appliedValues;
    /// Tangent drag.
    Handle m_handle;
    ValueMapping m_handleMapping;
    doc::DragStep m_dragStep; ///< the drag's pushes as one undo step
    bool m_dragRefused = false;
};

} // namespace fourveo::ui
