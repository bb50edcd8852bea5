// fourveo-viewer [scene.fourveo]: two 4D viewports on one scene (issue 4).
//   --screenshot PATH   render once, save the window as an image, and quit
//   --measure-playback N  play N frames (each rendered and read back), print the fps, and quit
//   --size WxH          window size (default 1280x720)
//   --select NAME       select the node called NAME;  --tool select|translate|rotate|scale
#include "viewer_window.h"

#include <fourveo/build_info.h>

#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/registry_shape_source.h>
#include <fourveo/viewport/process_environment.h>
#include <fourveo/viewport/viewport.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>
#include <QUndoStack>

#include <cstdio>
#include <iostream>

using namespace fourveo;

int main(int argc, char **argv) {
    viewport::prepareProcessEnvironment(argc, argv);
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("fourveo-viewer"));
    QApplication::setApplicationVersion(QString::fromUtf8(buildVersionLine()));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Fourveo 4D viewer"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("scene"), QStringLiteral("a .fourveo scene"));
    QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                  QStringLiteral("save the window to PATH and quit"),
                                  QStringLiteral("PATH"));
    QCommandLineOption measure(QStringLiteral("measure-playback"),
                               QStringLiteral("play N frames, print the fps and quit"),
                               QStringLiteral("N"));
    QCommandLineOption frame(QStringLiteral("frame"), QStringLiteral("start at frame F"),
                             QStringLiteral("F"));
    QCommandLineOption size(QStringLiteral("size"), QStringLiteral("window size WxH"),
                            QStringLiteral("WxH"), QStringLiteral("1280x720"));
    QCommandLineOption select(QStringLiteral("select"), QStringLiteral("select node NAME"),
                              QStringLiteral("NAME"));
    QCommandLineOption tool(QStringLiteral("tool"),
                            QStringLiteral("select, translate, rotate or scale"),
                            QStringLiteral("TOOL"));
    parser.addOptions({screenshot, measure, frame, size, select, tool});
    parser.process(app);

    sdk::PluginRegistry registry;
    registry.loadDefault();
    session::RegistryShapeSource source(registry);
    doc::Scene scene;
    scene.setShapeSource(&source);
    const QStringList args = parser.positionalArguments();
    if (!args.isEmpty()) {
        std::string error;
        std::vector<std::string> warnings;
        if (!doc::loadScene(scene, args.front().toStdString(), &error, &warnings)) {
            std::cerr << "fourveo-viewer: " << error << "\n";
            return 1;
        }
        for (const auto &w : warnings)
            std::cerr << "WARNING: " << w << "\n";
    } else if (registry.shapeGenerator("hypercube")) {
        // Something to look at: one tesseract (not an undo step of the user's).
        scene.push(new doc::AddNodeCommand(scene, doc::NodeType::Shape4, "hypercube", doc::kNoNode,
                                           doc::ShapeSpec{"hypercube", {}}));
        scene.undoStack()->clear();
    }
    if (parser.isSet(frame))
        scene.setCurrentFrame(parser.value(frame).toDouble());

    doc::SelectionModel selection(scene);
    viewer::ViewerWindow window(scene, selection);
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    if (wh.size() == 2)
        window.resize(wh[0].toInt(), wh[1].toInt());
    window.show();
    for (int i = 0; i < 2; ++i)
        window.viewport(i)->frameAll();
    if (parser.isSet(select)) {
        for (const doc::Node *node : scene.nodes())
            if (node->name() == parser.value(select).toStdString())
                selection.setSelection({node->id()});
        if (selection.selected().empty()) {
            std::cerr << "fourveo-viewer: --select: no node '" << parser.value(select).toStdString()
                      << "'\n";
            return 1;
        }
    }
    if (parser.isSet(tool)) {
        const QString name = parser.value(tool);
        const viz::Tool t = name == QLatin1String("translate") ? viz::Tool::Translate
                            : name == QLatin1String("rotate")  ? viz::Tool::Rotate
                            : name == QLatin1String("scale")   ? viz::Tool::Scale
                                                               : viz::Tool::Select;
        for (int i = 0; i < 2; ++i)
            window.viewport(i)->setTool(t);
    }

    if (parser.isSet(screenshot) || parser.isSet(measure)) {
        int code = 0;
        QTimer::singleShot(500, &window, [&] {
            if (parser.isSet(measure)) {
                const int n = parser.value(measure).toInt();
                window.measurePlayback(2); // warm-up: first uploads, shader compiles
                const double fps = window.measurePlayback(n);
                const double syncFps = window.measurePlayback(n, false);
                double advanced = 0, cpuMs = 0;
                int skipped = 0;
                const double drawn = window.measureRealtime(n / scene.timeSettings().fps, &advanced,
                                                            &cpuMs, &skipped);
                std::printf("real-time playback at %.0f fps for %.1f s: %.1f scene frames shown "
                            "per second (%d skipped), %.1f frames drawn per second per "
                            "viewport, %.1f ms of CPU (all threads) per frame shown\n",
                            scene.timeSettings().fps, n / scene.timeSettings().fps, advanced,
                            skipped, drawn, cpuMs);
                std::printf(
                    "playback: %d frames at %dx%d, two viewports: %.1f fps rendered (each "
                    "frame waited for); %.1f fps for the CPU side alone (evaluate, geometry, "
                    "buffers)\n",
                    n, window.width(), window.height(), fps, syncFps);
            }
            if (parser.isSet(screenshot)) {
                const QImage image = window.screenshot();
                if (image.isNull() || !image.save(parser.value(screenshot))) {
                    std::cerr << "fourveo-viewer: could not save the screenshot\n";
                    code = 1;
                }
            }
            QApplication::exit(code);
        });
    }
    return app.exec();
}
