// fourveo [scene.fourveo]: the studio. Without a file it opens the demo scene
// (passing-through.fourveo) as an untitled scene, so a newcomer sees an animation at once and
// Save asks where to put it. After a crash it offers the autosave first.
#include "main_window.h"
#include "translations.h"

#include <fourveo/build_info.h>

#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/document_session.h>
#include <fourveo/session/registry_shape_source.h>
#include <fourveo/ui/plugin_manager_dialog.h>
#include <fourveo/ui/preferences.h>
#include <fourveo/viewport/process_environment.h>
#include <fourveo/viewport/viewport.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <QTimer>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <unistd.h>

using namespace fourveo;

namespace {

/// Seconds since the kernel started this process (/proc/self/stat, field 22, in clock ticks).
double secondsSinceLaunch() {
    std::ifstream stat("/proc/self/stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    // Fields after the command name, which is in parentheses and may hold spaces.
    std::istringstream fields(text.substr(text.rfind(')') + 2));
    std::string field;
    for (int i = 3; i < 22; ++i)
        fields >> field;
    unsigned long long startTicks = 0;
    fields >> startTicks;
    timespec now{};
    clock_gettime(CLOCK_BOOTTIME, &now);
    return double(now.tv_sec) + now.tv_nsec / 1e9 -
           double(startTicks) / double(sysconf(_SC_CLK_TCK));
}

/// The bundled demo: installed next to the program (<prefix>/share/fourveo/scenes), else the
/// source tree's copy (a build that was not installed).
QString demoScene() {
    const QString installed = QDir(QCoreApplication::applicationDirPath())
                                  .filePath(QStringLiteral("../share/fourveo/scenes/"
                                                           "passing-through.fourveo"));
    if (QFileInfo::exists(installed))
        return installed;
    return QStringLiteral(FOURVEO_SOURCE_SCENES "/passing-through.fourveo");
}

} // namespace

int main(int argc, char **argv) {
    viewport::prepareProcessEnvironment(argc, argv);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Fourveo"));
    QApplication::setApplicationName(QStringLiteral("fourveo"));
    QApplication::setApplicationVersion(QString::fromUtf8(buildVersionLine()));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Fourveo 4D animation studio"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("scene"), QStringLiteral("a .fourveo scene"));
    QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                  QStringLiteral("save the window to PATH once drawn, and quit"),
                                  QStringLiteral("PATH"));
    QCommandLineOption size(QStringLiteral("size"), QStringLiteral("window size WxH"),
                            QStringLiteral("WxH"), QStringLiteral("1440x900"));
    QCommandLineOption measureStartup(
        QStringLiteral("measure-startup"),
        QStringLiteral("print the time from launch to the first frame drawn, and quit"));
    QCommandLineOption frame(QStringLiteral("frame"), QStringLiteral("go to frame F"),
                             QStringLiteral("F"));
    QCommandLineOption select(QStringLiteral("select"), QStringLiteral("select the node NAME"),
                              QStringLiteral("NAME"));
    parser.addOptions({screenshot, size, measureStartup, frame, select});
    parser.process(app);

    QSettings settings;
    const ui::Preferences preferences = ui::loadPreferences(settings);
    const QString language = studio::languageFor(preferences.language);
    const bool translated = studio::installTranslations(app, language);

    sdk::PluginRegistry registry;
    // The plugins' texts (shape names, parameter labels, importers' messages) from their own
    // catalogues, in the language the studio speaks.
    if (translated)
        registry.setLanguage(language.toStdString());
    // Windows > Plug-in Manager's choice: listed, not loaded.
    registry.setDisabledPlugins(ui::disabledPluginIds(settings));
    registry.loadDefault();
    for (const auto &error : registry.errors())
        std::cerr << "WARNING: " << error << "\n";
    session::RegistryShapeSource source(registry);
    doc::Scene scene;
    scene.setShapeSource(&source);
    doc::SelectionModel selection(scene);
    const QString recovery =
        QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) +
        QStringLiteral("/recovery");
    session::DocumentSession session(scene, &settings, recovery);
    studio::MainWindow window(scene, selection, session, registry, settings);
    window.applyPreferences(preferences);
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    window.resize(wh.value(0).toInt() > 0 ? wh.value(0).toInt() : 1440,
                  wh.value(1).toInt() > 0 ? wh.value(1).toInt() : 900);
    window.show();

    if (!window.offerRecovery(recovery)) {
        const QStringList args = parser.positionalArguments();
        if (!args.isEmpty()) {
            window.openFile(args.front());
        } else {
            // The demo opens untitled: Save asks where, the bundled file stays as it is.
            std::string error;
            if (!doc::loadScene(scene, demoScene().toStdString(), &error))
                std::cerr << "fourveo: " << error << "\n";
        }
    }
    if (parser.isSet(frame))
        scene.setCurrentFrame(parser.value(frame).toDouble());
    if (parser.isSet(select)) {
        for (const doc::Node *node : scene.nodes())
            if (QString::fromStdString(node->name()) == parser.value(select))
                selection.setSelection({node->id()});
        if (selection.selected().empty())
            std::cerr << "fourveo: --select: no node '" << parser.value(select).toStdString()
                      << "'\n";
    }
    // The scene's saved views, or everything framed at the frame asked for.
    window.restoreViews();
    // The user's userSetup.py, once the window is up (it loads Python; without one, Python
    // loads only when the Script Editor first runs something).
    QTimer::singleShot(0, &window, [&window] { window.runStartupScript(); });
    if (parser.isSet(measureStartup)) {
        // Both viewports report their first frame read back from GL; the clock started when
        // the kernel started the process, so loading the libraries counts too.
        auto drawn = std::make_shared<int>(0);
        for (int i = 0; i < 2; ++i) {
            QObject::connect(window.viewport(i), &viewport::Viewport::rendered, &app, [drawn] {
                if (++*drawn == 2) {
                    std::printf("start-up: %.3f s from launch to the first frame of both "
                                "viewports drawn\n",
                                secondsSinceLaunch());
                    QCoreApplication::exit(0);
                }
            });
            window.viewport(i)->syncNow(); // the demo's geometry is in the frame waited for
            window.viewport(i)->requestRenderedSignal();
        }
    }
    if (parser.isSet(screenshot)) {
        int code = 0;
        QTimer::singleShot(500, &window, [&] {
            const QImage image = window.screenshot();
            if (image.isNull() || !image.save(parser.value(screenshot))) {
                std::cerr << "fourveo: cannot write " << parser.value(screenshot).toStdString()
                          << "\n";
                code = 1;
            }
            app.exit(code);
        });
    }
    return app.exec();
}
