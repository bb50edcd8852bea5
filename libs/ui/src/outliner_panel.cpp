#include <fourveo/ui/outliner_model.h>
#include <fourveo/ui/outliner_panel.h>

#include <fourveo/document/actions.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>

#include <QAction>
#include <QApplication>
#include <QKeyEvent>
#include <QMenu>
#include <QTreeView>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace fourveo::ui {

using doc::kNoNode;
using doc::NodeId;

namespace {

bool contains(const std::vector<NodeId> &ids, NodeId id) {
    return std::find(ids.begin(), ids.end(), id) != ids.end();
}

/// The keys the outliner handles itself (and takes before any window shortcut).
enum class Key { None, Delete, Duplicate, Group, ToggleVisibility, Show };

Key outlinerKey(const QKeyEvent &event) {
    const Qt::KeyboardModifiers modifiers = event.modifiers() & ~Qt::KeypadModifier;
    if (modifiers == Qt::NoModifier) {
        if (event.key() == Qt::Key_Delete || event.key() == Qt::Key_Backspace)
            return Key::Delete;
        if (event.key() == Qt::Key_H)
            return Key::ToggleVisibility;
    }
    if (modifiers == Qt::ShiftModifier && event.key() == Qt::Key_H)
        return Key::Show;
    if (modifiers == Qt::ControlModifier && event.key() == Qt::Key_D)
        return Key::Duplicate;
    if (modifiers == Qt::ControlModifier && event.key() == Qt::Key_G)
        return Key::Group;
    return Key::None;
}

} // namespace

OutlinerPanel::OutlinerPanel(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent)
    : QWidget(parent)
    , m_scene(scene)
    , m_selection(selection) {
    m_model = new OutlinerModel(scene, this);
    m_view = new QTreeView(this);
    m_view->setObjectName(QStringLiteral("outlinerView"));
    m_view->setModel(m_model);
    m_view->setHeaderHidden(true);
    m_view->setUniformRowHeights(true);
    m_view->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_view->setDragEnabled(true);
    m_view->setAcceptDrops(true);
    m_view->setDropIndicatorShown(true);
    m_view->setDragDropMode(QAbstractItemView::InternalMove);
    m_view->setDefaultDropAction(Qt::MoveAction);
    m_view->setContextMenuPolicy(Qt::CustomContextMenu);
    m_view->installEventFilter(this);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_view);

    m_menu = new QMenu(this);
    auto add = [this](const QString &text, const QKeySequence &shortcut, auto slot) {
        auto *action = new QAction(text, this);
        // Shown in the menu; the keys themselves are handled by eventFilter while the tree has
        // the focus, so they never clash with the main window's shortcuts.
        action->setShortcut(shortcut);
        action->setShortcutContext(Qt::WidgetShortcut);
        connect(action, &QAction::triggered, this, slot);
        m_menu->addAction(action);
        m_actions.push_back(action);
    };
    add(tr("Rename"), QKeySequence(Qt::Key_F2), &OutlinerPanel::renameCurrent);
    add(tr("Delete"), QKeySequence(QKeySequence::Delete), &OutlinerPanel::deleteSelected);
    add(tr("Duplicate"), QKeySequence(Qt::CTRL | Qt::Key_D), &OutlinerPanel::duplicateSelected);
    add(tr("Group"), QKeySequence(Qt::CTRL | Qt::Key_G), &OutlinerPanel::groupSelected);
    add(tr("Ungroup"), QKeySequence(), &OutlinerPanel::ungroupSelected);
    add(tr("Hide"), QKeySequence(Qt::Key_H), [this] { setSelectedVisible(false); });
    add(tr("Show"), QKeySequence(Qt::SHIFT | Qt::Key_H), [this] { setSelectedVisible(true); });
    m_menu->insertSeparator(action(Action::Hide));

    connect(m_view, &QWidget::customContextMenuRequested, this, [this](const QPoint &pos) {
        // Right-clicking an unselected row picks it, as in Maya.
        const NodeId id = OutlinerModel::nodeId(m_view->indexAt(pos));
        if (id != kNoNode && !m_selection.isSelected(id))
            m_selection.setSelection({id});
        contextMenu()->popup(m_view->viewport()->mapToGlobal(pos));
    });
    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &OutlinerPanel::onViewSelectionChanged);
    connect(&m_selection, &doc::SelectionModel::selectionChanged, this,
            &OutlinerPanel::onDocumentSelectionChanged);
    connect(&m_selection, &doc::SelectionModel::currentChanged, this,
            &OutlinerPanel::onDocumentSelectionChanged);
    connect(m_view, &QTreeView::expanded, this,
            [this](const QModelIndex &index) { m_expanded.insert(OutlinerModel::nodeId(index)); });
    connect(m_view, &QTreeView::collapsed, this,
            [this](const QModelIndex &index) { m_expanded.erase(OutlinerModel::nodeId(index)); });
    connect(m_model, &QAbstractItemModel::rowsInserted, this, &OutlinerPanel::onRowsInserted);
    // A loaded file may give old ids to other nodes.
    connect(m_model, &QAbstractItemModel::modelReset, this, [this] { m_expanded.clear(); });
    connect(m_model, &OutlinerModel::editRefused, this, &OutlinerPanel::editRefused);

    onDocumentSelectionChanged();
}

OutlinerPanel::~OutlinerPanel() = default;

QAction *OutlinerPanel::action(Action which) const {
    return m_actions[std::size_t(which)];
}

QMenu *OutlinerPanel::contextMenu() {
    updateActions();
    return m_menu;
}

std::vector<NodeId> OutlinerPanel::selectedIds() const {
    return m_selection.selected();
}

void OutlinerPanel::updateActions() {
    const std::vector<NodeId> ids = selectedIds();
    bool anyGroup = false, anyShown = false, anyHidden = false;
    for (NodeId id : ids) {
        const doc::Node *node = m_scene.node(id);
        if (!node)
            continue;
        anyGroup = anyGroup || node->type() == doc::NodeType::Group;
        if (node->hasChannel(doc::Channel::Visibility)) {
            const bool visible = m_model->isNodeVisible(id);
            anyShown = anyShown || visible;
            anyHidden = anyHidden || !visible;
        }
    }
    const bool any = !ids.empty();
    action(Action::Rename)->setEnabled(m_selection.current() != kNoNode || any);
    action(Action::Delete)->setEnabled(any);
    action(Action::Duplicate)->setEnabled(any);
    action(Action::Group)->setEnabled(any);
    action(Action::Ungroup)->setEnabled(anyGroup);
    action(Action::Hide)->setEnabled(anyShown);
    action(Action::Show)->setEnabled(anyHidden);
}

void OutlinerPanel::onViewSelectionChanged() {
    if (m_syncing)
        return;
    std::vector<NodeId> picked;
    for (const QModelIndex &index : m_view->selectionModel()->selectedRows(0))
        picked.push_back(OutlinerModel::nodeId(index));
    // Keep the document's selection order: what stays keeps its place, new picks go last, and
    // the row the user clicked last (the view's current) is the current node.
    std::vector<NodeId> ordered;
    for (NodeId id : m_selection.selected())
        if (contains(picked, id))
            ordered.push_back(id);
    for (NodeId id : picked)
        if (!contains(ordered, id))
            ordered.push_back(id);
    const NodeId current = OutlinerModel::nodeId(m_view->currentIndex());
    const auto it = std::find(ordered.begin(), ordered.end(), current);
    if (it != ordered.end())
        std::rotate(it, it + 1, ordered.end());
    m_syncing = true;
    m_selection.setSelection(ordered);
    m_syncing = false;
}

void OutlinerPanel::onDocumentSelectionChanged() {
    if (m_syncing)
        return;
    m_syncing = true;
    QItemSelection rows;
    for (NodeId id : m_selection.selected()) {
        const QModelIndex index = m_model->indexOf(id);
        if (index.isValid())
            rows.select(index, index);
    }
    QItemSelectionModel *selection = m_view->selectionModel();
    selection->select(rows, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    const QModelIndex current = m_model->indexOf(m_selection.current());
    if (current.isValid()) {
        selection->setCurrentIndex(current, QItemSelectionModel::NoUpdate);
        m_view->scrollTo(current); // opens the parents of a node picked in a viewport
    }
    m_syncing = false;
}

void OutlinerPanel::onRowsInserted(const QModelIndex &parent, int first, int last) {
    for (int row = first; row <= last; ++row)
        restoreExpanded(m_model->index(row, 0, parent));
}

void OutlinerPanel::restoreExpanded(const QModelIndex &index) {
    if (m_expanded.count(OutlinerModel::nodeId(index)))
        m_view->expand(index);
    for (int row = 0, rows = m_model->rowCount(index); row < rows; ++row)
        restoreExpanded(m_model->index(row, 0, index));
}

bool OutlinerPanel::eventFilter(QObject *watched, QEvent *event) {
    if (watched == m_view &&
        (event->type() == QEvent::KeyPress || event->type() == QEvent::ShortcutOverride)) {
        const Key key = outlinerKey(*static_cast<QKeyEvent *>(event));
        // While a name is edited its editor has the focus, and keys it leaves come up here.
        const QWidget *focus = QApplication::focusWidget();
        const bool editing = focus && focus != m_view && m_view->isAncestorOf(focus);
        if (key == Key::None || editing)
            return QWidget::eventFilter(watched, event);
        if (event->type() == QEvent::ShortcutOverride) {
            event->accept(); // the key press comes to the tree, not to a window shortcut
            return true;
        }
        switch (key) {
        case Key::Delete:
            deleteSelected();
            break;
        case Key::Duplicate:
            duplicateSelected();
            break;
        case Key::Group:
            groupSelected();
            break;
        case Key::ToggleVisibility:
            toggleSelectedVisibility();
            break;
        case Key::Show:
            setSelectedVisible(true);
            break;
        case Key::None:
            break;
        }
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

void OutlinerPanel::renameCurrent() {
    NodeId id = m_selection.current();
    if (id == kNoNode && !m_selection.selected().empty())
        id = m_selection.selected().back();
    const QModelIndex index = m_model->indexOf(id);
    if (!index.isValid())
        return;
    m_view->setFocus();
    m_view->scrollTo(index);
    m_view->edit(index);
}

void OutlinerPanel::deleteSelected() {
    const std::vector<NodeId> ids = selectedIds();
    if (ids.empty())
        return;
    std::string error;
    if (!m_scene.push(new doc::DeleteNodesCommand(m_scene, ids), &error))
        emit editRefused(tr("Cannot delete: %1").arg(QString::fromStdString(error)));
}

void OutlinerPanel::duplicateSelected() {
    const std::vector<NodeId> ids = selectedIds();
    if (ids.empty())
        return;
    auto *command = new doc::DuplicateNodesCommand(m_scene, ids);
    const std::vector<NodeId> copies = command->duplicates();
    std::string error;
    if (!m_scene.push(command, &error)) {
        emit editRefused(tr("Cannot duplicate: %1").arg(QString::fromStdString(error)));
        return;
    }
    m_selection.setSelection(copies);
}

void OutlinerPanel::groupSelected() {
    const std::vector<NodeId> ids = selectedIds();
    if (ids.empty())
        return;
    std::string error;
    const NodeId group = doc::groupNodes(m_scene, ids, "group", &error);
    if (group == kNoNode) {
        emit editRefused(tr("Cannot group: %1").arg(QString::fromStdString(error)));
        return;
    }
    m_selection.setSelection({group});
}

void OutlinerPanel::ungroupSelected() {
    std::vector<NodeId> groups, children;
    for (NodeId id : selectedIds()) {
        const doc::Node *node = m_scene.node(id);
        if (!node || node->type() != doc::NodeType::Group)
            continue;
        std::vector<NodeId> kids;
        for (std::size_t i = 0; i < node->childCount(); ++i)
            kids.push_back(node->child(i)->id());
        // The check ungroupNode makes, made first so the step below is never empty.
        if (!kids.empty()) {
            const doc::ReparentNodesCommand check(m_scene, kids, node->parentId(), true,
                                                  node->indexInParent());
            if (!check.isValid()) {
                emit editRefused(
                    tr("Cannot ungroup: %1").arg(QString::fromStdString(check.error())));
                continue;
            }
        }
        groups.push_back(id);
        children.insert(children.end(), kids.begin(), kids.end());
    }
    if (groups.empty())
        return;
    QUndoStack *stack = m_scene.undoStack();
    stack->beginMacro(tr("Ungroup")); // several groups are one step
    for (NodeId group : groups) {
        std::string error;
        if (!doc::ungroupNode(m_scene, group, &error))
            emit editRefused(tr("Cannot ungroup: %1").arg(QString::fromStdString(error)));
    }
    stack->endMacro();
    m_selection.setSelection(children);
}

void OutlinerPanel::toggleSelectedVisibility() {
    bool anyShown = false;
    for (NodeId id : selectedIds()) {
        const doc::Node *node = m_scene.node(id);
        if (node && node->hasChannel(doc::Channel::Visibility) && m_model->isNodeVisible(id))
            anyShown = true;
    }
    setSelectedVisible(!anyShown);
}

void OutlinerPanel::setSelectedVisible(bool visible) {
    m_model->setNodesVisible(selectedIds(), visible);
}

} // namespace fourveo::ui
