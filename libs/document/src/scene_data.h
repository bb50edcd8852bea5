#pragma once
// Private: what a Scene holds.
#include <fourveo/document/scene.h>

#include <QUndoStack>

#include <unordered_map>
#include <vector>

namespace fourveo::doc {

struct SceneData {
    std::unique_ptr<Node> root;
    std::unordered_map<NodeId, Node *> byId;
    std::vector<const Node *> ordered; ///< by id; Node::m_slot is the index here
    NodeId nextId = 1;
    NodeId activeCamera = kNoNode;
    TimeSettings time;
    double currentFrame = 1.0;
    std::optional<SceneViews> views;
    const ShapeSource *source = nullptr;
    QUndoStack *stack = nullptr; ///< a child of the Scene
};

} // namespace fourveo::doc
