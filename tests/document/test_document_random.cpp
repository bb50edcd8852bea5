// Random sequences of edits (every kind of command, seeded): undoing all of them gives back the
// initial document exactly and redoing all gives the final one (compared in serialised form).
#include "document_test_util.h"

#include <fourveo/document/actions.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/ik_handle_commands.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/skin_weight_edits.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>

#include <QUndoStack>

#include <map>
#include <random>

using namespace fourveo;
using namespace fourveo::doc;

namespace {

/// The serialised scene plus what the file does not hold: the generated meshes.
std::string snapshot(const Scene &scene) {
    std::string s = serializeScene(scene);
    for (const Node *node : scene.nodes())
        if (node->mesh4())
            s += std::to_string(node->id()) + ":" +
                 std::to_string(node->mesh4()->mesh().tetCount()) + "\n";
    return s;
}

class RandomEditor {
public:
    RandomEditor(Scene &scene, unsigned seed)
        : m_scene(scene)
        , m_rng(seed) {}

    int pushes = 0;  ///< edits that went on the stack (valid commands, no-ops included)
    int refused = 0; ///< invalid ones (unknown keys, cycles, ...), which must change nothing
    static constexpr int kKinds = 35;
    int kinds[kKinds] = {};   ///< tries per kind of edit
    int applied[kKinds] = {}; ///< valid pushes per kind of edit

    void step() {
        const int kind = uniform(0, kKinds - 1);
        m_kind = kind;
        ++kinds[kind];
        switch (kind) {
        case 0: {
            const NodeType types[] = {NodeType::Group, NodeType::Shape4, NodeType::Camera4};
            const NodeType type = types[uniform(0, 2)];
            ShapeSpec spec;
            if (type == NodeType::Shape4)
                spec = uniform(0, 1) ? ShapeSpec{"hypercube", {{"size", real(0.5, 3)}}}
                                     : ShapeSpec{"hypersphere", {{"radius", 1}, {"segments", 1}}};
            push(new AddNodeCommand(m_scene, type, "n", anyNodeOrRoot(), spec, uniform(-1, 3)));
            break;
        }
        case 1:
            if (uniform(0, 1)) {
                push(new ImportMeshCommand(m_scene, shapes::makePentachoron(real(0.5, 2)), "imp",
                                           anyNodeOrRoot()));
            } else {
                TriMesh3 tri;
                tri.positions = {Vec3(0, 0, 0), Vec3(real(0.1, 1), 0, 0), Vec3(0, 1, 0)};
                tri.triangles = {{0, 1, 2}};
                tri.segments = {{0, 1}};
                push(new ImportMeshCommand(m_scene, tri, "tri", anyNodeOrRoot()));
            }
            break;
        case 2:
            if (m_scene.nodeCount() > 8)
                push(new DeleteNodesCommand(m_scene, someNodes()));
            break;
        case 3:
            if (m_scene.nodeCount() < 40)
                push(new DuplicateNodesCommand(m_scene, someNodes()));
            break;
        case 4:
            push(new RenameNodeCommand(m_scene, anyNode(), "name" + std::to_string(uniform(0, 9))));
            break;
        case 5:
            push(new ReparentNodesCommand(m_scene, someNodes(), anyNodeOrRoot(), uniform(0, 1),
                                          uniform(-1, 2)));
            break;
        case 6: {
            const int before = m_scene.undoStack()->count();
            const NodeId group = groupNodes(m_scene, someNodes(), "grp");
            if (group == kNoNode && m_scene.undoStack()->count() == before) {
                ++refused;
            } else {
                ++pushes;
                ++applied[kind];
            }
            break;
        }
        case 7: {
            if (ungroupNode(m_scene, uniform(0, 3) ? anyOf(NodeType::Group) : anyNode())) {
                ++pushes;
                ++applied[kind];
            } else
                ++refused;
            break;
        }
        case 8:
        case 9: {
            // Sometimes a drag: several mergeable pushes of one target.
            const NodeId node = anyNode();
            const Channel c = channelAt(uniform(0, kChannelCount - 1));
            const int drags = kind == 9 ? uniform(2, 6) : 1;
            bool merge = false;
            for (int i = 0; i < drags; ++i) {
                auto *cmd = new SetAttributeCommand(m_scene, node, c, valueFor(c));
                cmd->setMergeable(std::exchange(merge, true));
                push(cmd);
            }
            break;
        }
        case 10: {
            const NodeId node = anyNode();
            const Channel c = channelAt(uniform(0, kChannelCount - 1));
            std::vector<KeySpec> keys;
            for (int i = uniform(1, 3); i > 0; --i)
                keys.push_back({node, c, real(-5, 50), valueFor(c)});
            push(new SetKeysCommand(m_scene, keys, uniform(0, 3) != 0));
            break;
        }
        case 11:
            if (auto key = anyKey())
                push(new DeleteKeysCommand(m_scene, {*key}));
            break;
        case 12:
            if (auto key = anyKey()) {
                auto *cmd = new MoveKeysCommand(m_scene, {*key}, real(-6, 6), real(-1, 1),
                                                uniform(0, 3) != 0);
                push(cmd);
            }
            break;
        case 13:
            if (auto key = anyKey()) {
                TangentChange change;
                if (uniform(0, 1))
                    change.inType = anim::TangentType(uniform(0, 5));
                if (uniform(0, 1))
                    change.outType = anim::TangentType(uniform(0, 5));
                if (uniform(0, 2) == 0)
                    change.outVector = std::array<double, 2>{real(0, 3), real(-3, 3)};
                if (uniform(0, 2) == 0)
                    change.inVector = std::array<double, 2>{real(0, 3), real(-3, 3)};
                push(new SetTangentsCommand(m_scene, {*key}, change));
            }
            break;
        case 14:
            if (auto key = anyKey())
                push(new SetInfinityCommand(m_scene, {{key->node, key->channel}},
                                            anim::InfinityType(uniform(0, 4)),
                                            anim::InfinityType(uniform(0, 4))));
            break;
        case 15:
            if (auto key = anyKey())
                push(new SetCurveWeightedCommand(m_scene, {{key->node, key->channel}},
                                                 uniform(0, 1)));
            break;
        case 16:
            push(new ChangeShapeCommand(
                m_scene, anyNode(),
                uniform(0, 1)
                    ? ShapeSpec{"hypercube", {{"size", real(0.5, 3)}}}
                    : ShapeSpec{"hypersphere",
                                {{"radius", real(0.5, 2)}, {"segments", double(uniform(1, 2))}}}));
            break;
        case 17: {
            Camera4 camera;
            camera.from = Vec4(real(-3, 3), real(-3, 3), real(-3, 3), real(1, 5));
            camera.to = Vec4(real(-1, 1), real(-1, 1), real(-1, 1), real(-1, 1));
            push(new CameraLookAtCommand(
                m_scene, uniform(0, 3) ? anyOf(NodeType::Camera4) : anyNode(), camera));
            break;
        }
        case 18: {
            PlaneAngles a;
            for (double &x : a)
                x = real(-3, 3);
            push(new SetRotorKeyCommand(m_scene, anyNode(), real(0, 40), Rotor4::fromPlaneAngles(a),
                                        uniform(0, 1)));
            break;
        }
        case 19: {
            const Node *node = m_scene.node(anyNode());
            if (node && node->rotorTrack() && !node->rotorTrack()->empty())
                push(new DeleteRotorKeysCommand(m_scene, node->id(),
                                                {node->rotorTrack()->keys().front().frame}));
            break;
        }
        case 20:
            push(new SetRotationModeCommand(
                m_scene, anyNode(), uniform(0, 1) ? RotationMode::Rotor : RotationMode::Euler));
            break;
        case 21: {
            const double start = double(uniform(-10, 10));
            push(new SetTimeSettingsCommand(
                m_scene, {start, start + uniform(0, 100), double(uniform(12, 60))}));
            break;
        }
        case 22:
            push(new SetActiveCameraCommand(m_scene, uniform(0, 3) ? anyNode() : kNoNode));
            break;
        case 24: {
            // Unlocking twice as often as locking keeps most channels editable; a locked one
            // makes the edits above on it refused, which must change nothing either.
            const Channel channel = channelAt(uniform(0, kChannelCount - 1));
            push(new SetChannelLocksCommand(m_scene, {{anyNode(), channel}}, uniform(0, 2) == 0));
            break;
        }
        case 23: {
            // A compound edit of the user's: a macro of several commands.
            QUndoStack *stack = m_scene.undoStack();
            stack->beginMacro("random macro");
            const NodeId node = anyNode();
            push(new SetAttributeCommand(m_scene, node, Channel::Tx, real(-5, 5)));
            push(new SetKeysCommand(m_scene, {{node, Channel::Ty, 3, real(-1, 1)}}));
            push(new RenameNodeCommand(m_scene, node, "macro"));
            stack->endMacro();
            break;
        }
        case 25: {
            // Create a joint under a joint, a group or the root (or, refused, a shape).
            const int where = uniform(0, 4);
            const NodeId parent = where == 0   ? kNoNode
                                  : where == 1 ? anyOf(NodeType::Group)
                                  : where == 2 ? anyOf(NodeType::Shape4)
                                               : anyOf(NodeType::Joint4);
            // Placed along y, as the Joint Tool would: one step (a macro), like case 23.
            QUndoStack *stack = m_scene.undoStack();
            stack->beginMacro("create joint");
            auto *add = new AddNodeCommand(m_scene, NodeType::Joint4, "j", parent);
            const NodeId id = add->nodeId();
            push(add);
            if (m_scene.node(id))
                m_scene.push(new SetAttributeCommand(m_scene, id, Channel::Ty, real(0.2, 1.5)));
            stack->endMacro();
            break;
        }
        case 26: {
            JointAttributes attributes;
            for (double &angle : attributes.orient)
                angle = uniform(0, 2) ? 0.0 : real(-90, 90);
            attributes.radius = uniform(0, 5) ? real(0.1, 1) : 0.0; // 0 is refused
            push(new SetJointAttributesCommand(m_scene, anyOf(NodeType::Joint4), attributes));
            break;
        }
        case 27: {
            // Bind Skin: the weights first, then the command (refused for a non-shape).
            std::vector<NodeId> joints;
            for (int i = uniform(1, 3); i > 0; --i)
                joints.push_back(anyOf(NodeType::Joint4));
            std::sort(joints.begin(), joints.end());
            joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
            const NodeId shape = uniform(0, 5) ? anyOf(NodeType::Shape4) : anyNode();
            SkinPtr skin;
            if (!prepareBindSkin(m_scene, shape, joints,
                                 uniform(0, 1) ? SkinMethod::Linear : SkinMethod::Rotor,
                                 uniform(1, 4), skin)) {
                ++refused;
                break;
            }
            push(new BindSkinCommand(m_scene, shape, skin));
            break;
        }
        case 28:
            push(new UnbindSkinCommand(m_scene, uniform(0, 3) ? anySkinned() : anyNode()));
            break;
        case 29:
            if (uniform(0, 1))
                push(new SetSkinMethodCommand(
                    m_scene, anySkinned(), uniform(0, 1) ? SkinMethod::Linear : SkinMethod::Rotor));
            else
                push(new SetSkinMaxInfluencesCommand(m_scene, anySkinned(), uniform(0, 4)));
            break;
        case 30: {
            // New weights over the skin's joints; now and then a negative one (refused).
            const NodeId shape = anySkinned();
            const Node *node = m_scene.node(shape);
            if (!node || !node->skin()) {
                push(new SetSkinWeightsCommand(m_scene, shape, {}));
                break;
            }
            const SkinData &data = node->skin()->data();
            std::vector<std::vector<rig::Influence>> perVertex(data.weights.vertexCount());
            for (auto &row : perVertex)
                for (std::size_t j = 0; j < data.joints.size(); ++j)
                    row.push_back({rig::JointIndex(j), real(0.05, 1)});
            rig::SkinWeights weights;
            rig::buildSkinWeights(perVertex, data.weights.maxInfluences, weights);
            if (uniform(0, 4) == 0 && !weights.entries.empty())
                weights.entries.front().weight = -0.5;
            push(new SetSkinWeightsCommand(m_scene, shape, weights));
            break;
        }
        case 31:
            push(new GoToBindPoseCommand(m_scene, uniform(0, 4) ? anySkinned() : anyNode()));
            break;
        case 32: {
            // Create IK Handle on a joint with a parent and a grandparent joint (or, refused,
            // on whatever two nodes come up).
            std::vector<NodeId> ends;
            for (const Node *node : m_scene.nodes())
                if (ikChainError(m_scene, node->parent() ? node->parent()->parentId() : kNoNode,
                                 node->id(), "")
                        .empty())
                    ends.push_back(node->id());
            if (ends.empty() || uniform(0, 4) == 0) {
                push(new CreateIkHandleCommand(m_scene, anyNode(), anyNode()));
                break;
            }
            const NodeId end = ends[std::size_t(uniform(0, int(ends.size()) - 1))];
            push(new CreateIkHandleCommand(m_scene, m_scene.node(end)->parent()->parentId(), end,
                                           uniform(0, 1) ? "arm" : ""));
            break;
        }
        case 33: {
            // The handle's goal, pole vector or blend: static values or keys.
            const NodeId handle = anyOf(NodeType::IkHandle4);
            const Channel first = uniform(0, 1) ? Channel::Tx : Channel::PoleVectorX;
            if (uniform(0, 2) == 0) {
                push(new SetKeysCommand(m_scene, {{handle, Channel::IkBlend, double(uniform(1, 20)),
                                                   uniform(0, 5) ? real(0, 1) : 2.0}}));
                break;
            }
            std::vector<ChannelRef> targets;
            std::vector<double> values;
            for (int k = 0; k < 4; ++k) {
                targets.push_back({handle, channelAt(channelIndex(first) + k)});
                values.push_back(real(-3, 3));
            }
            targets.push_back({handle, Channel::IkBlend});
            values.push_back(real(0, 1));
            push(new SetAttributeCommand(m_scene, targets, values));
            break;
        }
        case 34: {
            // The weight tools (skin_weight_edits.h) on some vertices or on all; a node without
            // a skin, an unknown vertex or nothing to change is refused.
            const NodeId shape = uniform(0, 4) ? anySkinned() : anyNode();
            const Node *node = m_scene.node(shape);
            const std::size_t count =
                node && node->skin() ? node->skin()->data().weights.vertexCount() : 0;
            const std::size_t joints =
                node && node->skin() ? node->skin()->data().joints.size() : 1;
            std::vector<std::uint32_t> vertices;
            for (int i = uniform(0, 3); i > 0; --i)
                vertices.push_back(std::uint32_t(uniform(0, int(count) + 1)));
            bool ok = false;
            switch (uniform(0, 3)) {
            case 0:
                ok = setSkinWeight(m_scene, shape, std::uint32_t(uniform(0, int(count))),
                                   std::size_t(uniform(0, int(joints))),
                                   uniform(0, 5) ? real(0, 1) : 1.5);
                break;
            case 1:
                ok = normalizeSkinWeights(m_scene, shape, vertices);
                break;
            case 2:
                ok = pruneSkinWeights(m_scene, shape, real(0, 0.5), vertices);
                break;
            default:
                ok = mirrorSkinWeights(m_scene, shape, uniform(0, 3),
                                       uniform(0, 1) ? rig::MirrorDirection::PositiveToNegative
                                                     : rig::MirrorDirection::NegativeToPositive,
                                       vertices);
                break;
            }
            if (ok) {
                ++pushes;
                ++applied[m_kind];
            } else {
                ++refused;
            }
            break;
        }
        }
        // The commands keep every IK chain whole, whatever was done to its joints.
        for (const Node *node : m_scene.nodes())
            if (node->type() == NodeType::IkHandle4) {
                const std::string broken =
                    ikChainError(m_scene, node->ikHandle().root, node->ikHandle().end, "chain");
                if (!broken.empty())
                    qFatal("after kind %d (%s): %s %llu (%llu, %llu): %s", m_kind,
                           qPrintable(m_scene.undoStack()->text(m_scene.undoStack()->index() - 1)),
                           node->name().c_str(), (unsigned long long)node->id(),
                           (unsigned long long)node->ikHandle().root,
                           (unsigned long long)node->ikHandle().end, broken.c_str());
            }
    }

private:
    int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(m_rng); }
    double real(double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(m_rng);
    }

    void push(SceneCommand *command) {
        if (m_scene.push(command)) {
            ++pushes;
            ++applied[m_kind];
        } else {
            ++refused;
        }
    }
    NodeId anyNode() {
        const auto nodes = m_scene.nodes();
        if (nodes.empty())
            return 12345; // refused
        return nodes[std::size_t(uniform(0, int(nodes.size()) - 1))]->id();
    }
    /// A node of `type` when there is one, else any node.
    NodeId anyOf(NodeType type) {
        std::vector<NodeId> found;
        for (const Node *node : m_scene.nodes())
            if (node->type() == type)
                found.push_back(node->id());
        if (found.empty())
            return anyNode();
        return found[std::size_t(uniform(0, int(found.size()) - 1))];
    }
    /// A shape with a skin when there is one, else any node.
    NodeId anySkinned() {
        std::vector<NodeId> found;
        for (const Node *node : m_scene.nodes())
            if (node->skin())
                found.push_back(node->id());
        if (found.empty())
            return anyNode();
        return found[std::size_t(uniform(0, int(found.size()) - 1))];
    }
    NodeId anyNodeOrRoot() { return uniform(0, 3) == 0 ? kNoNode : anyNode(); }
    std::vector<NodeId> someNodes() {
        std::vector<NodeId> ids;
        for (int i = uniform(1, 3); i > 0; --i)
            ids.push_back(anyNode());
        return ids;
    }
    std::optional<KeyRef> anyKey() {
        std::vector<KeyRef> keys;
        for (const Node *node : m_scene.nodes())
            for (int c = 0; c < kChannelCount; ++c)
                if (const anim::Curve *curve = node->curve(channelAt(c)))
                    for (const anim::Key &k : curve->keys())
                        keys.push_back({node->id(), channelAt(c), k.frame});
        if (keys.empty())
            return std::nullopt;
        return keys[std::size_t(uniform(0, int(keys.size()) - 1))];
    }
    double valueFor(Channel c) {
        const ChannelInfo &info = channelInfo(c);
        switch (info.kind) {
        case ValueKind::Bool:
            return uniform(0, 1);
        case ValueKind::Enum:
            return uniform(0, int(info.maximum));
        case ValueKind::Color:
            return real(0, 1);
        case ValueKind::Angle:
            return real(-400, 400);
        default:
            return c == Channel::EyeDistance ? real(0.5, 5) : real(-3, 3);
        }
    }

    Scene &m_scene;
    std::mt19937 m_rng;
    int m_kind = 0;
};

} // namespace

class TestDocumentRandom : public QObject {
    Q_OBJECT

    void runSequence(unsigned seed, int edits) {
        Scene scene;
        scene.setShapeSource(&test::shapeSource());
        scene.setCurrentFrame(7);
        RandomEditor editor(scene, seed);
        // A starting document with a bit of everything.
        for (int i = 0; i < 12; ++i)
            editor.step();
        const std::string initial = snapshot(scene);
        const int initialIndex = scene.undoStack()->index();
        editor.pushes = 0;
        editor.refused = 0;
        // The document after each step (a merge or a macro overwrites its step's entry).
        QUndoStack *stack = scene.undoStack();
        std::map<int, std::string> states{{initialIndex, initial}};
        while (editor.pushes < edits) {
            try {
                editor.step();
            } catch (const std::exception &e) {
                qFatal("edit after %d pushes: %s (top: %s)", editor.pushes, e.what(),
                       qPrintable(stack->text(stack->index() - 1)));
            }
            states[stack->index()] = snapshot(scene);
        }
        const std::string final = snapshot(scene);
        QVERIFY(stack->index() > initialIndex);
        // Every kind of edit was made, not only tried (the fixed seeds are chosen so; a soak
        // seed may miss a rare one, like a look-at when every camera sits under a scale).
        for (int kind = 0; kind < RandomEditor::kKinds && seed < 1000; ++kind)
            QVERIFY2(editor.applied[kind] > 0, qPrintable(QString("kind %1").arg(kind)));

        while (stack->index() > initialIndex) {
            try {
                stack->undo();
            } catch (const std::exception &e) {
                qFatal("undo of %d (%s): %s", stack->index(),
                       qPrintable(stack->text(stack->index() - 1)), e.what());
            }
            QVERIFY2(snapshot(scene) == states.at(stack->index()),
                     qPrintable(QString("undo to %1: %2")
                                    .arg(stack->index())
                                    .arg(stack->text(stack->index()))));
        }
        QCOMPARE(snapshot(scene), initial);
        while (stack->canRedo()) {
            try {
                stack->redo();
            } catch (const std::exception &e) {
                qFatal("redo of %d (%s): %s", stack->index(),
                       qPrintable(stack->text(stack->index())), e.what());
            }
            QVERIFY2(snapshot(scene) == states.at(stack->index()),
                     qPrintable(QString("redo to %1: %2")
                                    .arg(stack->index())
                                    .arg(stack->text(stack->index() - 1))));
        }
        QCOMPARE(snapshot(scene), final);
        qInfo("seed %u: %d pushes, %d refused, %d undo steps", seed, editor.pushes, editor.refused,
              stack->count());
    }

private slots:
    void undoingThousandRandomEditsGivesBackTheInitialDocument_data() {
        QTest::addColumn<unsigned>("seed");
        QTest::newRow("seed 1") << 1u;
        QTest::newRow("seed 2024") << 2024u;
        QTest::newRow("seed 77") << 77u;
        // Soak runs: FOURVEO_DOCUMENT_SEEDS=n adds n more seeds.
        const int extra = qEnvironmentVariableIntValue("FOURVEO_DOCUMENT_SEEDS");
        for (int i = 0; i < extra; ++i)
            QTest::newRow(qPrintable(QString("soak %1").arg(1000 + i))) << unsigned(1000 + i);
    }
    void undoingThousandRandomEditsGivesBackTheInitialDocument() {
        QFETCH(unsigned, seed);
        runSequence(seed, 1000);
    }
};

QTEST_GUILESS_MAIN(TestDocumentRandom)
#include "test_document_random.moc"
