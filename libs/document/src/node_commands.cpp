#include <fourveo/document/node_commands.h>

#include <fourveo/document/ik_handle_commands.h>
#include <fourveo/document/scene.h>

#include "edit_rules.h"
#include "message.h"
#include "scene_editor.h"

#include <fourveo/math/transform.h>

#include <QCoreApplication>

#include <algorithm>

namespace fourveo::doc {

namespace {

QString commandText(const char *text) {
    return QCoreApplication::translate("fourveo::doc::Commands", text);
}

std::string defaultName(NodeType type) {
    switch (type) {
    case NodeType::Group:
        return "group";
    case NodeType::Shape4:
        return "shape";
    case NodeType::Object3:
        return "object";
    case NodeType::Camera4:
        return "camera";
    case NodeType::Joint4:
        return "joint";
    case NodeType::IkHandle4:
        return "ikHandle";
    }
    return "node";
}

} // namespace

// --- AddNodeCommand ------------------------------------------------------------------------

AddNodeCommand::AddNodeCommand(Scene &scene, const QString &text)
    : SceneCommand(scene, text) {}

AddNodeCommand::AddNodeCommand(Scene &scene, NodeType type, const std::string &name, NodeId parent,
                               const ShapeSpec &shape, int index)
    : SceneCommand(scene,
                   commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Add %1"))
                       .arg(QString::fromStdString(name.empty() ? defaultName(type) : name))) {
    if (type == NodeType::Object3) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                       "add node: 3D objects are imported (ImportMeshCommand)")));
        return;
    }
    if (type == NodeType::IkHandle4) {
        fail(message(QT_TRANSLATE_NOOP(
            "fourveo::doc", "add node: IK handles are made for a chain (CreateIkHandleCommand)")));
        return;
    }
    if (type != NodeType::Shape4 && !shape.isImported()) {
        fail(message(
            QT_TRANSLATE_NOOP("fourveo::doc", "add node: only 4D shapes have a generator")));
        return;
    }
    auto node = SceneEditor::createNode(SceneEditor::allocateId(scene), type, std::string());
    if (type == NodeType::Shape4) {
        if (shape.isImported()) {
            fail(message(QT_TRANSLATE_NOOP(
                "fourveo::doc", "add node: a 4D shape needs a generator (or ImportMeshCommand)")));
            return;
        }
        if (!scene.shapeSource()) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "add node: no shape source")));
            return;
        }
        TetMesh4 mesh;
        std::string error;
        if (!scene.shapeSource()->generate(shape.generatorId, shape.parameters, mesh, &error)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "add node: %1: %2"),
                         {shape.generatorId, error}));
            return;
        }
        SceneEditor::setShapeOf(*node, shape, makeMesh4(std::move(mesh)));
    }
    SceneEditor::setNameOf(*node, name.empty() ? defaultName(type) : name);
    setNode(std::move(node), parent, index);
}

AddNodeCommand::~AddNodeCommand() = default;

void AddNodeCommand::setNode(std::unique_ptr<Node> node, NodeId parent, int index) {
    const Node *p = scene().node(parent);
    if (!p) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "add node: no parent node %1"),
                     {std::to_string(parent)}));
        return;
    }
    if (!canParent(*p, node->type())) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "add node: a %1 cannot go under %2"),
                     {std::string(nodeTypeName(node->type())), p->name()}));
        return;
    }
    SceneEditor::setNameOf(*node, SceneEditor::uniqueName(scene(), node->name()));
    m_id = node->id();
    m_parent = parent;
    m_index = index;
    m_activatesCamera = node->type() == NodeType::Camera4 && scene().activeCamera() == kNoNode;
    m_node = std::move(node);
}

void AddNodeCommand::redo() {
    SceneEditor::insertNode(scene(), m_parent, m_index, std::move(m_node));
    if (m_activatesCamera)
        SceneEditor::setActiveCamera(scene(), m_id);
}

void AddNodeCommand::undo() {
    if (m_activatesCamera)
        SceneEditor::setActiveCamera(scene(), kNoNode);
    m_node = SceneEditor::takeNode(scene(), m_id);
}

// --- ImportMeshCommand ---------------------------------------------------------------------

ImportMeshCommand::ImportMeshCommand(Scene &scene, TetMesh4 mesh, const std::string &name,
                                     NodeId parent)
    : AddNodeCommand(scene,
                     commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Import 4D Mesh"))) {
    auto node = SceneEditor::createNode(SceneEditor::allocateId(scene), NodeType::Shape4,
                                        name.empty() ? "mesh" : name);
    SceneEditor::setShapeOf(*node, ShapeSpec{}, makeMesh4(std::move(mesh)));
    setNode(std::move(node), parent, -1);
}

ImportMeshCommand::ImportMeshCommand(Scene &scene, TriMesh3 mesh, const std::string &name,
                                     NodeId parent)
    : AddNodeCommand(scene,
                     commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Import 3D Mesh"))) {
    auto node = SceneEditor::createNode(SceneEditor::allocateId(scene), NodeType::Object3,
                                        name.empty() ? "mesh" : name);
    SceneEditor::setMesh3Of(*node, makeMesh3(std::move(mesh)));
    setNode(std::move(node), parent, -1);
}

// --- DeleteNodesCommand --------------------------------------------------------------------

DeleteNodesCommand::DeleteNodesCommand(Scene &scene, std::vector<NodeId> ids)
    : SceneCommand(scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Delete"))) {
    std::string error;
    if (!topMostNodes(scene, ids, m_ids, error)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "delete: %1"), {error}));
        return;
    }
    auto deleted = [&](const Node &node) {
        for (NodeId id : m_ids)
            if (scene.node(id)->isAncestorOf(node))
                return true;
        return false;
    };
    // An IK handle goes with a joint of its chain, as in Maya (deleting the root or the middle
    // deletes the end below it, so the end tells). A handle deleted so takes its own subtree,
    // which may hold another handle's chain: repeat until nothing more goes.
    const std::size_t given = m_ids.size();
    for (bool grew = true; grew;) {
        grew = false;
        for (const Node *handle : scene.nodes()) {
            if (handle->type() != NodeType::IkHandle4 || deleted(*handle))
                continue;
            const Node *end = scene.node(handle->ikHandle().end);
            if (end && deleted(*end)) {
                m_ids.push_back(handle->id());
                grew = true;
            }
        }
    }
    if (m_ids.size() != given) {
        const std::vector<NodeId> withHandles = m_ids;
        if (!topMostNodes(scene, withHandles, m_ids, error)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "delete: %1"), {error}));
            return;
        }
    }
    // A skin that stays must keep its joints: deleting one would leave it naming a node that
    // is gone (and a file that does not load).
    for (const Node *shape : scene.nodes()) {
        if (!shape->skin() || deleted(*shape))
            continue;
        for (NodeId joint : shape->skin()->data().joints) {
            const Node *j = scene.node(joint);
            if (j && deleted(*j)) {
                fail(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                               "delete: %1 moves the skin of %2; unbind it first"),
                             {j->name(), shape->name()}));
                return;
            }
        }
    }
}

DeleteNodesCommand::~DeleteNodesCommand() = default;

void DeleteNodesCommand::redo() {
    m_activeCameraBefore = scene().activeCamera();
    m_removed.clear();
    for (NodeId id : m_ids) {
        const Node *node = scene().node(id);
        Removed r{id, node->parentId(), node->indexInParent(), nullptr};
        r.node = SceneEditor::takeNode(scene(), id);
        m_removed.push_back(std::move(r));
    }
    if (m_activeCameraBefore != kNoNode && !scene().node(m_activeCameraBefore))
        SceneEditor::setActiveCamera(scene(), kNoNode);
}

void DeleteNodesCommand::undo() {
    for (auto it = m_removed.rbegin(); it != m_removed.rend(); ++it)
        SceneEditor::insertNode(scene(), it->parent, it->index, std::move(it->node));
    m_removed.clear();
    SceneEditor::setActiveCamera(scene(), m_activeCameraBefore);
}

// --- DuplicateNodesCommand -----------------------------------------------------------------

DuplicateNodesCommand::DuplicateNodesCommand(Scene &scene, std::vector<NodeId> ids)
    : SceneCommand(scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Duplicate"))) {
    std::vector<NodeId> top;
    std::string error;
    if (!topMostNodes(scene, ids, top, error)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "duplicate: %1"), {error}));
        return;
    }
    std::vector<std::string> names;
    for (NodeId id : top) {
        const Node *original = scene.node(id);
        auto copy = SceneEditor::cloneSubtree(scene, *original);
        SceneEditor::setNameOf(*copy, SceneEditor::uniqueName(scene, original->name(), names));
        names.push_back(copy->name());
        m_copyIds.push_back(copy->id());
        m_copies.push_back({original->parentId(), id, std::move(copy)});
    }
}

DuplicateNodesCommand::~DuplicateNodesCommand() = default;

void DuplicateNodesCommand::redo() {
    for (Copy &copy : m_copies) {
        const int index = scene().node(copy.after)->indexInParent() + 1;
        SceneEditor::insertNode(scene(), copy.parent, index, std::move(copy.node));
    }
}

void DuplicateNodesCommand::undo() {
    for (std::size_t i = m_copies.size(); i-- > 0;)
        m_copies[i].node = SceneEditor::takeNode(scene(), m_copyIds[i]);
}

// --- RenameNodeCommand ---------------------------------------------------------------------

RenameNodeCommand::RenameNodeCommand(Scene &scene, NodeId node, const std::string &name)
    : ChangeValue(scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Rename"))) {
    if (node == kNoNode || !scene.node(node)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rename: no node %1"),
                     {std::to_string(node)}));
        return;
    }
    if (name.empty()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rename: the name is empty")));
        return;
    }
    setChange({node}, {name});
}

std::string RenameNodeCommand::getValue(const NodeId &node) const {
    return scene().node(node)->name();
}

void RenameNodeCommand::setValue(const NodeId &node, const std::string &name) {
    SceneEditor::setName(scene(), node, name);
}

// --- ReparentNodesCommand ------------------------------------------------------------------

ReparentNodesCommand::ReparentNodesCommand(Scene &scene, std::vector<NodeId> ids, NodeId newParent,
                                           bool keepWorld, int index)
    : SceneCommand(scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Parent")))
    , m_newParent(newParent)
    , m_index(index) {
    std::vector<NodeId> top;
    std::string error;
    if (!topMostNodes(scene, ids, top, error)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "parent: %1"), {error}));
        return;
    }
    const Node *parent = scene.node(newParent);
    if (!parent) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "parent: no node %1"),
                     {std::to_string(newParent)}));
        return;
    }
    for (NodeId id : top) {
        const Node *node = scene.node(id);
        if (node->isAncestorOf(*parent)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "parent: %1 cannot go under itself"),
                         {node->name()}));
            return;
        }
        if (!canParent(*parent, node->type())) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "parent: a %1 cannot go under %2"),
                         {std::string(nodeTypeName(node->type())), parent->name()}));
            return;
        }
        // An IK chain stays root → middle → end: its middle and end joints keep their parents.
        if (node->parentId() != newParent)
            for (NodeId h : ikHandlesOnJoint(scene, id)) {
                if (scene.node(h)->ikHandle().root == id)
                    continue;
                fail(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                               "parent: %1 is in the chain of the IK handle %2; "
                                               "delete the handle first"),
                             {node->name(), scene.node(h)->name()}));
                return;
            }
    }
    const double frame = scene.currentFrame();
    if (keepWorld) {
        const Mat5 parentInverse = inverseAffine(scene.worldMatrix(newParent, frame));
        for (NodeId id : top) {
            const Node *node = scene.node(id);
            // Under a parent with the same world the local channels are right already, and
            // rewriting them through a decomposition would only add rounding.
            if (node->parentId() == newParent ||
                scene.worldMatrix(node->parentId(), frame) == scene.worldMatrix(newParent, frame))
                continue;
            const Mat5 local = parentInverse * scene.worldMatrix(id, frame);
            Animation &after = m_animation.edit(scene, id);
            if (!writeLocalTransform(*node, local, frame, after, error)) {
                fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "parent: %1"), {error}));
                return;
            }
            if (const auto locked = changedLockedChannel(node->animation(), after)) {
                fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "parent: %1"),
                             {lockedMessage(*node, *locked)}));
                return;
            }
        }
    }
    for (NodeId id : top)
        m_moves.push_back({id, kNoNode, -1});
    // Already the last children, in this order, with nothing to rewrite: no step.
    if (index < 0 && m_animation.isNoOp()) {
        bool inPlace = top.size() <= parent->childCount();
        for (std::size_t i = 0; inPlace && i < top.size(); ++i)
            inPlace = parent->child(parent->childCount() - top.size() + i)->id() == top[i];
        if (inPlace)
            setObsolete(true);
    }
}

void ReparentNodesCommand::redo() {
    for (std::size_t i = 0; i < m_moves.size(); ++i) {
        Move &move = m_moves[i];
        const Node *node = scene().node(move.id);
        move.oldParent = node->parentId();
        move.oldIndex = node->indexInParent();
        SceneEditor::moveNode(scene(), move.id, m_newParent, m_index < 0 ? -1 : m_index + int(i));
    }
    m_animation.apply(scene(), true);
}

void ReparentNodesCommand::undo() {
    m_animation.apply(scene(), false);
    for (auto it = m_moves.rbegin(); it != m_moves.rend(); ++it)
        SceneEditor::moveNode(scene(), it->id, it->oldParent, it->oldIndex);
}

} // namespace fourveo::doc
