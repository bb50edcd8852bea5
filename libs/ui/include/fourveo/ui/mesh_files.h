#pragma once
// Mesh files through the importer plugins, as the studio's file dialogs need them: the filter of
// one kind of mesh, the importer for a chosen path, and a read with the importer's defaults.
#include <fourveo/sdk/interfaces.h>

#include <QString>

#include <string>

namespace fourveo::sdk {
class PluginRegistry;
}

namespace fourveo::ui {

/// "3D meshes (*.obj)" or "4D meshes (*.4do *.obj4 ...)": every extension of the importers of
/// that kind, for a QFileDialog.
QString meshFileFilter(const sdk::PluginRegistry &plugins, sdk::MeshKind kind);

/// The importer of that kind whose extension `path` ends with (case-insensitive), or nullptr.
const sdk::MeshImporter *meshImporterFor(const sdk::PluginRegistry &plugins, const QString &path,
                                         sdk::MeshKind kind);

/// Reads `path` with the importer's default options. On failure returns false with the
/// importer's "file:line: what is wrong" and leaves `out` as it was.
bool readMeshFile(const sdk::MeshImporter &importer, const QString &path, sdk::MeshData &out,
                  std::string *error);

} // namespace fourveo::ui
