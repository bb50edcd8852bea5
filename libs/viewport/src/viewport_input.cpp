// Mouse and keys: 3D navigation through the keymap, 4D navigation, click selection, the W
// menu of the move tool's axis orientation, and handle drags measured from the press
// (handle_drag.h; rings seen as lines, edge_on_ring.h) and pushed as one merged undo step.
#include "viewport_private.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/channel_edit.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/viz/picking.h>
#include <fourveo/viz/skin_brush.h>

#include <QActionGroup>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <cmath>
#include <limits>

namespace fourveo::viewport {

namespace {

/// A press that moves less than this (pixels) before the release is a click.
constexpr double kClickSlop = 4.0;
/// How close (pixels) the cursor must be to a handle to grab it.
constexpr double kHandleGrabPixels = 9.0;
/// A channel a handle's probe drag moves by less than this is one the handle does not drive.
constexpr double kUnchanged = 1e-9;
/// 4D drags: degrees per pixel and hyperplane units per pixel.
constexpr double k4DTurnPerPixel = 0.4;
constexpr double k4DShiftPerPixel = 0.01;

constexpr doc::Channel kTranslate[] = {doc::Channel::Tx, doc::Channel::Ty, doc::Channel::Tz,
                                       doc::Channel::Tw};
constexpr doc::Channel kScale[] = {doc::Channel::Sx, doc::Channel::Sy, doc::Channel::Sz,
                                   doc::Channel::Sw};
using doc::kRotationChannels;

double segmentDistance(const viz::Vec2 &p, const viz::Vec2 &a, const viz::Vec2 &b) {
    const viz::Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

viz::Vec2 toVec2(const QPointF &p) {
    return viz::Vec2(p.x(), p.y());
}

} // namespace

// ---- RenderWindow -------------------------------------------------------------------------

RenderWindow::RenderWindow(ViewportPrivate &d)
    : Qt3DExtras::Qt3DWindow(nullptr, Qt3DRender::API::OpenGL)
    , d(d) {
    // Qt3DWindow asks for multisampling; with software GL (Xvfb, llvmpipe) that costs several
    // times the fill rate, so it is only used when FOURVEO_VIEWPORT_SAMPLES asks for it.
    QSurfaceFormat f = format();
    f.setSamples(qEnvironmentVariableIntValue("FOURVEO_VIEWPORT_SAMPLES"));
    setFormat(f);
}

void RenderWindow::mousePressEvent(QMouseEvent *event) {
    d.mousePress(event);
}
void RenderWindow::mouseMoveEvent(QMouseEvent *event) {
    d.mouseMove(event);
}
void RenderWindow::mouseReleaseEvent(QMouseEvent *event) {
    d.mouseRelease(event);
}
void RenderWindow::wheelEvent(QWheelEvent *event) {
    d.wheel(event);
}
void RenderWindow::keyPressEvent(QKeyEvent *event) {
    if (!d.key(event))
        Qt3DExtras::Qt3DWindow::keyPressEvent(event);
}
void RenderWindow::keyReleaseEvent(QKeyEvent *event) {
    d.keyRelease(event);
    Qt3DExtras::Qt3DWindow::keyReleaseEvent(event);
}
void RenderWindow::focusOutEvent(QFocusEvent *event) {
    d.wHeld = false; // its release goes to another window
    Qt3DExtras::Qt3DWindow::focusOutEvent(event);
}
void RenderWindow::resizeEvent(QResizeEvent *event) {
    Qt3DExtras::Qt3DWindow::resizeEvent(event);
    d.updateCamera();
}

// ---- helpers ------------------------------------------------------------------------------

viz::Ray3 ViewportPrivate::ray3(const QPointF &pos) const {
    const viz::Ray r = camera.rayThrough(pos.x(), pos.y(), windowWidth(), windowHeight());
    return {r.origin, r.direction};
}

std::optional<viz::EdgeOnRing> ViewportPrivate::edgeOnRing(int plane) const {
    if (!handles.valid || !handleAxes || plane < 0 || plane >= kPlaneCount)
        return std::nullopt;
    return viz::edgeOnRing(handles.circles[std::size_t(plane)], *handleAxes, camera, windowWidth(),
                           windowHeight());
}

HandlePick ViewportPrivate::pickHandle(const QPointF &pos) const {
    HandlePick best;
    if (!handles.valid || tool == viz::Tool::Select)
        return best;
    const viz::Vec2 p = toVec2(pos);
    const double w = windowWidth(), h = windowHeight();
    double bestDistance = kHandleGrabPixels;
    const auto origin = camera.toScreen(handles.origin, w, h);
    if (!origin)
        return best;
    if (tool == viz::Tool::Rotate) {
        // The nearest ring within reach: kHandleGrabPixels of a circle or an ellipse, the wider
        // kEdgeOnGrabPixels of a ring that shows as a line (edge_on_ring.h).
        bestDistance = std::numeric_limits<double>::infinity();
        for (int c = 0; c < 6; ++c) {
            const viz::RotationCircle &circle = handles.circles[std::size_t(c)];
            if (!circle.enabled)
                continue;
            if (const auto line = edgeOnRing(c)) {
                // Which half is under the mouse does not matter: the drag goes across the line.
                const double dist = viz::distanceTo(*line, p);
                if (dist < viz::kEdgeOnGrabPixels && dist < bestDistance) {
                    bestDistance = dist;
                    best = {HandlePick::Kind::Circle, c, 0};
                }
                continue;
            }
            for (int k = 0; k < viz::kCircleVertexCount; ++k) {
                const auto a = camera.toScreen(circle.points[std::size_t(k)], w, h);
                const auto b = camera.toScreen(
                    circle.points[std::size_t((k + 1) % viz::kCircleVertexCount)], w, h);
                if (!a || !b)
                    continue;
                const double dist = segmentDistance(p, *a, *b);
                if (dist < kHandleGrabPixels && dist < bestDistance) {
                    bestDistance = dist;
                    best = {HandlePick::Kind::Circle, c,
                            (p - *a).norm() <= (p - *b).norm() ? k
                                                               : (k + 1) % viz::kCircleVertexCount};
                }
            }
        }
        return best;
    }
    // Tips first: a collapsed axis has its tip on the origin, where every shaft starts.
    for (int pass = 0; pass < 2 && best.kind == HandlePick::Kind::None; ++pass) {
        for (int a = 0; a < 4; ++a) {
            const viz::AxisHandle &handle = handles.axes[std::size_t(a)];
            if (!handle.enabled)
                continue;
            const auto tip = camera.toScreen(handle.tip, w, h);
            if (!tip)
                continue;
            const double dist =
                pass == 0 ? (p - *tip).norm() - 4.0 : segmentDistance(p, *origin, *tip);
            if (dist < bestDistance) {
                bestDistance = dist;
                best = {HandlePick::Kind::Axis, a, 0};
            }
        }
    }
    return best;
}

void ViewportPrivate::clickSelect(const QPointF &pos, Qt::KeyboardModifiers modifiers) {
    std::vector<viz::PickSphere> spheres;
    spheres.reserve(markers.size());
    for (const viz::Marker &m : markers)
        spheres.push_back({m.id, m.position, m.radius});
    const viz::Ray ray = camera.rayThrough(pos.x(), pos.y(), windowWidth(), windowHeight());
    // Joints and IK goals are drawn on top of everything: one under the cursor wins over what
    // is in front.
    std::vector<viz::PickSphere> jointSpheres;
    viz::appendJointPickSpheres(joints, jointSpheres);
    viz::appendIkHandlePickSpheres(ikHandles, jointSpheres);
    auto hit = viz::pick(ray, {}, jointSpheres);
    if (!hit)
        hit = viz::pick(ray, frame, spheres);
    if (modifiers & Qt::ShiftModifier) {
        if (hit)
            selection.toggle(hit->id);
    } else if (hit) {
        selection.setSelection({hit->id});
    } else {
        selection.clear();
    }
}

// ---- handle drags -------------------------------------------------------------------------

void ViewportPrivate::startHandleDrag(const HandlePick &pick, const QPointF &pos) {
    const doc::Node *node = scene.node(handleNode);
    if (!node || !handleAxes)
        return;
    gesture = Gesture::Handle;
    active = pick;
    dragNode = handleNode;
    dragAxes = *handleAxes;
    dragHandles = handles;
    dragStartRay = ray3(pos);
    drag.reset();
    const double f = scene.currentFrame();
    for (int i = 0; i < 4; ++i) {
        startTranslate[i] = node->hasChannel(kTranslate[i]) ? node->valueAt(kTranslate[i], f) : 0;
        startScale[i] = node->hasChannel(kScale[i]) ? node->valueAt(kScale[i], f) : 1;
    }
    for (int i = 0; i < 6; ++i)
        startRotate[std::size_t(i)] = node->hasChannel(kRotationChannels[i])
                                          ? degToRad(node->valueAt(kRotationChannels[i], f))
                                          : 0;
    // A rotor node turns on its track once it has keys (Set Key makes the first).
    rotorDrag = pick.kind == HandlePick::Kind::Circle &&
                doc::rotationFollowsRotor(*node, doc::keyingFor(autoKey));
    startRotor = node->orientationAt(f);
    dragEdgeOn = pick.kind == HandlePick::Kind::Circle ? edgeOnRing(pick.index) : std::nullopt;
    if (dragEdgeOn)
        turnIndicator = viz::turnIndicator(*dragEdgeOn, toVec2(pos), toVec2(pos));
    syncHandles();
}

void ViewportPrivate::moveHandleDrag(const QPointF &pos, Qt::KeyboardModifiers modifiers) {
    const doc::Node *node = scene.node(dragNode);
    if (!node)
        return;
    const double w = windowWidth(), h = windowHeight();
    const viz::Vec2 delta = toVec2(pos - pressPos);
    const bool snap = modifiers & Qt::ControlModifier;
    const viz::SnapIncrements increments;
    const double size = dragHandles.size;
    const double unitsPerPixel =
        camera.worldPerPixel(std::max(camera.depthOf(dragHandles.origin), camera.nearPlane), h);
    // Locked channels keep their value, as under Maya's manipulators: the drag moves the rest.
    std::vector<doc::Channel> channels;
    std::vector<double> values;

    if (active.kind == HandlePick::Kind::Axis) {
        const int a = active.index;
        const viz::AxisHandle &handle = dragHandles.axes[std::size_t(a)];
        std::optional<double> distance =
            viz::axisDragDistance(handle, dragHandles.origin, dragStartRay, ray3(pos));
        if (!distance) {
            // One view unit along the 4D axis moves the handle by `length` in 3D.
            const auto o = camera.toScreen(dragHandles.origin, w, h);
            const auto t =
                camera.toScreen(dragHandles.origin + handle.length * handle.direction, w, h);
            const viz::Vec2 perUnit = o && t ? viz::Vec2(*t - *o) : viz::Vec2::Zero();
            distance = viz::screenDragAmount(delta, perUnit, unitsPerPixel);
        }
        if (tool == viz::Tool::Translate) {
            const double d =
                snap ? viz::snapToIncrement(*distance, increments.translate) : *distance;
            const Vec4 t = viz::translateAfterDrag(dragAxes, startTranslate, a, d);
            // The channels this handle moves at all (a unit drag's change), the same for the
            // whole drag: only they are written, so auto-key keys only what the drag changes.
            const Vec4 unit = viz::translateAfterDrag(dragAxes, startTranslate, a, 1.0);
            for (int i = 0; i < 4; ++i)
                if (node->hasChannel(kTranslate[i]) && !node->isLocked(kTranslate[i]) &&
                    std::abs(unit[i] - startTranslate[i]) > kUnchanged) {
                    channels.push_back(kTranslate[i]);
                    values.push_back(t[i]);
                }
        } else {
            double factor = viz::scaleFactorFromDrag(*distance, size);
            if (snap)
                factor = viz::snapScaleFactor(factor, increments.scale);
            const Vec4 s = viz::scaleAfterDrag(startScale, a, factor);
            const Vec4 doubled = viz::scaleAfterDrag(startScale, a, 2.0);
            for (int i = 0; i < 4; ++i)
                if (node->hasChannel(kScale[i]) && !node->isLocked(kScale[i]) &&
                    std::abs(doubled[i] - startScale[i]) > kUnchanged) {
                    channels.push_back(kScale[i]);
                    values.push_back(s[i]);
                }
        }
    } else if (active.kind == HandlePick::Kind::Circle) {
        double angle = 0.0;
        if (dragEdgeOn) {
            // A ring seen as a line turns by the drag across it (edge_on_ring.h).
            angle = viz::edgeOnTurn(*dragEdgeOn, delta);
        } else {
            const viz::RotationCircle &circle = dragHandles.circles[std::size_t(active.index)];
            const Vec3 point = circle.points[std::size_t(active.vertex)];
            const Vec3 tangent = viz::circleTangent(circle, active.vertex);
            // The grabbed point's movement on screen per radian (a small step, so perspective
            // is followed closely).
            constexpr double step = 1e-3;
            const auto a = camera.toScreen(point, w, h);
            const auto b = camera.toScreen(point + step * tangent, w, h);
            const viz::Vec2 perRadian = a && b ? viz::Vec2((*b - *a) / step) : viz::Vec2::Zero();
            angle = viz::screenDragAmount(delta, perRadian, degToRad(0.5));
        }
        if (snap)
            angle = viz::snapToIncrement(angle, degToRad(increments.rotateDegrees));
        showTurn(angle, pos);
        if (rotorDrag) {
            // R' = R·R_plane(δ), as for Euler channels (handle_drag.h), keyed on the track.
            const Rotor4 turned = startRotor * Rotor4::fromPlaneAngle(Plane(active.index), angle);
            std::string error;
            doc::ShownValues shown;
            shown.orientations.push_back({dragNode, turned});
            auto *command = new doc::SetShownValuesCommand(scene, shown, doc::keyingFor(autoKey));
            command->setText(handleDragText(*node));
            if (!drag.push(scene, command, &error)) {
                message = QString::fromStdString(error);
                updateHeadsUp();
            }
            return;
        }
        const PlaneAngles r = viz::rotateAfterDrag(startRotate, Plane(active.index), angle);
        const PlaneAngles turned = viz::rotateAfterDrag(startRotate, Plane(active.index), 0.5);
        for (int i = 0; i < 6; ++i)
            if (node->hasChannel(kRotationChannels[i]) && !node->isLocked(kRotationChannels[i]) &&
                std::abs(turned[std::size_t(i)] - startRotate[std::size_t(i)]) > kUnchanged) {
                channels.push_back(kRotationChannels[i]);
                values.push_back(radToDeg(r[std::size_t(i)]));
            }
    }
    if (channels.empty())
        return;
    std::string error;
    auto *command = new doc::SetShownValuesCommand(
        scene, doc::shownValues(dragNode, channels, values), doc::keyingFor(autoKey));
    command->setText(handleDragText(*node));
    if (!drag.push(scene, command, &error)) {
        message = QString::fromStdString(error);
        updateHeadsUp();
    }
}

QString ViewportPrivate::planeName(int plane) {
    // "xw" from the channel "rxw".
    const std::string_view channel = doc::channelInfo(kRotationChannels[plane]).name;
    return QString::fromLatin1(channel.data() + 1, qsizetype(channel.size() - 1));
}

void ViewportPrivate::showTurn(double radians, const QPointF &pos) {
    // A turn that rounds to zero shows as +0.0, never -0.0.
    const double degrees = std::abs(radToDeg(radians)) < 0.05 ? 0.0 : radToDeg(radians);
    dragReadout = Viewport::tr("%1 %2%3°")
                      .arg(planeName(active.index), degrees < 0 ? QString() : QStringLiteral("+"))
                      .arg(degrees, 0, 'f', 1);
    updateHeadsUp();
    if (dragEdgeOn) {
        turnIndicator = viz::turnIndicator(*dragEdgeOn, toVec2(pressPos), toVec2(pos));
        turnIndicator->radians = radians; // as snapped
        syncHandles();
    }
}

QString ViewportPrivate::handleDragText(const doc::Node &node) const {
    const QString name = QString::fromStdString(node.name());
    if (tool == viz::Tool::Translate)
        return Viewport::tr("Move %1").arg(name);
    if (tool == viz::Tool::Scale)
        return Viewport::tr("Scale %1").arg(name);
    return Viewport::tr("Rotate %1 (%2)").arg(name, planeName(active.index));
}

void ViewportPrivate::showMoveAxisMenu(const QPointF &pos) {
    // Maya's W marking menu, reduced to what the move tool has: its axis orientation. It opens
    // where the mouse is; a press-drag-release onto an entry or a click on one picks it.
    auto *menu = new QMenu(&q);
    menu->setObjectName(QStringLiteral("moveAxisMenu"));
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->addSection(Viewport::tr("Move Axis"));
    auto *group = new QActionGroup(menu);
    const std::pair<QString, viz::AxisOrientation> entries[] = {
        {Viewport::tr("Object"), viz::AxisOrientation::Object},
        {Viewport::tr("World"), viz::AxisOrientation::World}};
    for (const auto &[label, orientation] : entries) {
        QAction *a = menu->addAction(label);
        a->setCheckable(true);
        a->setChecked(moveAxis == orientation);
        group->addAction(a);
        QObject::connect(a, &QAction::triggered, &q, [this, o = orientation] {
            q.setTool(viz::Tool::Translate);
            q.setMoveAxis(o);
        });
    }
    menu->popup(window->mapToGlobal(pos.toPoint()));
}

bool ViewportPrivate::brushAt(const QPointF &pos, bool dab, bool strokeStart) {
    if (!brushRadius)
        return false;
    const viz::Ray r = camera.rayThrough(pos.x(), pos.y(), windowWidth(), windowHeight());
    const auto hit = viz::brushHit(r, frame, evaluated.view);
    const std::optional<Vec3> centre =
        hit ? std::optional<Vec3>(hit->point) : std::optional<Vec3>();
    if (centre != brushCentre) {
        brushCentre = centre;
        syncBrush();
    }
    if (!hit || !dab)
        return false;
    emit q.brushDab(hit->shape, hit->world, strokeStart);
    return true;
}

// ---- events -------------------------------------------------------------------------------

void ViewportPrivate::mousePress(QMouseEvent *event) {
    if (gesture != Gesture::None)
        return;
    message.clear();
    lastCameraKey = 0;
    const QPointF pos = event->position();
    pressPos = lastPos = pos;
    gestureButton = event->button();
    const Qt::KeyboardModifiers mods = event->modifiers() & ~Qt::KeypadModifier;
    if (mods == k4DModifiers) {
        gesture = Gesture::Navigate4D;
        drag.reset();
        return;
    }
    navAction = viz::dragAction(viz::keymap(keymapPreset), event->button(), mods);
    if (navAction != viz::NavAction::None) {
        gesture = Gesture::Navigate;
        return;
    }
    if (event->button() != Qt::LeftButton)
        return;
    if (wHeld && mods == Qt::NoModifier) {
        showMoveAxisMenu(pos);
        return; // the menu takes the rest of the press
    }
    if (placing || vertexMode) {
        gesture = Gesture::Click; // placed or picked on release; a vertex-mode drag is a box
        return;
    }
    if (brushRadius) {
        // A stroke starts even off the shape: dabs begin where the drag reaches it.
        gesture = Gesture::Paint;
        brushAt(pos, mods == Qt::NoModifier, true);
        return;
    }
    const HandlePick pick = pickHandle(pos);
    if (pick.kind != HandlePick::Kind::None) {
        startHandleDrag(pick, pos);
        if (gesture == Gesture::Handle)
            return;
    }
    gesture = Gesture::Click;
}

void ViewportPrivate::mouseMove(QMouseEvent *event) {
    const QPointF pos = event->position();
    const QPointF step = pos - lastPos;
    lastPos = pos;
    switch (gesture) {
    case Gesture::None: {
        if (brushRadius) {
            brushAt(pos, false, false);
            return;
        }
        const HandlePick pick = pickHandle(pos);
        if (!(pick == hover)) {
            hover = pick;
            syncHandles();
        }
        return;
    }
    case Gesture::Click:
        if (vertexMode)
            showVertexRectangle(pressPos, pos, true);
        return;
    case Gesture::Paint:
        brushAt(pos, (event->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier, false);
        return;
    case Gesture::Navigate:
        viz::applyDrag(camera, viz::keymap(keymapPreset), navAction, step.x(), step.y(),
                       windowHeight());
        updateCamera();
        return;
    case Gesture::Navigate4D:
        if (gestureButton == Qt::LeftButton) {
            if (step.x() != 0)
                editCamera(TurnXW, step.x() * k4DTurnPerPixel, drag);
            if (step.y() != 0)
                editCamera(TurnYW, step.y() * k4DTurnPerPixel, drag);
        } else if (gestureButton == Qt::RightButton) {
            if (step.x() != 0)
                editCamera(TurnZW, step.x() * k4DTurnPerPixel, drag);
        } else if (gestureButton == Qt::MiddleButton) {
            if (step.y() != 0)
                editCamera(ShiftW, -step.y() * k4DShiftPerPixel, drag);
        }
        return;
    case Gesture::Handle:
        moveHandleDrag(pos, event->modifiers());
        return;
    }
}

void ViewportPrivate::mouseRelease(QMouseEvent *event) {
    if (event->button() != gestureButton)
        return;
    const Gesture ended = gesture;
    gesture = Gesture::None;
    gestureButton = Qt::NoButton;
    drag.reset();
    if (ended == Gesture::Click) {
        const QPointF moved = event->position() - pressPos;
        if (vertexMode) {
            showVertexRectangle(pressPos, event->position(), false);
            if (std::hypot(moved.x(), moved.y()) > kClickSlop)
                vertexRectangle(pressPos, event->position(), event->modifiers());
            else
                vertexClick(event->position(), event->modifiers());
        } else if (std::hypot(moved.x(), moved.y()) > kClickSlop) {
            // a drag that is no click: nothing
        } else if (placing && (event->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier) {
            if (const auto point = q.hyperplanePoint(event->position()))
                emit q.pointPlaced(*point);
        } else if (!placing) {
            clickSelect(event->position(), event->modifiers());
        }
    }
    if (ended == Gesture::Paint)
        emit q.brushStrokeEnded();
    if (ended == Gesture::Handle) {
        active = {};
        dragEdgeOn.reset();
        turnIndicator.reset();
        dragReadout.clear();
        syncHandles();
    }
    updateHeadsUp();
}

void ViewportPrivate::wheel(QWheelEvent *event) {
    viz::applyWheel(camera, viz::keymap(keymapPreset), event->angleDelta().y());
    updateCamera();
}

bool ViewportPrivate::key(QKeyEvent *event) {
    const Qt::KeyboardModifiers mods = event->modifiers() & ~Qt::KeypadModifier;
    if (const viz::KeyBinding *b =
            viz::keyAction(viz::keymap(keymapPreset), event->key(), event->modifiers())) {
        if (b->action == viz::KeyBinding::Action::FrameSelected)
            q.frameSelected();
        else
            q.frameAll();
        return true;
    }
    if (mods != Qt::NoModifier && mods != Qt::ShiftModifier)
        return false;
    // Presses of one camera key in a row, at one frame, are one undo step (DragStep merges them
    // only while nothing else was pushed in between).
    const bool repeat = event->key() == lastCameraKey && scene.currentFrame() == lastCameraKeyFrame;
    lastCameraKey = 0;
    auto cameraKey = [&] {
        lastCameraKey = event->key();
        lastCameraKeyFrame = scene.currentFrame();
        return repeat;
    };
    if (placing && mods == Qt::NoModifier &&
        (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter ||
         event->key() == Qt::Key_Escape)) {
        setPlacing(false); // the chain is done
        return true;
    }
    if (brushRadius && mods == Qt::NoModifier && event->key() == Qt::Key_Escape) {
        setBrush(std::nullopt);
        return true;
    }
    switch (event->key()) {
    case Qt::Key_F8: // Maya: object / component mode
        setVertexMode(!vertexMode);
        return true;
    case Qt::Key_F9: // Maya: vertex selection
        setVertexMode(true);
        return true;
    case Qt::Key_Q:
        setTool(viz::Tool::Select);
        return true;
    case Qt::Key_W:
        if (!event->isAutoRepeat())
            wHeld = mods == Qt::NoModifier;
        setTool(viz::Tool::Translate);
        return true;
    case Qt::Key_E:
        setTool(viz::Tool::Rotate);
        return true;
    case Qt::Key_R:
        setTool(viz::Tool::Scale);
        return true;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        q.setHandlePixels(handlePixels * 1.25);
        return true;
    case Qt::Key_Minus:
        q.setHandlePixels(handlePixels / 1.25);
        return true;
    case Qt::Key_BracketLeft:
        q.shiftHyperplane(-0.1, cameraKey());
        return true;
    case Qt::Key_BracketRight:
        q.shiftHyperplane(0.1, cameraKey());
        return true;
    case Qt::Key_J:
    case Qt::Key_L:
        q.turn4D(0, event->key() == Qt::Key_L ? 5.0 : -5.0, cameraKey());
        return true;
    case Qt::Key_I:
    case Qt::Key_K:
        q.turn4D(1, event->key() == Qt::Key_K ? 5.0 : -5.0, cameraKey());
        return true;
    case Qt::Key_U:
    case Qt::Key_O:
        q.turn4D(2, event->key() == Qt::Key_O ? 5.0 : -5.0, cameraKey());
        return true;
    case Qt::Key_1:
        q.setMode(viz::GeometryMode::Slice);
        return true;
    case Qt::Key_2:
        q.setMode(viz::GeometryMode::Projection);
        return true;
    case Qt::Key_3:
        q.setMode(viz::GeometryMode::Both);
        return true;
    case Qt::Key_4:
        q.setMode(std::nullopt);
        return true;
    case Qt::Key_P:
        q.setProjection(projection == ProjectionKind::Perspective ? ProjectionKind::Parallel
                                                                  : ProjectionKind::Perspective);
        return true;
    case Qt::Key_M:
        q.setMarkersVisible(!markersVisible);
        return true;
    case Qt::Key_G:
        q.setGridVisible(!q.gridVisible());
        return true;
    default:
        return false;
    }
}

void ViewportPrivate::keyRelease(QKeyEvent *event) {
    if (event->key() == Qt::Key_W && !event->isAutoRepeat())
        wHeld = false;
}

} // namespace fourveo::viewport
