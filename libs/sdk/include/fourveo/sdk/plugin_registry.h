#pragma once
// Finds, checks and loads plugins, and keeps what they provide.
#include <fourveo/sdk/interfaces.h>

#include <memory>
#include <string>
#include <vector>

namespace fourveo::sdk {

/// What the registry knows about one plugin file, loaded or not.
struct PluginInfo {
    std::string path;
    std::string id;
    std::string name;
    std::string version;
    std::string compatVersion;
    int apiVersion = 0;
    bool loaded = false;
    std::string error; ///< why it was refused or failed to load; empty when loaded
};

class PluginRegistry {
public:
    PluginRegistry();
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry &) = delete;
    PluginRegistry &operator=(const PluginRegistry &) = delete;

    /// The default folders, in order: FOURVEO_PLUGIN_PATH (':'-separated), the build tree's plugin
    /// folder, and <executable>/../lib/fourveo/plugins for an installed program.
    static std::vector<std::string> defaultSearchPaths();

    /// Scans every folder for plugin libraries, reads their metadata first, refuses incompatible
    /// ones (recording why) and loads the rest. A second plugin with an id already loaded is refused.
    void loadFrom(const std::vector<std::string> &folders);
    void loadDefault() { loadFrom(defaultSearchPaths()); }

    /// Registers providers that live in the program itself (tests, built-ins).
    void addShapeGenerator(std::unique_ptr<ShapeGenerator> generator);
    void addImporter(std::unique_ptr<MeshImporter> importer);
    void addExporter(std::unique_ptr<MeshExporter> exporter);

    const std::vector<PluginInfo> &plugins() const;
    /// Every load error, as "path: reason".
    std::vector<std::string> errors() const;

    std::vector<const ShapeGenerator *> shapeGenerators() const;
    const ShapeGenerator *shapeGenerator(const std::string &id) const;
    std::vector<const MeshImporter *> importers() const;
    std::vector<const MeshExporter *> exporters() const;
    /// By the file's extension (case-insensitive); nullptr when no plugin handles it.
    const MeshImporter *importerForPath(const std::string &path) const;
    const MeshExporter *exporterForPath(const std::string &path) const;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace fourveo::sdk
