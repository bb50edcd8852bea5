// The plugin registry against real files: the plugins this build ships, and fixture plugins
// that are each broken in one way (tests/sdk/fixtures). Nothing here may crash the process.
#include <fourveo/sdk/plugin.h>
#include <fourveo/sdk/plugin_registry.h>

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <fstream>
#include <set>

using namespace fourveo;
using namespace fourveo::sdk;

namespace {

std::string fixtureDir(const char *name) {
    return std::string(FIXTURE_PLUGIN_DIR "/") + name;
}

const PluginInfo *findPlugin(const PluginRegistry &registry, const std::string &id) {
    for (const auto &info : registry.plugins())
        if (info.id == id)
            return &info;
    return nullptr;
}

bool contains(const std::vector<std::string> &items, const std::string &item) {
    return std::find(items.begin(), items.end(), item) != items.end();
}

// A built-in importer, to test lookups without any plugin.
class FakeImporter : public MeshImporter {
public:
    FakeImporter(std::string id, std::vector<std::string> extensions)
        : m_id(std::move(id))
        , m_extensions(std::move(extensions)) {}
    FileFormat format() const override { return {m_id, m_id, m_extensions, MeshKind::Tet4}; }
    bool read(const std::string &, const ResolvedParameters &, MeshData &, const ProgressCallback &,
              std::string *error) const override {
        *error = "fake";
        return false;
    }

private:
    std::string m_id;
    std::vector<std::string> m_extensions;
};

} // namespace

class TestSdkRegistry : public QObject {
    Q_OBJECT
private slots:
    void loadsTheBuiltPluginsWithTheirMetadata() {
        PluginRegistry registry;
        registry.loadFrom({FOURVEO_BUILD_PLUGIN_DIR});
        for (const auto &error : registry.errors())
            qWarning("%s", error.c_str());
        QVERIFY(registry.errors().empty());

        const PluginInfo *formats = findPlugin(registry, "formats");
        QVERIFY2(formats, "the formats plugin must be in the build plugin folder");
        QVERIFY(formats->loaded);
        QVERIFY(!formats->name.empty());
        QCOMPARE(formats->version, std::string(FOURVEO_VERSION));
        QCOMPARE(formats->apiVersion, kApiVersion);
        QVERIFY(formats->compatApiVersion <= kApiVersion);
        QCOMPARE(QFileInfo(QString::fromStdString(formats->path)).absolutePath(),
                 QFileInfo(FOURVEO_BUILD_PLUGIN_DIR).absoluteFilePath());
        for (const char *format : {"4do", "obj"}) {
            QVERIFY(contains(formats->importers, format));
            QVERIFY(contains(formats->exporters, format));
            QVERIFY(registry.importer(format));
            QVERIFY(registry.exporter(format));
        }
        QCOMPARE(registry.importerForPath("/tmp/Scene.OBJ")->format().id, std::string("obj"));
        QCOMPARE(registry.exporterForPath("out/frame.0001.4do")->format().id, std::string("4do"));
        QVERIFY(!registry.importerForPath("picture.png"));

        // The shapes plugin is optional here; when it is built it must load cleanly too.
        if (const PluginInfo *shapes = findPlugin(registry, "shapes")) {
            QVERIFY(shapes->loaded);
            QVERIFY(!shapes->shapeGenerators.empty());
            for (const auto &id : shapes->shapeGenerators)
                QVERIFY(registry.shapeGenerator(id));
        }
        for (const auto &info : registry.plugins())
            qInfo("%s %s %s (API %d..%d): %zu generators, %zu importers, %zu exporters",
                  info.id.c_str(), info.version.c_str(), info.name.c_str(), info.compatApiVersion,
                  info.apiVersion, info.shapeGenerators.size(), info.importers.size(),
                  info.exporters.size());
    }

    void aLanguageInstallsEachPluginsOwnCatalogueForTheRegistrysLife() {
        // Without a language (fourveo-cli) nothing is installed: the plugins speak English.
        PluginRegistry english;
        english.loadFrom({FOURVEO_BUILD_PLUGIN_DIR});
        const PluginInfo *formats = findPlugin(english, "formats");
        QVERIFY(formats);
        QVERIFY(formats->translations.empty());
        const MeshImporter *importer = english.importer("4do");
        QCOMPARE(importer->format().name, std::string("4DO tetrahedral mesh"));
        {
            // "de_AT" has no catalogue of its own and falls back to "de".
            PluginRegistry german;
            german.setLanguage("de_AT");
            QCOMPARE(german.language(), std::string("de_AT"));
            german.loadFrom({FOURVEO_BUILD_PLUGIN_DIR});
            const PluginInfo *translated = findPlugin(german, "formats");
            QVERIFY(translated);
            QCOMPARE(
                translated->translations,
                std::vector<std::string>{":/fourveo/plugins/formats/translations/formats_de.qm"});
            // The plugin translates when asked, so its texts are German wherever they are read.
            QCOMPARE(german.importer("4do")->format().name, std::string("4DO-Tetraedernetz"));
            QCOMPARE(importer->format().name, std::string("4DO-Tetraedernetz"));
            if (const PluginInfo *shapes = findPlugin(german, "shapes")) {
                QCOMPARE(shapes->translations.size(), std::size_t(1));
                QCOMPARE(german.shapeGenerator("hypercube")->label(), std::string("Hyperwürfel"));
                QCOMPARE(german.shapeGenerator("hypercube")->parameters().front().label,
                         std::string("Größe"));
            }
        }
        // The catalogues went with the registry that installed them.
        QCOMPARE(importer->format().name, std::string("4DO tetrahedral mesh"));
        // A language no plugin has installs nothing.
        PluginRegistry french;
        french.setLanguage("fr");
        french.loadFrom({FOURVEO_BUILD_PLUGIN_DIR});
        for (const PluginInfo &info : french.plugins())
            QVERIFY(info.translations.empty());
    }

    void readerErrorsFromTheEngineComeThroughThePluginInTheRegistrysLanguage() {
        // libs/mesh's messages (the 4DO parser, the number checks, the file reads, the polytope
        // tetrahedraliser) and the 4OFF reader's, read through the importer interface.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const auto write = [&](const char *name, const char *text) {
            const std::string path = dir.filePath(name).toStdString();
            std::ofstream(path) << text;
            return path;
        };
        const std::string badNumber = write("bad.4do", "4DO 1\nv 0 0 0 0\nv 1 0 4x 0\n");
        const std::string badIndex = write("index.4do", "4DO 1\nv 0 0 0 0\nv 1 0 0 0\nt 0 1 2 3\n");
        const std::string missing = dir.filePath("absent.4do").toStdString();
        const std::string openCell =
            write("open.4off", "4OFF\n4 1 0 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                               "3 0 1 2\n4 0 0 0 0\n");
        // One tetrahedral cell alone: each of its faces belongs to one cell only.
        const std::string lonelyCell =
            write("lonely.4off", "4OFF\n4 4 6 1\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
                                 "3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n4 0 1 2 3\n");
        const auto readError = [](const PluginRegistry &registry, const char *format,
                                  const std::string &path) {
            MeshData data;
            std::string error;
            if (registry.importer(format)->read(path, {}, data, {}, &error))
                return std::string("(read without an error)");
            return error;
        };
        {
            PluginRegistry german;
            german.setLanguage("de");
            german.loadFrom({FOURVEO_BUILD_PLUGIN_DIR});
            // German after the untranslated "file:line: ", with the German word order.
            QCOMPARE(readError(german, "4do", badNumber),
                     badNumber + ":3: v-Koordinate '4x' ist keine Zahl");
            QCOMPARE(readError(german, "4do", badIndex),
                     badIndex + ":4: t verweist auf Eckpunkt 2, aber bisher sind erst 2 Eckpunkte "
                                "definiert");
            QCOMPARE(readError(german, "4do", missing)
                         .rfind(missing + ": kann nicht geöffnet werden: ", 0),
                     std::size_t(0));
            QCOMPARE(readError(german, "4off", lonelyCell),
                     lonelyCell +
                         ":7: Fläche 0 gehört nur zu einer Zelle (Zelle 0); in einem "
                         "geschlossenen Polytop teilen sich genau zwei Zellen jede Fläche");
            QCOMPARE(readError(german, "4off", openCell),
                     openCell + ":8: Zelle 0 wiederholt Fläche 0");
            // What is no regular file, and a NUL byte at its line, through every reader.
            for (const char *format : {"4do", "4off", "tesserxel", "obj"})
                QCOMPARE(readError(german, format, "/dev/zero"),
                         std::string("/dev/zero: ist keine reguläre Datei"));
            const std::string binary = write("binary.obj", "v 0 0 0\n\x01\x02");
            std::ofstream(binary, std::ios::app) << std::string(1, '\0');
            QCOMPARE(readError(german, "obj", binary),
                     binary + ":2: die Datei enthält ein NUL-Byte (keine Textdatei?)");
        }
        // Without a language (fourveo-cli) the same files give the English.
        PluginRegistry english;
        english.loadFrom({FOURVEO_BUILD_PLUGIN_DIR});
        QCOMPARE(readError(english, "4do", badNumber),
                 badNumber + ":3: v coordinate '4x' is not a number");
        QCOMPARE(readError(english, "4do", badIndex),
                 badIndex + ":4: t refers to vertex 2 but only 2 vertices are defined so far");
        QCOMPARE(readError(english, "4off", lonelyCell),
                 lonelyCell + ":7: face 0 belongs to one cell only (cell 0); in a closed polytope "
                              "every face is shared by exactly two cells");
        QCOMPARE(readError(english, "4off", openCell), openCell + ":8: cell 0 repeats face 0");
        QCOMPARE(readError(english, "4do", missing),
                 missing + ": cannot open: No such file or directory");
    }

    void goodFixtureLoadsAndItsGeneratorRuns() {
        PluginRegistry registry;
        registry.loadFrom({fixtureDir("good")});
        // README.txt next to it is not named like a library and is not even looked at.
        QCOMPARE(registry.plugins().size(), std::size_t(1));
        const PluginInfo &info = registry.plugins().front();
        QVERIFY2(info.loaded, info.error.c_str());
        QCOMPARE(info.id, std::string("fixture.good"));
        QCOMPARE(info.name, std::string("Fixture good"));
        QCOMPARE(info.version, std::string("1.0.0"));
        QCOMPARE(info.description, std::string("Registry test fixture"));
        QCOMPARE(info.shapeGenerators, std::vector<std::string>{"fixture-simplex"});

        const ShapeGenerator *generator = registry.shapeGenerator("fixture-simplex");
        QVERIFY(generator);
        ResolvedParameters parameters;
        std::string error;
        QVERIFY(resolveParameters(generator->parameters(), {{"size", "2"}}, parameters, &error));
        TetMesh4 mesh;
        QVERIFY(generator->generate(parameters, mesh, &error));
        QCOMPARE(mesh.tetCount(), std::size_t(5));
        double volume = 0;
        for (std::size_t t = 0; t < mesh.tetCount(); ++t)
            volume += mesh.signedVolumeTerm(t);
        QCOMPARE(volume, 16.0 / 24.0); // corner simplex of edge 2: 2⁴/4!
    }

    void brokenPluginsAreRefusedEachWithItsReason_data() {
        QTest::addColumn<QString>("fixture");
        QTest::addColumn<QString>("reason");
        QTest::newRow("too old") << "too_old"
                                 << "is too old: it was built for plugin API";
        QTest::newRow("too new") << "too_new"
                                 << "is too new: it needs plugin API";
        QTest::newRow("missing id") << "missing_id"
                                    << "metadata has no \"id\"";
        QTest::newRow("wrong types")
            << "wrong_types"
            << "\"apiVersion\" must be a non-negative integer, not a string";
        QTest::newRow("not an object") << "not_object"
                                       << "plugin metadata is an array";
        QTest::newRow("wrong iid") << "wrong_iid"
                                   << "interface id 'org.example.Other/1'";
        QTest::newRow("no interface")
            << "no_interface"
            << "(NoInterfacePlugin) does not implement fourveo::sdk::Plugin";
        QTest::newRow("load fails") << "load_fails"
                                    << "cannot load the library";
        QTest::newRow("text named like a library") << "not_a_library"
                                                   << "not a Qt plugin";
        QTest::newRow("library without metadata") << "not_qt_plugin"
                                                  << "not a Qt plugin";
    }
    void brokenPluginsAreRefusedEachWithItsReason() {
        QFETCH(QString, fixture);
        QFETCH(QString, reason);
        PluginRegistry registry;
        registry.loadFrom({fixtureDir(qPrintable(fixture))});
        QCOMPARE(registry.plugins().size(), std::size_t(1));
        const PluginInfo &info = registry.plugins().front();
        QVERIFY(!info.loaded);
        QVERIFY2(QString::fromStdString(info.error).contains(reason), info.error.c_str());
        QVERIFY(registry.shapeGenerators().empty());
        QCOMPARE(registry.errors().size(), std::size_t(1));
        QCOMPARE(registry.errors().front(), info.path + ": " + info.error);
        QVERIFY(QFileInfo(QString::fromStdString(info.path)).absolutePath().endsWith(fixture));
        qInfo("%s", registry.errors().front().c_str());
    }

    void everyBrokenFixtureGetsADifferentMessage() {
        PluginRegistry registry;
        std::vector<std::string> folders;
        for (const char *name :
             {"too_old", "too_new", "missing_id", "wrong_types", "not_object", "wrong_iid",
              "no_interface", "load_fails", "not_a_library", "not_qt_plugin"})
            folders.push_back(fixtureDir(name));
        registry.loadFrom(folders);
        QCOMPARE(registry.errors().size(), folders.size());
        std::set<std::string> reasons;
        for (const auto &info : registry.plugins())
            reasons.insert(info.error);
        QCOMPARE(reasons.size(), folders.size());
    }

    void undefinedSymbolIsNamedInTheLoadError() {
        PluginRegistry registry;
        registry.loadFrom({fixtureDir("load_fails")});
        QVERIFY2(QString::fromStdString(registry.errors().front())
                     .contains("fourveo_fixture_symbol_that_nobody_defines"),
                 registry.errors().front().c_str());
    }

    void duplicatePluginIdIsRefused() {
        PluginRegistry registry;
        registry.loadFrom({fixtureDir("good"), fixtureDir("duplicate_id")});
        QCOMPARE(registry.plugins().size(), std::size_t(2));
        QVERIFY(registry.plugins()[0].loaded);
        const PluginInfo &second = registry.plugins()[1];
        QVERIFY(!second.loaded);
        QCOMPARE(second.error, "a plugin with id 'fixture.good' is already loaded from " +
                                   registry.plugins()[0].path);
        QVERIFY(!registry.shapeGenerator("fixture-other")); // nothing of it was registered
    }

    void duplicateGeneratorIdIsRefused() {
        PluginRegistry registry;
        registry.loadFrom({fixtureDir("good"), fixtureDir("duplicate_generator")});
        QCOMPARE(registry.plugins().size(), std::size_t(2));
        const PluginInfo &second = registry.plugins()[1];
        QVERIFY(!second.loaded);
        QVERIFY2(QString::fromStdString(second.error)
                     .contains("shape generator 'fixture-simplex' is already provided by plugin "
                               "'fixture.good'"),
                 second.error.c_str());
        QCOMPARE(registry.shapeGenerators().size(), std::size_t(1));
    }

    void disabledPluginIsListedWithItsMetadataButNotLoaded() {
        PluginRegistry registry;
        registry.setDisabledPlugins({"fixture.good"});
        registry.loadFrom({fixtureDir("good")});
        QCOMPARE(registry.plugins().size(), std::size_t(1));
        const PluginInfo &info = registry.plugins().front();
        QVERIFY(!info.enabled);
        QVERIFY(!info.loaded);
        QVERIFY2(info.error.empty(), info.error.c_str());
        QCOMPARE(info.id, std::string("fixture.good"));
        QCOMPARE(info.name, std::string("Fixture good"));
        QCOMPARE(info.version, std::string("1.0.0"));
        QCOMPARE(info.apiVersion, kApiVersion);
        QVERIFY(info.shapeGenerators.empty()); // only a loaded plugin says what it provides
        QVERIFY(!registry.shapeGenerator("fixture-simplex"));
        QVERIFY(registry.errors().empty());
    }

    void disabledPluginsLibraryIsNeverLoaded() {
        // Loading this one fails on an undefined symbol; disabled, nothing tries to.
        PluginRegistry registry;
        registry.setDisabledPlugins({"fixture.load_fails"});
        registry.loadFrom({fixtureDir("load_fails")});
        QCOMPARE(registry.plugins().size(), std::size_t(1));
        QVERIFY(!registry.plugins().front().enabled);
        QVERIFY(registry.plugins().front().error.empty());
        QVERIFY(registry.errors().empty());
    }

    void disablingAPluginFreesItsGeneratorIdForAnother() {
        // duplicate_generator is refused next to good (duplicateGeneratorIdIsRefused); with good
        // disabled, nothing of good was registered and it loads.
        PluginRegistry registry;
        registry.setDisabledPlugins({"fixture.good"});
        registry.loadFrom({fixtureDir("good"), fixtureDir("duplicate_generator")});
        QCOMPARE(registry.plugins().size(), std::size_t(2));
        QVERIFY(!registry.plugins()[0].enabled);
        const PluginInfo &second = registry.plugins()[1];
        QVERIFY2(second.loaded, second.error.c_str());
        QVERIFY(second.enabled);
        QCOMPARE(second.shapeGenerators, std::vector<std::string>{"fixture-simplex"});
        QVERIFY(registry.shapeGenerator("fixture-simplex"));
        QVERIFY(registry.errors().empty());
    }

    void disabledButIncompatiblePluginIsStillRefusedWithItsReason() {
        PluginRegistry registry;
        registry.setDisabledPlugins({"fixture.too_old", "fixture.not_in_any_folder"});
        registry.loadFrom({fixtureDir("too_old")});
        QCOMPARE(registry.plugins().size(), std::size_t(1));
        const PluginInfo &info = registry.plugins().front();
        QVERIFY(!info.loaded);
        QVERIFY2(QString::fromStdString(info.error).contains("is too old"), info.error.c_str());
        QCOMPARE(registry.errors().size(), std::size_t(1));
        QCOMPARE(registry.disabledPlugins().size(), std::size_t(2));
    }

    void aFolderListedTwiceIsScannedOnce() {
        PluginRegistry registry;
        registry.loadFrom({fixtureDir("good"), fixtureDir("good") + "/../good"});
        QCOMPARE(registry.plugins().size(), std::size_t(1));
        QVERIFY(registry.errors().empty());
    }

    void missingFoldersAreSkippedSilently() {
        PluginRegistry registry;
        registry.loadFrom({"/nonexistent/fourveo/plugins", ""});
        QVERIFY(registry.plugins().empty());
        QVERIFY(registry.errors().empty());
    }

    void twoRegistriesCanLoadTheSamePlugin() {
        PluginRegistry first;
        PluginRegistry second;
        first.loadFrom({fixtureDir("good")});
        second.loadFrom({fixtureDir("good")});
        QVERIFY(first.shapeGenerator("fixture-simplex"));
        QVERIFY(second.shapeGenerator("fixture-simplex"));
        QVERIFY(first.shapeGenerator("fixture-simplex") !=
                second.shapeGenerator("fixture-simplex"));
    }

    void pluginPathVariableComesFirst() {
        const QByteArray saved = qgetenv("FOURVEO_PLUGIN_PATH");
        qputenv("FOURVEO_PLUGIN_PATH",
                QByteArray::fromStdString(fixtureDir("good") + "::/nonexistent/plugins"));
        const std::vector<std::string> paths = PluginRegistry::defaultSearchPaths();
        PluginRegistry registry;
        registry.loadDefault();
        qputenv("FOURVEO_PLUGIN_PATH", saved);

        QVERIFY(paths.size() >= 3);
        QCOMPARE(paths[0], fixtureDir("good"));
        QCOMPARE(paths[1], std::string("/nonexistent/plugins"));
        QCOMPARE(paths[2], std::string(FOURVEO_BUILD_PLUGIN_DIR));
        const PluginInfo *good = findPlugin(registry, "fixture.good");
        QVERIFY(good && good->loaded);
        QVERIFY(findPlugin(registry, "formats")); // the build folder follows
    }

    void installedFolderIsNextToTheExecutable() {
        // In the build tree <bin>/../lib/fourveo/plugins is the build folder, listed once.
        const std::vector<std::string> paths = PluginRegistry::defaultSearchPaths();
        const QString expected =
            QDir::cleanPath(QCoreApplication::applicationDirPath() + "/../" FOURVEO_PLUGIN_SUBDIR);
        QCOMPARE(QString::fromStdString(paths.back()), expected);
        QCOMPARE(std::count(paths.begin(), paths.end(), paths.back()), std::ptrdiff_t(1));
    }

    void builtInProvidersAreLookedUpByExtension() {
        PluginRegistry registry;
        std::string error;
        QVERIFY(registry.addImporter(
            std::make_unique<FakeImporter>("gz", std::vector<std::string>{"gz"}), &error));
        QVERIFY(registry.addImporter(
            std::make_unique<FakeImporter>("4do-gz", std::vector<std::string>{"4do.gz"}), &error));
        QCOMPARE(registry.importerForPath("/a/b/Mesh.4DO.GZ")->format().id, std::string("4do-gz"));
        QCOMPARE(registry.importerForPath("x.gz")->format().id, std::string("gz"));
        QVERIFY(!registry.importerForPath("gz")); // a bare name is not an extension
        QVERIFY(!registry.importerForPath("/dir.gz/file"));

        QVERIFY(!registry.addImporter(
            std::make_unique<FakeImporter>("gz", std::vector<std::string>{"z"}), &error));
        QCOMPARE(error, std::string("importer 'gz' is already provided by the program itself"));
        QVERIFY(!registry.addImporter(
            std::make_unique<FakeImporter>("", std::vector<std::string>{"z"}), &error));
        QCOMPARE(registry.importers().size(), std::size_t(2));
    }
};

QTEST_GUILESS_MAIN(TestSdkRegistry)
#include "test_sdk_registry.moc"
