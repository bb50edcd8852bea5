// Keeping the Qt3D scene in step with the document: a sync evaluates the scene at its current
// frame, recomputes the geometry only of the objects whose inputs changed (mesh, world matrix,
// view, mode), rebuilds buffers only where the geometry or the colour changed, and moves the
// markers, handles and the axis indicator.
#include "viewport_private.h"

#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/viz/axis_indicator.h>
#include <fourveo/viz/edge_on_ring.h>

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QConeMesh>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DRender/QCameraLens>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QRenderSettings>

#include <QLabel>
#include <QQuaternion>
#include <QTimer>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <thread>

namespace fourveo::viewport {

QColor toQColor(const doc::Color4 &c) {
    auto clamp = [](double v) { return std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0; };
    return QColor::fromRgbF(float(clamp(c[0])), float(clamp(c[1])), float(clamp(c[2])),
                            float(clamp(c[3])));
}

namespace {

constexpr VertexLayout kLineLayout{viz::kLineStride, false};
/// One large object's buffer loops are split over the cores (the output never depends on it).
const int kBufferThreads = std::max(1, int(std::thread::hardware_concurrency()));

QMatrix4x4 toQMatrix(const Eigen::Matrix4d &m) {
    return QMatrix4x4(viz::toFloatRowMajor(m).data());
}

QVector3D toQVector(const Vec3 &v) {
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}

// The rotation taking +y (the axis of Qt3D's cone) to `direction`.
QQuaternion rotationFromY(const Vec3 &direction) {
    return QQuaternion::rotationTo(QVector3D(0, 1, 0), toQVector(direction.normalized()));
}

void pushLine(std::vector<float> &out, const Vec3 &a, const Vec3 &b, const doc::Color4 &c) {
    for (const Vec3 *p : {&a, &b}) {
        out.insert(out.end(), {float(p->x()), float(p->y()), float(p->z()), float(c[0]),
                               float(c[1]), float(c[2]), float(c[3])});
    }
}

std::unique_ptr<HandleTip> makeTip(ViewportPrivate &d, Qt3DRender::QLayer *layer) {
    auto tip = std::make_unique<HandleTip>();
    tip->material = makeMaterial(*d.effects, EffectKind::Solid, d.root);
    auto make = [&](Qt3DRender::QGeometryRenderer *mesh, Qt3DCore::QTransform *&transform) {
        auto *e = new Qt3DCore::QEntity(d.root);
        transform = new Qt3DCore::QTransform;
        e->addComponent(mesh);
        e->addComponent(transform);
        e->addComponent(tip->material.material);
        e->addComponent(layer);
        e->setEnabled(false);
        return e;
    };
    tip->cone = make(d.coneMesh, tip->coneTransform);
    tip->cube = make(d.cubeMesh, tip->cubeTransform);
    return tip;
}

} // namespace

// ---- construction -------------------------------------------------------------------------

void ViewportPrivate::buildScene() {
    root = new Qt3DCore::QEntity;
    effects = std::make_unique<Effects>(root);
    graph = buildFrameGraph(root, QColor::fromRgbF(0.24f, 0.25f, 0.27f));
    window->setActiveFrameGraph(graph.root);
    // Software GL under Xvfb: draw only when something changed.
    window->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);

    for (int selected = 0; selected < 2; ++selected)
        batches[selected] = std::make_unique<ObjectBatch>(*effects, root, graph.opaque,
                                                          graph.translucent, float(selected));
    markerBatch = std::make_unique<MarkerBatch>(*effects, root, graph.opaque);
    // Selected vertices show through their shape, as Maya draws components.
    vertexMarkerBatch = std::make_unique<MarkerBatch>(*effects, root, graph.onTop);
    // Joints show through the shapes they move, as the handles do (Maya's joints in X-ray).
    jointVertices = std::make_unique<VertexBuffer>(root, VertexLayout{viz::kSolidStride, true});
    jointMaterial = makeMaterial(*effects, EffectKind::Solid, root);
    jointMesh = std::make_unique<GpuMesh>(root, *jointVertices, Primitive::Triangles,
                                          jointMaterial.material, graph.onTop, false);
    ikVertices = std::make_unique<VertexBuffer>(root, kLineLayout);
    ikMaterial = makeMaterial(*effects, EffectKind::WideLines, root);
    ikLines = std::make_unique<GpuMesh>(root, *ikVertices, Primitive::Lines, ikMaterial.material,
                                        graph.onTop, false);
    auto *cone = new Qt3DExtras::QConeMesh(root);
    cone->setBottomRadius(0.35f);
    cone->setTopRadius(0.0f);
    cone->setLength(1.0f);
    cone->setSlices(16);
    coneMesh = cone;
    auto *cube = new Qt3DExtras::QCuboidMesh(root);
    cubeMesh = cube;

    gridVertices = std::make_unique<VertexBuffer>(root, kLineLayout);
    gridMaterial = makeMaterial(*effects, EffectKind::Lines, root);
    grid = std::make_unique<GpuMesh>(root, *gridVertices, Primitive::Lines, gridMaterial.material,
                                     graph.opaque, false);
    std::vector<float> gridData;
    viz::buildGroundGrid({}, gridData);
    gridVertices->set(gridData);
    grid->setVertexCount(gridVertices->count());

    handleLineVertices = std::make_unique<VertexBuffer>(root, kLineLayout);
    handleLineMaterial = makeMaterial(*effects, EffectKind::WideLines, root);
    handleLines = std::make_unique<GpuMesh>(root, *handleLineVertices, Primitive::Lines,
                                            handleLineMaterial.material, graph.onTop, false);
    for (int i = 0; i < 4; ++i)
        tips.push_back(makeTip(*this, graph.onTop));

    brushVertices = std::make_unique<VertexBuffer>(root, kLineLayout);
    brushMaterial = makeMaterial(*effects, EffectKind::WideLines, root);
    brushLines = std::make_unique<GpuMesh>(root, *brushVertices, Primitive::Lines,
                                           brushMaterial.material, graph.onTop, false);

    indicatorVertices = std::make_unique<VertexBuffer>(root, kLineLayout);
    indicatorMaterial = makeMaterial(*effects, EffectKind::WideLines, root);
    indicatorLines = std::make_unique<GpuMesh>(root, *indicatorVertices, Primitive::Lines,
                                               indicatorMaterial.material, graph.indicator, false);
    for (int i = 0; i < 4; ++i)
        indicatorTips.push_back(makeTip(*this, graph.indicator));

    window->setRootEntity(root);
    updateCamera();
}

void ViewportPrivate::scheduleSync() {
    if (syncPending)
        return;
    syncPending = true;
    QTimer::singleShot(0, &q, [this] {
        if (syncPending)
            sync();
    });
}

// ---- sync ---------------------------------------------------------------------------------

void ViewportPrivate::sync() {
    syncPending = false;
    doc::evaluate(scene, scene.currentFrame(), evaluated);
    syncObjects();
    syncMarkers();
    syncVertexMarkers();
    syncJoints();
    syncIkHandles();
    syncHandles();
    syncBrush();
    syncIndicator();
    updateHeadsUp();
}

void ViewportPrivate::syncObjects() {
    const bool allStale = forceRecompute || evaluated.view != lastView ||
                          evaluated.perspectiveDistance != lastPerspective || mode != lastMode ||
                          projection != lastProjection;
    forceRecompute = false;
    lastView = evaluated.view;
    lastPerspective = evaluated.perspectiveDistance;
    lastMode = mode;
    lastProjection = projection;

    for (auto &[id, view] : objects)
        view->seen = false;

    // Which objects need new geometry: collect them into `stale` and compute only those.
    stale.frame = evaluated.frame;
    stale.view = evaluated.view;
    stale.perspectiveDistance = evaluated.perspectiveDistance;
    stale.camera = evaluated.camera;
    stale.nodes.clear();
    stale.shapes.clear();
    stale.objects.clear();
    auto viewOf = [&](doc::NodeId id, bool &isNew) -> ObjectView & {
        auto &slot = objects[id];
        isNew = !slot;
        if (!slot)
            slot = std::make_unique<ObjectView>();
        slot->seen = true;
        return *slot;
    };
    for (const doc::EvaluatedShape &s : evaluated.shapes) {
        bool isNew = false;
        ObjectView &v = viewOf(s.id, isNew);
        const viz::GeometryMode m =
            mode                                            ? *mode
            : s.displayMode == doc::DisplayMode::Projection ? viz::GeometryMode::Projection
            : s.displayMode == doc::DisplayMode::Both       ? viz::GeometryMode::Both
                                                            : viz::GeometryMode::Slice;
        const viz::VertexHeat *h = heat && heat->shape == s.id ? heat.get() : nullptr;
        if (isNew || allStale || v.mesh4 != s.mesh || v.world != s.world || v.mode != m ||
            v.heat != h) {
            stale.shapes.push_back(s);
            v.mesh4 = s.mesh;
            v.world = s.world;
            v.mode = m;
            v.heat = h;
            v.color = {-1, -1, -1, -1}; // new geometry: new buffers
        }
    }
    for (const doc::EvaluatedObject3 &o : evaluated.objects) {
        bool isNew = false;
        ObjectView &v = viewOf(o.id, isNew);
        if (isNew || allStale || v.mesh3 != o.mesh || v.transform != o.transform) {
            stale.objects.push_back(o);
            v.mesh3 = o.mesh;
            v.transform = o.transform;
            v.color = {-1, -1, -1, -1};
        }
    }
    // A batch is uploaded again only when one of its objects changed, came or went.
    bool batchDirty[2] = {false, false};
    for (auto it = objects.begin(); it != objects.end();) {
        if (it->second->seen) {
            ++it;
            continue;
        }
        batchDirty[it->second->selected] = true;
        it = objects.erase(it);
    }

    viz::FrameGeometryOptions options;
    options.mode = mode;
    options.projection = projection;
    // The view runs on the GUI thread: each slice and projection uses every core. Projection
    // faces are drawn unlit, so they need no normals, and faces that project to zero area cost
    // the GPU nothing: the face list is taken as it is (the viewport frame benchmark's settings).
    options.threads = 0;
    options.texcoords = false;
    options.projectionFaceNormals = false;
    options.dropDegenerateFaces = false;
    options.heat = heat;
    if (!stale.shapes.empty() || !stale.objects.empty())
        viz::computeFrameGeometry(stale, options, computed);
    else
        computed.objects.clear();

    // Assemble this frame's geometry in evaluation order: recomputed objects from `computed`,
    // the others from the previous frame. Entries are swapped, never moved out, so that every
    // mesh keeps its storage: `computed` gets back what the same object had two syncs ago, and
    // the next computation reuses it (a projection finds its lists there and keeps them).
    std::swap(previous, frame);
    frame.objects.resize(evaluated.shapes.size() + evaluated.objects.size());
    std::size_t placed = 0;
    std::map<doc::NodeId, std::size_t> fresh;
    for (std::size_t i = 0; i < computed.objects.size(); ++i)
        fresh[computed.objects[i].id] = i;
    std::vector<const ObjectView *> order;
    order.reserve(objects.size());
    auto place = [&](doc::NodeId id, const doc::Color4 &color) {
        ObjectView &v = *objects[id];
        order.push_back(&v);
        // A shape showing heat colours is drawn as unselected: the selection's tint would shift
        // the ramp (Maya's weight painting shows the colours alone too).
        const bool selected = selection.isSelected(id) && !(heat && heat->shape == id);
        const auto f = fresh.find(id);
        viz::ObjectGeometry &g = frame.objects[placed];
        std::swap(g,
                  f != fresh.end() ? computed.objects[f->second] : previous.objects[v.frameIndex]);
        v.frameIndex = placed++;
        if (v.color != color) {
            g.color = color;
            v.color = color;
            viz::buildObjectBuffers(g, bufferOptions, v.buffers, kBufferThreads);
            batchDirty[selected] = true;
        }
        if (v.selected != selected) {
            v.selected = selected;
            batchDirty[0] = batchDirty[1] = true;
        }
    };
    for (const doc::EvaluatedShape &s : evaluated.shapes)
        place(s.id, s.color);
    for (const doc::EvaluatedObject3 &o : evaluated.objects)
        place(o.id, o.color);
    if (order != drawOrder) {
        drawOrder = std::move(order);
        batchDirty[0] = batchDirty[1] = true;
    }

    // Concatenate each changed batch in evaluation order (a memcpy per object, no rebuild).
    for (int b = 0; b < 2; ++b) {
        if (!batchDirty[b])
            continue;
        batchScratch.clear();
        for (const ObjectView *v : drawOrder)
            if (v->selected == bool(b))
                batchScratch.push_back(&v->buffers);
        batches[b]->upload(batchScratch);
    }
}

void ViewportPrivate::syncMarkers() {
    if (markersVisible)
        viz::computeMarkers(evaluated, markers);
    else
        markers.clear();
    markerBatch->upload(markers);
}

void ViewportPrivate::syncJoints() {
    viz::computeJoints(
        scene, evaluated, [this](doc::NodeId id) { return selection.isSelected(id); }, joints);
    viz::buildJointTriangles(joints, jointScratch);
    jointVertices->set(jointScratch);
    jointMesh->setVertexCount(jointVertices->count());
}

void ViewportPrivate::syncIkHandles() {
    viz::computeIkHandles(
        scene, evaluated, [this](doc::NodeId id) { return selection.isSelected(id); }, ikHandles);
    viz::buildIkHandleLines(ikHandles, ikScratch);
    ikVertices->set(ikScratch);
    ikLines->setVertexCount(ikVertices->count());
}

double ViewportPrivate::handleSize(const Vec3 &origin) const {
    const double depth = std::max(camera.depthOf(origin), camera.nearPlane);
    return handlePixels * camera.worldPerPixel(depth, windowHeight());
}

void ViewportPrivate::syncHandles() {
    const doc::NodeId node = selection.current();
    handles = {};
    handleAxes.reset();
    handleNode = doc::kNoNode;
    if (!placing && !brushRadius && !vertexMode && tool != viz::Tool::Select &&
        node != doc::kNoNode && selection.isSelected(node)) {
        // The move tool's arrows follow its axis orientation; rings and scale handles are the
        // node's own.
        handleAxes =
            viz::nodeAxes(evaluated, node,
                          tool == viz::Tool::Translate ? moveAxis : viz::AxisOrientation::Object);
        if (handleAxes) {
            handles = viz::computeHandles(*handleAxes, handleSize(handleAxes->origin.head<3>()));
            handleNode = node;
        }
    }
    const HandlePick &shown = gesture == Gesture::Handle ? active : hover;
    lineScratch.clear();
    for (int a = 0; a < 4; ++a) {
        HandleTip &tip = *tips[std::size_t(a)];
        tip.cone->setEnabled(false);
        tip.cube->setEnabled(false);
        if (!handles.valid || tool == viz::Tool::Rotate)
            continue;
        const viz::AxisHandle &h = handles.axes[std::size_t(a)];
        if (!h.enabled)
            continue;
        const bool lit = shown.kind == HandlePick::Kind::Axis && shown.index == a;
        const doc::Color4 color = lit ? viz::handleHighlightColor() : h.color;
        if (h.length > 1e-9)
            pushLine(lineScratch, handles.origin, h.tip, color);
        tip.material.setTint(toQColor(color));
        const float s = float(handles.size);
        // A collapsed axis (along view w) keeps its tip at the origin, pointing up, so it can
        // still be grabbed (handle_drag.h falls back to vertical mouse motion).
        const Vec3 dir = h.length > 1e-9 ? h.direction : Vec3(0, 1, 0);
        if (tool == viz::Tool::Translate) {
            tip.coneTransform->setTranslation(toQVector(h.tip + dir * 0.09 * handles.size));
            tip.coneTransform->setRotation(rotationFromY(dir));
            tip.coneTransform->setScale(0.18f * s);
            tip.cone->setEnabled(true);
        } else {
            tip.cubeTransform->setTranslation(toQVector(h.tip));
            tip.cubeTransform->setRotation(rotationFromY(dir));
            tip.cubeTransform->setScale(0.1f * s);
            tip.cube->setEnabled(true);
        }
    }
    if (handles.valid && tool == viz::Tool::Rotate) {
        for (int p = 0; p < 6; ++p) {
            const viz::RotationCircle &c = handles.circles[std::size_t(p)];
            if (!c.enabled)
                continue;
            const bool lit = shown.kind == HandlePick::Kind::Circle && shown.index == p;
            const doc::Color4 color = lit ? viz::handleHighlightColor() : c.color;
            for (int k = 0; k < viz::kCircleVertexCount; ++k)
                pushLine(lineScratch, c.points[std::size_t(k)],
                         c.points[std::size_t((k + 1) % viz::kCircleVertexCount)], color);
        }
        pushTurnIndicator();
    }
    pushVertexRectangle();
    handleLineVertices->set(lineScratch);
    handleLines->setVertexCount(handleLineVertices->count());
}

void ViewportPrivate::pushVertexRectangle() {
    if (!vertexRect)
        return;
    const double w = windowWidth(), h = windowHeight();
    const QPointF &a = vertexRect->first, &b = vertexRect->second;
    auto world = [&](double x, double y) {
        const viz::Ray r = camera.rayThrough(x, y, w, h);
        return Vec3(r.origin + r.direction * (2.0 * camera.nearPlane));
    };
    const Vec3 corners[] = {world(a.x(), a.y()), world(b.x(), a.y()), world(b.x(), b.y()),
                            world(a.x(), b.y())};
    constexpr doc::Color4 kRectangle{0.95, 0.95, 0.95, 1.0};
    for (int k = 0; k < 4; ++k)
        pushLine(lineScratch, corners[k], corners[(k + 1) % 4], kRectangle);
}

void ViewportPrivate::pushTurnIndicator() {
    if (!turnIndicator || gesture != Gesture::Handle)
        return;
    const viz::TurnIndicator &t = *turnIndicator;
    // Pixels to the 3D world in the plane through the handles' centre that faces the camera,
    // where a pixel is `scale` world units: the indicator is drawn at the ring's depth.
    const double w = windowWidth(), h = windowHeight();
    const Vec3 centre = dragHandles.origin;
    const auto at = camera.toScreen(centre, w, h);
    if (!at)
        return;
    const double scale = camera.worldPerPixel(camera.depthOf(centre), h);
    const Vec3 right = camera.right(), up = camera.up();
    auto world = [&](const viz::Vec2 &px) {
        return Vec3(centre + scale * ((px.x() - at->x()) * right - (px.y() - at->y()) * up));
    };
    const doc::Color4 color = viz::planeColor(Plane(t.plane));
    pushLine(lineScratch, world(t.guideFrom), world(t.guideTo), color);
    // The signs, upright on screen.
    auto label = [&](char sign, const viz::Vec2 &middle) {
        for (const auto &stroke : viz::labelStrokes(sign)) {
            const viz::Vec2 a = middle + t.labelSize * viz::Vec2(stroke[0].x(), -stroke[0].y());
            const viz::Vec2 b = middle + t.labelSize * viz::Vec2(stroke[1].x(), -stroke[1].y());
            pushLine(lineScratch, world(a), world(b), color);
        }
    };
    label('+', t.plusLabel);
    label('-', t.minusLabel);
    if (t.arrow) {
        // An arrowhead: two barbs back from the tip, 30° either side of the way it turns.
        constexpr double kBarb = 10.0;
        const viz::Vec2 back = -t.arrowDirection;
        const viz::Vec2 side(-back.y(), back.x());
        const double c = std::cos(degToRad(30.0)), s = std::sin(degToRad(30.0));
        pushLine(lineScratch, world(t.arrowTip), world(t.arrowTip + kBarb * (c * back + s * side)),
                 color);
        pushLine(lineScratch, world(t.arrowTip), world(t.arrowTip + kBarb * (c * back - s * side)),
                 color);
    }
}

void ViewportPrivate::syncBrush() {
    lineScratch.clear();
    if (brushRadius && brushCentre) {
        // The 4D ball's section by the hyperplane is a ball of the same radius around the point
        // on the cross-section: drawn as its outline seen from the camera.
        const Eigen::Matrix3d turn = camera.viewMatrix().topLeftCorner<3, 3>();
        const Vec3 right = turn.row(0).transpose(), up = turn.row(1).transpose();
        constexpr int kSegments = 48;
        const doc::Color4 color{1.0, 0.85, 0.2, 1.0};
        const auto at = [&](int k) {
            const double a = 2.0 * M_PI * k / kSegments;
            return Vec3(*brushCentre + *brushRadius * (std::cos(a) * right + std::sin(a) * up));
        };
        for (int k = 0; k < kSegments; ++k)
            pushLine(lineScratch, at(k), at(k + 1), color);
        // A short cross at the centre marks the point the dab is measured from.
        const double tick = 0.15 * *brushRadius;
        pushLine(lineScratch, *brushCentre - tick * right, *brushCentre + tick * right, color);
        pushLine(lineScratch, *brushCentre - tick * up, *brushCentre + tick * up, color);
    }
    brushVertices->set(lineScratch);
    brushLines->setVertexCount(brushVertices->count());
}

void ViewportPrivate::syncIndicator() {
    const auto axes = viz::computeAxisIndicator(evaluated);
    // Letters face the 3D camera: drawn along its right and up directions.
    const Eigen::Matrix3d turn = camera.viewMatrix().topLeftCorner<3, 3>();
    const Vec3 right = turn.row(0).transpose(), up = turn.row(1).transpose();
    constexpr double kLetterSize = 0.24, kLetterGap = 0.2;
    lineScratch.clear();
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const viz::IndicatorAxis &a = axes[i];
        const Vec3 tip = a.direction * a.length;
        if (a.length > 1e-9)
            pushLine(lineScratch, Vec3::Zero(), tip, a.color);
        // Beyond the tip; an axis along view w (a dot at the centre) gets its letter beside it.
        const Vec3 at = a.length > 1e-9 ? Vec3(tip + kLetterGap * a.direction)
                                        : Vec3(kLetterGap * (right + up));
        for (const auto &stroke : viz::labelStrokes(a.label))
            pushLine(lineScratch, at + kLetterSize * (stroke[0].x() * right + stroke[0].y() * up),
                     at + kLetterSize * (stroke[1].x() * right + stroke[1].y() * up), a.color);
        HandleTip &t = *indicatorTips[i];
        t.material.setTint(toQColor(a.color));
        t.cubeTransform->setTranslation(toQVector(tip));
        t.cubeTransform->setScale(0.16f);
        t.cube->setEnabled(true);
    }
    indicatorVertices->set(lineScratch);
    indicatorLines->setVertexCount(indicatorVertices->count());
}

void ViewportPrivate::updateCamera() {
    const double w = windowWidth(), h = windowHeight();
    graph.lens->setProjectionMatrix(toQMatrix(camera.projectionMatrix(w / h)));
    const Eigen::Matrix4d view = camera.viewMatrix();
    graph.cameraTransform->setMatrix(toQMatrix(view.inverse()));
    // The indicator's camera turns with the main one, three units from the indicator's origin.
    Eigen::Matrix4d indicatorView = Eigen::Matrix4d::Identity();
    indicatorView.topLeftCorner<3, 3>() = view.topLeftCorner<3, 3>();
    indicatorView(2, 3) = -3.0;
    graph.indicatorCameraTransform->setMatrix(toQMatrix(indicatorView.inverse()));
    placeIndicator(graph, int(w), int(h));
    syncIndicator(); // its letters face the camera
    // Handles keep their size on screen.
    if (handles.valid)
        syncHandles();
    updateHeadsUp();
}

void ViewportPrivate::updateHeadsUp() {
    const QString text = q.headsUpText();
    if (headsUp->text() != text) {
        headsUp->setText(text);
        emit q.headsUpChanged(text);
    }
}

} // namespace fourveo::viewport
