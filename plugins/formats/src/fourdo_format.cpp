#include "fourdo_format.h"

#include "messages.h"
#include "progress.h"

#include <fourveo/mesh/fourdo.h>

namespace fourveo::formats {

sdk::FileFormat fourdoFormat() {
    return {"4do",
            message(QT_TRANSLATE_NOOP("fourveo::formats", "4DO tetrahedral mesh")),
            {"4do"},
            sdk::MeshKind::Tet4};
}

bool FourdoImporter::read(const std::string &path, const sdk::ResolvedParameters &,
                          sdk::MeshData &out, const sdk::ProgressCallback &progress,
                          std::string *error) const {
    if (!reportProgress(progress, 0.0, path, error))
        return false;
    TetMesh4 mesh;
    if (!read4do(path, mesh, error) || !reportProgress(progress, 0.9, path, error))
        return false;
    out = std::move(mesh);
    finishProgress(progress);
    return true;
}

bool FourdoExporter::write(const std::string &path, const sdk::MeshData &data,
                           const sdk::ResolvedParameters &options,
                           const sdk::ProgressCallback &progress, std::string *error) const {
    const auto *mesh = std::get_if<TetMesh4>(&data);
    if (!mesh)
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                     "%1: 4DO holds 4D tetrahedral meshes and "
                                                     "this is a 3D triangle mesh; export it as "
                                                     "OBJ instead"),
                                   {path}));
    if (!reportProgress(progress, 0.0, path, error))
        return false;
    std::string refusal;
    const std::string text = format4do(*mesh, headerComment(options), &refusal);
    if (!refusal.empty()) // inf or NaN: nothing is written
        return fail(error, path + ": " + refusal);
    return writeTextWithProgress(progress, path, text, error);
}

} // namespace fourveo::formats
