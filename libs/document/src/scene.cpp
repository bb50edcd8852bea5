#include <fourveo/document/scene.h>

#include <fourveo/document/scene_command.h>

#include "scene_data.h"
#include "scene_editor.h"

#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <string_view>
#include <unordered_set>

namespace fourveo::doc {

Scene::Scene(QObject *parent)
    : QObject(parent)
    , d(std::make_unique<SceneData>()) {
    d->root = SceneEditor::createNode(kNoNode, NodeType::Group, std::string());
    d->stack = new QUndoStack(this);
    connect(d->stack, &QUndoStack::cleanChanged, this,
            [this](bool clean) { emit modifiedChanged(!clean); });
}

Scene::~Scene() {
    // Commands may own nodes; let them go before the tree.
    d->stack->clear();
}

const Node &Scene::root() const {
    return *d->root;
}

const Node *Scene::node(NodeId id) const {
    if (id == kNoNode)
        return d->root.get();
    const auto it = d->byId.find(id);
    return it == d->byId.end() ? nullptr : it->second;
}

std::span<const Node *const> Scene::nodes() const {
    return {d->ordered.data(), d->ordered.size()};
}

NodeId Scene::activeCamera() const {
    return d->activeCamera;
}

const TimeSettings &Scene::timeSettings() const {
    return d->time;
}

double Scene::currentFrame() const {
    return d->currentFrame;
}

void Scene::setCurrentFrame(double frame) {
    if (!std::isfinite(frame) || frame == d->currentFrame)
        return;
    // Changed, not keyed values belong to the frame they were set at: moving on returns those
    // channels to their curves. No undo step: the change's own step stays, and its redo sets the
    // value at its frame again.
    for (const Node *node : nodes())
        if (!node->animation().unkeyed.empty() && node->animation().unkeyed.frame != frame) {
            Animation animation = node->animation();
            animation.unkeyed = {};
            SceneEditor::setAnimation(*this, node->id(), animation);
        }
    d->currentFrame = frame;
    emit currentFrameChanged(frame);
}

const std::optional<SceneViews> &Scene::views() const {
    return d->views;
}

void Scene::setViews(std::optional<SceneViews> views) {
    d->views = std::move(views);
}

void Scene::setShapeSource(const ShapeSource *source) {
    d->source = source;
}

const ShapeSource *Scene::shapeSource() const {
    return d->source;
}

Mat5 Scene::worldMatrix(NodeId id, double frame) const {
    Mat5 world = Mat5::Identity();
    for (const Node *n = node(id); n && n->parent(); n = n->parent())
        world = n->localMatrix(frame) * world;
    return world;
}

QUndoStack *Scene::undoStack() const {
    return d->stack;
}

bool Scene::push(SceneCommand *command, std::string *error) {
    if (!command->isValid()) {
        if (error)
            *error = command->error();
        delete command;
        return false;
    }
    if (command->isObsolete()) {
        // Nothing would change. Pushing it would still throw away the redo history (QUndoStack
        // clears it before it drops an obsolete command): confirming a field after an undo must
        // not lose the redo.
        delete command;
        return true;
    }
    d->stack->push(command);
    return true;
}

bool Scene::isModified() const {
    return !d->stack->isClean();
}

void Scene::setClean() {
    d->stack->setClean();
}

// --- SceneEditor ---------------------------------------------------------------------------

const Node *findNode(const Scene &scene, NodeId id) {
    return scene.node(id);
}

std::unique_ptr<Node> SceneEditor::createNode(NodeId id, NodeType type, std::string name) {
    return std::unique_ptr<Node>(new Node(id, type, std::move(name)));
}

void SceneEditor::setShapeOf(Node &node, ShapeSpec spec, Mesh4Ptr mesh) {
    node.m_shape = std::move(spec);
    node.m_mesh4 = std::move(mesh);
}

NodeId SceneEditor::allocateId(Scene &scene) {
    return scene.d->nextId++;
}

std::string SceneEditor::uniqueName(const Scene &scene, const std::string &name,
                                    const std::vector<std::string> &alsoTaken) {
    // One pass to collect the names, then probes: linear in the scene, also for the 1000th
    // "cube".
    std::unordered_set<std::string_view> taken(alsoTaken.begin(), alsoTaken.end());
    for (const Node *n : scene.d->ordered)
        taken.insert(n->m_name);
    if (!taken.count(name))
        return name;
    std::size_t end = name.size();
    while (end > 0 && name[end - 1] >= '0' && name[end - 1] <= '9')
        --end;
    const std::string base = name.substr(0, end);
    for (std::size_t n = 1;; ++n) {
        std::string candidate = base + std::to_string(n);
        if (!taken.count(candidate))
            return candidate;
    }
}

std::unique_ptr<Node> SceneEditor::cloneSubtree(Scene &scene, const Node &node) {
    auto copy = createNode(allocateId(scene), node.m_type, node.m_name);
    copy->m_animation = node.m_animation;
    copy->m_shape = node.m_shape;
    copy->m_mesh4 = node.m_mesh4;
    copy->m_mesh3 = node.m_mesh3;
    copy->m_joint = node.m_joint;
    // A copied skin still names the original joints: the copy moves with the same skeleton.
    copy->m_skin = node.m_skin;
    // A copied IK handle drives the same chain.
    copy->m_ikHandle = node.m_ikHandle;
    for (const auto &child : node.m_children) {
        auto childCopy = cloneSubtree(scene, *child);
        childCopy->m_parent = copy.get();
        copy->m_children.push_back(std::move(childCopy));
    }
    return copy;
}

Node &SceneEditor::mutableNode(Scene &scene, NodeId id) {
    if (id == kNoNode)
        return *scene.d->root;
    return *scene.d->byId.at(id);
}

void SceneEditor::registerSubtree(Scene &scene, Node &node) {
    SceneData &d = *scene.d;
    d.byId.emplace(node.m_id, &node);
    auto pos = std::lower_bound(d.ordered.begin(), d.ordered.end(), node.m_id,
                                [](const Node *n, NodeId id) { return n->m_id < id; });
    pos = d.ordered.insert(pos, &node);
    for (auto it = pos; it != d.ordered.end(); ++it)
        const_cast<Node *>(*it)->m_slot = std::uint32_t(it - d.ordered.begin());
    if (node.m_id >= d.nextId)
        d.nextId = node.m_id + 1;
    for (auto &child : node.m_children)
        registerSubtree(scene, *child);
}

void SceneEditor::unregisterSubtree(Scene &scene, Node &node) {
    SceneData &d = *scene.d;
    d.byId.erase(node.m_id);
    auto pos = d.ordered.begin() + node.m_slot;
    pos = d.ordered.erase(pos);
    for (auto it = pos; it != d.ordered.end(); ++it)
        const_cast<Node *>(*it)->m_slot = std::uint32_t(it - d.ordered.begin());
    for (auto &child : node.m_children)
        unregisterSubtree(scene, *child);
}

void SceneEditor::emitSubtree(Scene &scene, const Node &node, bool added) {
    emit scene.changed({added ? ChangeEvent::Kind::NodeAdded : ChangeEvent::Kind::NodeRemoved,
                        node.m_id, std::nullopt});
    for (const auto &child : node.m_children)
        emitSubtree(scene, *child, added);
}

void SceneEditor::insertNode(Scene &scene, NodeId parentId, int index, std::unique_ptr<Node> node) {
    Node &parent = mutableNode(scene, parentId);
    Node &inserted = *node;
    node->m_parent = &parent;
    auto &children = parent.m_children;
    const std::size_t at =
        index < 0 ? children.size() : std::min<std::size_t>(std::size_t(index), children.size());
    children.insert(children.begin() + std::ptrdiff_t(at), std::move(node));
    registerSubtree(scene, inserted);
    emitSubtree(scene, inserted, true);
}

std::unique_ptr<Node> SceneEditor::takeNode(Scene &scene, NodeId id) {
    Node &node = mutableNode(scene, id);
    auto &siblings = node.m_parent->m_children;
    const auto it = siblings.begin() + node.indexInParent();
    std::unique_ptr<Node> taken = std::move(*it);
    siblings.erase(it);
    taken->m_parent = nullptr;
    unregisterSubtree(scene, *taken);
    emitSubtree(scene, *taken, false);
    return taken;
}

void SceneEditor::moveNode(Scene &scene, NodeId id, NodeId newParentId, int index) {
    Node &node = mutableNode(scene, id);
    Node &newParent = mutableNode(scene, newParentId);
    auto &siblings = node.m_parent->m_children;
    const auto it = siblings.begin() + node.indexInParent();
    std::unique_ptr<Node> moving = std::move(*it);
    siblings.erase(it);
    auto &children = newParent.m_children;
    const std::size_t at =
        index < 0 ? children.size() : std::min<std::size_t>(std::size_t(index), children.size());
    moving->m_parent = &newParent;
    children.insert(children.begin() + std::ptrdiff_t(at), std::move(moving));
    emit scene.changed({ChangeEvent::Kind::NodeReparented, id, std::nullopt});
}

void SceneEditor::setName(Scene &scene, NodeId id, std::string name) {
    Node &node = mutableNode(scene, id);
    if (node.m_name == name)
        return;
    node.m_name = std::move(name);
    emit scene.changed({ChangeEvent::Kind::NodeRenamed, id, std::nullopt});
}

void SceneEditor::setAnimation(Scene &scene, NodeId id, const Animation &animation) {
    Node &node = mutableNode(scene, id);
    Animation old = std::move(node.m_animation);
    node.m_animation = animation;
    for (int i = 0; i < kChannelCount; ++i) {
        const Channel c = channelAt(i);
        const double *wasUnkeyed = old.unkeyed.channels[i] ? &old.unkeyed.values[i] : nullptr;
        const double *isUnkeyed =
            animation.unkeyed.channels[i] ? &animation.unkeyed.values[i] : nullptr;
        const bool unkeyedChanged = (wasUnkeyed == nullptr) != (isUnkeyed == nullptr) ||
                                    (wasUnkeyed && (*wasUnkeyed != *isUnkeyed ||
                                                    old.unkeyed.frame != animation.unkeyed.frame));
        if (old.values[i] != animation.values[i] || old.locked[i] != animation.locked[i] ||
            unkeyedChanged)
            emit scene.changed({ChangeEvent::Kind::AttributeChanged, id, c});
        if (!sameCurve(old.curves[i].get(), animation.curves[i].get()))
            emit scene.changed({ChangeEvent::Kind::CurveChanged, id, c});
    }
    if (old.rotationMode != animation.rotationMode ||
        !sameRotorTrack(old.rotorTrack.get(), animation.rotorTrack.get()) ||
        old.unkeyed.orientation != animation.unkeyed.orientation)
        emit scene.changed({ChangeEvent::Kind::RotationChanged, id, std::nullopt});
}

void SceneEditor::setShape(Scene &scene, NodeId id, ShapeSpec spec, Mesh4Ptr mesh) {
    Node &node = mutableNode(scene, id);
    setShapeOf(node, std::move(spec), std::move(mesh));
    emit scene.changed({ChangeEvent::Kind::ShapeChanged, id, std::nullopt});
}

void SceneEditor::setJoint(Scene &scene, NodeId id, const JointAttributes &joint) {
    Node &node = mutableNode(scene, id);
    if (node.m_joint == joint)
        return;
    node.m_joint = joint;
    emit scene.changed({ChangeEvent::Kind::JointChanged, id, std::nullopt});
}

void SceneEditor::setSkin(Scene &scene, NodeId id, SkinPtr skin) {
    Node &node = mutableNode(scene, id);
    if (node.m_skin == skin)
        return;
    node.m_skin = std::move(skin);
    emit scene.changed({ChangeEvent::Kind::SkinChanged, id, std::nullopt});
}

void SceneEditor::setActiveCamera(Scene &scene, NodeId camera) {
    if (scene.d->activeCamera == camera)
        return;
    scene.d->activeCamera = camera;
    emit scene.changed({ChangeEvent::Kind::ActiveCameraChanged, camera, std::nullopt});
}

void SceneEditor::setTimeSettings(Scene &scene, const TimeSettings &settings) {
    if (scene.d->time == settings)
        return;
    scene.d->time = settings;
    emit scene.changed({ChangeEvent::Kind::TimeSettingsChanged, kNoNode, std::nullopt});
}

void SceneEditor::replaceContents(Scene &target, Scene &source) {
    SceneData &t = *target.d;
    SceneData &s = *source.d;
    // The old commands refer to the old nodes: drop them first.
    t.stack->clear();
    std::swap(t.root, s.root);
    std::swap(t.byId, s.byId);
    std::swap(t.ordered, s.ordered);
    std::swap(t.nextId, s.nextId);
    std::swap(t.activeCamera, s.activeCamera);
    std::swap(t.time, s.time);
    const bool frameChanged = t.currentFrame != s.currentFrame;
    std::swap(t.currentFrame, s.currentFrame);
    std::swap(t.views, s.views);
    s.stack->clear();
    emit target.changed({ChangeEvent::Kind::SceneReset, kNoNode, std::nullopt});
    if (frameChanged)
        emit target.currentFrameChanged(t.currentFrame);
}

} // namespace fourveo::doc
