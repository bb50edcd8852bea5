#pragma once
// Windows > Plug-in Manager: every plugin file the registry saw, loaded, disabled or refused
// (with the reason), what it provides, and a check box to turn it on or off. The choice is kept
// in the studio's QSettings and applies at the next start: a loaded plugin cannot be unloaded
// while a scene may use its shapes.
#include <QDialog>

#include <set>
#include <string>

class QCheckBox;
class QLabel;
class QSettings;
class QTreeWidget;

namespace fourveo::sdk {
class PluginRegistry;
}

namespace fourveo::ui {

/// The settings key holding the ids of the disabled plugins (a sorted string list).
inline constexpr const char *kDisabledPluginsKey = "plugins/disabled";

/// The ids the user disabled, for PluginRegistry::setDisabledPlugins() before loading.
std::set<std::string> disabledPluginIds(const QSettings &settings);
void saveDisabledPluginIds(QSettings &settings, const std::set<std::string> &ids);

class PluginManagerDialog : public QDialog {
    Q_OBJECT
public:
    /// Columns of pluginList().
    enum Column { LoadColumn, NameColumn, IdColumn, VersionColumn, StatusColumn, FileColumn };

    /// Lists registry.plugins() in scan order; the check boxes read and write `settings`.
    PluginManagerDialog(const sdk::PluginRegistry &registry, QSettings &settings,
                        QWidget *parent = nullptr);

    /// One top-level row per plugin file, in the registry's order.
    QTreeWidget *pluginList() const { return m_list; }
    /// The "Load" check box of row `row` (disabled for a plugin that cannot load).
    QCheckBox *loadBox(int row) const;
    /// Everything about the current row: versions, API range, file, provides, the full reason.
    QLabel *details() const { return m_details; }

signals:
    /// A check box changed the settings; `enabled` is the plugin's state from the next start.
    void pluginToggled(const QString &id, bool enabled);

private:
    void setEnabledAtNextStart(int row, bool enabled);
    void updateStatus(int row);
    void showDetails(int row);

    const sdk::PluginRegistry &m_registry;
    QSettings &m_settings;
    QTreeWidget *m_list;
    QLabel *m_details;
};

} // namespace fourveo::ui
