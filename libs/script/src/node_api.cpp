// Nodes: listing and finding them, making, deleting, renaming and reparenting them.
#include "handles.h"

#include <fourveo/document/node_commands.h>

#include <string_view>

using namespace fourveo;
using script::fail;
using script::pushCommand;

namespace {

// The type names of the scene format, which the C ABI takes and gives.
std::optional<doc::NodeType> creatableType(std::string_view name) {
    const std::optional<doc::NodeType> type = doc::nodeTypeFromName(name);
    if (type == doc::NodeType::Object3)
        return std::nullopt; // a 3D object comes from a file, not from nothing
    return type;
}

} // namespace

extern "C" {

size_t fv_scene_nodes(const fv_scene *scene, fv_node_id *out, size_t capacity) {
    const auto nodes = scene->scene->nodes();
    for (std::size_t i = 0; i < nodes.size() && i < capacity; ++i)
        out[i] = nodes[i]->id();
    return nodes.size();
}

fv_node_id fv_scene_find(const fv_scene *scene, const char *name) {
    if (!name)
        return 0;
    for (const doc::Node *node : scene->scene->nodes())
        if (node->name() == name)
            return node->id();
    return fail("no node named '" + std::string(name) + "'", fv_node_id(0));
}

const char *fv_node_name(const fv_scene *scene, fv_node_id id) {
    const doc::Node *node = script::findNode(scene, id);
    return node ? node->name().c_str() : nullptr;
}

const char *fv_node_type(const fv_scene *scene, fv_node_id id) {
    const doc::Node *node = script::findNode(scene, id);
    // The names are string literals (types.cpp), so their views end in a NUL.
    return node ? doc::nodeTypeName(node->type()).data() : nullptr;
}

fv_node_id fv_node_parent(const fv_scene *scene, fv_node_id id) {
    const doc::Node *node = script::findNode(scene, id);
    return node ? node->parentId() : 0;
}

const char *fv_node_generator(const fv_scene *scene, fv_node_id id) {
    const doc::Node *node = script::findNode(scene, id);
    if (!node || node->type() != doc::NodeType::Shape4)
        return nullptr;
    return node->shape().generatorId.c_str();
}

fv_node_id fv_scene_create(fv_scene *scene, const char *type, const char *name, fv_node_id parent,
                           const char *generator, const char *const *parameterNames,
                           const double *parameterValues, size_t count) {
    const std::optional<doc::NodeType> nodeType = creatableType(type ? type : "");
    if (!nodeType)
        return fail("create: '" + std::string(type ? type : "") +
                        "' is no type to create (group, shape4, camera4 or joint4; 3D objects and "
                        "4D meshes come from files)",
                    fv_node_id(0));
    doc::ShapeSpec shape;
    if (*nodeType == doc::NodeType::Shape4) {
        if (!generator || !*generator)
            return fail(std::string("create: a shape4 needs a generator (hypercube, "
                                    "hypersphere, ...)"),
                        fv_node_id(0));
        shape.generatorId = generator;
        for (std::size_t i = 0; i < count; ++i)
            shape.parameters[parameterNames[i]] = parameterValues[i];
    }
    const std::string nodeName =
        name && *name ? name : (generator && *generator ? generator : type);
    auto *command = new doc::AddNodeCommand(*scene->scene, *nodeType, nodeName, parent, shape);
    const bool valid = command->isValid();
    const doc::NodeId id = command->nodeId();
    if (!pushCommand(scene, command))
        return 0;
    return valid ? id : 0;
}

int fv_scene_delete(fv_scene *scene, const fv_node_id *nodes, size_t count) {
    std::vector<doc::NodeId> ids(nodes, nodes + count);
    for (doc::NodeId id : ids)
        if (!script::findNode(scene, id))
            return -1;
    return pushCommand(scene, new doc::DeleteNodesCommand(*scene->scene, std::move(ids))) ? 0 : -1;
}

int fv_node_rename(fv_scene *scene, fv_node_id id, const char *name) {
    if (!script::findNode(scene, id))
        return -1;
    return pushCommand(scene, new doc::RenameNodeCommand(*scene->scene, id, name ? name : "")) ? 0
                                                                                               : -1;
}

int fv_scene_reparent(fv_scene *scene, const fv_node_id *nodes, size_t count, fv_node_id parent,
                      int keepWorld) {
    std::vector<doc::NodeId> ids(nodes, nodes + count);
    for (doc::NodeId id : ids)
        if (!script::findNode(scene, id))
            return -1;
    if (parent != 0 && !script::findNode(scene, parent))
        return -1;
    return pushCommand(scene, new doc::ReparentNodesCommand(*scene->scene, std::move(ids), parent,
                                                            keepWorld != 0))
               ? 0
               : -1;
}

} // extern "C"
