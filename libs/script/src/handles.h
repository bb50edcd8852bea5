#pragma once
// Private: what the C ABI's opaque handles hold, and its error convention (fourveo.h).
#include <fourveo/script/fourveo.h>

#include <fourveo/document/scene.h>
#include <fourveo/document/scene_command.h>
#include <fourveo/session/registry_shape_source.h>

#include <memory>
#include <string>
#include <vector>

struct fv_scene {
    std::unique_ptr<fourveo::session::RegistryShapeSource> source;
    std::unique_ptr<fourveo::doc::Scene> scene;
    std::string path;
    std::vector<std::string> warnings;
    int chunkDepth = 0;       ///< open undo chunks (fv_scene_begin_chunk)
    bool chunkFailed = false; ///< one of them ended with keep = 0: the outermost rolls back
};

struct fv_geometry {
    std::vector<float> positions;
    std::vector<std::uint32_t> triangles;
    std::vector<float> cornerNormals;
    std::vector<fv_node_id> triangleNodes;
};

namespace fourveo::script {

/// Sets this thread's last error (fv_last_error).
void setLastError(const std::string &message);
/// setLastError(message), then `result`: `return fail(message, -1);`.
template <typename T>
T fail(const std::string &message, T result) {
    setLastError(message);
    return result;
}

/// A scene with the shapes of every loaded plugin behind it, or null (the error set).
fv_scene *makeScene();

/// Pushes `command` on the scene's undo stack; when the document refuses it (it is deleted,
/// nothing changed), sets the error and returns false.
bool pushCommand(fv_scene *scene, doc::SceneCommand *command);

/// The node, or null with "no node with id N" set.
const doc::Node *findNode(const fv_scene *scene, fv_node_id id);

} // namespace fourveo::script
