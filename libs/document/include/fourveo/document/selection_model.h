#pragma once
// The selection: an ordered set of node ids and a current node, and the selected vertices of one
// 4D shape (Maya's component selection: the Component Editor's rows, what the Skin menu's weight
// tools act on). Not part of the document and not an undo step (as in Maya); nodes that leave the
// scene leave the selection.
#include <fourveo/document/types.h>

#include <QObject>

#include <cstdint>
#include <vector>

namespace fourveo::doc {

class Scene;
struct ChangeEvent;

class SelectionModel : public QObject {
    Q_OBJECT
public:
    explicit SelectionModel(Scene &scene, QObject *parent = nullptr);

    /// In selection order (the last one picked last).
    const std::vector<NodeId> &selected() const { return m_selected; }
    bool isSelected(NodeId id) const;
    /// The node the attribute editor shows; kNoNode for none.
    NodeId current() const { return m_current; }

    /// Replaces the selection; ids not in the scene and repeats are dropped. The current node
    /// becomes the last one (or none).
    void setSelection(const std::vector<NodeId> &ids);
    /// Adds to the end (no change when already selected) and makes it current.
    void select(NodeId id);
    void deselect(NodeId id);
    void toggle(NodeId id);
    void clear();
    /// Any node of the scene, selected or not, or kNoNode.
    void setCurrent(NodeId id);

    /// The shape whose vertices are selected (kNoNode when none are), and those vertices,
    /// sorted, each once. The shape is always selected too: a node selection without it clears
    /// the vertices, and so do its removal, a change of its shape (another mesh) and a reset.
    NodeId vertexShape() const { return m_vertexShape; }
    const std::vector<std::uint32_t> &selectedVertices() const { return m_vertices; }
    bool isVertexSelected(std::uint32_t vertex) const;
    /// Replaces the vertex selection with `vertices` of the 4D shape `shape` (sorted; repeats
    /// and vertices past its mesh dropped) and selects the shape alone. Empty: clearVertices().
    void setVertexSelection(NodeId shape, std::vector<std::uint32_t> vertices);
    void clearVertices();

signals:
    void selectionChanged();
    void currentChanged(fourveo::doc::NodeId current);
    void vertexSelectionChanged();

private:
    void onSceneChanged(const ChangeEvent &event);
    void dropMissing();
    /// Clears the vertices when their shape is no longer selected.
    void dropStaleVertices();

    Scene &m_scene;
    std::vector<NodeId> m_selected;
    NodeId m_current = kNoNode;
    NodeId m_vertexShape = kNoNode;
    std::vector<std::uint32_t> m_vertices;
};

} // namespace fourveo::doc
