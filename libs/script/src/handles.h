#pragma once
// Private: what the C ABI's opaque handles hold, and its error convention (fourveo.h).
#include <fourveo/script/fourveo.h>

#include <fourveo/document/scene.h>
#include <fourveo/document/scene_command.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/sdk/interfaces.h>
#include <fourveo/session/registry_shape_source.h>

#include <memory>
#include <string>
#include <vector>

struct fv_scene {
    std::unique_ptr<fourveo::session::RegistryShapeSource> source;
    std::unique_ptr<fourveo::doc::Scene> ownedScene; ///< null for the studio's (borrowed) scene
    fourveo::doc::Scene *scene = nullptr;            ///< ownedScene, or the studio's
    bool borrowed = false; ///< fv_studio_scene(): fv_scene_free leaves it alone
    std::string path;
    std::vector<std::string> warnings;
    int chunkDepth = 0;       ///< open undo chunks (fv_scene_begin_chunk)
    bool chunkFailed = false; ///< one of them ended with keep = 0: the outermost rolls back
};

/// A mesh on its own, outside any scene: 4D (tetrahedra) or 3D (triangles), as the format
/// plugins read and write them. Slicing it prepares it once.
struct fv_mesh {
    fourveo::sdk::MeshData data;
    std::unique_ptr<fourveo::PreparedMesh> prepared; ///< made on the first slice or projection
    /// The last slice's or projection's triangles: their buffers serve the next one, so that a
    /// script slicing frame after frame allocates (and faults in) nothing new.
    fourveo::TriMesh3 scratch;
};

struct fv_geometry {
    struct Object {
        fv_node_id node = 0;
        std::size_t firstVertex = 0, vertexCount = 0, firstTriangle = 0, triangleCount = 0;
    };
    std::vector<float> positions;
    std::vector<std::uint32_t> triangles;
    std::vector<std::uint32_t> localTriangles; ///< from the first vertex of the triangle's object
    std::vector<float> cornerNormals;
    std::vector<float> velocities; ///< FV_GEOMETRY_VELOCITIES: 3 per vertex, else empty
    std::vector<fv_node_id> triangleNodes;
    std::vector<Object> objects;
    bool zUp = false; ///< FV_GEOMETRY_Z_UP: (x, y, z) stored as (x, -z, y)
};

namespace fourveo::sdk {
class PluginRegistry;
}

namespace fourveo::script {

/// Sets this thread's last error (fv_last_error).
void setLastError(const std::string &message);
/// setLastError(message), then `result`: `return fail(message, -1);`.
template <typename T>
T fail(const std::string &message, T result) {
    setLastError(message);
    return result;
}

/// The folder libfourveo_script was loaded from (the plugins and the Python host are beside it).
std::string libraryFolder();

/// The node and the channel `attribute` names on it, or false with the error set (no such node,
/// no such attribute, or one this type of node does not have).
bool resolveChannel(const fv_scene *scene, fv_node_id id, const char *attribute,
                    const doc::Node *&node, doc::Channel &channel);

/// The plugins of FOURVEO_PLUGIN_PATH and of <this library's folder>/fourveo/plugins, loaded
/// on first use.
const sdk::PluginRegistry &registry();

/// A scene with the shapes of every loaded plugin behind it, or null (the error set).
fv_scene *makeScene();

/// Pushes `command` on the scene's undo stack; when the document refuses it (it is deleted,
/// nothing changed), sets the error and returns false.
bool pushCommand(fv_scene *scene, doc::SceneCommand *command);

/// Appends `mesh` to `out` as (part of) the object of `node`: its positions, its triangles
/// renumbered, a normal per corner (the mesh's own, else the face's), `node` for each triangle.
/// Consecutive calls for one node extend its object.
void appendTriangles(const TriMesh3 &mesh, fv_node_id node, fv_geometry &out);

/// The node, or null with "no node with id N" set.
const doc::Node *findNode(const fv_scene *scene, fv_node_id id);

} // namespace fourveo::script
