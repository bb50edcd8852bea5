#include <fourveo/document/actions.h>

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/channel_edit.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>

#include "edit_rules.h"
#include "message.h"

#include <fourveo/math/transform.h>

#include <QCoreApplication>
#include <QUndoStack>

namespace fourveo::doc {

namespace {

bool refuse(std::string *error, std::string message) {
    if (error)
        *error = std::move(message);
    return false;
}

} // namespace

NodeId groupNodes(Scene &scene, const std::vector<NodeId> &ids, const std::string &name,
                  std::string *error) {
    std::vector<NodeId> top;
    std::string why;
    if (!topMostNodes(scene, ids, top, why))
        return refuse(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "group: %1"), {why})),
               kNoNode;
    for (NodeId id : top)
        if (scene.node(id)->type() == NodeType::Object3)
            return refuse(error,
                          message(QT_TRANSLATE_NOOP(
                              "fourveo::doc", "group: 3D objects cannot go under a 4D group"))),
                   kNoNode;
    const Node *first = scene.node(top.front());
    NodeId parent = first->parentId();
    for (NodeId id : top)
        if (scene.node(id)->parentId() != parent)
            parent = kNoNode;
    const int index = parent == first->parentId() ? first->indexInParent() : -1;
    // The new group's world is its parent's; check now that every node can keep its world
    // under it, so the macro below never stops halfway.
    const double frame = scene.currentFrame();
    const Mat5 parentInverse = inverseAffine(scene.worldMatrix(parent, frame));
    for (NodeId id : top) {
        const Node *node = scene.node(id);
        Animation scratch = node->animation();
        if (scene.worldMatrix(node->parentId(), frame) != scene.worldMatrix(parent, frame) &&
            !writeLocalTransform(*node, parentInverse * scene.worldMatrix(id, frame), frame,
                                 scratch, why))
            return refuse(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "group: %1"), {why})),
                   kNoNode;
        if (const auto locked = changedLockedChannel(node->animation(), scratch))
            return refuse(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "group: %1"),
                                         {lockedMessage(*node, *locked)})),
                   kNoNode;
    }

    auto *add = new AddNodeCommand(scene, NodeType::Group, name, parent, {}, index);
    if (!add->isValid()) {
        refuse(error, add->error());
        delete add;
        return kNoNode;
    }
    const NodeId group = add->nodeId();
    QUndoStack *stack = scene.undoStack();
    stack->beginMacro(QCoreApplication::translate("fourveo::doc::Commands", "Group"));
    stack->push(add);
    auto *reparent = new ReparentNodesCommand(scene, top, group, true);
    const bool ok = scene.push(reparent, &why);
    stack->endMacro();
    if (!ok) {
        // Cannot happen for a fresh identity group; if it does, take the half step back.
        stack->undo();
        return refuse(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "group: %1"), {why})),
               kNoNode;
    }
    return group;
}

bool ungroupNode(Scene &scene, NodeId group, std::string *error) {
    const Node *node = group == kNoNode ? nullptr : scene.node(group);
    if (!node || node->type() != NodeType::Group)
        return refuse(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "ungroup: no group %1"),
                                     {std::to_string(group)}));
    std::vector<NodeId> children;
    for (std::size_t i = 0; i < node->childCount(); ++i)
        children.push_back(node->child(i)->id());
    QUndoStack *stack = scene.undoStack();
    // The children take the group's place: inserted before it, then the group goes.
    ReparentNodesCommand *reparent = nullptr;
    if (!children.empty()) {
        reparent = new ReparentNodesCommand(scene, children, node->parentId(), true,
                                            node->indexInParent());
        if (!reparent->isValid()) {
            refuse(error,
                   message(QT_TRANSLATE_NOOP("fourveo::doc", "ungroup: %1"), {reparent->error()}));
            delete reparent;
            return false;
        }
    }
    stack->beginMacro(QCoreApplication::translate("fourveo::doc::Commands", "Ungroup"));
    if (reparent)
        stack->push(reparent);
    stack->push(new DeleteNodesCommand(scene, {group}));
    stack->endMacro();
    return true;
}

bool ungroupNodes(Scene &scene, const std::vector<NodeId> &ids, std::vector<NodeId> *children,
                  std::string *error) {
    // Checked first, so the step below never ends up empty.
    bool ok = true;
    std::vector<NodeId> groups;
    for (const NodeId id : ids) {
        const Node *node = id == kNoNode ? nullptr : scene.node(id);
        if (!node || node->type() != NodeType::Group)
            continue;
        std::vector<NodeId> kids;
        for (std::size_t i = 0; i < node->childCount(); ++i)
            kids.push_back(node->child(i)->id());
        if (!kids.empty()) {
            const ReparentNodesCommand check(scene, kids, node->parentId(), true,
                                             node->indexInParent());
            if (!check.isValid()) {
                ok = refuse(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "ungroup: %1"),
                                           {check.error()}));
                continue;
            }
        }
        groups.push_back(id);
        if (children)
            children->insert(children->end(), kids.begin(), kids.end());
    }
    if (groups.empty())
        return ok;
    QUndoStack *stack = scene.undoStack();
    if (groups.size() > 1)
        stack->beginMacro(QCoreApplication::translate("fourveo::doc::Commands", "Ungroup"));
    for (const NodeId group : groups)
        ok = ungroupNode(scene, group, error) && ok;
    if (groups.size() > 1)
        stack->endMacro();
    return ok;
}

bool isNodeVisible(const Scene &scene, NodeId id) {
    const Node *node = id == kNoNode ? nullptr : scene.node(id);
    if (!node || !node->hasChannel(Channel::Visibility))
        return true;
    return node->valueAt(Channel::Visibility, scene.currentFrame()) >= 0.5;
}

bool setNodesVisible(Scene &scene, const std::vector<NodeId> &ids, bool visible,
                     std::string *error) {
    ShownValues shown;
    for (const NodeId id : ids) {
        const Node *node = id == kNoNode ? nullptr : scene.node(id);
        if (node && node->hasChannel(Channel::Visibility) && isNodeVisible(scene, id) != visible)
            shown.channels.push_back({{id, Channel::Visibility}, visible ? 1.0 : 0.0});
    }
    if (shown.empty())
        return true;
    auto *command = new SetShownValuesCommand(scene, shown, Keying::Off);
    command->setText(QCoreApplication::translate(
        "fourveo::doc::Commands", visible ? QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Show")
                                          : QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Hide")));
    return scene.push(command, error);
}

} // namespace fourveo::doc
