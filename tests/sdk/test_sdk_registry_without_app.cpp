// The registry in a program that never creates a QCoreApplication (QTEST_APPLESS_MAIN): plugins
// still load, and the installed folder is found through /proc/self/exe.
#include <fourveo/sdk/plugin_registry.h>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QtTest>

using namespace fourveo::sdk;

class TestSdkRegistryWithoutApp : public QObject {
    Q_OBJECT
private slots:
    void thereIsNoApplicationObject() { QVERIFY(!QCoreApplication::instance()); }

    void pluginsLoadWithoutAnApplication() {
        PluginRegistry registry;
        registry.loadFrom({FIXTURE_PLUGIN_DIR "/good", FIXTURE_PLUGIN_DIR "/load_fails"});
        QCOMPARE(registry.plugins().size(), std::size_t(2));
        QVERIFY(registry.plugins()[0].loaded);
        QVERIFY(registry.shapeGenerator("fixture-simplex"));
        QVERIFY(!registry.plugins()[1].loaded);
    }

    void installedFolderComesFromTheExecutablePath() {
        const QString exeDir = QFileInfo(QStringLiteral("/proc/self/exe")).canonicalPath();
        QVERIFY(!exeDir.isEmpty());
        const std::vector<std::string> paths = PluginRegistry::defaultSearchPaths();
        QCOMPARE(QString::fromStdString(paths.back()),
                 QDir::cleanPath(exeDir + "/../" FOURVEO_PLUGIN_SUBDIR));
    }
};

QTEST_APPLESS_MAIN(TestSdkRegistryWithoutApp)
#include "test_sdk_registry_without_app.moc"
