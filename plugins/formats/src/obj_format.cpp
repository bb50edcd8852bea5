#include "obj_format.h"

#include "messages.h"
#include "obj_import.h"
#include "progress.h"

#include <fourveo/mesh/obj.h>

namespace fourveo::formats {

sdk::FileFormat objFormat() {
    return {"obj",
            message(QT_TRANSLATE_NOOP("fourveo::formats", "Wavefront OBJ triangle mesh")),
            {"obj"},
            sdk::MeshKind::Tri3};
}

bool ObjImporter::read(const std::string &path, const sdk::ResolvedParameters &, sdk::MeshData &out,
                       const sdk::ProgressCallback &progress, std::string *error) const {
    if (!reportProgress(progress, 0.0, path, error))
        return false;
    TriMesh3 mesh;
    if (!readObj(path, mesh, error) || !reportProgress(progress, 0.9, path, error))
        return false;
    out = std::move(mesh);
    finishProgress(progress);
    return true;
}

namespace {

sdk::ParameterSpec flag(const char *id, const char *label, const char *description) {
    sdk::ParameterSpec spec;
    spec.id = id;
    spec.label = message(label);
    spec.description = message(description);
    spec.type = sdk::ParameterType::Bool;
    spec.defaultValue = 1.0;
    return spec;
}

} // namespace

std::vector<sdk::ParameterSpec> ObjExporter::options() const {
    sdk::ParameterSpec object;
    object.id = "object";
    object.label = message(QT_TRANSLATE_NOOP("fourveo::formats", "Object name"));
    object.description =
        message(QT_TRANSLATE_NOOP("fourveo::formats", "The name on the file's `o` line"));
    object.type = sdk::ParameterType::String;
    object.defaultText = "fourveo";
    return {flag("normals", QT_TRANSLATE_NOOP("fourveo::formats", "Normals"),
                 QT_TRANSLATE_NOOP("fourveo::formats", "Write vn lines when the mesh has normals")),
            flag("texcoords", QT_TRANSLATE_NOOP("fourveo::formats", "Texture coordinates"),
                 QT_TRANSLATE_NOOP("fourveo::formats", "Write vt lines when the mesh has them")),
            flag("segments", QT_TRANSLATE_NOOP("fourveo::formats", "Segments"),
                 QT_TRANSLATE_NOOP("fourveo::formats", "Write feature edges as l lines")),
            object, commentOption()};
}

bool ObjExporter::write(const std::string &path, const sdk::MeshData &data,
                        const sdk::ResolvedParameters &options,
                        const sdk::ProgressCallback &progress, std::string *error) const {
    const auto *mesh = std::get_if<TriMesh3>(&data);
    if (!mesh)
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                     "%1: OBJ holds 3D triangle meshes; slice "
                                                     "or project the 4D mesh first (fourveo-cli "
                                                     "slice/project), or export it as 4DO"),
                                   {path}));
    if (!reportProgress(progress, 0.0, path, error))
        return false;
    // Options that were not resolved (an empty ResolvedParameters) keep the defaults.
    auto option = [&](const char *id) {
        return options.numbers.count(id) ? options.flag(id) : true;
    };
    ObjWriteOptions write;
    write.normals = option("normals");
    write.texcoords = option("texcoords");
    write.segments = option("segments");
    const std::string name = options.texts.count("object") ? options.text("object") : "fourveo";
    if (!reportProgress(progress, 0.5, path, error))
        return false;
    // Written as it is formatted: a projection of a large mesh is hundreds of megabytes of text,
    // which need not be held whole. A number no float holds writes nothing.
    if (!writeObjFile(path, *mesh, headerComment(options), name, write, error))
        return false;
    finishProgress(progress);
    return true;
}

} // namespace fourveo::formats
