// Edit > Preferences: the values survive a save and load through QSettings, bad stored values
// fall back to the defaults, and the dialog shows and returns what the user edits.
#include <fourveo/ui/preferences.h>
#include <fourveo/ui/preferences_dialog.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

using namespace fourveo;

class PreferencesTest : public QObject {
    Q_OBJECT
private:
    std::unique_ptr<QTemporaryDir> m_dir;

    std::unique_ptr<QSettings> settings() {
        return std::make_unique<QSettings>(m_dir->filePath("fourveo.ini"), QSettings::IniFormat);
    }

private slots:
    void init() {
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
    }

    void defaultsAreMayaThreeMinutesAndTheSystemLanguage() {
        const ui::Preferences p;
        QCOMPARE(p.keymap, ui::KeymapChoice::Maya);
        QCOMPARE(p.autosaveMinutes, 3);
        QVERIFY(p.language.isEmpty());
        // Empty settings load as the defaults, without warnings.
        QTest::failOnWarning(QRegularExpression(".*"));
        QCOMPARE(ui::loadPreferences(*settings()), p);
    }

    void savedPreferencesLoadBackEqualFromTheFile() {
        const ui::Preferences edited{ui::KeymapChoice::Blender, 0, QStringLiteral("de")};
        {
            auto s = settings();
            ui::savePreferences(*s, edited);
            s->sync();
            QCOMPARE(s->status(), QSettings::NoError);
        }
        // A fresh QSettings reads the INI file, where every value comes back as a string.
        QCOMPARE(ui::loadPreferences(*settings()), edited);

        const ui::Preferences other{ui::KeymapChoice::Maya, 120, QStringLiteral("en")};
        {
            auto s = settings();
            ui::savePreferences(*s, other);
        }
        QCOMPARE(ui::loadPreferences(*settings()), other);
    }

    void unknownOrOutOfRangeStoredValuesFallBackToDefaultsWithAWarning_data() {
        QTest::addColumn<QString>("key");
        QTest::addColumn<QVariant>("stored");
        QTest::newRow("keymap unknown") << "keymap" << QVariant("houdini");
        QTest::newRow("keymap number") << "keymap" << QVariant(1);
        QTest::newRow("autosave negative") << "autosaveMinutes" << QVariant(-1);
        QTest::newRow("autosave too long") << "autosaveMinutes" << QVariant(121);
        QTest::newRow("autosave text") << "autosaveMinutes" << QVariant("soon");
        QTest::newRow("autosave fraction") << "autosaveMinutes" << QVariant("2.5");
        QTest::newRow("language unknown") << "language" << QVariant("fr");
    }
    void unknownOrOutOfRangeStoredValuesFallBackToDefaultsWithAWarning() {
        QFETCH(QString, key);
        QFETCH(QVariant, stored);
        // Every other key holds a valid, non-default value: only the bad one falls back.
        const ui::Preferences valid{ui::KeymapChoice::Blender, 10, QStringLiteral("de")};
        {
            auto s = settings();
            ui::savePreferences(*s, valid);
            s->setValue("preferences/" + key, stored);
        }
        ui::Preferences expected = valid;
        const ui::Preferences defaults;
        if (key == "keymap")
            expected.keymap = defaults.keymap;
        else if (key == "autosaveMinutes")
            expected.autosaveMinutes = defaults.autosaveMinutes;
        else
            expected.language = defaults.language;
        QTest::ignoreMessage(QtWarningMsg, QRegularExpression("fourveo\\.ini: preferences/" + key +
                                                              ": unexpected value"));
        QCOMPARE(ui::loadPreferences(*settings()), expected);
    }

    void theDialogShowsTheGivenPreferences() {
        ui::PreferencesDialog dialog({ui::KeymapChoice::Blender, 0, QStringLiteral("de")});
        QCOMPARE(dialog.keymapBox()->currentText(), QStringLiteral("Blender"));
        QCOMPARE(dialog.autosaveBox()->value(), 0);
        QCOMPARE(dialog.autosaveBox()->text(), QStringLiteral("Off"));
        QCOMPARE(dialog.languageBox()->currentText(), QStringLiteral("Deutsch"));
        QCOMPARE(dialog.languageBox()->count(), 3);
        bool noted = false;
        for (const QLabel *label : dialog.findChildren<QLabel *>())
            noted = noted || label->text().contains(QStringLiteral("next start"));
        QVERIFY2(noted, "the dialog says the language applies at the next start");
        QCOMPARE(dialog.preferences(),
                 ui::Preferences({ui::KeymapChoice::Blender, 0, QStringLiteral("de")}));

        ui::PreferencesDialog defaults({});
        QCOMPARE(defaults.keymapBox()->currentText(), QStringLiteral("Maya"));
        QCOMPARE(defaults.autosaveBox()->text(), QStringLiteral("3 min"));
        QCOMPARE(defaults.languageBox()->currentText(), QStringLiteral("System"));
        QCOMPARE(defaults.preferences(), ui::Preferences());
    }

    void editsMadeWithTheKeyboardComeBackFromPreferencesAndOkAccepts() {
        ui::PreferencesDialog dialog({});
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));

        QTest::keyClick(dialog.keymapBox(), Qt::Key_Down);
        QCOMPARE(dialog.keymapBox()->currentText(), QStringLiteral("Blender"));

        QSpinBox *autosave = dialog.autosaveBox();
        autosave->setFocus();
        QTest::keyClick(autosave, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(autosave, "45");
        QTest::keyClick(autosave, Qt::Key_Enter);
        QCOMPARE(autosave->value(), 45);

        QTest::keyClick(dialog.languageBox(), Qt::Key_End);
        QCOMPARE(dialog.languageBox()->currentText(), QStringLiteral("Deutsch"));

        QCOMPARE(dialog.preferences(),
                 ui::Preferences({ui::KeymapChoice::Blender, 45, QStringLiteral("de")}));
        QTest::mouseClick(dialog.buttonBox()->button(QDialogButtonBox::Ok), Qt::LeftButton);
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
    }

    void steppingAutosaveDownToZeroTurnsItOffAndCancelRejects() {
        ui::PreferencesDialog dialog({ui::KeymapChoice::Maya, 1, QString()});
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QTest::keyClick(dialog.autosaveBox(), Qt::Key_Down);
        QCOMPARE(dialog.autosaveBox()->text(), QStringLiteral("Off"));
        QCOMPARE(dialog.preferences().autosaveMinutes, 0);
        // The range ends at 0: another step down stays off.
        QTest::keyClick(dialog.autosaveBox(), Qt::Key_Down);
        QCOMPARE(dialog.preferences().autosaveMinutes, 0);

        QTest::mouseClick(dialog.buttonBox()->button(QDialogButtonBox::Cancel), Qt::LeftButton);
        QCOMPARE(dialog.result(), int(QDialog::Rejected));
        QVERIFY(!dialog.isVisible());
    }
};

QTEST_MAIN(PreferencesTest)
#include "test_ui_preferences.moc"
