#include <fourveo/ui/node_edit_actions.h>

#include <fourveo/document/actions.h>
#include <fourveo/document/change_event.h>
#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>

#include <QAction>

namespace fourveo::ui {

NodeEditActions::NodeEditActions(doc::Scene &scene, doc::SelectionModel &selection, QObject *parent)
    : QObject(parent)
    , m_scene(scene)
    , m_selection(selection) {
    make(Kind::Delete, tr("&Delete"), &NodeEditActions::deleteSelected);
    make(Kind::Duplicate, tr("D&uplicate"), &NodeEditActions::duplicateSelected);
    make(Kind::Group, tr("&Group"), &NodeEditActions::groupSelected);
    make(Kind::Ungroup, tr("U&ngroup"), &NodeEditActions::ungroupSelected);
    make(Kind::Hide, tr("&Hide"), nullptr);
    make(Kind::Show, tr("&Show"), nullptr);
    make(Kind::ToggleVisibility, tr("&Hide / Show Selection"),
         &NodeEditActions::toggleSelectedVisibility);
    connect(action(Kind::Hide), &QAction::triggered, this, [this] { setSelectedVisible(false); });
    connect(action(Kind::Show), &QAction::triggered, this, [this] { setSelectedVisible(true); });
    // Maya's keys; the main window replaces them with its keymap's.
    action(Kind::Delete)->setShortcut(QKeySequence(QKeySequence::Delete));
    action(Kind::Duplicate)->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    action(Kind::Group)->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_G));
    action(Kind::Ungroup)->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_G));
    action(Kind::Hide)->setShortcut(QKeySequence(Qt::Key_H));
    action(Kind::Show)->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_H));
    action(Kind::ToggleVisibility)->setShortcut(QKeySequence(Qt::Key_H));
    for (QAction *a : m_actions)
        a->setShortcutContext(Qt::WidgetShortcut); // shown in menus; a window makes them global
    connect(&m_selection, &doc::SelectionModel::selectionChanged, this,
            &NodeEditActions::updateEnabled);
    // Not on every frame of playback: only Hide and Show depend on the frame (an animated
    // visibility), and the outliner updates them when it opens its menu, their only place.
    connect(&m_scene, &doc::Scene::changed, this, &NodeEditActions::updateEnabled);
    updateEnabled();
}

QAction *NodeEditActions::make(Kind kind, const QString &text, void (NodeEditActions::*slot)()) {
    auto *a = new QAction(text, this);
    if (slot)
        connect(a, &QAction::triggered, this, slot);
    m_actions[std::size_t(kind)] = a;
    return a;
}

bool NodeEditActions::report(bool ok, const QString &what, const std::string &error) {
    if (!ok)
        emit editRefused(what.arg(QString::fromStdString(error)));
    return ok;
}

void NodeEditActions::updateEnabled() {
    const std::vector<doc::NodeId> &ids = m_selection.selected();
    bool anyGroup = false, anyShown = false, anyHidden = false;
    for (const doc::NodeId id : ids) {
        const doc::Node *node = m_scene.node(id);
        if (!node)
            continue;
        anyGroup = anyGroup || node->type() == doc::NodeType::Group;
        if (node->hasChannel(doc::Channel::Visibility)) {
            const bool visible = doc::isNodeVisible(m_scene, id);
            anyShown = anyShown || visible;
            anyHidden = anyHidden || !visible;
        }
    }
    const bool any = !ids.empty();
    action(Kind::Delete)->setEnabled(any);
    action(Kind::Duplicate)->setEnabled(any);
    action(Kind::Group)->setEnabled(any);
    action(Kind::Ungroup)->setEnabled(anyGroup);
    action(Kind::Hide)->setEnabled(anyShown);
    action(Kind::Show)->setEnabled(anyHidden);
    action(Kind::ToggleVisibility)->setEnabled(anyShown || anyHidden);
}

void NodeEditActions::deleteSelected() {
    const std::vector<doc::NodeId> ids = m_selection.selected();
    if (ids.empty())
        return;
    std::string error;
    report(m_scene.push(new doc::DeleteNodesCommand(m_scene, ids), &error), tr("Cannot delete: %1"),
           error);
}

void NodeEditActions::duplicateSelected() {
    const std::vector<doc::NodeId> ids = m_selection.selected();
    if (ids.empty())
        return;
    auto *command = new doc::DuplicateNodesCommand(m_scene, ids);
    const std::vector<doc::NodeId> copies = command->duplicates();
    std::string error;
    if (report(m_scene.push(command, &error), tr("Cannot duplicate: %1"), error))
        m_selection.setSelection(copies);
}

void NodeEditActions::groupSelected() {
    const std::vector<doc::NodeId> ids = m_selection.selected();
    if (ids.empty())
        return;
    std::string error;
    const doc::NodeId group = doc::groupNodes(m_scene, ids, "group", &error);
    if (report(group != doc::kNoNode, tr("Cannot group: %1"), error))
        m_selection.setSelection({group});
}

void NodeEditActions::ungroupSelected() {
    std::vector<doc::NodeId> children;
    std::string error;
    const bool ok = doc::ungroupNodes(m_scene, m_selection.selected(), &children, &error);
    report(ok, tr("Cannot ungroup: %1"), error);
    if (!children.empty())
        m_selection.setSelection(children);
}

void NodeEditActions::toggleSelectedVisibility() {
    bool anyShown = false;
    for (const doc::NodeId id : m_selection.selected()) {
        const doc::Node *node = m_scene.node(id);
        if (node && node->hasChannel(doc::Channel::Visibility) && doc::isNodeVisible(m_scene, id))
            anyShown = true;
    }
    setSelectedVisible(!anyShown);
}

void NodeEditActions::setSelectedVisible(bool visible) {
    std::string error;
    report(doc::setNodesVisible(m_scene, m_selection.selected(), visible, &error),
           tr("Cannot change the visibility: %1"), error);
}

} // namespace fourveo::ui
