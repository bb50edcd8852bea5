#include <fourveo/document/skin_weight_edits.h>

#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/skin_commands.h>

#include "message.h"

#include <QCoreApplication>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <vector>

namespace fourveo::doc {

namespace {

bool fail(std::string *error, std::string text) {
    if (error)
        *error = std::move(text);
    return false;
}

/// The skinned 4D shape `id`, or null with "<verb>: ..." in `error`.
const Node *skinnedShape(const Scene &scene, NodeId id, const char *verb, std::string *error) {
    const Node *node = id == kNoNode ? nullptr : scene.node(id);
    if (!node || node->type() != NodeType::Shape4) {
        fail(error,
             message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: select a skinned 4D shape"), {verb}));
        return nullptr;
    }
    if (!node->skin()) {
        fail(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2 has no skin"),
                            {verb, node->name()}));
        return nullptr;
    }
    return node;
}

/// `vertices`, or every vertex of the table when it is empty.
std::vector<std::uint32_t> targetsOf(const rig::SkinWeights &weights,
                                     std::span<const std::uint32_t> vertices) {
    if (!vertices.empty())
        return {vertices.begin(), vertices.end()};
    std::vector<std::uint32_t> all(weights.vertexCount());
    std::iota(all.begin(), all.end(), 0u);
    return all;
}

/// Pushes the new table as one step named `text`; refuses a table equal to the current one.
bool pushWeights(Scene &scene, const Node &node, rig::SkinWeights weights, const QString &text,
                 const char *verb, std::string *error) {
    if (weights == node.skin()->data().weights)
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2: nothing to change"),
                                   {verb, node.name()}));
    auto *command = new SetSkinWeightsCommand(scene, node.id(), std::move(weights));
    command->setText(text);
    return scene.push(command, error);
}

QString commandText(const char *text) {
    return QCoreApplication::translate("fourveo::doc::Commands", text);
}

std::string numberText(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", x);
    return buffer;
}

} // namespace

bool setSkinWeight(Scene &scene, NodeId shape, std::uint32_t vertex, std::size_t jointIndex,
                   double weight, std::string *error) {
    const char *verb = "set skin weight";
    const Node *node = skinnedShape(scene, shape, verb, error);
    if (!node)
        return false;
    const SkinData &data = node->skin()->data();
    rig::SkinWeights weights = data.weights;
    std::string why;
    if (jointIndex >= data.joints.size() ||
        !rig::setInfluenceWeight(weights, data.joints.size(), vertex,
                                 static_cast<rig::JointIndex>(jointIndex), weight, &why)) {
        if (why.empty())
            why = "joint " + std::to_string(jointIndex) + " is not one of the skin's " +
                  std::to_string(data.joints.size()) + " joints";
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2: %3"),
                                   {verb, node->name(), why}));
    }
    const Node *joint = scene.node(data.joints[jointIndex]);
    const QString text =
        commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Skin Weight %1[%2] %3 = %4"))
            .arg(QString::fromStdString(node->name()))
            .arg(vertex)
            .arg(QString::fromStdString(joint ? joint->name() : std::to_string(jointIndex)))
            .arg(QString::fromStdString(numberText(weight)));
    return pushWeights(scene, *node, std::move(weights), text, verb, error);
}

bool normalizeSkinWeights(Scene &scene, NodeId shape, std::span<const std::uint32_t> vertices,
                          std::string *error) {
    const char *verb = "normalize weights";
    const Node *node = skinnedShape(scene, shape, verb, error);
    if (!node)
        return false;
    rig::SkinWeights weights = node->skin()->data().weights;
    const std::vector<std::uint32_t> targets = targetsOf(weights, vertices);
    std::string why;
    if (!rig::normalizeWeights(weights, targets, &why))
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2: %3"),
                                   {verb, node->name(), why}));
    return pushWeights(
        scene, *node, std::move(weights),
        commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Normalize Weights")), verb, error);
}

bool pruneSkinWeights(Scene &scene, NodeId shape, double threshold,
                      std::span<const std::uint32_t> vertices, std::string *error) {
    const char *verb = "prune small weights";
    const Node *node = skinnedShape(scene, shape, verb, error);
    if (!node)
        return false;
    rig::SkinWeights weights = node->skin()->data().weights;
    const std::vector<std::uint32_t> targets = targetsOf(weights, vertices);
    std::string why;
    if (!rig::pruneWeights(weights, threshold, targets, &why))
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2: %3"),
                                   {verb, node->name(), why}));
    if (weights == node->skin()->data().weights)
        return fail(error,
                    message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2: no weight is below %3"),
                            {verb, node->name(), numberText(threshold)}));
    return pushWeights(
        scene, *node, std::move(weights),
        commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Prune Small Weights")), verb,
        error);
}

bool mirrorSkinWeights(Scene &scene, NodeId shape, int axis, rig::MirrorDirection direction,
                       std::span<const std::uint32_t> vertices, std::size_t *mirrored,
                       std::string *error) {
    const char *verb = "mirror skin weights";
    const Node *node = skinnedShape(scene, shape, verb, error);
    if (!node)
        return false;
    if (axis < 0 || axis > 3)
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: axis %2 is not 0 to 3"),
                                   {verb, std::to_string(axis)}));
    const Skin &skin = *node->skin();
    if (!skin.isPrepared())
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::doc",
                                                     "%1: %2 has no mesh to find counterparts in"),
                                   {verb, node->name()}));
    const SkinData &data = skin.data();
    Vec4 normal = Vec4::Zero();
    normal[axis] = 1.0;
    std::vector<Vec4> joints;
    joints.reserve(data.bindMatrices.size());
    for (const Mat5 &m : data.bindMatrices)
        joints.push_back(m.block<4, 1>(0, 4));
    double extent = 0.0;
    for (const Vec4 &a : joints)
        for (const Vec4 &b : joints)
            extent = std::max(extent, (a - b).norm());
    const std::vector<rig::JointIndex> twins =
        rig::mirrorJointMap(joints, normal, 0.0, 1e-3 * std::max(extent, 1.0));
    const std::vector<std::uint32_t> targets = targetsOf(data.weights, vertices);
    rig::SkinWeights weights;
    std::string why;
    std::size_t count = 0;
    if (!rig::mirrorWeights(data.weights, skin.restPositions(), normal, 0.0, twins, direction,
                            targets, weights, &count, &why))
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: %2: %3"),
                                   {verb, node->name(), why}));
    if (!pushWeights(
            scene, *node, std::move(weights),
            commandText(QT_TRANSLATE_NOOP("fourveo::doc::Commands", "Mirror Skin Weights")), verb,
            error))
        return false;
    if (mirrored)
        *mirrored = count;
    return true;
}

} // namespace fourveo::doc
