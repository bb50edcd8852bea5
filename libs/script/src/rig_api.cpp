// Rigging: joint attributes, Bind Skin and its edits, the weights table, posed meshes. Each edit
// is a document command (skin_commands.h), so it is one undo step in the studio too.
#include "handles.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/skin_commands.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using namespace fourveo;
using script::fail;
using script::pushCommand;

namespace {

// Per thread, as fv_last_error.
thread_local std::string lastNote;

// The node as a joint, or null with the error set.
const doc::Node *findJoint(const fv_scene *scene, fv_node_id id) {
    const doc::Node *node = script::findNode(scene, id);
    if (node && node->type() != doc::NodeType::Joint4)
        return fail(node->name() + ": a " + std::string(doc::nodeTypeName(node->type())) +
                        " is not a joint4",
                    static_cast<const doc::Node *>(nullptr));
    return node;
}

// The node as a 4D shape, or null with the error set.
const doc::Node *findShape(const fv_scene *scene, fv_node_id id) {
    const doc::Node *node = script::findNode(scene, id);
    if (node && node->type() != doc::NodeType::Shape4)
        return fail(node->name() + ": a " + std::string(doc::nodeTypeName(node->type())) +
                        " has no skin (skins are on 4D shapes)",
                    static_cast<const doc::Node *>(nullptr));
    return node;
}

// The skin of a 4D shape, or null with the error set (also when the shape has none).
const doc::Skin *findSkin(const fv_scene *scene, fv_node_id id) {
    const doc::Node *node = findShape(scene, id);
    if (!node)
        return nullptr;
    if (!node->skin())
        return fail(node->name() + ": not bound to a skin",
                    static_cast<const doc::Skin *>(nullptr));
    return node->skin().get();
}

std::optional<doc::SkinMethod> methodOrFail(const char *name) {
    const std::optional<doc::SkinMethod> method =
        doc::skinMethodFromName(name ? name : doc::skinMethodName(doc::SkinMethod::Linear));
    if (!method) // a null name is linear, so here name is not null
        script::setLastError("unknown skinning method '" + std::string(name) +
                             "' (linear or rotor)");
    return method;
}

} // namespace

extern "C" {

int fv_joint_attributes(const fv_scene *scene, fv_node_id id, double *orient, double *radius) {
    const doc::Node *joint = findJoint(scene, id);
    if (!joint)
        return -1;
    if (orient)
        std::copy(joint->joint().orient.begin(), joint->joint().orient.end(), orient);
    if (radius)
        *radius = joint->joint().radius;
    return 0;
}

int fv_joint_set_attributes(fv_scene *scene, fv_node_id id, const double *orient, double radius) {
    const doc::Node *joint = findJoint(scene, id);
    if (!joint)
        return -1;
    doc::JointAttributes attributes = joint->joint();
    if (orient)
        std::copy(orient, orient + 6, attributes.orient.begin());
    attributes.radius = radius;
    return pushCommand(scene, new doc::SetJointAttributesCommand(*scene->scene, id, attributes))
               ? 0
               : -1;
}

int fv_node_bind_skin(fv_scene *scene, fv_node_id shape, const fv_node_id *joints, size_t count,
                      const char *method, int maxInfluences) {
    lastNote.clear();
    const std::optional<doc::SkinMethod> skinMethod = methodOrFail(method);
    if (!skinMethod)
        return -1;
    const std::vector<doc::NodeId> jointIds(joints, joints + (joints ? count : 0));
    doc::SkinPtr skin;
    std::string note, error;
    if (!doc::prepareBindSkin(*scene->scene, shape, jointIds, *skinMethod,
                              maxInfluences > 0 ? maxInfluences : rig::kDefaultMaxInfluences, skin,
                              &note, &error))
        return fail(error, -1);
    if (!pushCommand(scene, new doc::BindSkinCommand(*scene->scene, shape, skin)))
        return -1;
    lastNote = note;
    return note.empty() ? 0 : 1;
}

const char *fv_last_note(void) {
    return lastNote.c_str();
}

int fv_node_unbind_skin(fv_scene *scene, fv_node_id shape) {
    return pushCommand(scene, new doc::UnbindSkinCommand(*scene->scene, shape)) ? 0 : -1;
}

int fv_node_go_to_bind_pose(fv_scene *scene, fv_node_id shape) {
    return pushCommand(scene, new doc::GoToBindPoseCommand(*scene->scene, shape)) ? 0 : -1;
}

size_t fv_node_skin_joints(const fv_scene *scene, fv_node_id shape, fv_node_id *out,
                           size_t capacity) {
    const doc::Node *node = findShape(scene, shape);
    if (!node || !node->skin())
        return 0;
    const std::vector<doc::NodeId> &joints = node->skin()->data().joints;
    for (std::size_t i = 0; i < joints.size() && i < capacity; ++i)
        out[i] = joints[i];
    return joints.size();
}

const char *fv_node_skin_method(const fv_scene *scene, fv_node_id shape) {
    const doc::Skin *skin = findSkin(scene, shape);
    // The names are string literals (types.cpp), so their views end in a NUL.
    return skin ? doc::skinMethodName(skin->data().method).data() : nullptr;
}

int fv_node_set_skin_method(fv_scene *scene, fv_node_id shape, const char *method) {
    const std::optional<doc::SkinMethod> skinMethod = methodOrFail(method);
    if (!skinMethod)
        return -1;
    return pushCommand(scene, new doc::SetSkinMethodCommand(*scene->scene, shape, *skinMethod))
               ? 0
               : -1;
}

int fv_node_skin_max_influences(const fv_scene *scene, fv_node_id shape) {
    const doc::Skin *skin = findSkin(scene, shape);
    return skin ? skin->data().weights.maxInfluences : -1;
}

int fv_node_set_skin_max_influences(fv_scene *scene, fv_node_id shape, int count) {
    return pushCommand(scene, new doc::SetSkinMaxInfluencesCommand(*scene->scene, shape, count))
               ? 0
               : -1;
}

int fv_node_skin_weight_sizes(const fv_scene *scene, fv_node_id shape, size_t *vertices,
                              size_t *entries) {
    const doc::Skin *skin = findSkin(scene, shape);
    if (!skin)
        return -1;
    if (vertices)
        *vertices = skin->data().weights.vertexCount();
    if (entries)
        *entries = skin->data().weights.entries.size();
    return 0;
}

int fv_node_skin_weights(const fv_scene *scene, fv_node_id shape, uint32_t *offsets,
                         uint32_t *joints, double *weights) {
    const doc::Skin *skin = findSkin(scene, shape);
    if (!skin)
        return -1;
    const rig::SkinWeights &table = skin->data().weights;
    if (offsets)
        std::copy(table.offsets.begin(), table.offsets.end(), offsets);
    for (std::size_t i = 0; i < table.entries.size(); ++i) {
        if (joints)
            joints[i] = table.entries[i].joint;
        if (weights)
            weights[i] = table.entries[i].weight;
    }
    return 0;
}

int fv_node_set_skin_weights(fv_scene *scene, fv_node_id shape, const uint32_t *offsets,
                             size_t vertices, const uint32_t *joints, const double *weights) {
    const doc::Skin *skin = findSkin(scene, shape);
    if (!skin)
        return -1;
    if (!offsets || (vertices > 0 && offsets[vertices] > 0 && (!joints || !weights)))
        return fail(std::string("set skin weights: no weights given"), -1);
    // The rows as lists, so that buildSkinWeights sorts, caps and renormalises each as the
    // skin requires; the command then checks them against the mesh and the joints.
    std::vector<std::vector<rig::Influence>> perVertex(vertices);
    for (std::size_t v = 0; v < vertices; ++v) {
        if (offsets[v + 1] < offsets[v])
            return fail("set skin weights: vertex " + std::to_string(v) + ": the offsets decrease",
                        -1);
        for (std::uint32_t i = offsets[v]; i < offsets[v + 1]; ++i)
            perVertex[v].push_back({joints[i], weights[i]});
    }
    rig::SkinWeights table;
    std::string error;
    if (!rig::buildSkinWeights(perVertex, skin->data().weights.maxInfluences, table, &error))
        return fail("set skin weights: " + error, -1);
    return pushCommand(scene,
                       new doc::SetSkinWeightsCommand(*scene->scene, shape, std::move(table)))
               ? 0
               : -1;
}

fv_mesh *fv_scene_posed_mesh(const fv_scene *scene, fv_node_id shape, double frame) {
    const doc::Node *node = findShape(scene, shape);
    if (!node)
        return nullptr;
    if (!std::isfinite(frame))
        return fail(std::string("posed mesh: the frame is not finite"),
                    static_cast<fv_mesh *>(nullptr));
    const doc::EvaluatedScene evaluated = doc::evaluate(*scene->scene, frame);
    TetMesh4 mesh;
    if (!doc::shapeWorldMesh(*scene->scene, evaluated, shape, mesh))
        return fail(node->name() + ": has no mesh (its generator is not loaded)",
                    static_cast<fv_mesh *>(nullptr));
    auto out = std::make_unique<fv_mesh>();
    out->data = std::move(mesh);
    return out.release();
}

} // extern "C"
