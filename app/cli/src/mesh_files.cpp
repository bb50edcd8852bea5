#include "mesh_files.h"

#include "command.h"
#include "exit_codes.h"

#include <fourveo/sdk/plugin_registry.h>

#include <filesystem>

namespace fourveo::cli {

std::string extensionsFor(const sdk::PluginRegistry &registry, sdk::MeshKind kind, bool importers)
{
    std::string list;
    auto add = [&](const sdk::FileFormat &format) {
        if (format.kind != kind)
            return;
        for (const auto &ext : format.extensions)
            list += (list.empty() ? "." : ", .") + ext;
    };
    if (importers) {
        for (const auto *importer : registry.importers())
            add(importer->format());
    } else {
        for (const auto *exporter : registry.exporters())
            add(exporter->format());
    }
    return list.empty() ? "none" : list;
}

int loadMesh(const sdk::PluginRegistry &registry, const std::string &path, sdk::MeshData &out)
{
    const sdk::MeshImporter *importer = registry.importerForPath(path);
    if (!importer) {
        return fail(ExitUsage, path + ": no importer reads this file type (4D: " +
                                   extensionsFor(registry, sdk::MeshKind::Tet4, true) +
                                   "; 3D: " + extensionsFor(registry, sdk::MeshKind::Tri3, true) +
                                   ")");
    }
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return fail(ExitBadInput, path + ": no such file");
    sdk::ResolvedParameters options;
    std::string error;
    if (!sdk::resolveParameters(importer->options(), {}, options, &error))
        return fail(ExitFailure, error);
    if (!importer->read(path, options, out, {}, &error))
        return fail(ExitBadInput, error);
    return ExitOk;
}

int loadTetMesh(const sdk::PluginRegistry &registry, const std::string &path, TetMesh4 &out)
{
    sdk::MeshData data;
    if (const int code = loadMesh(registry, path, data); code != ExitOk)
        return code;
    if (auto *mesh = std::get_if<TetMesh4>(&data)) {
        out = std::move(*mesh);
        return ExitOk;
    }
    return fail(ExitUsage, path + ": this is a 3D mesh; the command needs a 4D mesh (" +
                               extensionsFor(registry, sdk::MeshKind::Tet4, true) + ")");
}

int saveMesh(const sdk::PluginRegistry &registry, const std::string &path,
             const sdk::MeshData &data, const std::string &comment)
{
    const sdk::MeshExporter *exporter = registry.exporterForPath(path);
    if (!exporter) {
        return fail(ExitUsage, path + ": no exporter writes this file type (" +
                                   extensionsFor(registry, sdk::kindOf(data), false) + ")");
    }
    if (exporter->format().kind != sdk::kindOf(data)) {
        const bool is4d = sdk::kindOf(data) == sdk::MeshKind::Tet4;
        return fail(ExitUsage,
                    path + ": " + exporter->format().name + " holds " +
                        (is4d ? "3D meshes; slice or project the 4D mesh first, or write one of: "
                              : "4D meshes; a 3D mesh can be written as: ") +
                        extensionsFor(registry, sdk::kindOf(data), false));
    }
    const auto specs = exporter->options();
    sdk::ParameterValues values;
    for (const auto &spec : specs) {
        if (spec.id == "comment" && !comment.empty())
            values["comment"] = comment;
    }
    sdk::ResolvedParameters options;
    std::string error;
    if (!sdk::resolveParameters(specs, values, options, &error))
        return fail(ExitFailure, error);
    if (!exporter->write(path, data, options, {}, &error))
        return fail(ExitFailure, error);
    return ExitOk;
}

} // namespace fourveo::cli
