// The Viewport widget: settings, the heads-up line, help, capture, and the wiring to the
// document's signals.
#include "viewport_private.h"

#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>

#include <Qt3DCore/QEntity>
#include <Qt3DRender/QRenderCapture>

#include <QCoreApplication>
#include <QEventLoop>
#include <QKeySequence>
#include <QLabel>
#include <QLocale>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace fourveo::viewport {

namespace {

// The heads-up line's words, translated in the context "fourveo::viewport::Viewport".
const char *const kHudContext = "fourveo::viewport::Viewport";

const char *toolName(viz::Tool tool) {
    switch (tool) {
    case viz::Tool::Select:
        return QT_TRANSLATE_NOOP("fourveo::viewport::Viewport", "select");
    case viz::Tool::Translate:
        return QT_TRANSLATE_NOOP("fourveo::viewport::Viewport", "move");
    case viz::Tool::Rotate:
        return QT_TRANSLATE_NOOP("fourveo::viewport::Viewport", "rotate");
    case viz::Tool::Scale:
        return QT_TRANSLATE_NOOP("fourveo::viewport::Viewport", "scale");
    }
    return "select";
}

const char *modeName(std::optional<viz::GeometryMode> mode) {
    if (!mode)
        return QT_TRANSLATE_NOOP("fourveo::viewport::Viewport", "as set");
    switch (*mode) {
    case viz::GeometryMode::Slice:
        return QT_TRANSLATE_NOOP("fourveo::viewport::Viewport", "slice");
    case viz::GeometryMode::Projection:
        return QT_TRANSLATE_NOOP("fourveo::viewport::Viewport", "projection");
    case viz::GeometryMode::Both:
        return QT_TRANSLATE_NOOP("fourveo::viewport::Viewport", "both");
    }
    return "slice";
}

QString hudWord(const char *word) {
    return QCoreApplication::translate(kHudContext, word);
}

} // namespace

ViewportPrivate::ViewportPrivate(Viewport &q, doc::Scene &scene, doc::SelectionModel &selection)
    : q(q)
    , scene(scene)
    , selection(selection) {
    // A milder cue than the default keeps the object's own colour recognisable in projections.
    bufferOptions.depthCueStrength = 0.5;
}

ViewportPrivate::~ViewportPrivate() = default;

double ViewportPrivate::windowWidth() const {
    return std::max(1, window ? window->width() : 1);
}
double ViewportPrivate::windowHeight() const {
    return std::max(1, window ? window->height() : 1);
}

void ViewportPrivate::setTool(viz::Tool t) {
    setPlacing(false);      // choosing a tool ends the Joint Tool, as in Maya
    setBrush(std::nullopt); // and Paint Skin Weights
    if (t != viz::Tool::Select)
        setVertexMode(false); // the transform tools move objects
    tool = t;
    hover = {};
    syncHandles();
    updateHeadsUp();
}

void ViewportPrivate::setPlacing(bool on) {
    if (placing == on)
        return;
    placing = on;
    if (on)
        setVertexMode(false);
    hover = {};
    syncHandles();
    updateHeadsUp();
    if (!on)
        emit q.placingEnded();
}

void ViewportPrivate::setBrush(std::optional<double> radius) {
    if (radius && !(std::isfinite(*radius) && *radius > 0))
        radius.reset();
    const bool wasOn = brushRadius.has_value();
    if (radius)
        setVertexMode(false); // one mode at a time: vertex selection ends
    brushRadius = radius;
    if (!radius)
        brushCentre.reset();
    syncBrush();
    syncHandles(); // no transform handles while painting
    updateHeadsUp();
    if (wasOn && !radius)
        emit q.brushEnded();
}

Viewport::Viewport(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent)
    : QWidget(parent)
    , d(std::make_unique<ViewportPrivate>(*this, scene, selection)) {
    d->window = new RenderWindow(*d);
    d->container = QWidget::createWindowContainer(d->window, this);
    d->container->setFocusPolicy(Qt::StrongFocus);
    d->container->setMinimumSize(160, 120);
    d->headsUp = new QLabel(this);
    // A long line must not widen the viewport.
    d->headsUp->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    d->headsUp->setStyleSheet(
        QStringLiteral("QLabel { background: #2b2d31; color: #d8d8d8; padding: 2px 6px; "
                       "font-family: monospace; }"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(d->headsUp);
    layout->addWidget(d->container, 1);
    d->buildScene();

    connect(&scene, &doc::Scene::changed, this, [this](const doc::ChangeEvent &event) {
        if (event.kind == doc::ChangeEvent::Kind::SceneReset)
            d->forceRecompute = true;
        d->scheduleSync();
    });
    connect(&scene, &doc::Scene::currentFrameChanged, this, [this] { d->scheduleSync(); });
    connect(&selection, &doc::SelectionModel::selectionChanged, this,
            [this] { d->scheduleSync(); });
    connect(&selection, &doc::SelectionModel::currentChanged, this, [this] { d->scheduleSync(); });
    connect(&selection, &doc::SelectionModel::vertexSelectionChanged, this,
            [this] { d->scheduleSync(); });
    d->sync();
}

Viewport::~Viewport() {
    // The Qt3D scene belongs to the window's aspect engine; the window goes with the container.
    d->objects.clear();
}

void Viewport::setMode(std::optional<viz::GeometryMode> mode) {
    d->mode = mode;
    d->scheduleSync();
}
std::optional<viz::GeometryMode> Viewport::mode() const {
    return d->mode;
}

void Viewport::setProjection(ProjectionKind kind) {
    d->projection = kind;
    d->scheduleSync();
}
ProjectionKind Viewport::projection() const {
    return d->projection;
}

void Viewport::setTool(viz::Tool tool) {
    d->setTool(tool);
}
viz::Tool Viewport::tool() const {
    return d->tool;
}

void Viewport::setPlacing(bool on) {
    d->setPlacing(on);
}
bool Viewport::placing() const {
    return d->placing;
}

void Viewport::setBrush(std::optional<double> radius) {
    d->setBrush(radius);
}
std::optional<double> Viewport::brush() const {
    return d->brushRadius;
}
void Viewport::setVertexHeat(std::shared_ptr<const viz::VertexHeat> heat) {
    d->heat = std::move(heat);
    d->scheduleSync();
}
std::optional<Vec3> Viewport::brushOutline() const {
    return d->brushRadius ? d->brushCentre : std::nullopt;
}
bool Viewport::brushDabAt(const QPointF &pos, bool strokeStart) {
    return d->brushAt(pos, true, strokeStart);
}
void Viewport::setVertexMode(bool on) {
    d->setVertexMode(on);
}
bool Viewport::vertexMode() const {
    return d->vertexMode;
}
const std::vector<viz::Marker> &Viewport::vertexMarkers() const {
    return d->vertexMarkers;
}

std::optional<Vec4> Viewport::hyperplanePoint(const QPointF &pos) const {
    return viz::hyperplanePoint(d->camera, d->evaluated.view, pos.x(), pos.y(), d->windowWidth(),
                                d->windowHeight());
}

const viz::JointDrawing &Viewport::joints() const {
    return d->joints;
}

const std::vector<viz::IkHandleMarker> &Viewport::ikHandles() const {
    return d->ikHandles;
}

void Viewport::setMoveAxis(viz::AxisOrientation orientation) {
    d->moveAxis = orientation;
    d->syncHandles();
    d->updateHeadsUp();
}
viz::AxisOrientation Viewport::moveAxis() const {
    return d->moveAxis;
}

void Viewport::setMarkersVisible(bool visible) {
    d->markersVisible = visible;
    d->scheduleSync();
}
bool Viewport::markersVisible() const {
    return d->markersVisible;
}

void Viewport::setGridVisible(bool visible) {
    d->grid->setEnabled(visible);
}
bool Viewport::gridVisible() const {
    return d->grid->entity()->isEnabled();
}

void Viewport::setAutoKey(bool on) {
    d->autoKey = on;
    d->updateHeadsUp();
}
bool Viewport::autoKey() const {
    return d->autoKey;
}

void Viewport::setKeymap(viz::KeymapPreset preset) {
    d->keymapPreset = preset;
}
viz::KeymapPreset Viewport::keymap() const {
    return d->keymapPreset;
}

void Viewport::setHandlePixels(double pixels) {
    d->handlePixels = std::clamp(pixels, 20.0, 600.0);
    d->syncHandles();
}
double Viewport::handlePixels() const {
    return d->handlePixels;
}

viz::Camera3 Viewport::camera() const {
    return d->camera;
}
void Viewport::setCamera(const viz::Camera3 &camera) {
    d->camera = camera;
    d->updateCamera();
}

void Viewport::frameSelected() {
    if (d->syncPending) // as frameAll()
        d->sync();
    const viz::Bounds3 bounds = viz::boundsOf(d->frame, d->selection.selected());
    if (viz::frameBounds(d->camera, bounds, d->windowWidth() / d->windowHeight()))
        d->updateCamera();
}

void Viewport::frameAll() {
    // Right after a load or a frame change the geometry is not computed yet (the sync waits for
    // the event loop): frame what the scene shows now, not what was drawn last.
    if (d->syncPending)
        d->sync();
    const viz::Bounds3 bounds = viz::boundsOf(d->frame);
    if (viz::frameBounds(d->camera, bounds, d->windowWidth() / d->windowHeight()))
        d->updateCamera();
}

bool Viewport::shiftHyperplane(double distance, bool merge) {
    if (!merge)
        d->drag.reset();
    return d->editCamera(ShiftW, distance, d->drag);
}

bool Viewport::turn4D(int axis, double degrees, bool merge) {
    if (axis < 0 || axis > 2)
        return false;
    if (!merge)
        d->drag.reset();
    return d->editCamera(axis, degrees, d->drag);
}

QString Viewport::headsUpText() const {
    const QString proj =
        d->projection == ProjectionKind::Perspective ? tr("persp") : tr("parallel");
    // An offset that rounds to zero shows as 0.00, never -0.00.
    const double offset = std::abs(d->hyperplaneOffset()) < 0.005 ? 0.0 : d->hyperplaneOffset();
    // The tool comes first: it and the turn of a ring drag are what changes under the user's
    // hand, and a narrow viewport cuts off the end of the line.
    QString tool = d->placing       ? tr("joint tool")
                   : d->brushRadius ? tr("paint skin weights")
                   : d->vertexMode  ? tr("select vertices")
                                    : hudWord(toolName(d->tool));
    if (d->tool == viz::Tool::Translate) // the move tool's axis orientation, as Maya names it
        tool = tr("%1 (%2)").arg(tool, d->moveAxis == viz::AxisOrientation::World
                                           ? tr("world", "move axis orientation")
                                           : tr("object", "move axis orientation"));
    if (!d->dragReadout.isEmpty())
        tool += QLatin1Char(' ') + d->dragReadout;
    // Numbers in the user's locale ("0,50" in German), without thousands' separators.
    QLocale numbers;
    numbers.setNumberOptions(numbers.numberOptions() | QLocale::OmitGroupSeparator);
    QString text = tr("%1 · frame %2 · %3 (%4) · hyperplane w %5")
                       .arg(tool)
                       .arg(numbers.toString(d->scene.currentFrame(), 'f', 0))
                       .arg(hudWord(modeName(d->mode)), proj)
                       .arg(numbers.toString(offset, 'f', 2));
    if (d->autoKey)
        text += tr(" · auto-key");
    if (!d->markersVisible)
        text += tr(" · markers off");
    if (!d->message.isEmpty())
        text += QStringLiteral(" · ") + d->message;
    return text;
}

namespace {

/// A key as the user's language names it, as the menus do ("Pos1", "Leertaste" in German).
QString keyName(QKeyCombination key) {
    return QKeySequence(key).toString(QKeySequence::NativeText);
}

/// Two keys of a pair: "[ / ]".
QString keyPair(Qt::Key first, Qt::Key second) {
    return keyName(first) + QStringLiteral(" / ") + keyName(second);
}

/// `modifiers` named as QKeySequence names them ("Strg+", "Alt+Umschalt+" in German), before a
/// mouse action: withModifiers(Qt::AltModifier, "LMB drag") is "Alt+LMB drag".
QString withModifiers(Qt::KeyboardModifiers modifiers, const QString &action) {
    // QKeySequence names modifiers only together with a key: name one and drop the key.
    const QString named = keyName(QKeyCombination(modifiers, Qt::Key_A));
    return named.left(named.size() - keyName(Qt::Key_A).size()) + action;
}

} // namespace

std::vector<Viewport::Binding> Viewport::bindings() const {
    const QString camera = tr("Camera"), select = tr("Selection"), tools = tr("Tools"),
                  navigation = tr("4D navigation"), display = tr("Display");
    const QString lmb = tr("LMB drag"), mmb = tr("MMB drag"), rmb = tr("RMB drag");
    const Qt::KeyboardModifiers shiftAlt = Qt::ShiftModifier | Qt::AltModifier;
    std::vector<Binding> b;
    if (d->keymapPreset == viz::KeymapPreset::Maya) {
        b.push_back({camera, withModifiers(Qt::AltModifier, lmb), tr("Tumble")});
        b.push_back({camera, withModifiers(Qt::AltModifier, mmb), tr("Track")});
        b.push_back(
            {camera, tr("%1, wheel").arg(withModifiers(Qt::AltModifier, rmb)), tr("Dolly")});
        b.push_back({camera, keyName(Qt::Key_F), tr("Frame the selection")});
        b.push_back({camera, keyName(Qt::Key_A), tr("Frame all")});
    } else {
        b.push_back({camera, mmb, tr("Orbit")});
        b.push_back({camera, withModifiers(Qt::ShiftModifier, mmb), tr("Pan")});
        b.push_back(
            {camera, tr("%1, wheel").arg(withModifiers(Qt::ControlModifier, mmb)), tr("Zoom")});
        b.push_back({camera, tr("Keypad ."), tr("Frame the selection")});
        b.push_back({camera, keyName(Qt::Key_Home), tr("Frame all")});
    }
    b.push_back({select, tr("Click"), tr("Select an object (its slice, projection or marker)")});
    b.push_back({select, withModifiers(Qt::ShiftModifier, tr("click")),
                 tr("Add to or take from the selection")});
    b.push_back({select, tr("Click on empty space"), tr("Clear the selection")});
    b.push_back({select, keyName(Qt::Key_F9),
                 tr("Vertex selection: click a cross-section to select a 4D vertex")});
    b.push_back({select, keyName(Qt::Key_F8), tr("Object / vertex selection")});
    b.push_back({select, tr("Drag (vertex selection)"),
                 tr("Select the vertices of the cut tetrahedra in the rectangle")});
    b.push_back({select, withModifiers(Qt::ControlModifier, tr("click or drag (vertex selection)")),
                 tr("Take vertices from the selection")});
    b.push_back({tools, keyName(Qt::Key_Q), tr("Select tool")});
    b.push_back({tools, keyName(Qt::Key_W), tr("Move tool")});
    b.push_back({tools, tr("%1 held + click").arg(keyName(Qt::Key_W)),
                 tr("Move tool's axis orientation: Object or World (a menu)")});
    b.push_back({tools, keyName(Qt::Key_E), tr("Rotate tool")});
    b.push_back({tools, keyName(Qt::Key_R), tr("Scale tool")});
    b.push_back({tools, keyPair(Qt::Key_Plus, Qt::Key_Minus), tr("Larger / smaller handles")});
    b.push_back({tools, withModifiers(Qt::ControlModifier, tr("drag")), tr("Snap a handle drag")});
    b.push_back({tools, tr("Drag across a ring seen as a line"),
                 tr("Turn in its plane (+ and - beside it show which way)")});
    // Create > Joint Tool's keys, as in Maya: the clicks place the chain, Enter ends it.
    const QString rigging = tr("Joint Tool");
    b.push_back({rigging, tr("Click"),
                 tr("Place a joint on the viewport's hyperplane, under the last one")});
    b.push_back({rigging, tr("%1 or %2").arg(keyName(Qt::Key_Return), keyName(Qt::Key_Escape)),
                 tr("End the chain (the tool ends)")});
    b.push_back(
        {navigation, withModifiers(shiftAlt, lmb), tr("Turn in xw (left/right), yw (up/down)")});
    b.push_back({navigation, withModifiers(shiftAlt, rmb), tr("Turn in zw (left/right)")});
    b.push_back({navigation, withModifiers(shiftAlt, mmb), tr("Move the hyperplane along view w")});
    b.push_back({navigation, keyPair(Qt::Key_BracketLeft, Qt::Key_BracketRight),
                 tr("Move the hyperplane by -0.1 / +0.1 along view w")});
    b.push_back({navigation, keyPair(Qt::Key_J, Qt::Key_L), tr("Turn in xw by -5 / +5 degrees")});
    b.push_back({navigation, keyPair(Qt::Key_I, Qt::Key_K), tr("Turn in yw by -5 / +5 degrees")});
    b.push_back({navigation, keyPair(Qt::Key_U, Qt::Key_O), tr("Turn in zw by -5 / +5 degrees")});
    b.push_back({display, keyName(Qt::Key_1), tr("Slice")});
    b.push_back({display, keyName(Qt::Key_2), tr("Projection")});
    b.push_back({display, keyName(Qt::Key_3), tr("Projection with slice")});
    b.push_back({display, keyName(Qt::Key_4), tr("Each shape's own mode")});
    b.push_back({display, keyName(Qt::Key_P), tr("Parallel / perspective projection")});
    b.push_back({display, keyName(Qt::Key_M), tr("Markers on / off")});
    b.push_back({display, keyName(Qt::Key_G), tr("Grid on / off")});
    return b;
}

QString Viewport::helpText() const {
    const viz::Keymap &k = viz::keymap(d->keymapPreset);
    QString text = tr("Keymap: %1").arg(QString::fromStdString(k.name));
    QString group;
    for (const Binding &b : bindings()) {
        if (b.group != group)
            text += QLatin1Char('\n') + (group = b.group) + QLatin1Char(':');
        text += QStringLiteral("\n  ") + b.keys + QStringLiteral(": ") + b.action;
    }
    return text;
}

QWindow *Viewport::renderWindow() const {
    return d->window;
}

void Viewport::syncNow() {
    d->sync();
}

QImage Viewport::capture(int timeoutMs, const QRect &region) {
    if (d->syncPending)
        d->sync();
    Qt3DRender::QRenderCaptureReply *reply = region.isValid()
                                                 ? d->graph.capture->requestCapture(region)
                                                 : d->graph.capture->requestCapture();
    QEventLoop loop;
    QTimer timer;
    timer.setSingleShot(true);
    connect(&timer, &QTimer::timeout, &loop, &QEventLoop::quit);
    connect(reply, &Qt3DRender::QRenderCaptureReply::completed, &loop, &QEventLoop::quit);
    timer.start(timeoutMs);
    if (!reply->isComplete())
        loop.exec();
    QImage image = reply->isComplete() ? reply->image() : QImage();
    reply->deleteLater();
    return image;
}

QImage Viewport::captureShowingChanges(int timeoutMs) {
    if (capture(timeoutMs, QRect(0, 0, 1, 1)).isNull()) // the frame that takes the change in
        return {};
    return capture(timeoutMs);
}

void Viewport::requestRenderedSignal() {
    Qt3DRender::QRenderCaptureReply *reply = d->graph.capture->requestCapture(QRect(0, 0, 1, 1));
    connect(reply, &Qt3DRender::QRenderCaptureReply::completed, this, [this, reply] {
        reply->deleteLater();
        emit rendered();
    });
}

std::optional<QPointF> Viewport::toWindow(const Vec3 &world) const {
    const auto p = d->camera.toScreen(world, d->windowWidth(), d->windowHeight());
    if (!p)
        return std::nullopt;
    return QPointF(p->x(), p->y());
}

const viz::FrameGeometry &Viewport::frameGeometry() const {
    return d->frame;
}
const viz::HandleSet &Viewport::handles() const {
    return d->handles;
}

std::optional<viz::TurnIndicator> Viewport::turnIndicator() const {
    return d->gesture == ViewportPrivate::Gesture::Handle ? d->turnIndicator : std::nullopt;
}

std::optional<viz::EdgeOnRing> Viewport::edgeOnRing(Plane plane) const {
    return d->tool == viz::Tool::Rotate ? d->edgeOnRing(int(plane)) : std::nullopt;
}

void Viewport::resizeEvent(QResizeEvent *event) {
    QWidget::resizeEvent(event);
}

} // namespace fourveo::viewport
