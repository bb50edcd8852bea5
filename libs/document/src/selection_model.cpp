#include <fourveo/document/selection_model.h>

#include <fourveo/document/change_event.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>

#include <algorithm>

namespace fourveo::doc {

SelectionModel::SelectionModel(Scene &scene, QObject *parent)
    : QObject(parent)
    , m_scene(scene) {
    connect(&scene, &Scene::changed, this, &SelectionModel::onSceneChanged);
}

bool SelectionModel::isSelected(NodeId id) const {
    return std::find(m_selected.begin(), m_selected.end(), id) != m_selected.end();
}

void SelectionModel::setSelection(const std::vector<NodeId> &ids) {
    std::vector<NodeId> next;
    for (NodeId id : ids)
        if (id != kNoNode && m_scene.node(id) &&
            std::find(next.begin(), next.end(), id) == next.end())
            next.push_back(id);
    const NodeId current = next.empty() ? kNoNode : next.back();
    if (next != m_selected) {
        m_selected = std::move(next);
        dropStaleVertices();
        emit selectionChanged();
    }
    setCurrent(current);
}

void SelectionModel::select(NodeId id) {
    if (id == kNoNode || !m_scene.node(id))
        return;
    if (!isSelected(id)) {
        m_selected.push_back(id);
        emit selectionChanged();
    }
    setCurrent(id);
}

void SelectionModel::deselect(NodeId id) {
    const auto it = std::find(m_selected.begin(), m_selected.end(), id);
    if (it == m_selected.end())
        return;
    m_selected.erase(it);
    dropStaleVertices();
    emit selectionChanged();
    if (m_current == id)
        setCurrent(m_selected.empty() ? kNoNode : m_selected.back());
}

void SelectionModel::toggle(NodeId id) {
    if (isSelected(id))
        deselect(id);
    else
        select(id);
}

void SelectionModel::clear() {
    setSelection({});
}

void SelectionModel::setCurrent(NodeId id) {
    if (id != kNoNode && !m_scene.node(id))
        id = kNoNode;
    if (id == m_current)
        return;
    m_current = id;
    emit currentChanged(id);
}

bool SelectionModel::isVertexSelected(std::uint32_t vertex) const {
    return std::binary_search(m_vertices.begin(), m_vertices.end(), vertex);
}

void SelectionModel::setVertexSelection(NodeId shape, std::vector<std::uint32_t> vertices) {
    const Node *node = shape == kNoNode ? nullptr : m_scene.node(shape);
    if (node && node->type() == NodeType::Shape4 && node->mesh4()) {
        const std::size_t count = node->mesh4()->mesh().vertexCount();
        std::erase_if(vertices, [count](std::uint32_t v) { return v >= count; });
    } else {
        vertices.clear();
    }
    if (vertices.empty()) {
        clearVertices();
        return;
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    // The shape first, so the node selection's own check keeps the old vertices of this shape
    // or drops those of another one before the new ones are set.
    if (m_selected != std::vector<NodeId>{shape})
        setSelection({shape});
    setCurrent(shape);
    if (shape == m_vertexShape && vertices == m_vertices)
        return;
    m_vertexShape = shape;
    m_vertices = std::move(vertices);
    emit vertexSelectionChanged();
}

void SelectionModel::clearVertices() {
    if (m_vertexShape == kNoNode && m_vertices.empty())
        return;
    m_vertexShape = kNoNode;
    m_vertices.clear();
    emit vertexSelectionChanged();
}

void SelectionModel::dropStaleVertices() {
    if (m_vertexShape != kNoNode && (!m_scene.node(m_vertexShape) || !isSelected(m_vertexShape)))
        clearVertices();
}

void SelectionModel::onSceneChanged(const ChangeEvent &event) {
    if (event.kind == ChangeEvent::Kind::ShapeChanged && event.node == m_vertexShape) {
        // Another mesh: the indices name other vertices, or none.
        clearVertices();
    } else if (event.kind == ChangeEvent::Kind::NodeRemoved) {
        dropMissing();
    } else if (event.kind == ChangeEvent::Kind::SceneReset) {
        // A loaded file may reuse ids for other nodes: nothing of the old selection stays.
        clearVertices();
        if (!m_selected.empty()) {
            m_selected.clear();
            emit selectionChanged();
        }
        setCurrent(kNoNode);
    }
}

void SelectionModel::dropMissing() {
    std::vector<NodeId> kept;
    for (NodeId id : m_selected)
        if (m_scene.node(id))
            kept.push_back(id);
    if (kept.size() != m_selected.size()) {
        m_selected = std::move(kept);
        dropStaleVertices();
        emit selectionChanged();
    }
    if (m_current != kNoNode && !m_scene.node(m_current))
        setCurrent(m_selected.empty() ? kNoNode : m_selected.back());
}

} // namespace fourveo::doc
