#include <fourveo/ui/outliner_panel.h>

#include <fourveo/ui/node_edit_actions.h>
#include <fourveo/ui/outliner_model.h>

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

    // The edits the Edit menu has too, one set of actions (node_edit_actions.h); the tree takes
    // their keys itself while it has the focus (eventFilter), so they never reach a window
    // shortcut twice.
    m_editActions = new NodeEditActions(scene, selection, this);
    connect(m_editActions, &NodeEditActions::editRefused, this, &OutlinerPanel::editRefused);
    m_rename = new QAction(tr("Rename"), this);
    m_rename->setShortcut(QKeySequence(Qt::Key_F2));
    m_rename->setShortcutContext(Qt::WidgetShortcut);
    connect(m_rename, &QAction::triggered, this, &OutlinerPanel::renameCurrent);
    m_menu = new QMenu(this);
    m_menu->addAction(m_rename);
    for (const Action a : {Action::Delete, Action::Duplicate, Action::Group, Action::Ungroup})
        m_menu->addAction(action(a));
    m_menu->addSeparator();
    m_menu->addAction(action(Action::Hide));
    m_menu->addAction(action(Action::Show));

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
    using Kind = NodeEditActions::Kind;
    switch (which) {
    case Action::Rename:
        return m_rename;
    case Action::Delete:
        return m_editActions->action(Kind::Delete);
    case Action::Duplicate:
        return m_editActions->action(Kind::Duplicate);
    case Action::Group:
        return m_editActions->action(Kind::Group);
    case Action::Ungroup:
        return m_editActions->action(Kind::Ungroup);
    case Action::Hide:
        return m_editActions->action(Kind::Hide);
    case Action::Show:
        return m_editActions->action(Kind::Show);
    }
    return nullptr;
}

QMenu *OutlinerPanel::contextMenu() {
    updateActions();
    return m_menu;
}

std::vector<NodeId> OutlinerPanel::selectedIds() const {
    return m_selection.selected();
}

void OutlinerPanel::updateActions() {
    m_editActions->updateEnabled();
    m_rename->setEnabled(m_selection.current() != kNoNode || !selectedIds().empty());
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
            m_editActions->deleteSelected();
            break;
        case Key::Duplicate:
            m_editActions->duplicateSelected();
            break;
        case Key::Group:
            m_editActions->groupSelected();
            break;
        case Key::ToggleVisibility:
            m_editActions->toggleSelectedVisibility();
            break;
        case Key::Show:
            m_editActions->setSelectedVisible(true);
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

} // namespace fourveo::ui
