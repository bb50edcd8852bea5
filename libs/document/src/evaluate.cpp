#include <fourveo/document/evaluate.h>

#include <fourveo/document/scene.h>

#include <fourveo/math/rotor4.h>
#include <fourveo/math/transform.h>
#include <fourveo/rig/skinning.h>
#include <fourveo/rig/two_bone_ik.h>

#include <algorithm>

namespace fourveo::doc {

const EvaluatedNode *EvaluatedScene::find(NodeId id) const {
    const auto it = std::lower_bound(nodes.begin(), nodes.end(), id,
                                     [](const EvaluatedNode &n, NodeId v) { return n.id < v; });
    return it != nodes.end() && it->id == id ? &*it : nullptr;
}

namespace {

// The skinned mesh of `skin` with the joints where `nodes` has them, or null when the skin
// cannot deform this frame (not prepared, or a joint missing from the scene).
Mesh4Ptr skinnedMesh(const Scene &scene, const Mesh4Ptr &restPtr, const Skin &skin,
                     const std::vector<EvaluatedNode> &nodes) {
    const SharedMesh4 &rest = *restPtr;
    if (!skin.isPrepared() || skin.binding().vertexCount() != rest.mesh().vertexCount())
        return nullptr;
    const SkinData &data = skin.data();
    std::vector<Mat5> world(data.joints.size());
    for (std::size_t j = 0; j < data.joints.size(); ++j) {
        const Node *joint = scene.node(data.joints[j]);
        if (!joint || joint->id() == kNoNode || joint->type() != NodeType::Joint4)
            return nullptr;
        world[j] = nodes[joint->slot()].world;
    }
    rig::SkinningPalette palette;
    if (!rig::updateSkinningPalette(skin.binding(), world, palette))
        return nullptr;
    // Same topology and attributes, new positions. The normals would be those of the rest pose:
    // they are dropped, and whoever needs them computes them from the deformed positions.
    TetMesh4 deformed = rest.mesh();
    deformed.normals.clear();
    const bool ok =
        data.method == SkinMethod::Rotor
            ? rig::skinRotorBlend(skin.binding(), palette, skin.restPositions(), deformed.positions)
            : rig::skinLinearBlend(skin.binding(), palette, skin.restPositions(),
                                   deformed.positions);
    // A pose of the rest mesh: its PreparedMesh keeps the rest's prepared topology and only
    // computes the boxes of these positions (SharedMesh4, PreparedMesh::withPositions).
    return ok ? std::make_shared<const SharedMesh4>(std::move(deformed), restPtr) : nullptr;
}

// Pre-multiplies the world matrix of `node` and of everything below it by `m`.
void transformSubtree(const Node &node, const Mat5 &m, std::vector<EvaluatedNode> &nodes) {
    std::vector<const Node *> pending{&node};
    while (!pending.empty()) {
        const Node &n = *pending.back();
        pending.pop_back();
        Mat5 &world = nodes[n.slot()].world;
        world = m * world;
        for (std::size_t i = 0; i < n.childCount(); ++i)
            pending.push_back(n.child(i));
    }
}

// The rotation `rotation` about the point `pivot`, as a 5×5 affine matrix.
Mat5 rotationAbout(const Mat4 &rotation, const Vec4 &pivot) {
    Mat5 m = Mat5::Identity();
    m.topLeftCorner<4, 4>() = rotation;
    m.topRightCorner<4, 1>() = pivot - rotation * pivot;
    return m;
}

Vec4 positionOf(const EvaluatedNode &node) {
    return node.world.topRightCorner<4, 1>();
}

// The IK pass (docs/architecture.md, Rigging): each handle in id order turns its root and middle
// joints, with everything below them, from the pose `nodes` holds (FK, and the handles before
// it). True when some handle moved anything.
bool solveIkHandles(const Scene &scene, double frame, std::vector<EvaluatedNode> &nodes) {
    bool moved = false;
    for (const Node *handle : scene.nodes()) {
        if (handle->type() != NodeType::IkHandle4)
            continue;
        const IkHandleAttributes &ik = handle->ikHandle();
        const Node *root = scene.node(ik.root);
        const Node *end = scene.node(ik.end);
        const Node *middle = end ? end->parent() : nullptr;
        // The commands and the reader keep every chain whole; a broken one solves nothing.
        if (!root || !end || !middle || middle->parent() != root ||
            root->type() != NodeType::Joint4 || middle->type() != NodeType::Joint4 ||
            end->type() != NodeType::Joint4)
            continue;
        const double blend = handle->valueAt(Channel::IkBlend, frame);
        if (!(blend > 0.0))
            continue; // exactly the FK pose
        const Vec4 p = positionOf(nodes[root->slot()]);
        const Vec4 m = positionOf(nodes[middle->slot()]);
        const Vec4 e = positionOf(nodes[end->slot()]);
        const Vec4 goal = positionOf(nodes[handle->slot()]);
        const Vec4 pole(handle->valueAt(Channel::PoleVectorX, frame),
                        handle->valueAt(Channel::PoleVectorY, frame),
                        handle->valueAt(Channel::PoleVectorZ, frame),
                        handle->valueAt(Channel::PoleVectorW, frame));
        const rig::TwoBoneIkResult solved = rig::solveTwoBoneIk(p, m, e, goal, pole);
        Mat4 rootDelta = solved.rootDelta;
        Mat4 middleDelta = solved.middleDelta;
        if (blend < 1.0) {
            // Maya's ikBlend slerps each joint's local rotation from FK to IK. The root's local
            // change is rootDelta; the middle's, seen from its parent, is rootDelta⁻¹ ·
            // middleDelta · rootDelta. Each goes to its power `blend` (rig::blendFkIk from the
            // identity), and the middle's is turned back into a world delta after the root's.
            const Rotor4 identity;
            const Mat4 rootPart =
                rig::blendFkIk(identity, Rotor4::fromMatrix(rootDelta), blend).toMatrix();
            const Mat4 middleLocal = rootDelta.transpose() * middleDelta * rootDelta;
            const Mat4 middlePart =
                rig::blendFkIk(identity, Rotor4::fromMatrix(middleLocal), blend).toMatrix();
            rootDelta = rootPart;
            middleDelta = rootPart * middlePart * rootPart.transpose();
        }
        transformSubtree(*root, rotationAbout(rootDelta, p), nodes);
        transformSubtree(*middle, rotationAbout(middleDelta, positionOf(nodes[middle->slot()])),
                         nodes);
        moved = true;
    }
    return moved;
}

} // namespace

EvaluatedScene evaluate(const Scene &scene, double frame) {
    EvaluatedScene out;
    evaluate(scene, frame, out);
    return out;
}

void evaluate(const Scene &scene, double frame, EvaluatedScene &out) {
    const auto nodes = scene.nodes();
    out.frame = frame;
    out.nodes.resize(nodes.size());
    out.objects.clear();
    // Shape entries are overwritten in place, and their mesh pointers only when they differ:
    // export jobs evaluating at once would otherwise contend on the reference counts of meshes
    // many shapes share (every cube of a grid has the same mesh), twice per shape per frame.
    std::size_t shapeCount = 0;
    auto addShape = [&](EvaluatedShape shape, const Mesh4Ptr &mesh) {
        if (shapeCount == out.shapes.size()) {
            shape.mesh = mesh;
            out.shapes.push_back(std::move(shape));
        } else {
            EvaluatedShape &slot = out.shapes[shapeCount];
            if (slot.mesh != mesh)
                slot.mesh = mesh;
            slot.id = shape.id;
            slot.world = shape.world;
            slot.color = shape.color;
            slot.displayMode = shape.displayMode;
            slot.marker = shape.marker;
            slot.skinned = false;
        }
        ++shapeCount;
    };
    out.view = Mat5::Identity();
    out.perspectiveDistance = channelInfo(Channel::EyeDistance).defaultValue;
    out.camera = kNoNode;
    const NodeId activeCamera = scene.activeCamera();

    // Depth first from the root, so a parent is done before its children and the shape lists
    // come out in tree order. The stack holds nodes still to visit.
    // Skinned shapes, by their index in out.shapes: deformed once every joint is posed.
    std::vector<std::pair<std::size_t, const Node *>> skinned;
    std::vector<const Node *> pending;
    pending.reserve(64);
    const Node &root = scene.root();
    for (std::size_t i = root.childCount(); i-- > 0;)
        pending.push_back(root.child(i));
    while (!pending.empty()) {
        const Node &node = *pending.back();
        pending.pop_back();
        EvaluatedNode &e = out.nodes[node.slot()];
        e.id = node.id();
        e.type = node.type();
        e.parent = node.parentId();
        const bool ownVisible = node.valueAt(Channel::Visibility, frame) >= 0.5;
        if (e.parent == kNoNode) {
            e.world = node.localMatrix(frame);
            e.visible = ownVisible;
        } else {
            const EvaluatedNode &parent = out.nodes[node.parent()->slot()];
            e.world = parent.world * node.localMatrix(frame);
            e.visible = parent.visible && ownVisible;
        }

        auto color = [&] {
            return Color4{
                node.valueAt(Channel::ColorR, frame), node.valueAt(Channel::ColorG, frame),
                node.valueAt(Channel::ColorB, frame), node.valueAt(Channel::ColorA, frame)};
        };
        switch (node.type()) {
        case NodeType::Shape4: {
            const auto mode =
                static_cast<DisplayMode>(int(node.valueAt(Channel::DisplayMode, frame)));
            if (e.visible && node.mesh4() && mode != DisplayMode::Hidden) {
                if (node.skin())
                    skinned.emplace_back(shapeCount, &node);
                addShape({e.id, nullptr, e.world, color(), mode,
                          node.valueAt(Channel::Marker, frame) >= 0.5},
                         node.mesh4());
            }
            break;
        }
        case NodeType::Object3:
            if (e.visible && node.mesh3()) {
                EvaluatedObject3 object{e.id, node.mesh3(), Eigen::Matrix4d::Identity(), color()};
                object.transform.topLeftCorner<3, 3>() = e.world.topLeftCorner<3, 3>();
                object.transform.topRightCorner<3, 1>() = e.world.block<3, 1>(0, 4);
                out.objects.push_back(std::move(object));
            }
            break;
        case NodeType::Camera4:
            if (e.id == activeCamera) {
                out.view = inverseAffine(e.world);
                out.perspectiveDistance = node.valueAt(Channel::EyeDistance, frame);
                out.camera = e.id;
            }
            break;
        case NodeType::Group:
        case NodeType::Joint4:    // a transform without geometry
        case NodeType::IkHandle4: // solved once every node has its FK world
            break;
        }
        for (std::size_t i = node.childCount(); i-- > 0;)
            pending.push_back(node.child(i));
    }
    out.shapes.resize(shapeCount);
    // FK → IK → skin: the handles turn their chains, and what hangs below a chain follows.
    if (solveIkHandles(scene, frame, out.nodes)) {
        for (EvaluatedShape &shape : out.shapes)
            shape.world = out.nodes[scene.node(shape.id)->slot()].world;
        if (out.camera != kNoNode)
            out.view = inverseAffine(out.nodes[scene.node(out.camera)->slot()].world);
    }
    for (const auto &[index, node] : skinned) {
        if (Mesh4Ptr mesh = skinnedMesh(scene, node->mesh4(), *node->skin(), out.nodes)) {
            EvaluatedShape &shape = out.shapes[index];
            shape.mesh = std::move(mesh);
            shape.world = Mat5::Identity();
            shape.skinned = true;
        }
    }
}

bool shapeWorldMesh(const Scene &scene, const EvaluatedScene &frame, NodeId shape, TetMesh4 &out,
                    bool *skinned) {
    const Node *node = shape == kNoNode ? nullptr : scene.node(shape);
    const EvaluatedNode *evaluated = frame.find(shape);
    if (!node || node->type() != NodeType::Shape4 || !node->mesh4() || !evaluated ||
        frame.nodes.size() != scene.nodeCount())
        return false;
    if (node->skin()) {
        if (Mesh4Ptr mesh = skinnedMesh(scene, node->mesh4(), *node->skin(), frame.nodes)) {
            out = mesh->mesh();
            if (skinned)
                *skinned = true;
            return true;
        }
    }
    out = node->mesh4()->mesh();
    const Mat5 &world = evaluated->world;
    const Mat4 linear = world.topLeftCorner<4, 4>();
    for (Vec4 &p : out.positions)
        p = linear * p + world.topRightCorner<4, 1>();
    if (!out.normals.empty()) {
        const Mat4 normalMatrix = linear.inverse().transpose();
        for (Vec4 &n : out.normals) {
            const Vec4 m = normalMatrix * n;
            n = m.norm() > 0 ? Vec4(m.normalized()) : n;
        }
    }
    if (skinned)
        *skinned = false;
    return true;
}

} // namespace fourveo::doc
