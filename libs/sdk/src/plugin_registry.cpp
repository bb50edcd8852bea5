#include <fourveo/sdk/plugin_registry.h>

#include "plugin_metadata.h"

#include <fourveo/sdk/plugin.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>
#include <QTranslator>

#include <algorithm>
#include <cctype>
#include <exception>
#include <map>
#include <set>

namespace fourveo::sdk {

struct PluginRegistry::Private {
    // The plugins' catalogues: removed from the application when the registry goes (their data
    // lives in the libraries, which stay loaded).
    std::vector<std::unique_ptr<QTranslator>> translators;
    std::string language;
    // Providers first so they are destroyed before anything else; the libraries themselves stay
    // loaded until the process ends (their code backs the providers and Qt's plugin cache).
    std::vector<std::unique_ptr<ShapeGenerator>> generators;
    std::vector<std::unique_ptr<MeshImporter>> importers;
    std::vector<std::unique_ptr<MeshExporter>> exporters;
    std::vector<PluginInfo> plugins;
    std::set<std::string> seenFiles;
    std::set<std::string> disabled;
    std::map<std::string, std::string> pluginPaths; // id of each loaded plugin -> its file
    // "shape:<id>", "import:<format>", "export:<format>" -> who provides it, for messages.
    std::map<std::string, std::string> owners;

    void loadFile(const QString &path);
    bool registerPlugin(Plugin &plugin, PluginInfo &info);
    void installTranslations(PluginInfo &info);
};

namespace {

std::string toLower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::string executableDir() {
    if (QCoreApplication::instance())
        return QCoreApplication::applicationDirPath().toStdString();
    const QFileInfo self(QStringLiteral("/proc/self/exe"));
    return self.canonicalFilePath().isEmpty() ? std::string() : self.canonicalPath().toStdString();
}

// `path` is `folder` or lies below it (both compared as canonical paths when they exist).
bool isInside(const QString &path, const QString &folder) {
    auto canonical = [](const QString &p) {
        const QString c = QFileInfo(p).canonicalFilePath();
        return c.isEmpty() ? QDir::cleanPath(p) : c;
    };
    const QString a = canonical(path);
    const QString b = canonical(folder);
    return a == b || a.startsWith(b + QLatin1Char('/'));
}

// Qt's messages repeat the full path, which errors() already puts in front.
std::string qtReason(QString message, const QString &path) {
    message.replace(QLatin1Char('\'') + path + QLatin1Char('\''), QStringLiteral("the file"));
    message.replace(path, QStringLiteral("the file"));
    return message.toStdString();
}

// The longest extension of `formats` that `path` ends with (".tar.gz" before ".gz").
template <typename Provider>
const Provider *forPath(const std::vector<std::unique_ptr<Provider>> &providers,
                        const std::string &path) {
    const std::string name =
        toLower(QFileInfo(QString::fromStdString(path)).fileName().toStdString());
    const Provider *best = nullptr;
    std::size_t bestLength = 0;
    for (const auto &provider : providers) {
        for (const auto &extension : provider->format().extensions) {
            const std::string suffix = "." + toLower(extension);
            if (name.size() > suffix.size() && suffix.size() > bestLength &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
                best = provider.get();
                bestLength = suffix.size();
            }
        }
    }
    return best;
}

template <typename Provider>
std::vector<const Provider *> view(const std::vector<std::unique_ptr<Provider>> &providers) {
    std::vector<const Provider *> out;
    for (const auto &provider : providers)
        out.push_back(provider.get());
    return out;
}

std::string key(const ShapeGenerator &g) {
    return "shape:" + g.id();
}
std::string key(const MeshImporter &i) {
    return "import:" + i.format().id;
}
std::string key(const MeshExporter &e) {
    return "export:" + e.format().id;
}

const char *what(const ShapeGenerator &) {
    return "shape generator";
}
const char *what(const MeshImporter &) {
    return "importer";
}
const char *what(const MeshExporter &) {
    return "exporter";
}

std::string providerId(const ShapeGenerator &g) {
    return g.id();
}
std::string providerId(const MeshImporter &i) {
    return i.format().id;
}
std::string providerId(const MeshExporter &e) {
    return e.format().id;
}

// Checks that every provider is non-null, has an id and that no id is taken, by the registry
// or by another provider of the same plugin.
template <typename Provider>
bool checkProviders(const std::vector<std::unique_ptr<Provider>> &providers,
                    const std::map<std::string, std::string> &owners, std::set<std::string> &taken,
                    std::string &error) {
    for (const auto &provider : providers) {
        if (!provider) {
            error = "it returned an empty (null) provider";
            return false;
        }
        const std::string id = providerId(*provider);
        if (id.empty()) {
            error = std::string("it has a ") + what(*provider) + " with an empty id";
            return false;
        }
        const std::string k = key(*provider);
        auto owner = owners.find(k);
        if (owner != owners.end()) {
            error = std::string(what(*provider)) + " '" + id + "' is already provided by " +
                    owner->second;
            return false;
        }
        if (!taken.insert(k).second) {
            error = std::string("it has two ") + what(*provider) + "s with id '" + id + "'";
            return false;
        }
    }
    return true;
}

template <typename Provider>
bool addBuiltIn(std::vector<std::unique_ptr<Provider>> &list,
                std::map<std::string, std::string> &owners, std::unique_ptr<Provider> provider,
                std::string *error) {
    std::vector<std::unique_ptr<Provider>> one;
    one.push_back(std::move(provider));
    std::set<std::string> taken;
    std::string message;
    if (!checkProviders(one, owners, taken, message)) {
        if (error)
            *error = message;
        return false;
    }
    owners[key(*one.front())] = "the program itself";
    list.push_back(std::move(one.front()));
    return true;
}

} // namespace

PluginRegistry::PluginRegistry()
    : d(std::make_unique<Private>()) {}

PluginRegistry::~PluginRegistry() = default;

std::vector<std::string> PluginRegistry::defaultSearchPaths() {
    std::vector<std::string> paths;
    // Each folder once: in the build tree <bin>/../lib/fourveo/plugins is the build folder.
    auto add = [&paths](const QString &folder) {
        const QString clean = QDir::cleanPath(folder);
        for (const std::string &known : paths)
            if (isInside(clean, QString::fromStdString(known)) &&
                isInside(QString::fromStdString(known), clean))
                return;
        paths.push_back(clean.toStdString());
    };
    const QString env = qEnvironmentVariable("FOURVEO_PLUGIN_PATH");
    for (const QString &part : env.split(QLatin1Char(':'), Qt::SkipEmptyParts))
        add(part);
    const std::string exeDir = executableDir();
    // The build tree's folder only serves programs that run from that build tree: an installed
    // program would otherwise pick up a developer's build and then refuse its own plugins as
    // duplicates.
    if (exeDir.empty() ||
        isInside(QString::fromStdString(exeDir), QStringLiteral(FOURVEO_BUILD_DIR)))
        add(QStringLiteral(FOURVEO_BUILD_PLUGIN_DIR));
    if (!exeDir.empty())
        add(QString::fromStdString(exeDir + "/../" + FOURVEO_INSTALL_PLUGIN_SUBDIR));
    return paths;
}

void PluginRegistry::loadFrom(const std::vector<std::string> &folders) {
    for (const auto &folder : folders) {
        const QDir dir(QString::fromStdString(folder));
        if (folder.empty() || !dir.exists())
            continue;
        const QFileInfoList entries =
            dir.entryInfoList(QDir::Files | QDir::NoDotAndDotDot, QDir::Name);
        for (const QFileInfo &entry : entries) {
            if (!QLibrary::isLibrary(entry.fileName()))
                continue;
            const std::string canonical = entry.canonicalFilePath().toStdString();
            if (!d->seenFiles.insert(canonical).second)
                continue;
            d->loadFile(entry.absoluteFilePath());
        }
    }
}

void PluginRegistry::Private::loadFile(const QString &path) {
    PluginInfo info;
    info.path = path.toStdString();
    auto refuse = [&](const std::string &reason) {
        info.loaded = false;
        info.error = reason;
        plugins.push_back(info);
    };

    // Metadata first: Qt reads it from the file without loading (running) the library.
    QPluginLoader loader(path);
    const QJsonObject qtMetaData = loader.metaData();
    if (qtMetaData.isEmpty())
        return refuse("not a Qt plugin (" + qtReason(loader.errorString(), path) + ")");
    std::string error;
    if (!detail::readPluginMetadata(qtMetaData, kApiVersion, info, &error))
        return refuse(error);
    if (disabled.count(info.id)) {
        // Listed with what its metadata says, so it can be enabled again; its code never runs.
        info.enabled = false;
        plugins.push_back(info);
        return;
    }
    if (auto first = pluginPaths.find(info.id); first != pluginPaths.end())
        return refuse("a plugin with id '" + info.id + "' is already loaded from " + first->second);

    QObject *instance = loader.instance();
    if (!instance)
        return refuse("cannot load the library: " + qtReason(loader.errorString(), path));
    auto *plugin = qobject_cast<Plugin *>(instance);
    if (!plugin)
        return refuse("its instance (" + std::string(instance->metaObject()->className()) +
                      ") does not implement fourveo::sdk::Plugin");
    if (!registerPlugin(*plugin, info))
        return refuse(info.error);
    info.loaded = true;
    info.error.clear();
    installTranslations(info);
    pluginPaths[info.id] = info.path;
    plugins.push_back(info);
}

void PluginRegistry::Private::installTranslations(PluginInfo &info) {
    if (language.empty() || !QCoreApplication::instance())
        return;
    const QString folder =
        QStringLiteral(":/fourveo/plugins/%1/translations").arg(QString::fromStdString(info.id));
    const QStringList files =
        QDir(folder).entryList({QStringLiteral("*.qm")}, QDir::Files, QDir::Name);
    // "de_AT" first, then "de": the first of the two that the plugin has.
    const QString full = QString::fromStdString(language);
    for (const QString &wanted : {full, full.section(QLatin1Char('_'), 0, 0)}) {
        const QString ending = QLatin1Char('_') + wanted + QStringLiteral(".qm");
        for (const QString &file : files) {
            if (!file.endsWith(ending))
                continue;
            auto translator = std::make_unique<QTranslator>();
            const QString path = folder + QLatin1Char('/') + file;
            if (translator->load(path) && QCoreApplication::installTranslator(translator.get())) {
                info.translations.push_back(path.toStdString());
                translators.push_back(std::move(translator));
            }
        }
        if (!info.translations.empty())
            return;
    }
}

bool PluginRegistry::Private::registerPlugin(Plugin &plugin, PluginInfo &info) {
    std::vector<std::unique_ptr<ShapeGenerator>> newGenerators;
    std::vector<std::unique_ptr<MeshImporter>> newImporters;
    std::vector<std::unique_ptr<MeshExporter>> newExporters;
    std::string error;
    try {
        newGenerators = plugin.shapeGenerators();
        newImporters = plugin.importers();
        newExporters = plugin.exporters();
        std::set<std::string> taken;
        if (!checkProviders(newGenerators, owners, taken, error) ||
            !checkProviders(newImporters, owners, taken, error) ||
            !checkProviders(newExporters, owners, taken, error)) {
            info.error = "refused: " + error;
            return false;
        }
    } catch (const std::exception &e) {
        info.error = std::string("failed while listing what it provides: ") + e.what();
        return false;
    } catch (...) {
        info.error = "failed while listing what it provides: unknown exception";
        return false;
    }
    const std::string owner = "plugin '" + info.id + "' (" + info.path + ")";
    for (auto &g : newGenerators) {
        owners[key(*g)] = owner;
        info.shapeGenerators.push_back(g->id());
        generators.push_back(std::move(g));
    }
    for (auto &i : newImporters) {
        owners[key(*i)] = owner;
        info.importers.push_back(i->format().id);
        importers.push_back(std::move(i));
    }
    for (auto &e : newExporters) {
        owners[key(*e)] = owner;
        info.exporters.push_back(e->format().id);
        exporters.push_back(std::move(e));
    }
    return true;
}

bool PluginRegistry::addShapeGenerator(std::unique_ptr<ShapeGenerator> generator,
                                       std::string *error) {
    return addBuiltIn(d->generators, d->owners, std::move(generator), error);
}

bool PluginRegistry::addImporter(std::unique_ptr<MeshImporter> importer, std::string *error) {
    return addBuiltIn(d->importers, d->owners, std::move(importer), error);
}

bool PluginRegistry::addExporter(std::unique_ptr<MeshExporter> exporter, std::string *error) {
    return addBuiltIn(d->exporters, d->owners, std::move(exporter), error);
}

void PluginRegistry::setLanguage(std::string language) {
    d->language = std::move(language);
}

const std::string &PluginRegistry::language() const {
    return d->language;
}

void PluginRegistry::setDisabledPlugins(std::set<std::string> ids) {
    d->disabled = std::move(ids);
}

const std::set<std::string> &PluginRegistry::disabledPlugins() const {
    return d->disabled;
}

const std::vector<PluginInfo> &PluginRegistry::plugins() const {
    return d->plugins;
}

std::vector<std::string> PluginRegistry::errors() const {
    std::vector<std::string> out;
    for (const auto &info : d->plugins)
        if (!info.loaded && info.enabled)
            out.push_back(info.path + ": " + info.error);
    return out;
}

std::vector<const ShapeGenerator *> PluginRegistry::shapeGenerators() const {
    return view(d->generators);
}

const ShapeGenerator *PluginRegistry::shapeGenerator(const std::string &id) const {
    for (const auto &g : d->generators)
        if (g->id() == id)
            return g.get();
    return nullptr;
}

std::vector<const MeshImporter *> PluginRegistry::importers() const {
    return view(d->importers);
}

std::vector<const MeshExporter *> PluginRegistry::exporters() const {
    return view(d->exporters);
}

const MeshImporter *PluginRegistry::importer(const std::string &formatId) const {
    for (const auto &i : d->importers)
        if (i->format().id == formatId)
            return i.get();
    return nullptr;
}

const MeshExporter *PluginRegistry::exporter(const std::string &formatId) const {
    for (const auto &e : d->exporters)
        if (e->format().id == formatId)
            return e.get();
    return nullptr;
}

const MeshImporter *PluginRegistry::importerForPath(const std::string &path) const {
    return forPath(d->importers, path);
}

const MeshExporter *PluginRegistry::exporterForPath(const std::string &path) const {
    return forPath(d->exporters, path);
}

} // namespace fourveo::sdk
