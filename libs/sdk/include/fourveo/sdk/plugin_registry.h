#pragma once
// Finds, checks and loads plugins, and keeps what they provide.
#include <fourveo/sdk/interfaces.h>

#include <memory>
#include <set>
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
    std::string description;
    int apiVersion = 0;
    int compatApiVersion = 0;
    bool loaded = false;
    /// False for a plugin the user turned off (setDisabledPlugins): its metadata was read and
    /// checked, its library was not loaded, and that is no error.
    bool enabled = true;
    std::string error; ///< why it was refused or failed to load; empty when loaded or disabled
    /// Ids of what a loaded plugin provides: generator ids, importer and exporter format ids.
    std::vector<std::string> shapeGenerators;
    std::vector<std::string> importers;
    std::vector<std::string> exporters;
    /// The plugin's translation catalogues that the registry installed for its language
    /// (setLanguage), as resource paths; empty when it has none for that language.
    std::vector<std::string> translations;
};

class PluginRegistry {
public:
    PluginRegistry();
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry &) = delete;
    PluginRegistry &operator=(const PluginRegistry &) = delete;

    /// The default folders, in order: FOURVEO_PLUGIN_PATH (':'-separated), the build tree's plugin
    /// folder (only for an executable inside that build tree), and
    /// <executable>/../lib/fourveo/plugins for an installed program. Works without a
    /// QCoreApplication (the executable is then found through /proc/self/exe).
    static std::vector<std::string> defaultSearchPaths();

    /// Scans every folder for plugin libraries (files named like shared libraries, in name
    /// order), reads their metadata first, refuses incompatible ones (recording why) and loads
    /// the rest. A plugin whose id, generator id or format id is already registered is refused
    /// whole. A file already seen (same canonical path) is skipped; missing folders are skipped.
    void loadFrom(const std::vector<std::string> &folders);
    void loadDefault() { loadFrom(defaultSearchPaths()); }

    /// Plugin ids that later loadFrom() calls list but do not load (the studio's Plug-in Manager
    /// choice). A disabled plugin whose metadata is broken or incompatible is still refused with
    /// its reason. Plugins already loaded stay loaded: their providers may be in use.
    void setDisabledPlugins(std::set<std::string> ids);
    const std::set<std::string> &disabledPlugins() const;

    /// The language ("de", "de_AT") whose translations later loadFrom() calls install for each
    /// plugin they load, as Qt Creator's plugins have theirs: the catalogues a plugin carries as
    /// Qt resources, :/fourveo/plugins/<plugin id>/translations/<name>_<language>.qm (what
    /// fourveo_add_plugin(... TRANSLATIONS <name>_de.ts) builds in), go on QCoreApplication for as
    /// long as the registry lives, so the plugin's QCoreApplication::translate() calls find them.
    /// "de_AT" falls back to "de". Empty (the default) installs none: a program that does not ask,
    /// fourveo-cli, keeps the plugins' English.
    void setLanguage(std::string language);
    const std::string &language() const;

    /// Registers providers that live in the program itself (tests, built-ins). Refuses (false,
    /// with a message) an id that is already registered.
    bool addShapeGenerator(std::unique_ptr<ShapeGenerator> generator, std::string *error = nullptr);
    bool addImporter(std::unique_ptr<MeshImporter> importer, std::string *error = nullptr);
    bool addExporter(std::unique_ptr<MeshExporter> exporter, std::string *error = nullptr);

    /// Every plugin file seen, in scan order, loaded or refused.
    const std::vector<PluginInfo> &plugins() const;
    /// Every load error, as "path: reason" (disabled plugins are not errors).
    std::vector<std::string> errors() const;

    std::vector<const ShapeGenerator *> shapeGenerators() const;
    const ShapeGenerator *shapeGenerator(const std::string &id) const;
    std::vector<const MeshImporter *> importers() const;
    std::vector<const MeshExporter *> exporters() const;
    /// By format id ("obj"); nullptr when none.
    const MeshImporter *importer(const std::string &formatId) const;
    const MeshExporter *exporter(const std::string &formatId) const;
    /// By the file's extension (case-insensitive); nullptr when no plugin handles it.
    const MeshImporter *importerForPath(const std::string &path) const;
    const MeshExporter *exporterForPath(const std::string &path) const;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace fourveo::sdk
