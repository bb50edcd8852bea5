#pragma once
// The selection: an ordered set of node ids and a current node. Not part of the document and not
// an undo step (as in Maya); nodes that leave the scene leave the selection.
#include <fourveo/document/types.h>

#include <QObject>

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

signals:
    void selectionChanged();
    void currentChanged(fourveo::doc::NodeId current);

private:
    void onSceneChanged(const ChangeEvent &event);
    void dropMissing();

    Scene &m_scene;
    std::vector<NodeId> m_selected;
    NodeId m_current = kNoNode;
};

} // namespace fourveo::doc
