#pragma once
// Shared by the export, scene and Blender tests: running fourveo-cli and reading what it wrote.
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace fourveo::cli::test {

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};

/// Runs fourveo-cli (in `environment`, by default the test's). A run that does not start,
/// crashes or outlives `timeoutMs` (it is then killed) has exit code -1 and says so in `err`, so
/// no check can take it for a success.
inline Run cli(const QStringList &args, int timeoutMs = 120000,
               const QProcessEnvironment &environment = QProcessEnvironment::systemEnvironment()) {
    QProcess p;
    p.setProcessEnvironment(environment);
    p.start(QStringLiteral(FOURVEO_CLI_PATH), args);
    const bool finished = p.waitForFinished(timeoutMs);
    if (!finished) {
        p.kill();
        p.waitForFinished(5000);
    }
    Run run{finished && p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
    if (!finished)
        run.err += QStringLiteral("\n[cli_test_util: fourveo-cli %1 did not finish in %2 ms: %3]")
                       .arg(args.join(QLatin1Char(' ')))
                       .arg(timeoutMs)
                       .arg(p.errorString());
    return run;
}

inline QByteArray readAll(const QString &path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline void writeText(const QString &path, const QByteArray &text) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(text) != text.size())
        qFatal("cannot write %s", qPrintable(path));
}

/// One `o` group of an OBJ file: its material, its vertices (1-based indices are global in OBJ,
/// so faces here are made local to the group) and triangles.
struct ObjGroup {
    std::string name;
    std::string material;
    std::vector<std::array<double, 3>> v;
    std::vector<std::array<long, 3>> f; ///< 0-based, local to the group
    std::size_t lines = 0;
};

struct ObjFile {
    std::vector<std::string> comments;
    std::vector<std::string> mtllib;
    std::vector<ObjGroup> groups;
    std::size_t vertices = 0; ///< all v lines
    bool ok = true;           ///< false when a face refers outside its own group's vertices
};

ObjFile readObjFile(const QString &path);

/// Signed volume by the divergence theorem (positive when outward).
double signedVolume(const ObjGroup &g);
/// Every directed edge once, its reverse once: closed and consistently oriented.
bool watertight(const ObjGroup &g);

/// The files in a folder, by name.
inline QStringList filesIn(const QString &dir) {
    return QDir(dir).entryList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
}

} // namespace fourveo::cli::test
