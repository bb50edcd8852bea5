// Vertex selection in the viewport (Viewport::setVertexMode): a click or a drag rectangle on the
// 4D shapes' cross-sections, through viz/vertex_pick.h, into the SelectionModel's vertices; and
// their markers.
#include "viewport_private.h"

#include <fourveo/document/selection_model.h>
#include <fourveo/viz/picking.h>
#include <fourveo/viz/vertex_pick.h>

#include <algorithm>
#include <iterator>

namespace fourveo::viewport {

namespace {

const doc::EvaluatedShape *evaluatedShape(const doc::EvaluatedScene &scene, doc::NodeId id) {
    for (const doc::EvaluatedShape &s : scene.shapes)
        if (s.id == id)
            return &s;
    return nullptr;
}

/// `current` with `picked` added (Shift), taken away (Ctrl) or instead (neither); sorted.
std::vector<std::uint32_t> combined(const std::vector<std::uint32_t> &current,
                                    const std::vector<std::uint32_t> &picked,
                                    Qt::KeyboardModifiers modifiers, bool toggle) {
    std::vector<std::uint32_t> out;
    if (modifiers & Qt::ControlModifier) {
        std::set_difference(current.begin(), current.end(), picked.begin(), picked.end(),
                            std::back_inserter(out));
    } else if (modifiers & Qt::ShiftModifier) {
        if (toggle)
            std::set_symmetric_difference(current.begin(), current.end(), picked.begin(),
                                          picked.end(), std::back_inserter(out));
        else
            std::set_union(current.begin(), current.end(), picked.begin(), picked.end(),
                           std::back_inserter(out));
    } else {
        out = picked;
    }
    return out;
}

} // namespace

void ViewportPrivate::setVertexMode(bool on) {
    if (vertexMode == on)
        return;
    vertexMode = on;
    if (on) {
        setPlacing(false);
        setBrush(std::nullopt); // one mode at a time: painting ends
        if (tool != viz::Tool::Select)
            tool = viz::Tool::Select; // Maya's component mode selects; transforms are objects'
    }
    hover = {};
    syncHandles();
    updateHeadsUp();
}

void ViewportPrivate::vertexClick(const QPointF &pos, Qt::KeyboardModifiers modifiers) {
    // Only the cross-sections take clicks: a Slice shape's mesh, a Both shape's section.
    viz::FrameGeometry sections;
    for (const viz::ObjectGeometry &o : frame.objects) {
        if (o.is3D || o.mode == viz::GeometryMode::Projection)
            continue;
        viz::ObjectGeometry g;
        g.id = o.id;
        g.mesh = o.mode == viz::GeometryMode::Slice ? o.mesh : o.section;
        sections.objects.push_back(std::move(g));
    }
    const viz::Ray ray = camera.rayThrough(pos.x(), pos.y(), windowWidth(), windowHeight());
    const auto hit = viz::pick(ray, sections);
    const doc::EvaluatedShape *shape = hit ? evaluatedShape(evaluated, hit->id) : nullptr;
    const auto vertex = shape ? viz::pickSectionVertex(shape->mesh->mesh(),
                                                       evaluated.view * shape->world, hit->point)
                              : std::nullopt;
    if (!vertex) {
        if (!(modifiers & (Qt::ShiftModifier | Qt::ControlModifier)))
            selection.clearVertices();
        return;
    }
    const std::vector<std::uint32_t> current = selection.vertexShape() == shape->id
                                                   ? selection.selectedVertices()
                                                   : std::vector<std::uint32_t>{};
    const std::vector<std::uint32_t> next = combined(current, {*vertex}, modifiers, true);
    if (next.empty())
        selection.clearVertices();
    else
        selection.setVertexSelection(shape->id, next);
}

void ViewportPrivate::vertexRectangle(const QPointF &from, const QPointF &to,
                                      Qt::KeyboardModifiers modifiers) {
    const double w = windowWidth(), h = windowHeight();
    const viz::ScreenProjector toScreen = [&](const Vec3 &p) { return camera.toScreen(p, w, h); };
    // The shape whose vertices are selected, else the current node, else the first shape with
    // vertices in the rectangle.
    std::vector<const doc::EvaluatedShape *> candidates;
    for (doc::NodeId id : {selection.vertexShape(), selection.current()})
        if (const doc::EvaluatedShape *s =
                id == doc::kNoNode ? nullptr : evaluatedShape(evaluated, id))
            candidates.push_back(s);
    if (candidates.empty())
        for (const doc::EvaluatedShape &s : evaluated.shapes)
            candidates.push_back(&s);
    for (const doc::EvaluatedShape *shape : candidates) {
        const std::vector<std::uint32_t> picked = viz::sectionVerticesInRectangle(
            shape->mesh->mesh(), evaluated.view * shape->world, toScreen,
            viz::Vec2(from.x(), from.y()), viz::Vec2(to.x(), to.y()));
        if (picked.empty() && shape != candidates.back())
            continue;
        const std::vector<std::uint32_t> current = selection.vertexShape() == shape->id
                                                       ? selection.selectedVertices()
                                                       : std::vector<std::uint32_t>{};
        const std::vector<std::uint32_t> next = combined(current, picked, modifiers, false);
        if (next.empty()) {
            if (!(modifiers & Qt::ShiftModifier))
                selection.clearVertices();
        } else {
            selection.setVertexSelection(shape->id, next);
        }
        return;
    }
    if (!(modifiers & (Qt::ShiftModifier | Qt::ControlModifier)))
        selection.clearVertices();
}

void ViewportPrivate::showVertexRectangle(const QPointF &from, const QPointF &to, bool shown) {
    if (shown)
        vertexRect.emplace(from, to);
    else if (!vertexRect)
        return;
    else
        vertexRect.reset();
    syncHandles();
}

void ViewportPrivate::syncVertexMarkers() {
    vertexMarkers.clear();
    if (const doc::EvaluatedShape *shape = selection.vertexShape() == doc::kNoNode
                                               ? nullptr
                                               : evaluatedShape(evaluated, selection.vertexShape()))
        vertexMarkers = viz::vertexMarkers(shape->mesh->mesh(), evaluated.view * shape->world,
                                           selection.selectedVertices(), shape->id);
    vertexMarkerBatch->upload(vertexMarkers);
}

} // namespace fourveo::viewport
