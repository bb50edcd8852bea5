// Meshes on their own: generated, read and written through the plugins, sliced and projected.
#include "handles.h"

#include <fourveo/document/node_commands.h>
#include <fourveo/mesh/projection.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/parameters/parameters.h>
#include <fourveo/sdk/plugin_registry.h>

#include <cmath>
#include <filesystem>

using namespace fourveo;
using script::fail;

namespace {

// Reads `path` with the importer for its extension, as fourveo-cli does.
bool readMesh(const std::string &path, sdk::MeshData &out) {
    const sdk::MeshImporter *importer = script::registry().importerForPath(path);
    if (!importer)
        return fail(path + ": no importer reads this file type", false);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return fail(path + ": no such file", false);
    sdk::ResolvedParameters options;
    std::string error;
    if (!sdk::resolveParameters(importer->options(), {}, options, &error) ||
        !importer->read(path, options, out, {}, &error))
        return fail(error, false);
    return true;
}

// The row-major 5x5 matrix, identity for null; false when it is not affine or not finite.
bool readTransform(const double *values, Mat5 &out) {
    out = Mat5::Identity();
    if (!values)
        return true;
    for (int r = 0; r < 5; ++r)
        for (int c = 0; c < 5; ++c)
            out(r, c) = values[r * 5 + c];
    if (!out.allFinite())
        return fail(std::string("transform: a number is not finite"), false);
    if (out(4, 0) != 0 || out(4, 1) != 0 || out(4, 2) != 0 || out(4, 3) != 0 || out(4, 4) != 1)
        return fail(std::string("transform: the last row must be 0 0 0 0 1 (an affine matrix)"),
                    false);
    return true;
}

const PreparedMesh *prepared(fv_mesh *mesh, const char *what) {
    const auto *tet = std::get_if<TetMesh4>(&mesh->data);
    if (!tet)
        return fail(std::string(what) + ": this is a 3D mesh; only a 4D mesh can be cut or "
                                        "projected",
                    static_cast<const PreparedMesh *>(nullptr));
    if (!mesh->prepared)
        mesh->prepared = std::make_unique<PreparedMesh>(*tet);
    return mesh->prepared.get();
}

// The mesh prepared for cutting or projecting under `transform`, or null with the error set.
const PreparedMesh *preparedUnder(fv_mesh *mesh, const double *transform, const char *what,
                                  Mat5 &matrix) {
    if (!readTransform(transform, matrix))
        return nullptr;
    return prepared(mesh, what);
}

} // namespace

extern "C" {

fv_mesh *fv_mesh_generate(const char *generator, const char *const *names, const double *values,
                          size_t count) {
    doc::ShapeParameters parameters;
    for (std::size_t i = 0; i < count; ++i)
        parameters[names[i]] = values[i];
    session::RegistryShapeSource source(script::registry());
    TetMesh4 mesh;
    std::string error;
    if (!source.generate(generator ? generator : "", parameters, mesh, &error))
        return fail(std::string(generator ? generator : "") + ": " + error,
                    static_cast<fv_mesh *>(nullptr));
    auto out = std::make_unique<fv_mesh>();
    out->data = std::move(mesh);
    return out.release();
}

fv_mesh *fv_mesh_read(const char *path) {
    if (!path)
        return fail(std::string("read: no path given"), static_cast<fv_mesh *>(nullptr));
    auto out = std::make_unique<fv_mesh>();
    if (!readMesh(path, out->data))
        return nullptr;
    return out.release();
}

int fv_mesh_write(const fv_mesh *mesh, const char *path) {
    const std::string target = path ? path : "";
    const sdk::MeshExporter *exporter = script::registry().exporterForPath(target);
    if (!exporter)
        return fail(target + ": no exporter writes this file type", -1);
    if (exporter->format().kind != sdk::kindOf(mesh->data))
        return fail(target + ": " + exporter->format().name +
                        (sdk::kindOf(mesh->data) == sdk::MeshKind::Tet4
                             ? " holds 3D meshes; slice or project the 4D mesh first"
                             : " holds 4D meshes"),
                    -1);
    sdk::ResolvedParameters options;
    std::string error;
    if (!sdk::resolveParameters(exporter->options(), {}, options, &error) ||
        !exporter->write(target, mesh->data, options, {}, &error))
        return fail(error, -1);
    return 0;
}

void fv_mesh_free(fv_mesh *mesh) {
    delete mesh;
}

int fv_mesh_dimension(const fv_mesh *mesh) {
    return std::holds_alternative<TetMesh4>(mesh->data) ? 4 : 3;
}

size_t fv_mesh_vertex_count(const fv_mesh *mesh) {
    return std::visit([](const auto &m) { return m.positions.size(); }, mesh->data);
}

size_t fv_mesh_cell_count(const fv_mesh *mesh) {
    if (const auto *tet = std::get_if<TetMesh4>(&mesh->data))
        return tet->tets.size();
    return std::get<TriMesh3>(mesh->data).triangles.size();
}

// Vec4 and Vec3 are plain arrays of doubles, and Tet and the triangles arrays of indices, so the
// vectors are the flat arrays the ABI promises (static_asserts below).
static_assert(sizeof(Vec4) == 4 * sizeof(double) && sizeof(Vec3) == 3 * sizeof(double));
static_assert(sizeof(Tet) == 4 * sizeof(std::uint32_t) &&
              sizeof(std::array<Index, 3>) == 3 * sizeof(std::uint32_t));

const double *fv_mesh_positions(const fv_mesh *mesh) {
    if (const auto *tet = std::get_if<TetMesh4>(&mesh->data))
        return tet->positions.empty() ? nullptr : tet->positions.front().data();
    const auto &tri = std::get<TriMesh3>(mesh->data);
    return tri.positions.empty() ? nullptr : tri.positions.front().data();
}

const uint32_t *fv_mesh_cells(const fv_mesh *mesh) {
    if (const auto *tet = std::get_if<TetMesh4>(&mesh->data))
        return tet->tets.empty() ? nullptr : tet->tets.front().data();
    const auto &tri = std::get<TriMesh3>(mesh->data);
    return tri.triangles.empty() ? nullptr : tri.triangles.front().data();
}

fv_geometry *fv_mesh_slice(fv_mesh *mesh, const double *transform, double w) {
    if (!std::isfinite(w))
        return fail(std::string("slice: w is not a number"), static_cast<fv_geometry *>(nullptr));
    Mat5 matrix;
    const PreparedMesh *ready = preparedUnder(mesh, transform, "slice", matrix);
    if (!ready)
        return nullptr;
    SliceOptions options;
    options.w = w;
    options.texcoords = false;
    auto out = std::make_unique<fv_geometry>();
    slice(*ready, matrix, options, mesh->scratch);
    script::appendTriangles(mesh->scratch, 0, *out);
    return out.release();
}

fv_geometry *fv_mesh_project(fv_mesh *mesh, const double *transform, double eyeDistance) {
    Mat5 matrix;
    const PreparedMesh *ready = preparedUnder(mesh, transform, "project", matrix);
    if (!ready)
        return nullptr;
    ProjectionOptions options;
    options.edges = false;
    if (eyeDistance > 0.0) {
        options.kind = ProjectionKind::Perspective;
        options.eyeDistance = eyeDistance;
    }
    auto out = std::make_unique<fv_geometry>();
    project(*ready, matrix, options, mesh->scratch);
    script::appendTriangles(mesh->scratch, 0, *out);
    return out.release();
}

fv_node_id fv_scene_import(fv_scene *scene, const char *path, const char *name, fv_node_id parent) {
    if (!path)
        return fail(std::string("import: no path given"), fv_node_id(0));
    if (parent != 0 && !script::findNode(scene, parent))
        return 0;
    sdk::MeshData data;
    if (!readMesh(path, data))
        return 0;
    const std::string nodeName = name && *name ? name : std::filesystem::path(path).stem().string();
    doc::AddNodeCommand *command = nullptr;
    if (auto *tet = std::get_if<TetMesh4>(&data))
        command = new doc::ImportMeshCommand(*scene->scene, std::move(*tet), nodeName, parent);
    else
        command = new doc::ImportMeshCommand(*scene->scene, std::move(std::get<TriMesh3>(data)),
                                             nodeName, parent);
    const doc::NodeId id = command->nodeId();
    return script::pushCommand(scene, command) ? id : 0;
}

} // extern "C"
