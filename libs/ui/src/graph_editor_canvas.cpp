#include "graph_editor_canvas.h"

#include <fourveo/ui/channel_style.h>
#include <fourveo/ui/graph_editor.h>
#include <fourveo/ui/graph_editor_sampling.h>

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/scene.h>

#include <fourveo/anim/curve.h>
#include <fourveo/anim/tangents.h>

#include <QAction>
#include <QContextMenuEvent>
#include <QCoreApplication>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace fourveo::ui {

namespace {

constexpr double kKeySize = 6.0;       // key squares, pixels
constexpr double kPickRadius = 6.0;    // how close a click must be to a key or handle
constexpr double kHandleLength = 40.0; // non-weighted tangent handles, pixels
constexpr double kMinTangentX = 1e-3;  // frames: a handle dragged past its key turns vertical
const QColor kBackground(58, 58, 58), kGridLine(72, 72, 72), kAxisLine(40, 40, 40),
    kGridText(150, 150, 150), kKey(15, 15, 15), kSelectedKey(255, 255, 255),
    kHandleLine(150, 120, 80), kCurrentFrame(220, 60, 60);

std::pair<doc::NodeId, int> keyOf(const doc::ChannelRef &ref) {
    return {ref.node, doc::channelIndex(ref.channel)};
}

doc::ChannelRef channelOf(const doc::KeyRef &key) {
    return {key.node, key.channel};
}

bool contains(const std::vector<doc::KeyRef> &keys, const doc::KeyRef &key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

} // namespace

GraphCanvas::GraphCanvas(GraphEditor &editor)
    : QWidget(&editor)
    , m_editor(editor) {
    setObjectName(QStringLiteral("graphCanvas"));
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(120, 80);
    m_view.pixels = QRectF(rect());
}

// --- What is shown -------------------------------------------------------------------------

ValueMapping GraphCanvas::mappingFor(const doc::ChannelRef &ref, const anim::Curve &curve) const {
    if (!m_editor.isNormalised())
        return {};
    if (m_drag != Drag::None) {
        const auto it = m_frozen.find(keyOf(ref));
        if (it != m_frozen.end())
            return it->second;
    }
    return ValueMapping::normalising(curve);
}

std::vector<GraphCanvas::Shown> GraphCanvas::shownCurves() const {
    std::vector<Shown> shown;
    for (const doc::ChannelRef &ref : m_editor.shownCurves()) {
        const doc::Node *node = m_editor.m_scene.node(ref.node);
        const anim::Curve *curve = node ? node->curve(ref.channel) : nullptr;
        if (curve && !curve->empty())
            shown.push_back({ref, curve, mappingFor(ref, *curve), channelColor(ref.channel)});
    }
    return shown;
}

QPointF GraphCanvas::keyPixel(const Shown &shown, double frame, double value) const {
    return m_view.toPixel(frame, shown.mapping.toDisplay(value));
}

std::vector<doc::KeyRef> GraphCanvas::allShownKeys() const {
    std::vector<doc::KeyRef> keys;
    for (const Shown &s : shownCurves())
        for (const anim::Key &key : s.curve->keys())
            keys.push_back({s.ref.node, s.ref.channel, key.frame});
    return keys;
}

std::optional<QRectF> GraphCanvas::keyBounds(const std::vector<doc::KeyRef> &keys) const {
    std::optional<QRectF> bounds;
    for (const Shown &s : shownCurves()) {
        for (const anim::Key &key : s.curve->keys()) {
            if (!contains(keys, {s.ref.node, s.ref.channel, key.frame}))
                continue;
            const QPointF p(key.frame, s.mapping.toDisplay(key.value));
            if (!bounds)
                bounds = QRectF(p, p);
            else
                bounds = QRectF(
                    QPointF(std::min(bounds->left(), p.x()), std::min(bounds->top(), p.y())),
                    QPointF(std::max(bounds->right(), p.x()), std::max(bounds->bottom(), p.y())));
        }
    }
    return bounds;
}

std::vector<GraphCanvas::Handle> GraphCanvas::handles() const {
    std::vector<Handle> result;
    const double fpp = m_view.framesPerPixel();
    const double vpp = m_view.valuesPerPixel();
    for (const Shown &s : shownCurves()) {
        for (const anim::Key &key : s.curve->keys()) {
            const doc::KeyRef ref{s.ref.node, s.ref.channel, key.frame};
            if (!contains(m_editor.selectedKeys(), ref))
                continue;
            const QPointF at = keyPixel(s, key.frame, key.value);
            for (const bool out : {false, true}) {
                const anim::Tangent &t = out ? key.out : key.in;
                // The tangent vector in pixels (y down); the in handle points back in time.
                QPointF d(t.x / fpp, -(t.y / s.mapping.scale) / vpp);
                if (s.curve->isWeighted()) {
                    d /= 3.0; // the Bezier control point
                } else {
                    const double length = std::hypot(d.x(), d.y());
                    if (length < 1e-9)
                        continue;
                    d *= kHandleLength / length;
                }
                result.push_back({ref, out, out ? at + d : at - d, at});
            }
        }
    }
    return result;
}

std::optional<doc::KeyRef> GraphCanvas::keyAt(const QPointF &pixel) const {
    std::optional<doc::KeyRef> best;
    double bestDistance = kPickRadius;
    for (const Shown &s : shownCurves()) {
        for (const anim::Key &key : s.curve->keys()) {
            const QPointF d = keyPixel(s, key.frame, key.value) - pixel;
            const double distance = std::max(std::abs(d.x()), std::abs(d.y()));
            if (distance <= bestDistance) {
                bestDistance = distance;
                best = doc::KeyRef{s.ref.node, s.ref.channel, key.frame};
            }
        }
    }
    return best;
}

std::optional<GraphCanvas::Handle> GraphCanvas::handleAt(const QPointF &pixel) const {
    std::optional<Handle> best;
    double bestDistance = kPickRadius;
    for (const Handle &h : handles()) {
        // A weighted handle drawn on top of its key (zoomed out, or a short tangent) leaves
        // the key to be picked and dragged.
        const QPointF arm = h.pixel - h.keyPixel;
        if (std::hypot(arm.x(), arm.y()) < 2.0 * kPickRadius)
            continue;
        const QPointF d = h.pixel - pixel;
        const double distance = std::hypot(d.x(), d.y());
        if (distance <= bestDistance) {
            bestDistance = distance;
            best = h;
        }
    }
    return best;
}

// --- Drawing -------------------------------------------------------------------------------

void GraphCanvas::paintEvent(QPaintEvent *) {
    QPainter painter(this);
    painter.fillRect(rect(), kBackground);
    drawGrid(painter);
    painter.setRenderHint(QPainter::Antialiasing, true);
    drawCurves(painter);

    const double x = m_view.frameToPixel(m_editor.m_scene.currentFrame());
    painter.setPen(QPen(kCurrentFrame, 1.5));
    painter.drawLine(QPointF(x, 0.0), QPointF(x, height()));

    if (m_drag == Drag::Box) {
        painter.setPen(QPen(Qt::white, 1.0, Qt::DashLine));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(QRectF(m_pressPos, m_lastPos).normalized());
    }
    if (m_editor.shownCurves().empty()) {
        painter.setPen(kGridText);
        painter.drawText(
            rect(), Qt::AlignCenter,
            QCoreApplication::translate("fourveo::ui::GraphEditor",
                                        "Select animated nodes to see their curves here"));
    }
}

void GraphCanvas::drawGrid(QPainter &painter) const {
    // At least 60 pixels between frame lines, 40 between value lines: about 30 lines at most
    // on a large screen, so 200 is only a guard.
    for (const double f : gridLines(m_view.frameMin, m_view.frameMax, frameGridStep(m_view), 200)) {
        const double x = m_view.frameToPixel(f);
        painter.setPen(f == 0.0 ? kAxisLine : kGridLine);
        painter.drawLine(QPointF(x, 0.0), QPointF(x, height()));
    }
    for (const double v : gridLines(m_view.valueMin, m_view.valueMax, valueGridStep(m_view), 200)) {
        const double y = m_view.valueToPixel(v);
        painter.setPen(v == 0.0 ? kAxisLine : kGridLine);
        painter.drawLine(QPointF(0.0, y), QPointF(width(), y));
    }
    painter.setPen(kGridText);
    for (const AxisLabel &label : axisLabels(m_view, QFontMetrics(font())))
        painter.drawText(label.baseline, label.text);
}

void GraphCanvas::drawCurves(QPainter &painter) const {
    const std::vector<Shown> shown = shownCurves();
    for (const Shown &s : shown) {
        const auto parts =
            sampleCurve(*s.curve, m_view.frameMin, m_view.frameMax, 2.0 * m_view.framesPerPixel());
        for (const CurvePolyline &part : parts) {
            QPainterPath path;
            for (std::size_t i = 0; i < part.points.size(); ++i) {
                const QPointF p = keyPixel(s, part.points[i].x(), part.points[i].y());
                if (i == 0)
                    path.moveTo(p);
                else
                    path.lineTo(p);
            }
            painter.setPen(QPen(s.colour, 1.5, part.infinity ? Qt::DashLine : Qt::SolidLine));
            painter.setBrush(Qt::NoBrush);
            painter.drawPath(path);
        }
    }
    for (const Handle &h : handles()) {
        const Shown *s = nullptr;
        for (const Shown &c : shown)
            if (c.ref == channelOf(h.key))
                s = &c;
        const auto index = s ? s->curve->findKey(h.key.frame) : std::nullopt;
        if (!index)
            continue;
        const anim::Key &key = s->curve->key(*index);
        painter.setPen(QPen(kHandleLine, 1.0));
        painter.drawLine(keyPixel(*s, key.frame, key.value), h.pixel);
        painter.setBrush(kHandleLine);
        painter.drawEllipse(h.pixel, 3.0, 3.0);
    }
    painter.setRenderHint(QPainter::Antialiasing, false);
    for (const Shown &s : shown) {
        for (const anim::Key &key : s.curve->keys()) {
            const bool selected =
                contains(m_editor.selectedKeys(), {s.ref.node, s.ref.channel, key.frame});
            const QPointF p = keyPixel(s, key.frame, key.value);
            const QRectF square(p.x() - kKeySize / 2, p.y() - kKeySize / 2, kKeySize, kKeySize);
            painter.setPen(selected ? kKey : s.colour);
            painter.setBrush(selected ? kSelectedKey : kKey);
            painter.drawRect(square);
        }
    }
}

void GraphCanvas::resizeEvent(QResizeEvent *) {
    // Keep the graph window: a bigger widget shows the same frames and values larger.
    m_view.pixels = QRectF(0.0, 0.0, std::max(width(), 1), std::max(height(), 1));
}

// --- Input ---------------------------------------------------------------------------------

void GraphCanvas::startDrag(Drag drag, Qt::MouseButton button, const QPointF &pos) {
    m_drag = drag;
    m_dragButton = button;
    m_pressPos = m_lastPos = pos;
    m_dragStep.reset();
    m_dragRefused = false;
    m_frozen.clear();
    for (const Shown &s : shownCurves())
        m_frozen[keyOf(s.ref)] = s.mapping;
}

void GraphCanvas::mousePressEvent(QMouseEvent *event) {
    const QPointF pos = event->position();
    if (m_drag != Drag::None)
        return;
    if (event->button() == Qt::MiddleButton) {
        startDrag(Drag::Pan, Qt::MiddleButton, pos);
        return;
    }
    if (event->button() == Qt::RightButton && (event->modifiers() & Qt::AltModifier)) {
        startDrag(Drag::Zoom, Qt::RightButton, pos); // Maya's Alt+RMB dolly
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    // Maya's modifiers: Shift adds to the key selection, Ctrl takes keys out of it.
    const bool adds = event->modifiers() & Qt::ShiftModifier;
    const bool removes = !adds && (event->modifiers() & Qt::ControlModifier);
    m_boxMode = adds ? BoxMode::Add : removes ? BoxMode::Remove : BoxMode::Replace;
    if (const auto handle = handleAt(pos); handle && m_boxMode == BoxMode::Replace) {
        startDrag(Drag::Tangent, Qt::LeftButton, pos);
        m_handle = *handle;
        m_handleMapping = m_frozen[keyOf(channelOf(handle->key))];
        return;
    }
    if (const auto key = keyAt(pos)) {
        std::vector<doc::KeyRef> keys = m_editor.selectedKeys();
        if (removes) {
            keys.erase(std::remove(keys.begin(), keys.end(), *key), keys.end());
            m_editor.setSelectedKeys(keys);
            return;
        }
        if (!contains(keys, *key)) {
            if (!adds)
                keys.clear();
            keys.push_back(*key);
            m_editor.setSelectedKeys(keys);
        }
        startDrag(Drag::Keys, Qt::LeftButton, pos);
        m_dragKeys = m_editor.selectedKeys();
        m_appliedFrames = 0.0;
        m_dragValueScales.clear();
        for (const doc::KeyRef &k : m_dragKeys)
            m_dragValueScales.push_back(m_frozen[keyOf({k.node, k.channel})].scale);
        m_appliedValues.assign(m_dragKeys.size(), 0.0);
        return;
    }
    startDrag(Drag::Box, Qt::LeftButton, pos);
}

void GraphCanvas::mouseMoveEvent(QMouseEvent *event) {
    const QPointF pos = event->position();
    switch (m_drag) {
    case Drag::None:
        return;
    case Drag::Pan:
        m_view.pan(pos - m_lastPos);
        break;
    case Drag::Zoom: {
        // Right and up zoom in, about where the drag started: 100 pixels make a factor e.
        const QPointF d = pos - m_lastPos;
        m_view.zoomAbout(m_pressPos, std::exp(d.x() * 0.01), std::exp(-d.y() * 0.01));
        break;
    }
    case Drag::Keys:
        dragKeys(pos, event->modifiers());
        break;
    case Drag::Tangent:
        dragTangent(pos);
        break;
    case Drag::Box:
        break;
    }
    m_lastPos = pos;
    update();
}

void GraphCanvas::mouseReleaseEvent(QMouseEvent *event) {
    const QPointF pos = event->position();
    if (m_drag == Drag::None || event->button() != m_dragButton)
        return;
    if (m_drag == Drag::Keys)
        dragKeys(pos, event->modifiers());
    else if (m_drag == Drag::Tangent)
        dragTangent(pos);
    else if (m_drag == Drag::Box)
        finishBox(pos);
    m_drag = Drag::None;
    m_dragStep.reset();
    m_frozen.clear();
    update();
}

bool GraphCanvas::pushDragStep(doc::SceneCommand *command) {
    // Say once per drag why the keys stopped, not on every mouse move.
    if (!m_editor.push(command, !m_dragRefused, &m_dragStep)) {
        m_dragRefused = true;
        return false;
    }
    return true;
}

void GraphCanvas::dragKeys(const QPointF &pos, Qt::KeyboardModifiers modifiers) {
    if (m_dragKeys.empty())
        return;
    const QPointF delta = pos - m_pressPos;
    // Whole frames unless snapping is off; values follow the mouse.
    const bool snap = m_editor.snapsToFrames();
    double frames = delta.x() * m_view.framesPerPixel();
    if (snap)
        frames = std::round(frames);
    // In display units: in the normalised view each curve moves by its own scale, so every
    // dragged key follows the mouse on screen.
    double display = -delta.y() * m_view.valuesPerPixel();
    // Shift held while dragging keeps the keys on their frames or on their values, whichever
    // the mouse has moved along less (Maya's constrained drag).
    if (modifiers & Qt::ShiftModifier) {
        if (std::abs(delta.x()) >= std::abs(delta.y()))
            display = 0.0;
        else
            frames = 0.0;
    }
    std::vector<double> values(m_dragKeys.size()), offsets(m_dragKeys.size());
    bool moves = frames != m_appliedFrames;
    for (std::size_t i = 0; i < m_dragKeys.size(); ++i) {
        values[i] = display * m_dragValueScales[i];
        // Flags and enums only take whole values.
        const doc::ValueKind kind = doc::channelInfo(m_dragKeys[i].channel).kind;
        if (kind == doc::ValueKind::Bool || kind == doc::ValueKind::Enum)
            values[i] = std::round(values[i]);
        offsets[i] = values[i] - m_appliedValues[i];
        moves = moves || offsets[i] != 0.0;
    }
    if (!moves)
        return;
    const double df = frames - m_appliedFrames;
    if (!pushDragStep(new doc::MoveKeysCommand(m_editor.m_scene, m_dragKeys, df, offsets, snap)))
        return; // e.g. onto a key that stays: the keys wait where they are
    for (doc::KeyRef &key : m_dragKeys)
        key.frame = snap ? anim::snapToFrame(key.frame + df) : key.frame + df;
    m_appliedFrames = frames;
    m_appliedValues = values;
    m_editor.setSelectedKeys(m_dragKeys);
}

void GraphCanvas::dragTangent(const QPointF &pos) {
    const doc::Node *node = m_editor.m_scene.node(m_handle.key.node);
    const anim::Curve *curve = node ? node->curve(m_handle.key.channel) : nullptr;
    const auto index = curve ? curve->findKey(m_handle.key.frame) : std::nullopt;
    if (!index)
        return;
    const anim::Key &key = curve->key(*index);
    const QPointF graph = m_view.toGraph(pos);
    // From the key to the mouse in frames and value units; the in vector points back.
    double x = graph.x() - key.frame;
    double y = m_handleMapping.fromDisplay(graph.y()) - key.value;
    if (!m_handle.out) {
        x = -x;
        y = -y;
    }
    if (x < kMinTangentX)
        x = kMinTangentX;
    std::array<double, 2> vector{x, y};
    if (curve->isWeighted()) {
        vector = {3.0 * x, 3.0 * y}; // the handle is the control point at a third
    } else {
        // Only the slope counts: keep the tangent's length along x.
        const anim::Tangent &t = m_handle.out ? key.out : key.in;
        const double length = t.x > 0.0 ? t.x : 1.0;
        vector = {length, y / x * length};
    }
    doc::TangentChange change;
    if (m_handle.out)
        change.outVector = vector;
    else
        change.inVector = vector;
    if (!key.broken) {
        // A unified key turns its other handle with this one, so the curve stays smooth.
        const anim::Tangent other = anim::followingTangent(
            {anim::TangentType::Fixed, vector[0], vector[1]}, m_handle.out ? key.in : key.out);
        (m_handle.out ? change.inVector : change.outVector) =
            std::array<double, 2>{other.x, other.y};
    }
    pushDragStep(new doc::SetTangentsCommand(m_editor.m_scene, {m_handle.key}, change));
}

void GraphCanvas::finishBox(const QPointF &pos) {
    const QRectF box = QRectF(m_pressPos, pos).normalized();
    std::vector<doc::KeyRef> keys =
        m_boxMode == BoxMode::Replace ? std::vector<doc::KeyRef>{} : m_editor.selectedKeys();
    for (const Shown &s : shownCurves()) {
        for (const anim::Key &key : s.curve->keys()) {
            const doc::KeyRef ref{s.ref.node, s.ref.channel, key.frame};
            if (!box.contains(keyPixel(s, key.frame, key.value)))
                continue;
            if (m_boxMode == BoxMode::Remove)
                keys.erase(std::remove(keys.begin(), keys.end(), ref), keys.end());
            else if (!contains(keys, ref))
                keys.push_back(ref);
        }
    }
    m_editor.setSelectedKeys(std::move(keys));
}

void GraphCanvas::wheelEvent(QWheelEvent *event) {
    // One notch (120) zooms by 1.2 about the cursor.
    const double factor = std::pow(1.2, event->angleDelta().y() / 120.0);
    m_view.zoomAbout(event->position(), factor, factor);
    update();
    event->accept();
}

namespace {
bool isCanvasKey(const QKeyEvent &event) {
    if (event.modifiers() & ~Qt::KeypadModifier)
        return false;
    const int key = event.key();
    return key == Qt::Key_F || key == Qt::Key_A || key == Qt::Key_Delete ||
           key == Qt::Key_Backspace;
}
} // namespace

bool GraphCanvas::event(QEvent *event) {
    // F, A and Delete mean this view while it has the focus, even when the main window binds
    // them to the viewports (frame) or the outliner (delete nodes).
    if (event->type() == QEvent::ShortcutOverride &&
        isCanvasKey(*static_cast<QKeyEvent *>(event))) {
        event->accept();
        return true;
    }
    return QWidget::event(event);
}

void GraphCanvas::keyPressEvent(QKeyEvent *event) {
    if (!isCanvasKey(*event)) {
        QWidget::keyPressEvent(event);
        return;
    }
    switch (event->key()) {
    case Qt::Key_F:
        m_editor.frameSelected();
        break;
    case Qt::Key_A:
        m_editor.frameAll();
        break;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        m_editor.deleteSelectedKeys();
        break;
    default:
        break;
    }
    event->accept();
}

void GraphCanvas::contextMenuEvent(QContextMenuEvent *event) {
    if (m_drag != Drag::None || (event->modifiers() & Qt::AltModifier))
        return; // Alt+RMB zooms
    QMenu menu(this);
    QMenu *tangents =
        menu.addMenu(QCoreApplication::translate("fourveo::ui::GraphEditor", "Tangents"));
    for (int t = 0; t <= int(anim::TangentType::Fixed); ++t)
        tangents->addAction(m_editor.tangentAction(anim::TangentType(t)));
    tangents->addSeparator();
    tangents->addAction(m_editor.breakTangentsAction());
    tangents->addAction(m_editor.unifyTangentsAction());
    QMenu *pre =
        menu.addMenu(QCoreApplication::translate("fourveo::ui::GraphEditor", "Pre Infinity"));
    QMenu *post =
        menu.addMenu(QCoreApplication::translate("fourveo::ui::GraphEditor", "Post Infinity"));
    for (int t = 0; t <= int(anim::InfinityType::Oscillate); ++t) {
        pre->addAction(m_editor.preInfinityAction(anim::InfinityType(t)));
        post->addAction(m_editor.postInfinityAction(anim::InfinityType(t)));
    }
    menu.addAction(m_editor.weightedAction());
    menu.addSeparator();
    menu.addAction(m_editor.deleteKeysAction());
    menu.addSeparator();
    menu.addAction(m_editor.frameSelectedAction());
    menu.addAction(m_editor.frameAllAction());
    menu.addAction(m_editor.normaliseAction());
    menu.exec(event->globalPos());
}

} // namespace fourveo::ui
