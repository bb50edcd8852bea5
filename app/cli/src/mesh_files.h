#pragma once
// Reading and writing meshes through the format plugins, with fourveo-cli's exit codes.
#include <fourveo/sdk/interfaces.h>

#include <string>

namespace fourveo::sdk {
class PluginRegistry;
}

namespace fourveo::cli {

/// Reads `path` with the importer for its extension. On failure prints the error and returns
/// ExitBadInput (missing or malformed file) or ExitUsage (no importer for the extension).
int loadMesh(const sdk::PluginRegistry &registry, const std::string &path, sdk::MeshData &out);

/// Reads a 4D mesh; a 3D file is a usage error.
int loadTetMesh(const sdk::PluginRegistry &registry, const std::string &path, TetMesh4 &out);

/// Writes `data` with the exporter for the extension of `path`. Returns ExitOk, ExitUsage (no
/// exporter, or it does not take this kind of mesh) or ExitFailure (the write failed).
/// `comment` goes into the file's header when the exporter declares a "comment" option.
int saveMesh(const sdk::PluginRegistry &registry, const std::string &path,
             const sdk::MeshData &data, const std::string &comment = {});

/// The exporters' extensions that take `kind`, as ".obj, .4do", for messages.
std::string extensionsFor(const sdk::PluginRegistry &registry, sdk::MeshKind kind, bool importers);

} // namespace fourveo::cli
