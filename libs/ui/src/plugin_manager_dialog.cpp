#include <fourveo/ui/plugin_manager_dialog.h>

#include <fourveo/sdk/plugin.h>
#include <fourveo/sdk/plugin_registry.h>

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QStringList>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace fourveo::ui {

namespace {

const QColor kRefusedColor(0xc0, 0x39, 0x2b);

QString qs(const std::string &text) {
    return QString::fromStdString(text);
}

bool refused(const sdk::PluginInfo &info) {
    return !info.loaded && info.enabled;
}

} // namespace

std::set<std::string> disabledPluginIds(const QSettings &settings) {
    std::set<std::string> ids;
    for (const QString &id : settings.value(QLatin1String(kDisabledPluginsKey)).toStringList())
        if (!id.trimmed().isEmpty())
            ids.insert(id.trimmed().toStdString());
    return ids;
}

void saveDisabledPluginIds(QSettings &settings, const std::set<std::string> &ids) {
    QStringList list;
    for (const std::string &id : ids)
        list << qs(id);
    if (list.isEmpty())
        settings.remove(QLatin1String(kDisabledPluginsKey));
    else
        settings.setValue(QLatin1String(kDisabledPluginsKey), list);
    settings.sync();
}

PluginManagerDialog::PluginManagerDialog(const sdk::PluginRegistry &registry, QSettings &settings,
                                         QWidget *parent)
    : QDialog(parent)
    , m_registry(registry)
    , m_settings(settings)
    , m_list(new QTreeWidget)
    , m_details(new QLabel) {
    setWindowTitle(tr("Plug-in Manager"));
    resize(820, 520);

    m_list->setRootIsDecorated(false);
    m_list->setUniformRowHeights(true);
    m_list->setSelectionMode(QAbstractItemView::SingleSelection);
    m_list->setHeaderLabels(
        {tr("Load"), tr("Name"), tr("Id"), tr("Version"), tr("Status"), tr("File")});
    m_list->header()->setStretchLastSection(true);

    const std::set<std::string> disabled = disabledPluginIds(settings);
    const auto &plugins = registry.plugins();
    for (std::size_t i = 0; i < plugins.size(); ++i) {
        const sdk::PluginInfo &info = plugins[i];
        auto *item = new QTreeWidgetItem(m_list);
        item->setText(NameColumn, info.name.empty() ? tr("(unnamed)") : qs(info.name));
        item->setText(IdColumn, qs(info.id));
        item->setText(VersionColumn, qs(info.version));
        item->setText(FileColumn, qs(info.path));
        item->setToolTip(FileColumn, qs(info.path));

        // A plugin that was refused cannot be turned on here: it would be refused again.
        auto *box = new QCheckBox;
        box->setChecked(!refused(info) && !disabled.count(info.id));
        box->setEnabled(!refused(info) && !info.id.empty());
        box->setToolTip(refused(info) ? tr("This plug-in cannot load: %1").arg(qs(info.error))
                                      : tr("Load this plug-in when Fourveo starts"));
        const int row = int(i);
        connect(box, &QCheckBox::toggled, this,
                [this, row](bool on) { setEnabledAtNextStart(row, on); });
        auto *cell = new QWidget;
        auto *cellLayout = new QHBoxLayout(cell);
        cellLayout->setContentsMargins(4, 0, 4, 0);
        cellLayout->addWidget(box, 0, Qt::AlignCenter);
        m_list->setItemWidget(item, LoadColumn, cell);
        updateStatus(row);
    }
    for (int c = LoadColumn; c < FileColumn; ++c)
        m_list->resizeColumnToContents(c);
    m_list->setColumnWidth(StatusColumn, std::min(m_list->columnWidth(StatusColumn), 260));

    m_details->setWordWrap(true);
    m_details->setTextFormat(Qt::RichText);
    m_details->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_details->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    m_details->setMinimumHeight(120);
    connect(m_list, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem *current) {
        showDetails(current ? m_list->indexOfTopLevelItem(current) : -1);
    });

    auto *note = new QLabel(tr("Changes take effect the next time Fourveo starts: a loaded "
                               "plug-in cannot be unloaded while a scene may use its shapes."));
    note->setWordWrap(true);

    auto *empty = new QLabel(tr("No plug-in files were found. Fourveo looks in the folders of "
                                "FOURVEO_PLUGIN_PATH and in its own plug-in folder."));
    empty->setWordWrap(true);
    empty->setVisible(plugins.empty());

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_list, 3);
    layout->addWidget(empty);
    layout->addWidget(m_details, 1);
    layout->addWidget(note);
    layout->addWidget(buttons);

    if (m_list->topLevelItemCount() > 0)
        m_list->setCurrentItem(m_list->topLevelItem(0));
    else
        showDetails(-1);
}

QCheckBox *PluginManagerDialog::loadBox(int row) const {
    QTreeWidgetItem *item = m_list->topLevelItem(row);
    QWidget *cell = item ? m_list->itemWidget(item, LoadColumn) : nullptr;
    return cell ? cell->findChild<QCheckBox *>() : nullptr;
}

void PluginManagerDialog::setEnabledAtNextStart(int row, bool enabled) {
    const sdk::PluginInfo &info = m_registry.plugins()[std::size_t(row)];
    std::set<std::string> disabled = disabledPluginIds(m_settings);
    if (enabled)
        disabled.erase(info.id);
    else
        disabled.insert(info.id);
    saveDisabledPluginIds(m_settings, disabled);
    // Files with the same id share the setting: their boxes follow.
    for (int other = 0; other < m_list->topLevelItemCount(); ++other) {
        if (m_registry.plugins()[std::size_t(other)].id != info.id)
            continue;
        if (QCheckBox *box = loadBox(other); box && box->isEnabled() && other != row) {
            const QSignalBlocker block(box);
            box->setChecked(enabled);
        }
        updateStatus(other);
    }
    if (m_list->currentItem())
        showDetails(m_list->indexOfTopLevelItem(m_list->currentItem()));
    emit pluginToggled(qs(info.id), enabled);
}

void PluginManagerDialog::updateStatus(int row) {
    const sdk::PluginInfo &info = m_registry.plugins()[std::size_t(row)];
    QTreeWidgetItem *item = m_list->topLevelItem(row);
    const QCheckBox *box = loadBox(row);
    const bool onAtNextStart = box && box->isChecked();
    QString status;
    if (info.loaded)
        status = onAtNextStart ? tr("Loaded") : tr("Loaded; disabled from the next start");
    else if (!info.enabled)
        status = onAtNextStart ? tr("Disabled; loads at the next start") : tr("Disabled");
    else
        status = tr("Refused: %1").arg(qs(info.error));
    item->setText(StatusColumn, status);
    item->setToolTip(StatusColumn, status);
    if (refused(info))
        for (int c = NameColumn; c <= FileColumn; ++c)
            item->setForeground(c, kRefusedColor);
}

void PluginManagerDialog::showDetails(int row) {
    if (row < 0 || row >= int(m_registry.plugins().size())) {
        m_details->clear();
        return;
    }
    const sdk::PluginInfo &info = m_registry.plugins()[std::size_t(row)];
    auto esc = [](const std::string &text) { return qs(text).toHtmlEscaped(); };
    auto line = [](const QString &label, const QString &value) {
        return QStringLiteral("<b>%1</b> %2<br>").arg(label.toHtmlEscaped(), value);
    };
    QString html = QStringLiteral("<p>");
    html += QStringLiteral("<b>%1</b>")
                .arg(info.name.empty() ? tr("(unnamed)").toHtmlEscaped() : esc(info.name));
    if (!info.id.empty())
        html += QStringLiteral(" &nbsp;(%1)").arg(esc(info.id));
    html += QStringLiteral("<br>");
    if (!info.description.empty())
        html += esc(info.description) + QStringLiteral("<br>");
    if (!info.version.empty())
        html += line(tr("Version:"), tr("%1 (compatible with %2 and later)")
                                         .arg(esc(info.version), esc(info.compatVersion)));
    // No version: the metadata could not be read, so the range is unknown.
    if (!info.version.empty())
        html += line(tr("Plug-in API:"), tr("%1 to %2 (this Fourveo: %3)")
                                             .arg(info.compatApiVersion)
                                             .arg(info.apiVersion)
                                             .arg(sdk::kApiVersion));
    html += line(tr("File:"), esc(info.path));

    if (info.loaded) {
        QStringList provides;
        QStringList generators;
        for (const std::string &id : info.shapeGenerators) {
            const sdk::ShapeGenerator *g = m_registry.shapeGenerator(id);
            generators << (g ? QStringLiteral("%1 (%2)").arg(esc(g->label()), esc(id)) : esc(id));
        }
        auto formats = [&](const std::vector<std::string> &ids, bool import) {
            QStringList out;
            for (const std::string &id : ids) {
                const sdk::MeshImporter *i = import ? m_registry.importer(id) : nullptr;
                const sdk::MeshExporter *e = import ? nullptr : m_registry.exporter(id);
                if (!i && !e) {
                    out << esc(id);
                    continue;
                }
                const sdk::FileFormat f = i ? i->format() : e->format();
                QStringList extensions;
                for (const std::string &e : f.extensions)
                    extensions << QStringLiteral("*.") + esc(e);
                out << QStringLiteral("%1 (%2)").arg(esc(f.name),
                                                     extensions.join(QLatin1Char(' ')));
            }
            return out;
        };
        if (!generators.isEmpty())
            provides << tr("shape generators: %1").arg(generators.join(QStringLiteral(", ")));
        if (const QStringList in = formats(info.importers, true); !in.isEmpty())
            provides << tr("importers: %1").arg(in.join(QStringLiteral(", ")));
        if (const QStringList out = formats(info.exporters, false); !out.isEmpty())
            provides << tr("exporters: %1").arg(out.join(QStringLiteral(", ")));
        html += line(tr("Provides:"),
                     provides.isEmpty() ? tr("nothing") : provides.join(QStringLiteral("; ")));
    } else {
        html += line(tr("Provides:"), tr("known once it is loaded"));
    }
    if (refused(info))
        html += line(tr("Status:"), QStringLiteral("<span style=\"color:%1\">%2</span>")
                                        .arg(kRefusedColor.name(), esc(info.error)));
    else
        html += line(tr("Status:"), m_list->topLevelItem(row)->text(StatusColumn).toHtmlEscaped());
    html += QStringLiteral("</p>");
    m_details->setText(html);
}

} // namespace fourveo::ui
