// Blender reads exported sequences: ten frames of passing-through and six of the skinned
// hyper-tentacle, imported with Blender's own OBJ importers in background mode, object by object:
// counts, bounds (forward −Z, up Y), manifold meshes, materials and their colours. Skipped when
// `blender` is not on PATH (ctest -L blender).
#include "cli_test_util.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

using namespace fourveo::cli::test;

class BlenderTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_blender;
    QJsonArray m_files;

    QString path(const QString &name) const { return m_dir.filePath(name); }

    /// Blender with the check script on a manifest for `importer` ("new" or "legacy").
    Run runBlender(const QString &importer) {
        QJsonObject manifest{{"importer", importer}, {"files", m_files}};
        const QString manifestPath = path("manifest-" + importer + ".json");
        writeText(manifestPath, QJsonDocument(manifest).toJson());
        QProcess p;
        p.start(m_blender, {"-b", "--factory-startup", "--python-exit-code", "1", "--python",
                            QStringLiteral(FOURVEO_SOURCE_DIR "/tests/cli/blender_import_check.py"),
                            "--", manifestPath});
        p.waitForFinished(300000);
        return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
                QString::fromUtf8(p.readAllStandardOutput()),
                QString::fromUtf8(p.readAllStandardError())};
    }

    /// Exports `frames` of `scene` to seq/`prefix`.####.obj and adds each frame's objects (counts,
    /// bounds, material, Kd) to the manifest; returns each frame's objects.
    std::vector<QJsonObject> addSequence(const QString &scene, const QString &prefix, int first,
                                         int last, int step) {
        std::vector<QJsonObject> frames;
        const Run r =
            cli({"export", QStringLiteral(FOURVEO_SOURCE_DIR "/resources/scenes/") + scene, "-o",
                 path("seq/" + prefix + ".####.obj"), "--frames",
                 QString("%1-%2x%3").arg(first).arg(last).arg(step)});
        if (r.exitCode != 0) {
            qWarning("%s", qPrintable(r.err));
            return frames;
        }
        // Kd per material, from the shared library.
        std::map<std::string, QJsonArray> kd;
        std::string material;
        for (const QByteArray &line : readAll(path("seq/" + prefix + ".mtl")).split('\n')) {
            const QList<QByteArray> words = line.split(' ');
            if (words.size() == 2 && words[0] == "newmtl")
                material = words[1].toStdString();
            else if (words.size() == 4 && words[0] == "Kd")
                kd[material] =
                    QJsonArray{words[1].toDouble(), words[2].toDouble(), words[3].toDouble()};
        }
        for (int frame = first; frame <= last; frame += step) {
            const QString file =
                path("seq/%1.%2.obj").arg(prefix).arg(frame, 4, 10, QLatin1Char('0'));
            const ObjFile obj = readObjFile(file);
            if (!obj.ok)
                return {};
            QJsonObject objects;
            for (const ObjGroup &g : obj.groups) {
                std::array<double, 3> lo = g.v.at(0), hi = g.v.at(0);
                for (const auto &v : g.v)
                    for (int a = 0; a < 3; ++a) {
                        lo[a] = std::min(lo[a], v[a]);
                        hi[a] = std::max(hi[a], v[a]);
                    }
                objects[QString::fromStdString(g.name)] =
                    QJsonObject{{"vertices", qint64(g.v.size())},
                                {"faces", qint64(g.f.size())},
                                {"min", QJsonArray{lo[0], lo[1], lo[2]}},
                                {"max", QJsonArray{hi[0], hi[1], hi[2]}},
                                {"material", QString::fromStdString(g.material)},
                                {"kd", kd.count(g.material) ? kd.at(g.material) : QJsonArray{}}};
            }
            m_files.append(QJsonObject{{"file", file}, {"objects", objects}});
            frames.push_back(objects);
        }
        return frames;
    }

private slots:
    void initTestCase() {
        m_blender = QStandardPaths::findExecutable("blender");
        if (m_blender.isEmpty())
            QSKIP("blender is not on PATH");
        QVERIFY(m_dir.isValid());
        // Frames 55-64: the hypercube is inside the 3D world, the hypersphere crosses it, the
        // ground is there throughout.
        const std::vector<QJsonObject> passing =
            addSequence("passing-through.fourveo", "pt", 55, 64, 1);
        QCOMPARE(passing.size(), std::size_t(10));
        for (const QJsonObject &objects : passing)
            QCOMPARE(objects.size(), 3);
        // The skinned tentacle, every 30th frame of its swing: one object a frame, whose
        // cross-section moves and changes shape as the chain bends through w.
        const std::vector<QJsonObject> tentacle =
            addSequence("hyper-tentacle.fourveo", "tentacle", 1, 151, 30);
        QCOMPARE(tentacle.size(), std::size_t(6));
        std::set<qint64> vertexCounts;
        std::set<double> tipHeights;
        for (const QJsonObject &objects : tentacle) {
            QCOMPARE(objects.size(), 1);
            const QJsonObject t = objects.begin().value().toObject();
            QVERIFY(!t["kd"].toArray().isEmpty());
            vertexCounts.insert(t["vertices"].toInteger());
            tipHeights.insert(t["max"].toArray()[1].toDouble());
        }
        QVERIFY2(vertexCounts.size() > 1, "the skinned cross-section never changes shape");
        QVERIFY2(tipHeights.size() > 1, "the skinned cross-section never moves");
    }

    void blendersObjImporterReadsEveryFrameAsExported() {
        const Run r = runBlender("new");
        QVERIFY2(r.exitCode == 0, qPrintable(r.out.right(2000) + r.err.right(2000)));
        QVERIFY2(r.out.contains("FOURVEO-BLENDER-OK 16 files, 36 objects"), qPrintable(r.out));
    }

    void theLegacyImporterReadsThemToo() {
        const Run r = runBlender("legacy");
        QVERIFY2(r.exitCode == 0, qPrintable(r.out.right(2000) + r.err.right(2000)));
        QVERIFY2(r.out.contains("FOURVEO-BLENDER-OK 16 files, 36 objects"), qPrintable(r.out));
    }
};

QTEST_GUILESS_MAIN(BlenderTest)
#include "blender_test.moc"
