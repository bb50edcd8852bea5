#include <fourveo/document/ik_handle_commands.h>

#include <fourveo/document/scene.h>

#include "edit_rules.h"
#include "message.h"
#include "scene_editor.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace fourveo::doc {

namespace {

std::string label(const Scene &scene, NodeId id) {
    const Node *node = id == kNoNode ? nullptr : scene.node(id);
    return node ? node->name() : "node " + std::to_string(id);
}

} // namespace

std::string ikChainError(const Scene &scene, NodeId root, NodeId end, const char *verb) {
    const std::string v = verb;
    for (const NodeId id : {root, end}) {
        const Node *node = id == kNoNode ? nullptr : scene.node(id);
        if (!node)
            return message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: no joint %2"),
                           {v, std::to_string(id)});
        if (node->type() != NodeType::Joint4)
            return message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2 is a %3, not a joint4"),
                           {v, node->name(), std::string(nodeTypeName(node->type()))});
    }
    const Node *middle = scene.node(end)->parent();
    if (root == end || !middle || middle->id() == kNoNode || middle->type() != NodeType::Joint4)
        return message(
            QT_TRANSLATE_NOOP("fourveo::doc",
                              "%1: the end joint %2 does not hang from a middle joint (the chain "
                              "must be root → middle → end)"),
            {v, label(scene, end)});
    if (middle->id() == root || middle->parentId() != root)
        return message(
            QT_TRANSLATE_NOOP("fourveo::doc",
                              "%1: the middle joint %2 hangs from %3, not from the root joint %4 "
                              "(the chain must be root → middle → end)"),
            {v, middle->name(),
             middle->parentId() == kNoNode ? std::string("the scene root")
                                           : label(scene, middle->parentId()),
             label(scene, root)});
    return {};
}

std::vector<NodeId> ikHandlesOnJoint(const Scene &scene, NodeId joint) {
    std::vector<NodeId> out;
    if (joint == kNoNode)
        return out;
    for (const Node *node : scene.nodes()) {
        if (node->type() != NodeType::IkHandle4)
            continue;
        const IkHandleAttributes &ik = node->ikHandle();
        const Node *end = scene.node(ik.end);
        const NodeId middle = end ? end->parentId() : kNoNode;
        if (ik.root == joint || ik.end == joint || middle == joint)
            out.push_back(node->id());
    }
    return out;
}

CreateIkHandleCommand::CreateIkHandleCommand(Scene &scene, NodeId root, NodeId end,
                                             const std::string &name)
    : AddNodeCommand(scene, QCoreApplication::translate(
                                "fourveo::doc::Commands",
                                QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Create IK Handle"))) {
    const std::string error = ikChainError(scene, root, end, "create IK handle");
    if (!error.empty()) {
        fail(error);
        return;
    }
    const double frame = scene.currentFrame();
    const NodeId middle = scene.node(end)->parentId();
    const Vec4 p = scene.worldMatrix(root, frame).topRightCorner<4, 1>();
    const Vec4 m = scene.worldMatrix(middle, frame).topRightCorner<4, 1>();
    const Vec4 e = scene.worldMatrix(end, frame).topRightCorner<4, 1>();
    auto node = SceneEditor::createNode(SceneEditor::allocateId(scene), NodeType::IkHandle4,
                                        name.empty() ? "ikHandle" : name);
    SceneEditor::setIkHandleOf(*node, {root, end});
    Animation &animation = SceneEditor::animationOf(*node);
    for (int k = 0; k < 4; ++k)
        animation.values[std::size_t(channelIndex(Channel::Tx) + k)] = e[k];
    // The pole along the current bend, so the solve gives back the pose the chain has.
    const Vec4 reach = e - p;
    Vec4 bend = m - p;
    const double reachLength = reach.norm();
    if (reachLength > 0.0)
        bend -= bend.dot(reach / reachLength) * (reach / reachLength);
    const double scale = std::max((m - p).norm(), (e - m).norm());
    if (reachLength > 0.0 && !(bend.norm() > 1e-9 * scale)) {
        // A straight chain has no bend: the world axis most across it (y first, the default),
        // made orthogonal to it, so the pole never lies along the chain (a tentacle along y).
        const Vec4 along = reach / reachLength;
        int best = 1;
        for (const int axis : {1, 0, 2, 3})
            if (std::abs(along[axis]) < std::abs(along[best]) - 1e-12)
                best = axis;
        bend = Vec4::Unit(best) - along[best] * along;
    }
    if (reachLength > 0.0 && bend.norm() > 1e-9 * scale) {
        bend.normalize();
        for (int k = 0; k < 4; ++k)
            animation.values[std::size_t(channelIndex(Channel::PoleVectorX) + k)] = bend[k];
    }
    setNode(std::move(node), kNoNode, -1);
}

} // namespace fourveo::doc
