// The child process the kill -9 tests kill: it opens a scene and saves or autosaves it through
// DocumentSession, exactly as the studio's File > Save and its autosave timer do, and says on
// standard output when the write it is to be killed in starts ("writing") and ends ("written").
//
//   save_kill_child save SCENE RECOVERY      edit, autosave (the recovery), then Save
//   save_kill_child autosave SCENE RECOVERY  edit, autosave, edit, then the autosave to kill
//
// After "written" it waits on standard input, so the kill may also land after the write.
#include "../document/document_test_util.h"
#include "save_kill_edits.h"

#include <fourveo/session/document_session.h>

#include <QCoreApplication>
#include <QString>

#include <cstdio>
#include <cstring>

using namespace fourveo;

namespace {

int failed(const char *what, const QString &error) {
    std::fprintf(stderr, "save_kill_child: %s: %s\n", what, qPrintable(error));
    return 1;
}

void say(const char *line) {
    std::fputs(line, stdout);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char **argv) {
    QCoreApplication app(argc, argv);
    if (argc != 4 || (std::strcmp(argv[1], "save") != 0 && std::strcmp(argv[1], "autosave") != 0))
        return failed("usage", "save|autosave SCENE RECOVERY");
    const bool save = std::strcmp(argv[1], "save") == 0;
    doc::Scene scene;
    scene.setShapeSource(&doc::test::shapeSource());
    session::DocumentSession session(scene, nullptr, QString::fromLocal8Bit(argv[3]));
    QString error;
    if (!session.open(QString::fromLocal8Bit(argv[2]), &error))
        return failed("open", error);
    if (!session::test::editStep(scene, 1) || !session.autosaveNow(&error))
        return failed("first autosave", error);
    if (!save && !session::test::editStep(scene, 2))
        return failed("second edit", {});
    say("writing\n");
    if (!(save ? session.save(&error) : session.autosaveNow(&error)))
        return failed("write", error);
    say("written\n");
    // Killed here at the latest; a test that lets it run closes standard input.
    char buffer[16];
    while (std::fread(buffer, 1, sizeof buffer, stdin) > 0) {
    }
    return 0;
}
