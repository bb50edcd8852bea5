// File > Export: the dialog writes the frames a user asks for in the background, as an OBJ
// sequence or one .usda, reports progress, can be cancelled without leaving partial files, and
// refuses bad fields.
#include "ui_test_util.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/ui/export_dialog.h>

#include <QComboBox>
#include <QDir>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

using namespace fourveo;

namespace {

QStringList filesIn(const QString &folder, const QString &filter) {
    return QDir(folder).entryList({filter}, QDir::Files, QDir::Name);
}

QString readAll(const QString &path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

/// The time codes of `attribute`'s samples in a .usda ("point3f[] points"), in file order.
QList<int> sampleTimes(const QString &usda, const QString &attribute) {
    QList<int> times;
    const qsizetype start = usda.indexOf(attribute + ".timeSamples = {");
    if (start < 0)
        return times;
    const qsizetype end = usda.indexOf(QLatin1Char('}'), start);
    const QStringList lines = usda.mid(start, end - start).split(QLatin1Char('\n'));
    static const QRegularExpression sample(QStringLiteral("^\\s*(-?\\d+): \\["));
    for (const QString &line : lines)
        if (const auto match = sample.match(line); match.hasMatch())
            times << match.captured(1).toInt();
    return times;
}

} // namespace

class ExportDialogTest : public QObject {
    Q_OBJECT
private slots:
    void init() {
        m_scene = std::make_unique<doc::Scene>();
        m_scene->setShapeSource(&doc::test::shapeSource());
        auto *add = new doc::AddNodeCommand(*m_scene, doc::NodeType::Shape4, "cube", doc::kNoNode,
                                            doc::ShapeSpec{"hypercube", {}});
        QVERIFY(m_scene->push(add));
        // The cube travels along w, so the frames differ.
        QVERIFY(m_scene->push(
            new doc::SetKeysCommand(*m_scene, {{add->nodeId(), doc::Channel::Tw, 1, -0.5},
                                               {add->nodeId(), doc::Channel::Tw, 10, 0.5}})));
    }
    void cleanup() { m_scene.reset(); }

    void exportingThroughTheDialogWritesEveryFrameAndTheMaterials() {
        QTemporaryDir dir;
        ui::ExportDialog dialog(*m_scene, dir.filePath("shot.fourveo"));
        const QString folder = dir.filePath("out");
        dialog.patternEdit()->setText(folder + "/cube.####.obj");
        dialog.startBox()->setValue(2);
        dialog.endBox()->setValue(5);
        dialog.jobsBox()->setValue(2);
        dialog.modeBox()->setCurrentIndex(1); // slice
        QSignalSpy finished(&dialog, &ui::ExportDialog::exportFinished);
        QTest::mouseClick(dialog.exportButton(), Qt::LeftButton);
        QVERIFY(dialog.isExporting() || finished.count() == 1);
        QVERIFY(finished.count() == 1 || finished.wait(10000));
        QCOMPARE(finished.front().front().toBool(), true);
        QCOMPARE(filesIn(folder, "*.obj"),
                 QStringList({"cube.0002.obj", "cube.0003.obj", "cube.0004.obj", "cube.0005.obj"}));
        QCOMPARE(filesIn(folder, "*.mtl"), QStringList({"cube.mtl"}));
        QVERIFY(filesIn(folder, "*.tmp").isEmpty());
        QFile frame(folder + "/cube.0003.obj");
        QVERIFY(frame.open(QIODevice::ReadOnly));
        const QByteArray text = frame.readAll();
        QVERIFY(text.contains("\no cube"));
        QVERIFY(text.contains("mtllib cube.mtl"));
        QVERIFY2(dialog.statusText().contains("4 of 4"), qPrintable(dialog.statusText()));
        QVERIFY(dialog.exportButton()->isEnabled());
    }

    void theWholePathShowsAndFramesAtOnceSaysWhatItIs() {
        QTemporaryDir dir;
        ui::ExportDialog dialog(*m_scene, dir.filePath("a-scene-with-a-long-name.fourveo"));
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QLineEdit *path = dialog.patternEdit();
        QVERIFY2(path->width() > path->fontMetrics().horizontalAdvance(path->text()),
                 qPrintable(QString("%1 px for %2").arg(path->width()).arg(path->text())));
        auto *jobs = dialog.findChild<QSpinBox *>("jobs");
        QVERIFY(jobs);
        QVERIFY2(jobs->toolTip().contains("at the same time"), qPrintable(jobs->toolTip()));
    }

    void cancellingLeavesOnlyCompleteFrames() {
        QTemporaryDir dir;
        ui::ExportDialog dialog(*m_scene, QString());
        const QString folder = dir.filePath("out");
        dialog.patternEdit()->setText(folder + "/cube.####.obj");
        dialog.startBox()->setValue(1);
        dialog.endBox()->setValue(3000);
        QSignalSpy finished(&dialog, &ui::ExportDialog::exportFinished);
        QVERIFY(dialog.startExport());
        QVERIFY(dialog.cancelButton()->isEnabled());
        // Nothing that would change the export is clickable while it runs, Browse included.
        QPushButton *browse = dialog.findChild<QPushButton *>("browse");
        QVERIFY(browse && !browse->isEnabled());
        QTest::mouseClick(dialog.cancelButton(), Qt::LeftButton);
        QVERIFY(finished.wait(20000));
        QVERIFY(browse->isEnabled());
        QCOMPARE(finished.front().front().toBool(), false); // not every frame was written
        QVERIFY(filesIn(folder, "*.tmp").isEmpty());
        const int written = int(filesIn(folder, "cube.*.obj").size());
        QVERIFY(written < 3000);
        QVERIFY2(dialog.statusText().contains(QString::number(written) + " of 3000"),
                 qPrintable(dialog.statusText()));
    }

    void badFieldsAreRefusedWithTheReasonAndWriteNothing() {
        QTemporaryDir dir;
        ui::ExportDialog dialog(*m_scene, QString());
        const QString folder = dir.filePath("out");
        dialog.patternEdit()->setText(folder + "/cube.####.obj");
        dialog.startBox()->setValue(5);
        dialog.endBox()->setValue(2);
        QVERIFY(!dialog.startExport());
        QVERIFY(dialog.statusText().contains("before the start"));
        dialog.endBox()->setValue(9);
        dialog.patternEdit()->setText(folder + "/cube.obj"); // several frames, no ####
        QVERIFY(!dialog.startExport());
        QVERIFY(dialog.statusText().contains("####"));
        dialog.patternEdit()->setText(folder + "/cube.####.png");
        QVERIFY(!dialog.startExport());
        QVERIFY(!QDir(folder).exists());
    }

    void usdExportWritesOneFileSampledAtEveryFrameOfTheRange() {
        QTemporaryDir dir;
        ui::ExportDialog dialog(*m_scene, dir.filePath("shot.fourveo"));
        dialog.typeBox()->setCurrentIndex(ui::ExportDialog::UsdFile);
        QCOMPARE(dialog.fileType(), ui::ExportDialog::UsdFile);
        const QString path = dir.filePath("out/cube.usda");
        dialog.patternEdit()->setText(path);
        dialog.startBox()->setValue(2);
        dialog.endBox()->setValue(8);
        dialog.stepBox()->setValue(2);
        dialog.modeBox()->setCurrentIndex(1); // slice
        QSignalSpy finished(&dialog, &ui::ExportDialog::exportFinished);
        QTest::mouseClick(dialog.exportButton(), Qt::LeftButton);
        QVERIFY(finished.count() == 1 || finished.wait(10000));
        QCOMPARE(finished.front().front().toBool(), true);
        QCOMPARE(filesIn(dir.filePath("out"), "*"), QStringList{"cube.usda"}); // no .tmp left
        const QString usda = readAll(path);
        QVERIFY(usda.startsWith("#usda 1.0\n"));
        QVERIFY(usda.contains("startTimeCode = 2\n"));
        QVERIFY(usda.contains("endTimeCode = 8\n"));
        QVERIFY(usda.contains("def Mesh \"cube\""));
        QVERIFY(usda.contains("doc = \"Fourveo (studio export): shot.fourveo\""));
        const QList<int> frames{2, 4, 6, 8};
        QCOMPARE(sampleTimes(usda, "point3f[] points"), frames);
        QCOMPARE(sampleTimes(usda, "int[] faceVertexCounts"), frames);
        QCOMPARE(sampleTimes(usda, "int[] faceVertexIndices"), frames);
        QVERIFY2(dialog.statusText().contains("Exported 4 of 4 frames to " + path),
                 qPrintable(dialog.statusText()));
    }

    void aFrameBeyondSinglePrecisionIsRefusedWithItsObjectAndNothingIsWritten() {
        // Issue 16: the studio's File > Export wrote `v inf …` for a tx of 4e38. Both file
        // types now refuse before writing, and the dialog shows why: frame, object and value.
        const doc::NodeId cube = m_scene->nodes().front()->id();
        QVERIFY(m_scene->push(new doc::SetKeysCommand(
            *m_scene, {{cube, doc::Channel::Tx, 1, 0.0}, {cube, doc::Channel::Tx, 4, 4e38}})));
        for (const auto type : {ui::ExportDialog::ObjSequence, ui::ExportDialog::UsdFile}) {
            QTemporaryDir dir;
            ui::ExportDialog dialog(*m_scene, dir.filePath("shot.fourveo"));
            dialog.typeBox()->setCurrentIndex(type);
            const QString folder = dir.filePath("out");
            dialog.patternEdit()->setText(folder + (type == ui::ExportDialog::UsdFile
                                                        ? QStringLiteral("/cube.usda")
                                                        : QStringLiteral("/cube.####.obj")));
            dialog.startBox()->setValue(1);
            dialog.endBox()->setValue(5);
            dialog.modeBox()->setCurrentIndex(1); // slice
            QSignalSpy finished(&dialog, &ui::ExportDialog::exportFinished);
            QTest::mouseClick(dialog.exportButton(), Qt::LeftButton);
            QVERIFY(finished.count() == 1 || finished.wait(20000));
            QCOMPARE(finished.front().front().toBool(), false);
            // The first frame whose cube leaves the float range is named (frame 4, the key, or
            // one before it where the curve passes 3.4e38), with the cube and the value.
            const QString status = dialog.statusText();
            QVERIFY2(status.contains(QRegularExpression("frame [234]: object 'cube': vertex \\d+ "
                                                        "has x = ")),
                     qPrintable(status));
            QVERIFY2(status.contains("single precision cannot hold"), qPrintable(status));
            QVERIFY2(filesIn(folder, "*").isEmpty(), qPrintable(filesIn(folder, "*").join(' ')));
        }
    }

    void aRangeBeyondTheFieldsIsClampedBeforeItBecomesInt() {
        // Issue 16: a scene's end of 1e20 is valid; the dialog converted it to int (undefined
        // there) for its fields and for the frames its materials come from.
        QVERIFY(m_scene->push(new doc::SetTimeSettingsCommand(*m_scene, {-1e20, 1e20, 24})));
        QTemporaryDir dir;
        ui::ExportDialog dialog(*m_scene, dir.filePath("shot.fourveo"));
        QCOMPARE(dialog.startBox()->value(), -1000000);
        QCOMPARE(dialog.endBox()->value(), 1000000);
        const QString folder = dir.filePath("out");
        dialog.patternEdit()->setText(folder + "/cube.####.obj");
        dialog.startBox()->setValue(1);
        dialog.endBox()->setValue(2);
        QSignalSpy finished(&dialog, &ui::ExportDialog::exportFinished);
        QVERIFY(dialog.startExport());
        QVERIFY(finished.count() == 1 || finished.wait(120000));
        QCOMPARE(finished.front().front().toBool(), true);
        QCOMPARE(filesIn(folder, "*.obj"), QStringList({"cube.0001.obj", "cube.0002.obj"}));
    }

    void fileTypeAndPathEndingFollowEachOther() {
        ui::ExportDialog dialog(*m_scene, "/tmp/shots/shot.fourveo");
        QCOMPARE(dialog.fileType(), ui::ExportDialog::ObjSequence);
        QCOMPARE(dialog.patternEdit()->text(), QString("/tmp/shots/shot/shot.####.obj"));
        // The default sequence has a folder of its own; the default .usda sits by the scene.
        dialog.typeBox()->setCurrentIndex(ui::ExportDialog::UsdFile);
        QCOMPARE(dialog.patternEdit()->text(), QString("/tmp/shots/shot.usda"));
        dialog.typeBox()->setCurrentIndex(ui::ExportDialog::ObjSequence);
        QCOMPARE(dialog.patternEdit()->text(), QString("/tmp/shots/shot/shot.####.obj"));
        // A path of the user's own keeps its folder and name; only the ending changes.
        dialog.patternEdit()->setText("/tmp/renders/take2.####.obj");
        dialog.typeBox()->setCurrentIndex(ui::ExportDialog::UsdFile);
        QCOMPARE(dialog.patternEdit()->text(), QString("/tmp/renders/take2.usda"));
        dialog.typeBox()->setCurrentIndex(ui::ExportDialog::ObjSequence);
        QCOMPARE(dialog.patternEdit()->text(), QString("/tmp/renders/take2.####.obj"));
        // Typing a file name picks the type and keeps the name as typed.
        dialog.patternEdit()->clear();
        QTest::keyClicks(dialog.patternEdit(), "/tmp/a.usda");
        QCOMPARE(dialog.fileType(), ui::ExportDialog::UsdFile);
        QCOMPARE(dialog.patternEdit()->text(), QString("/tmp/a.usda"));
        dialog.patternEdit()->clear();
        QTest::keyClicks(dialog.patternEdit(), "/tmp/b.####.obj");
        QCOMPARE(dialog.fileType(), ui::ExportDialog::ObjSequence);
        QCOMPARE(dialog.patternEdit()->text(), QString("/tmp/b.####.obj"));
    }

    void cancellingAUsdExportLeavesNoFile() {
        QTemporaryDir dir;
        ui::ExportDialog dialog(*m_scene, QString());
        dialog.typeBox()->setCurrentIndex(ui::ExportDialog::UsdFile);
        dialog.patternEdit()->setText(dir.filePath("long.usda"));
        dialog.startBox()->setValue(1);
        dialog.endBox()->setValue(200000);
        QSignalSpy finished(&dialog, &ui::ExportDialog::exportFinished);
        QVERIFY(dialog.startExport());
        QVERIFY(dialog.cancelButton()->isEnabled());
        QTest::mouseClick(dialog.cancelButton(), Qt::LeftButton);
        QVERIFY(finished.wait(20000));
        QCOMPARE(finished.front().front().toBool(), false);
        QVERIFY(filesIn(dir.path(), "*").isEmpty());
        QVERIFY2(dialog.statusText().contains("no file written"), qPrintable(dialog.statusText()));
    }

    void usdExportRefusesAPathThatIsNotUsda() {
        QTemporaryDir dir;
        ui::ExportDialog dialog(*m_scene, QString());
        dialog.typeBox()->setCurrentIndex(ui::ExportDialog::UsdFile);
        dialog.patternEdit()->setText(dir.filePath("out/cube.####.obj"));
        QVERIFY(!dialog.startExport());
        QVERIFY2(dialog.statusText().contains(".usda"), qPrintable(dialog.statusText()));
        dialog.patternEdit()->setText(dir.filePath("out/cube.usda"));
        dialog.startBox()->setValue(5);
        dialog.endBox()->setValue(2);
        QVERIFY(!dialog.startExport());
        QVERIFY(dialog.statusText().contains("before the start"));
        QVERIFY(!QDir(dir.filePath("out")).exists());
    }

private:
    std::unique_ptr<doc::Scene> m_scene;
};

QTEST_MAIN(ExportDialogTest)
#include "test_ui_export_dialog.moc"
