#include <fourveo/document/skin_commands.h>

#include <fourveo/document/scene.h>

#include "edit_rules.h"
#include "message.h"
#include "scene_editor.h"

#include <fourveo/anim/rotor_track.h>
#include <fourveo/rig/automatic_weights.h>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace fourveo::doc {

namespace {

QString commandText(const char *text) {
    return QCoreApplication::translate("fourveo::doc::Commands", text);
}

/// tx ty tz tw, the six rotations, sx sy sz sw: the order of JointBindPose::values.
Channel bindPoseChannel(int k) {
    if (k < 4)
        return channelAt(channelIndex(Channel::Tx) + k);
    if (k < 10)
        return channelAt(channelIndex(Channel::Rxy) + k - 4);
    return channelAt(channelIndex(Channel::Sx) + k - 10);
}

std::string nodeText(const Scene &scene, NodeId id) {
    const Node *node = id == kNoNode ? nullptr : scene.node(id);
    return node ? node->name() : std::to_string(id);
}

/// Checks that every joint of `joints` is a joint4 of the scene, listed once.
bool checkJoints(const Scene &scene, const std::vector<NodeId> &joints, std::string &error) {
    if (joints.empty()) {
        error = message(QT_TRANSLATE_NOOP("fourveo::doc", "no joints given"));
        return false;
    }
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const Node *joint = joints[j] == kNoNode ? nullptr : scene.node(joints[j]);
        if (!joint) {
            error = message(QT_TRANSLATE_NOOP("fourveo::doc", "no joint %1"),
                            {std::to_string(joints[j])});
            return false;
        }
        if (joint->type() != NodeType::Joint4) {
            error = message(QT_TRANSLATE_NOOP("fourveo::doc", "%1 is a %2, not a joint4"),
                            {joint->name(), std::string(nodeTypeName(joint->type()))});
            return false;
        }
        if (std::find(joints.begin(), joints.begin() + std::ptrdiff_t(j), joints[j]) !=
            joints.begin() + std::ptrdiff_t(j)) {
            error =
                message(QT_TRANSLATE_NOOP("fourveo::doc", "%1 is listed twice"), {joint->name()});
            return false;
        }
    }
    return true;
}

Vec4 origin(const Mat5 &m) {
    return m.topRightCorner<4, 1>();
}

} // namespace

// --- SetJointAttributesCommand -------------------------------------------------------------

SetJointAttributesCommand::SetJointAttributesCommand(Scene &scene, NodeId joint,
                                                     const JointAttributes &attributes)
    : ChangeValue(scene,
                  commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Joint Attributes"))) {
    const Node *node = joint == kNoNode ? nullptr : scene.node(joint);
    if (!node || node->type() != NodeType::Joint4) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "joint attributes: %1 is not a joint4"),
                     {nodeText(scene, joint)}));
        return;
    }
    for (double angle : attributes.orient)
        if (!std::isfinite(angle)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                           "joint attributes: %1: an orient angle is not finite"),
                         {node->name()}));
            return;
        }
    if (!std::isfinite(attributes.radius) || attributes.radius <= 0.0) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                       "joint attributes: %1: the radius must be a number > 0"),
                     {node->name()}));
        return;
    }
    setChange({joint}, {attributes});
}

JointAttributes SetJointAttributesCommand::getValue(const NodeId &node) const {
    return scene().node(node)->joint();
}

void SetJointAttributesCommand::setValue(const NodeId &node, const JointAttributes &attributes) {
    SceneEditor::setJoint(scene(), node, attributes);
}

// --- prepareBindSkin -----------------------------------------------------------------------

bool prepareBindSkin(const Scene &scene, NodeId shape, const std::vector<NodeId> &joints,
                     SkinMethod method, int maxInfluences, SkinPtr &out, std::string *note,
                     std::string *error, const rig::WeightsProgress &progress) {
    auto refuse = [&](const std::string &what) {
        if (error)
            *error = message(QT_TRANSLATE_NOOP("fourveo::doc", "bind skin: %1"), {what});
        return false;
    };
    const Node *node = shape == kNoNode ? nullptr : scene.node(shape);
    if (!node)
        return refuse(
            message(QT_TRANSLATE_NOOP("fourveo::doc", "no node %1"), {std::to_string(shape)}));
    if (node->type() != NodeType::Shape4)
        return refuse(message(
            QT_TRANSLATE_NOOP("fourveo::doc", "%1 is a %2; only a 4D shape (shape4) has a skin"),
            {node->name(), std::string(nodeTypeName(node->type()))}));
    if (!node->mesh4())
        return refuse(message(QT_TRANSLATE_NOOP("fourveo::doc", "%1 has no mesh"), {node->name()}));
    std::string why;
    if (!checkJoints(scene, joints, why))
        return refuse(why);
    if (maxInfluences < 1)
        return refuse(message(
            QT_TRANSLATE_NOOP("fourveo::doc", "the maximum influences must be at least 1")));

    const double frame = scene.currentFrame();
    SkinData data;
    data.joints = joints;
    data.method = method;
    data.geomBindMatrix = scene.worldMatrix(shape, frame);
    std::vector<rig::BoneSegment> bones;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const Node *joint = scene.node(joints[j]);
        data.bindMatrices.push_back(scene.worldMatrix(joints[j], frame));
        JointBindPose pose;
        for (int k = 0; k < kBindPoseValueCount; ++k)
            pose.values[std::size_t(k)] = joint->valueAt(bindPoseChannel(k), frame);
        if (joint->rotationMode() == RotationMode::Rotor && joint->rotorTrack())
            pose.rotor = stableRotor(joint->orientationAt(frame));
        data.bindPose.push_back(pose);
        const Vec4 start = origin(data.bindMatrices.back());
        bool anyChild = false;
        for (std::size_t c = 0; c < joint->childCount(); ++c) {
            const Node *child = joint->child(c);
            if (child->type() != NodeType::Joint4)
                continue;
            bones.push_back(
                {rig::JointIndex(j), start, origin(scene.worldMatrix(child->id(), frame))});
            anyChild = true;
        }
        if (!anyChild)
            bones.push_back({rig::JointIndex(j), start, start});
    }

    const TetMesh4 &mesh = node->mesh4()->mesh();
    TetMesh4 world;
    world.positions.reserve(mesh.vertexCount());
    const Mat5 &g = data.geomBindMatrix;
    for (const Vec4 &p : mesh.positions)
        world.positions.push_back(g.topLeftCorner<4, 4>() * p + g.topRightCorner<4, 1>());
    world.tets = mesh.tets;
    rig::BoneHeatOptions options;
    options.maxInfluences = maxInfluences;
    std::string heatError;
    bool cancelled = false;
    rig::WeightsProgress watched;
    if (progress)
        watched = [&](double fraction) {
            cancelled = cancelled || !progress(fraction);
            return !cancelled;
        };
    if (!rig::boneHeatWeights(world, bones, data.weights, options, watched, &heatError)) {
        if (cancelled)
            return refuse(message(QT_TRANSLATE_NOOP("fourveo::doc", "cancelled")));
        if (!rig::closestDistanceWeights(world, bones, data.weights, maxInfluences, 4.0, &why))
            return refuse(why);
        if (note)
            *note = message(QT_TRANSLATE_NOOP("fourveo::doc",
                                              "bind skin: %1: bone heat weights failed (%2); "
                                              "closest distance weights instead"),
                            {node->name(), heatError});
    } else if (note) {
        note->clear();
    }
    if (!makeSkin(std::move(data), &mesh, out, &why))
        return refuse(why);
    return true;
}

// --- SkinCommand ---------------------------------------------------------------------------

const Node *SkinCommand::shapeOrFail(NodeId id, const char *verb, bool mustBeBound) {
    const Node *node = id == kNoNode ? nullptr : scene().node(id);
    if (!node) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: no node %2"),
                     {verb, std::to_string(id)}));
        return nullptr;
    }
    if (node->type() != NodeType::Shape4) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                       "%1: %2 is a %3; only a 4D shape (shape4) has a skin"),
                     {verb, node->name(), std::string(nodeTypeName(node->type()))}));
        return nullptr;
    }
    if (mustBeBound && !node->skin()) {
        fail(
            message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2 has no skin"), {verb, node->name()}));
        return nullptr;
    }
    return node;
}

SkinPtr SkinCommand::getValue(const NodeId &node) const {
    return scene().node(node)->skin();
}

void SkinCommand::setValue(const NodeId &node, const SkinPtr &skin) {
    SceneEditor::setSkin(scene(), node, skin);
}

BindSkinCommand::BindSkinCommand(Scene &scene, NodeId shape, SkinPtr skin)
    : SkinCommand(scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Bind Skin"))) {
    const Node *node = shapeOrFail(shape, "bind skin", false);
    if (!node)
        return;
    if (!skin) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "bind skin: no skin given")));
        return;
    }
    std::string why;
    if (!checkJoints(scene, skin->data().joints, why)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "bind skin: %1"), {why}));
        return;
    }
    if (!node->mesh4() || !skin->isPrepared() ||
        skin->binding().vertexCount() != node->mesh4()->mesh().vertexCount()) {
        fail(message(
            QT_TRANSLATE_NOOP("fourveo::doc", "bind skin: the skin's weights do not fit %1's mesh"),
            {node->name()}));
        return;
    }
    setChange({shape}, {std::move(skin)});
}

UnbindSkinCommand::UnbindSkinCommand(Scene &scene, NodeId shape)
    : SkinCommand(scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Unbind Skin"))) {
    if (shapeOrFail(shape, "unbind skin", true))
        setChange({shape}, {SkinPtr()});
}

namespace {

/// The shape's skin with `edit` applied to a copy of its data, remade against its mesh.
template <typename Edit>
SkinPtr editedSkin(const Node &node, Edit edit, std::string &error) {
    SkinData data = node.skin()->data();
    edit(data);
    SkinPtr out;
    if (!makeSkin(std::move(data), node.mesh4() ? &node.mesh4()->mesh() : nullptr, out, &error))
        return nullptr;
    return out;
}

} // namespace

SetSkinWeightsCommand::SetSkinWeightsCommand(Scene &scene, NodeId shape, rig::SkinWeights weights)
    : SkinCommand(scene,
                  commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set Skin Weights"))) {
    const Node *node = shapeOrFail(shape, "skin weights", true);
    if (!node)
        return;
    if (weights == node->skin()->data().weights) {
        setChange({shape}, {node->skin()});
        return;
    }
    std::string error;
    SkinPtr skin = editedSkin(
        *node, [&](SkinData &data) { data.weights = std::move(weights); }, error);
    if (!skin) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "skin weights: %1: %2"),
                     {node->name(), error}));
        return;
    }
    setChange({shape}, {std::move(skin)});
}

SetSkinMethodCommand::SetSkinMethodCommand(Scene &scene, NodeId shape, SkinMethod method)
    : SkinCommand(scene,
                  commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Skinning Method"))) {
    const Node *node = shapeOrFail(shape, "skinning method", true);
    if (!node)
        return;
    if (node->skin()->data().method == method) {
        setChange({shape}, {node->skin()});
        return;
    }
    std::string error;
    SkinPtr skin = editedSkin(
        *node, [&](SkinData &data) { data.method = method; }, error);
    if (!skin) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "skinning method: %1: %2"),
                     {node->name(), error}));
        return;
    }
    setChange({shape}, {std::move(skin)});
}

SetSkinMaxInfluencesCommand::SetSkinMaxInfluencesCommand(Scene &scene, NodeId shape,
                                                         int maxInfluences)
    : SkinCommand(scene,
                  commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Max Influences"))) {
    const Node *node = shapeOrFail(shape, "max influences", true);
    if (!node)
        return;
    if (maxInfluences < 1) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "max influences: expected at least 1")));
        return;
    }
    const rig::SkinWeights &current = node->skin()->data().weights;
    if (current.maxInfluences == maxInfluences) {
        setChange({shape}, {node->skin()});
        return;
    }
    std::vector<std::vector<rig::Influence>> perVertex(current.vertexCount());
    for (std::size_t v = 0; v < perVertex.size(); ++v) {
        const auto row = current.influences(v);
        perVertex[v].assign(row.begin(), row.end());
    }
    rig::SkinWeights weights;
    std::string error;
    SkinPtr skin;
    if (rig::buildSkinWeights(perVertex, maxInfluences, weights, &error))
        skin = editedSkin(
            *node, [&](SkinData &data) { data.weights = std::move(weights); }, error);
    if (!skin) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "max influences: %1: %2"),
                     {node->name(), error}));
        return;
    }
    setChange({shape}, {std::move(skin)});
}

// --- GoToBindPoseCommand -------------------------------------------------------------------

GoToBindPoseCommand::GoToBindPoseCommand(Scene &scene, NodeId shape)
    : SceneCommand(scene,
                   commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Go to Bind Pose"))) {
    const Node *node = shape == kNoNode ? nullptr : scene.node(shape);
    if (!node || node->type() != NodeType::Shape4 || !node->skin()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "go to bind pose: %1 has no skin"),
                     {nodeText(scene, shape)}));
        return;
    }
    const SkinData &data = node->skin()->data();
    std::string why;
    if (!checkJoints(scene, data.joints, why)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "go to bind pose: %1"), {why}));
        return;
    }
    const double frame = scene.currentFrame();
    for (std::size_t j = 0; j < data.joints.size(); ++j) {
        const Node *joint = scene.node(data.joints[j]);
        const JointBindPose &pose = data.bindPose[j];
        Animation &after = m_changes.edit(scene, joint->id());
        const bool rotorTrack = after.rotationMode == RotationMode::Rotor && after.rotorTrack;
        for (int k = 0; k < kBindPoseValueCount; ++k) {
            const Channel channel = bindPoseChannel(k);
            after.unkeyed.channels.reset(std::size_t(channelIndex(channel)));
            if (rotorTrack && isRotationChannel(channel))
                continue; // the rotor track decides the rotation
            writeChannel(after, channel, frame, pose.values[std::size_t(k)]);
        }
        if (rotorTrack) {
            after.unkeyed.orientation.reset();
            PlaneAngles angles;
            for (int k = 0; k < kPlaneCount; ++k)
                angles[k] = degToRad(pose.values[std::size_t(4 + k)]);
            auto track = std::make_shared<anim::RotorTrack>(*after.rotorTrack);
            track->setKey(frame,
                          pose.rotor ? *pose.rotor : stableRotor(Rotor4::fromPlaneAngles(angles)));
            after.rotorTrack = std::move(track);
        }
        if (const auto locked = changedLockedChannel(joint->animation(), after)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "go to bind pose: %1"),
                         {lockedMessage(*joint, *locked)}));
            return;
        }
    }
    if (m_changes.isNoOp())
        setObsolete(true);
}

void GoToBindPoseCommand::redo() {
    m_changes.apply(scene(), true);
}

void GoToBindPoseCommand::undo() {
    m_changes.apply(scene(), false);
}

} // namespace fourveo::doc
