// The studio in German as a German user meets it: Qt's own buttons and file dialog, the
// built-in plugins' shape names, parameter labels and importer messages (the engine's reader
// messages among them), the names of keys, and numbers shown and typed with a decimal comma,
// while the scene file keeps its decimal point.
// The process speaks German from the start (initTestCase), as the studio does after
// installTranslations at start-up.
#include "main_window.h"
#include "studio_test_util.h"
#include "translations.h"

#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/rig/skin_weights.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/document_session.h>
#include <fourveo/session/registry_shape_source.h>
#include <fourveo/ui/channel_box.h>
#include <fourveo/ui/graph_editor_view.h>
#include <fourveo/ui/shortcuts_dialog.h>
#include <fourveo/ui/timeline_panel.h>
#include <fourveo/viewport/viewport.h>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <algorithm>
#include <functional>
#include <memory>

using namespace fourveo;
using namespace fourveo::studio::test;

namespace {

/// The texts of a dialog's buttons (without '&'), in their order.
QStringList buttonTexts(const QWidget *dialog) {
    QStringList texts;
    for (const QAbstractButton *b : dialog->findChildren<QAbstractButton *>())
        if (qobject_cast<const QPushButton *>(b))
            texts << plain(b->text());
    return texts;
}

} // namespace

class StudioGermanTest : public QObject, StudioUnderTest {
    Q_OBJECT
private slots:
    void initTestCase() {
        // The test runs with LC_ALL=C: the German studio sets German numbers itself.
        QVERIFY(studio::installTranslations(*qApp, QStringLiteral("de")));
        QCOMPARE(QLocale().language(), QLocale::German);
        m_qtCatalogue = studio::hasQtTranslations(QStringLiteral("de"));
    }

    void init() { QVERIFY(openStudio(QStringLiteral("de"))); }

    void cleanup() {
        m_scene->undoStack()->setClean(); // no "unsaved changes" question as the window goes
        closeStudio();
    }

    // --- Qt's own buttons and dialogs ----------------------------------------------------------

    void qtsButtonsAreGerman() {
        if (!m_qtCatalogue)
            QSKIP("qtbase_de.qm is not installed (Debian: qt6-translations-l10n)");
        QDialogButtonBox box(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
        QCOMPARE(box.button(QDialogButtonBox::Cancel)->text(), QStringLiteral("Abbrechen"));
        // The studio's own question about unsaved changes: Save, Discard, Cancel.
        menuAction(*m_window, "Erstellen", "Hyperwürfel")->trigger();
        QVERIFY(m_session->isModified());
        QStringList shown;
        const auto answering = whenModal([&shown](QWidget *modal) {
            shown = buttonTexts(modal);
            auto *message = qobject_cast<QMessageBox *>(modal);
            QVERIFY(message);
            message->button(QMessageBox::Cancel)->click();
        });
        QVERIFY(!m_window->maybeSave()); // cancelled: the scene stays
        QVERIFY2(shown.contains("Speichern") && shown.contains("Verwerfen") &&
                     shown.contains("Abbrechen"),
                 qPrintable(shown.join(", ")));
        QMessageBox question(QMessageBox::Question, QStringLiteral("?"), QStringLiteral("?"),
                             QMessageBox::Yes | QMessageBox::No);
        QCOMPARE(plain(question.button(QMessageBox::Yes)->text()), QStringLiteral("Ja"));
        QCOMPARE(plain(question.button(QMessageBox::No)->text()), QStringLiteral("Nein"));
    }

    void theOpenDialogIsGerman() {
        if (!m_qtCatalogue)
            QSKIP("qtbase_de.qm is not installed (Debian: qt6-translations-l10n)");
        QStringList buttons;
        QString fileNameLabel;
        const auto answering = whenModal([&](QWidget *modal) {
            auto *dialog = qobject_cast<QFileDialog *>(modal);
            QVERIFY(dialog);
            buttons = buttonTexts(dialog);
            if (auto *label = dialog->findChild<QLabel *>(QStringLiteral("fileNameLabel")))
                fileNameLabel = label->text();
            dialog->reject();
        });
        menuAction(*m_window, "Datei", "Öffnen")->trigger();
        QVERIFY2(buttons.contains("Öffnen") && buttons.contains("Abbrechen"),
                 qPrintable(buttons.join(", ")));
        QCOMPARE(plain(fileNameLabel), QStringLiteral("Dateiname:"));
    }

    // --- The plugins' texts --------------------------------------------------------------------

    void theBuiltInPluginsSpeakGerman() {
        // The registry installed the plugins' own catalogues.
        for (const sdk::PluginInfo &info : m_registry->plugins())
            if (info.id == "shapes" || info.id == "formats")
                QVERIFY2(info.translations.size() == 1, info.id.c_str());
        // A shape name in the Create menu, its parameters' labels in the attribute editor.
        QAction *create = menuAction(*m_window, "Erstellen", "Hyperwürfel");
        QVERIFY(create);
        QCOMPARE(create->statusTip(),
                 QStringLiteral("Tesserakt [-Größe/2, Größe/2]^4: 8 Würfelzellen, 32 Kanten"));
        create->trigger();
        auto *channels = m_window->findChild<ui::ChannelBox *>();
        QVERIFY(channels);
        QGroupBox *shape = nullptr;
        for (QGroupBox *group : channels->findChildren<QGroupBox *>())
            if (group->isVisible() && group->title().startsWith("Form"))
                shape = group;
        QVERIFY(shape);
        QCOMPARE(shape->title(), QStringLiteral("Form: Hyperwürfel"));
        QWidget *size = shape->findChild<QWidget *>(QStringLiteral("param_size"));
        QVERIFY(size);
        auto *form = qobject_cast<QFormLayout *>(size->parentWidget()->layout());
        QVERIFY(form);
        auto *label = qobject_cast<QLabel *>(form->labelForField(size));
        QVERIFY(label);
        QCOMPARE(label->text(), QStringLiteral("Größe"));
        QCOMPARE(size->toolTip(), QStringLiteral("Kantenlänge"));
        // An importer's error, in the message box the studio shows.
        const sdk::MeshImporter *importer = m_registry->importer("tesserxel");
        QVERIFY(importer);
        QCOMPARE(QString::fromStdString(importer->format().name),
                 QStringLiteral("tesserxel-4D-OBJ-Tetraedernetz (benennen Sie die .obj-Dateien "
                                "von tesserxel in .obj4 um)"));
        const QString bad = m_dir->filePath("faces.obj4");
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("v 0 0 0 0\nv 1 0 0 0\nv 0 1 0 0\nf 1 2 3\n");
        }
        QString shown;
        const auto answering = whenModal([&shown](QWidget *modal) {
            auto *box = qobject_cast<QMessageBox *>(modal);
            shown = box ? box->text() : QString();
            modal->close();
        });
        QVERIFY(!m_window->importFile(*importer, bad));
        QCOMPARE(shown, bad + QStringLiteral(":4: f ist eine Fläche: dies ist ein "
                                             "tesserxel-Flächennetz, gelesen werden nur "
                                             "Tetraedernetze (t-Zeilen)"));
    }

    void theMake4DOperatorsAndTheirParametersAreGerman() {
        QAction *make4d = m_window->findChild<QAction *>(QStringLiteral("make4dAction"));
        QVERIFY(make4d);
        QStringList operators, labels;
        QString description;
        auto answer = whenModal([&](QWidget *dialog) {
            auto *choice = dialog->findChild<QComboBox *>(QStringLiteral("operator"));
            for (int i = 0; choice && i < choice->count(); ++i)
                operators << choice->itemText(i);
            for (const QLabel *label : dialog->findChildren<QLabel *>())
                if (label->isVisible())
                    labels << label->text();
            dialog->close();
        });
        make4d->trigger();
        QCOMPARE(operators, QStringList({"Prisma (Produkt mit einer Strecke)", "Pyramide",
                                         "Rotation", "Produkt mit einem Kreis"}));
        QVERIFY2(labels.contains(QStringLiteral("Höhe")), qPrintable(labels.join(" | ")));
        QVERIFY2(labels.contains(QStringLiteral("Zentriert")), qPrintable(labels.join(" | ")));
        QVERIFY2(
            std::any_of(labels.begin(), labels.end(),
                        [](const QString &t) { return t.startsWith("Extrudiert den Körper"); }),
            qPrintable(labels.join(" | ")));
    }

    void theEnginesReaderErrorsAreGermanAfterTheirFileAndLine() {
        // The 4DO reader is libs/mesh's, which has no Qt; the formats plugin gives it the
        // studio's language, and the German comes with the plugin's catalogue.
        const sdk::MeshImporter *importer = m_registry->importer("4do");
        QVERIFY(importer);
        const QString bad = m_dir->filePath("bad.4do");
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("4DO 1\nv 0 0 0 0\nv 1 0 4x 0\n");
        }
        QString shown;
        const auto answering = whenModal([&shown](QWidget *modal) {
            auto *box = qobject_cast<QMessageBox *>(modal);
            shown = box ? box->text() : QString();
            modal->close();
        });
        QVERIFY(!m_window->importFile(*importer, bad));
        QCOMPARE(shown, bad + QStringLiteral(":3: v-Koordinate '4x' ist keine Zahl"));
    }

    void riggingSpeaksGerman() {
        // The Skin menu and its refusal in the status bar are the studio's own strings.
        QAction *bind = menuAction(*m_window, "Skin", "Skin binden");
        QVERIFY(bind);
        bind->trigger();
        QCOMPARE(m_window->statusBar()->currentMessage(),
                 QStringLiteral("Skin binden: Wählen Sie das Wurzelgelenk eines Skeletts (oder "
                                "einige seiner Gelenke) und eine 4D-Form aus"));
        // The rig library has no Qt: its messages come through the engine's translator, with
        // their German in the studio's catalogue (context fourveo::rig).
        rig::SkinWeights weights;
        std::string error;
        QVERIFY(!rig::buildSkinWeights({{{0, -0.5}}}, 4, weights, &error));
        QCOMPARE(QString::fromStdString(error),
                 QStringLiteral("Eckpunkt 0: Gewicht von Gelenk 0 ist negativ (-0.5)"));
    }

    // --- Key names -----------------------------------------------------------------------------

    void keysAreNamedInGerman() {
        if (!m_qtCatalogue)
            QSKIP("qtbase_de.qm is not installed (Debian: qt6-translations-l10n)");
        QAction *remove = menuAction(*m_window, "Bearbeiten", "Löschen");
        QVERIFY(remove);
        QCOMPARE(remove->shortcut().toString(QKeySequence::NativeText), QStringLiteral("Entf"));
        // Help > Keyboard Shortcuts: the menus' keys and the viewports' bindings.
        menuAction(*m_window, "Hilfe", "Tastenkürzel")->trigger();
        auto *dialog = m_window->findChild<ui::ShortcutsDialog *>();
        QVERIFY(dialog);
        const QString rows = dialog->shownRows().join('\n');
        for (const char *row : {"Löschen: Entf", "Rückgängig: Strg+Z",
                                "Griffziehen einrasten: "
                                "Strg+ziehen",
                                "Drehen: Alt+LMT ziehen"})
            QVERIFY2(rows.contains(QString::fromUtf8(row)), row);
        QVERIFY2(!rows.contains("Ctrl") && !rows.contains("Del"), qPrintable(rows));
        dialog->close();
        // Blender's Home key is "Pos1".
        m_window->viewport(0)->setKeymap(viz::KeymapPreset::Blender);
        bool home = false;
        for (const viewport::Viewport::Binding &b : m_window->viewport(0)->bindings())
            home = home || b.keys == QStringLiteral("Pos1");
        QVERIFY(home);
        // The timeline's tips name the keys the same way.
        auto *timeline = m_window->findChild<ui::TimelinePanel *>();
        QVERIFY(timeline);
        QCOMPARE(timeline->playAction()->toolTip(),
                 QStringLiteral("Abspielen / Pause (Alt+V oder Leertaste)"));
    }

    // --- Numbers -------------------------------------------------------------------------------

    void theChannelBoxShowsAndReadsGermanNumbersAndTheFileKeepsPoints() {
        menuAction(*m_window, "Erstellen", "Hyperwürfel")->trigger();
        const doc::NodeId cube = m_scene->nodes().front()->id();
        QVERIFY(m_scene->push(new doc::SetAttributeCommand(*m_scene, cube, doc::Channel::Tw, 1.5)));
        auto *channels = m_window->findChild<ui::ChannelBox *>();
        auto *tw = channels->findChild<QLineEdit *>(QStringLiteral("tw"));
        QVERIFY(tw);
        QCOMPARE(tw->text(), QStringLiteral("1,5"));
        auto type = [](QLineEdit *edit, const QString &text) {
            edit->selectAll();
            QTest::keyClicks(edit, text);
            QTest::keyClick(edit, Qt::Key_Return);
        };
        type(tw, QStringLiteral("2,25"));
        QCOMPARE(m_scene->node(cube)->value(doc::Channel::Tw), 2.25);
        QCOMPARE(tw->text(), QStringLiteral("2,25"));
        // A point typed by habit reads as the decimal point, never as thousands.
        type(tw, QStringLiteral("0.75"));
        QCOMPARE(m_scene->node(cube)->value(doc::Channel::Tw), 0.75);
        type(tw, QStringLiteral("2,25"));
        // The scene file keeps the C locale.
        const QString path = m_dir->filePath("german.fourveo");
        QString error;
        QVERIFY2(m_session->saveAs(path, &error), qPrintable(error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray saved = file.readAll();
        QVERIFY2(saved.contains("2.25"), saved.constData());
        QVERIFY(!saved.contains("2,25"));
    }

    void theTimelineGraphEditorAndHeadsUpShowGermanNumbers() {
        auto *timeline = m_window->findChild<ui::TimelinePanel *>();
        QDoubleSpinBox *frame = timeline->currentFrameField();
        frame->selectAll();
        QTest::keyClicks(frame, "12,5");
        QTest::keyClick(frame, Qt::Key_Return);
        QCOMPARE(m_scene->currentFrame(), 12.5);
        QCOMPARE(frame->text(), QStringLiteral("12,5"));
        frame->selectAll();
        QTest::keyClicks(frame, "7.5"); // QDoubleSpinBox alone would read 75
        QTest::keyClick(frame, Qt::Key_Return);
        QCOMPARE(m_scene->currentFrame(), 7.5);
        // The graph editor's value axis, with steps below one.
        auto labelsOf = [this](double valueMax) {
            ui::GraphView view;
            view.pixels = QRectF(0, 0, 600, 400);
            view.valueMin = -valueMax;
            view.valueMax = valueMax;
            QStringList labels;
            for (const ui::AxisLabel &label : ui::axisLabels(view, m_window->fontMetrics()))
                labels << label.text;
            return labels;
        };
        const QStringList small = labelsOf(1.0);
        QVERIFY2(small.contains("0,4") && small.contains("-0,4"), qPrintable(small.join(' ')));
        QVERIFY(!small.join(' ').contains('.'));
        const QStringList large = labelsOf(1e5); // no thousands' separator ("20.000")
        QVERIFY2(large.contains("20000") && !large.join(' ').contains('.'),
                 qPrintable(large.join(' ')));
        // The viewports' heads-up line.
        QVERIFY(m_window->viewport(0)->shiftHyperplane(0.25, false));
        m_window->viewport(0)->syncNow();
        const QString hud = m_window->viewport(0)->headsUpText();
        QVERIFY2(hud.contains(QStringLiteral("Bild 8 · ")) &&
                     hud.contains(QStringLiteral("Hyperebene w 0,25")),
                 qPrintable(hud));
    }

private:
    bool m_qtCatalogue = false;
};

QTEST_MAIN(StudioGermanTest)
#include "test_studio_german.moc"
