#include <fourveo/document/value_commands.h>

#include <fourveo/document/scene.h>

#include "edit_rules.h"
#include "message.h"
#include "scene_editor.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace fourveo::doc {

namespace {

QString commandText(const char *text) {
    return QCoreApplication::translate("fourveo::doc::Commands", text);
}

std::string nodeLabel(NodeId id) {
    return "node " + std::to_string(id);
}

} // namespace

// --- SetAttributeCommand -------------------------------------------------------------------

SetAttributeCommand::SetAttributeCommand(Scene &scene, NodeId node, Channel channel, double value)
    : ChangeValue(scene,
                  commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set %1"))
                      .arg(QString::fromUtf8(channelInfo(channel).label.data(),
                                             qsizetype(channelInfo(channel).label.size())))) {
    init({{node, channel}}, {value});
}

SetAttributeCommand::SetAttributeCommand(Scene &scene, std::vector<ChannelRef> targets,
                                         std::vector<double> values)
    : ChangeValue(scene,
                  commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set Attributes"))) {
    init(std::move(targets), std::move(values));
}

void SetAttributeCommand::init(std::vector<ChannelRef> targets, std::vector<double> values) {
    if (targets.empty() || targets.size() != values.size()) {
        fail(
            message(QT_TRANSLATE_NOOP("fourveo::doc", "set attribute: need one value per target")));
        return;
    }
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const ChannelRef &t = targets[i];
        const Node *node = t.node == kNoNode ? nullptr : scene().node(t.node);
        const ChannelInfo &info = channelInfo(t.channel);
        if (!node) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set attribute: no %1"),
                         {nodeLabel(t.node)}));
            return;
        }
        if (!node->hasChannel(t.channel)) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set attribute: %1 has no channel %2"),
                         {node->name(), std::string(info.name)}));
            return;
        }
        if (!isValidValue(t.channel, values[i])) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set attribute: %1 is not a valid %2"),
                         {std::to_string(values[i]), std::string(info.name)}));
            return;
        }
        if (node->isLocked(t.channel) && node->value(t.channel) != values[i]) {
            fail(lockedMessage(*node, t.channel));
            return;
        }
        if (std::count(targets.begin(), targets.end(), t) > 1) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "set attribute: %1.%2 given twice"),
                         {node->name(), std::string(info.name)}));
            return;
        }
    }
    setChange(std::move(targets), std::move(values));
}

double SetAttributeCommand::getValue(const ChannelRef &target) const {
    return scene().node(target.node)->value(target.channel);
}

void SetAttributeCommand::setValue(const ChannelRef &target, const double &value) {
    Animation animation = scene().node(target.node)->animation();
    animation.values[channelIndex(target.channel)] = value;
    SceneEditor::setAnimation(scene(), target.node, animation);
}

// --- SetRotationModeCommand ----------------------------------------------------------------

SetRotationModeCommand::SetRotationModeCommand(Scene &scene, NodeId node, RotationMode mode)
    : ChangeValue(scene,
                  commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set Rotation Mode"))) {
    const Node *n = node == kNoNode ? nullptr : scene.node(node);
    if (!n) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "rotation mode: no %1"), {nodeLabel(node)}));
        return;
    }
    if (n->type() == NodeType::Object3 && mode != RotationMode::Euler) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                       "rotation mode: %1 is a 3D object (Euler channels only)"),
                     {n->name()}));
        return;
    }
    if (mode != n->rotationMode())
        for (int k = 0; k < kPlaneCount; ++k) {
            const Channel rotation = channelAt(channelIndex(Channel::Rxy) + k);
            if (n->isLocked(rotation)) {
                fail(lockedMessage(*n, rotation));
                return;
            }
        }
    setChange({node}, {mode});
}

RotationMode SetRotationModeCommand::getValue(const NodeId &node) const {
    return scene().node(node)->rotationMode();
}

void SetRotationModeCommand::setValue(const NodeId &node, const RotationMode &mode) {
    Animation animation = scene().node(node)->animation();
    animation.rotationMode = mode;
    SceneEditor::setAnimation(scene(), node, animation);
}

// --- ChangeShapeCommand --------------------------------------------------------------------

ChangeShapeCommand::ChangeShapeCommand(Scene &scene, NodeId node, const ShapeSpec &spec)
    : ChangeValue(scene, commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Change Shape"))) {
    const Node *n = node == kNoNode ? nullptr : scene.node(node);
    if (!n || n->type() != NodeType::Shape4) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "change shape: no 4D shape %1"),
                     {nodeLabel(node)}));
        return;
    }
    if (spec.isImported()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "change shape: a generator id is needed")));
        return;
    }
    if (n->skin() && !(spec == n->shape())) {
        // The weights and the bind pose belong to this mesh's vertices.
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                       "change shape: %1 is bound to a skin; unbind it first"),
                     {n->name()}));
        return;
    }
    if (spec == n->shape()) {
        setChange({node}, {ShapeState{spec, n->mesh4()}});
        return;
    }
    if (!scene.shapeSource()) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "change shape: no shape source")));
        return;
    }
    TetMesh4 mesh;
    std::string error;
    if (!scene.shapeSource()->generate(spec.generatorId, spec.parameters, mesh, &error)) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "change shape: %1: %2"),
                     {spec.generatorId, error}));
        return;
    }
    setChange({node}, {ShapeState{spec, makeMesh4(std::move(mesh))}});
}

ShapeState ChangeShapeCommand::getValue(const NodeId &node) const {
    const Node *n = scene().node(node);
    return ShapeState{n->shape(), n->mesh4()};
}

void ChangeShapeCommand::setValue(const NodeId &node, const ShapeState &state) {
    SceneEditor::setShape(scene(), node, state.spec, state.mesh);
}

// --- SetTimeSettingsCommand ----------------------------------------------------------------

SetTimeSettingsCommand::SetTimeSettingsCommand(Scene &scene, const TimeSettings &settings)
    : ChangeValue(scene,
                  commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set Frame Range"))) {
    if (!std::isfinite(settings.start) || !std::isfinite(settings.end) ||
        !std::isfinite(settings.fps) || settings.start > settings.end || settings.fps <= 0.0) {
        fail(message(QT_TRANSLATE_NOOP("fourveo::doc",
                                       "time settings: need finite start <= end and fps > 0")));
        return;
    }
    setChange({0}, {settings});
}

TimeSettings SetTimeSettingsCommand::getValue(const int &) const {
    return scene().timeSettings();
}

void SetTimeSettingsCommand::setValue(const int &, const TimeSettings &settings) {
    SceneEditor::setTimeSettings(scene(), settings);
}

// --- SetActiveCameraCommand ----------------------------------------------------------------

SetActiveCameraCommand::SetActiveCameraCommand(Scene &scene, NodeId camera)
    : ChangeValue(scene,
                  commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Set Active Camera"))) {
    if (camera != kNoNode) {
        const Node *n = scene.node(camera);
        if (!n || n->type() != NodeType::Camera4) {
            fail(message(QT_TRANSLATE_NOOP("fourveo::doc", "active camera: no camera %1"),
                         {nodeLabel(camera)}));
            return;
        }
    }
    setChange({0}, {camera});
}

NodeId SetActiveCameraCommand::getValue(const int &) const {
    return scene().activeCamera();
}

void SetActiveCameraCommand::setValue(const int &, const NodeId &camera) {
    SceneEditor::setActiveCamera(scene(), camera);
}

} // namespace fourveo::doc
