// Windows > Plug-in Manager with the SDK's fixture plugins: every file the registry saw is
// listed with its state, a refused plugin shows its full reason in red and cannot be enabled,
// and a check box writes the studio's settings, which the next registry obeys.
#include <fourveo/sdk/plugin.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/ui/plugin_manager_dialog.h>

#include <QCheckBox>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

using namespace fourveo;
using Dialog = ui::PluginManagerDialog;

namespace {

std::string fixtureDir(const char *name) {
    return std::string(FIXTURE_PLUGIN_DIR "/") + name;
}

int rowOf(const sdk::PluginRegistry &registry, const std::string &id) {
    const auto &plugins = registry.plugins();
    for (std::size_t i = 0; i < plugins.size(); ++i)
        if (plugins[i].id == id)
            return int(i);
    return -1;
}

// A click in the middle of the box toggles it, as a user's would (its dialog is shown, so it
// has its laid-out size).
void click(QCheckBox *box) {
    QVERIFY(box->isVisible());
    QTest::mouseClick(box, Qt::LeftButton, {}, box->rect().center());
}

void show(QDialog &dialog) {
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
}

} // namespace

class PluginManagerTest : public QObject {
    Q_OBJECT
private slots:
    void init() {
        QVERIFY(m_dir.isValid());
        m_settings =
            std::make_unique<QSettings>(m_dir.filePath("fourveo.ini"), QSettings::IniFormat);
        m_settings->clear();
    }
    void cleanup() { m_settings.reset(); }

    void everyPluginFileIsListedWithItsMetadataAndState() {
        sdk::PluginRegistry registry;
        registry.loadFrom({fixtureDir("good"), fixtureDir("too_old")});
        Dialog dialog(registry, *m_settings);
        show(dialog);
        QTreeWidget *list = dialog.pluginList();
        QCOMPARE(list->topLevelItemCount(), 2);
        const int good = rowOf(registry, "fixture.good");
        QTreeWidgetItem *item = list->topLevelItem(good);
        QCOMPARE(item->text(Dialog::NameColumn), QString("Fixture good"));
        QCOMPARE(item->text(Dialog::IdColumn), QString("fixture.good"));
        QCOMPARE(item->text(Dialog::VersionColumn), QString("1.0.0"));
        QCOMPARE(item->text(Dialog::StatusColumn), QString("Loaded"));
        QCOMPARE(item->text(Dialog::FileColumn),
                 QString::fromStdString(registry.plugins()[std::size_t(good)].path));
        QVERIFY(dialog.loadBox(good)->isEnabled());
        QVERIFY(dialog.loadBox(good)->isChecked());

        list->setCurrentItem(item);
        const QString details = dialog.details()->text();
        QVERIFY2(details.contains("Fixture simplex (fixture-simplex)"), qPrintable(details));
        QVERIFY2(details.contains("1.0.0 (compatible with 1.0.0 and later)"), qPrintable(details));
        QVERIFY2(details.contains(QString("%1 to %1 (this Fourveo: %1)").arg(sdk::kApiVersion)),
                 qPrintable(details));
        QVERIFY(details.contains(item->text(Dialog::FileColumn)));
    }

    void refusedPluginShowsItsFullReasonInRedAndCannotBeEnabled() {
        sdk::PluginRegistry registry;
        registry.loadFrom({fixtureDir("good"), fixtureDir("too_old")});
        Dialog dialog(registry, *m_settings);
        show(dialog);
        const int row = rowOf(registry, "fixture.too_old");
        QVERIFY(row >= 0);
        const std::string &reason = registry.plugins()[std::size_t(row)].error;
        QVERIFY(QString::fromStdString(reason).contains("is too old"));
        QTreeWidgetItem *item = dialog.pluginList()->topLevelItem(row);
        QCOMPARE(item->text(Dialog::StatusColumn),
                 QString("Refused: ") + QString::fromStdString(reason));
        QCOMPARE(item->foreground(Dialog::StatusColumn).color(), QColor(0xc0, 0x39, 0x2b));
        QCOMPARE(item->foreground(Dialog::NameColumn).color(), QColor(0xc0, 0x39, 0x2b));
        QCheckBox *box = dialog.loadBox(row);
        QVERIFY(!box->isEnabled());
        QVERIFY(!box->isChecked());
        click(box);
        QVERIFY(!box->isChecked());
        QVERIFY(!m_settings->contains(ui::kDisabledPluginsKey));

        dialog.pluginList()->setCurrentItem(item);
        const QString details = dialog.details()->text();
        QVERIFY2(details.contains(QString::fromStdString(reason).toHtmlEscaped()),
                 qPrintable(details));
        // Its metadata was read: the range it was built for shows why it was refused.
        const int api = sdk::kApiVersion - 1;
        QVERIFY2(details.contains(QString("%1 to %1 (this Fourveo: %2)").arg(api).arg(api + 1)),
                 qPrintable(details));
        QVERIFY(details.contains("color:#c0392b"));
    }

    void pluginWithoutReadableMetadataIsListedAsRefused() {
        sdk::PluginRegistry registry;
        registry.loadFrom({fixtureDir("missing_id"), fixtureDir("not_a_library")});
        Dialog dialog(registry, *m_settings);
        show(dialog);
        QCOMPARE(dialog.pluginList()->topLevelItemCount(), 2);
        for (int row = 0; row < 2; ++row) {
            QVERIFY(dialog.pluginList()
                        ->topLevelItem(row)
                        ->text(Dialog::StatusColumn)
                        .startsWith("Refused: "));
            QVERIFY(!dialog.loadBox(row)->isEnabled());
        }
        QVERIFY(dialog.pluginList()
                    ->topLevelItem(0)
                    ->text(Dialog::StatusColumn)
                    .contains("metadata has no \"id\""));
    }

    void uncheckingWritesTheSettingAndTheNextRegistryDoesNotLoadThePlugin() {
        sdk::PluginRegistry registry;
        registry.loadFrom({fixtureDir("good")});
        Dialog dialog(registry, *m_settings);
        show(dialog);
        QSignalSpy toggled(&dialog, &Dialog::pluginToggled);
        QCheckBox *box = dialog.loadBox(0);
        click(box);
        QVERIFY(!box->isChecked());
        QCOMPARE(toggled.count(), 1);
        QCOMPARE(toggled.front().at(0).toString(), QString("fixture.good"));
        QCOMPARE(toggled.front().at(1).toBool(), false);
        QCOMPARE(m_settings->value(ui::kDisabledPluginsKey).toStringList(),
                 QStringList{"fixture.good"});
        // This run keeps it: the status says when the change applies.
        QCOMPARE(dialog.pluginList()->topLevelItem(0)->text(Dialog::StatusColumn),
                 QString("Loaded; disabled from the next start"));
        QVERIFY(registry.shapeGenerator("fixture-simplex"));

        // The settings as a new session reads them from the file.
        QSettings reread(m_dir.filePath("fourveo.ini"), QSettings::IniFormat);
        sdk::PluginRegistry next;
        next.setDisabledPlugins(ui::disabledPluginIds(reread));
        next.loadFrom({fixtureDir("good")});
        QCOMPARE(next.plugins().size(), std::size_t(1));
        QVERIFY(!next.plugins().front().loaded);
        QVERIFY(!next.plugins().front().enabled);
        QVERIFY(!next.shapeGenerator("fixture-simplex"));
        QVERIFY(next.errors().empty());

        // That session's dialog shows it disabled; checking it again clears the setting.
        Dialog again(next, reread);
        show(again);
        QCOMPARE(again.pluginList()->topLevelItem(0)->text(Dialog::StatusColumn),
                 QString("Disabled"));
        QVERIFY(again.loadBox(0)->isEnabled());
        QVERIFY(!again.loadBox(0)->isChecked());
        click(again.loadBox(0));
        QVERIFY(again.loadBox(0)->isChecked());
        QCOMPARE(again.pluginList()->topLevelItem(0)->text(Dialog::StatusColumn),
                 QString("Disabled; loads at the next start"));
        QVERIFY(!reread.contains(ui::kDisabledPluginsKey));
        sdk::PluginRegistry third;
        third.setDisabledPlugins(ui::disabledPluginIds(reread));
        third.loadFrom({fixtureDir("good")});
        QVERIFY(third.plugins().front().loaded);
    }

    void otherDisabledIdsInTheSettingAreKept() {
        // A plugin whose file is gone for now keeps its choice.
        ui::saveDisabledPluginIds(*m_settings, {"someone.elses"});
        sdk::PluginRegistry registry;
        registry.loadFrom({fixtureDir("good")});
        Dialog dialog(registry, *m_settings);
        show(dialog);
        click(dialog.loadBox(0));
        QCOMPARE(ui::disabledPluginIds(*m_settings),
                 (std::set<std::string>{"fixture.good", "someone.elses"}));
        click(dialog.loadBox(0));
        QCOMPARE(ui::disabledPluginIds(*m_settings), std::set<std::string>{"someone.elses"});
    }

    void theDialogSaysChangesApplyAtTheNextStart() {
        sdk::PluginRegistry registry;
        Dialog dialog(registry, *m_settings);
        show(dialog);
        bool found = false;
        for (const QLabel *label : dialog.findChildren<QLabel *>())
            found = found || label->text().contains("next time Fourveo starts");
        QVERIFY(found);
        QCOMPARE(dialog.pluginList()->topLevelItemCount(), 0);
    }

private:
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
};

QTEST_MAIN(PluginManagerTest)
#include "test_ui_plugin_manager.moc"
