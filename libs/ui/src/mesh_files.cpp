#include <fourveo/ui/mesh_files.h>

#include <fourveo/sdk/plugin_registry.h>

#include <QCoreApplication>
#include <QStringList>

namespace fourveo::ui {

QString meshFileFilter(const sdk::PluginRegistry &plugins, sdk::MeshKind kind) {
    QStringList patterns;
    for (const sdk::MeshImporter *importer : plugins.importers())
        if (importer->format().kind == kind)
            for (const std::string &ext : importer->format().extensions)
                patterns << QStringLiteral("*.") + QString::fromStdString(ext);
    const char *label = kind == sdk::MeshKind::Tri3
                            ? QT_TRANSLATE_NOOP("fourveo::ui::MeshFiles", "3D meshes (%1)")
                            : QT_TRANSLATE_NOOP("fourveo::ui::MeshFiles", "4D meshes (%1)");
    return QCoreApplication::translate("fourveo::ui::MeshFiles", label)
        .arg(patterns.join(QLatin1Char(' ')));
}

const sdk::MeshImporter *meshImporterFor(const sdk::PluginRegistry &plugins, const QString &path,
                                         sdk::MeshKind kind) {
    for (const sdk::MeshImporter *importer : plugins.importers())
        if (importer->format().kind == kind)
            for (const std::string &ext : importer->format().extensions)
                if (path.endsWith(QStringLiteral(".") + QString::fromStdString(ext),
                                  Qt::CaseInsensitive))
                    return importer;
    return nullptr;
}

bool readMeshFile(const sdk::MeshImporter &importer, const QString &path, sdk::MeshData &out,
                  std::string *error) {
    sdk::ResolvedParameters options;
    return sdk::resolveParameters(importer.options(), {}, options, error) &&
           importer.read(path.toStdString(), options, out, {}, error);
}

} // namespace fourveo::ui
