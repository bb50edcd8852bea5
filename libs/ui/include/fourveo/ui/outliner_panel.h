#pragma once
// The outliner dock's widget: the scene tree in a QTreeView (OutlinerModel), its selection kept
// in step with the studio's doc::SelectionModel both ways, Maya's outliner keys (double-click or
// F2 rename, Delete, H hide/show) and a context menu. Every edit is one undo step.
#include <fourveo/document/types.h>

#include <QWidget>

#include <unordered_set>
#include <vector>

class QAction;
class QItemSelection;
class QMenu;
class QModelIndex;
class QTreeView;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

namespace fourveo::ui {

class NodeEditActions;
class OutlinerModel;

class OutlinerPanel : public QWidget {
    Q_OBJECT
public:
    /// The context menu's entries, in menu order.
    enum class Action { Rename, Delete, Duplicate, Group, Ungroup, Hide, Show };

    OutlinerPanel(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent = nullptr);
    ~OutlinerPanel() override;

    QTreeView *view() const { return m_view; }
    OutlinerModel *model() const { return m_model; }
    /// The action behind a context-menu entry; all but Rename are editActions()'.
    QAction *action(Action which) const;
    /// The node edits shared with the main window's Edit menu (node_edit_actions.h).
    NodeEditActions *editActions() const { return m_editActions; }
    /// The context menu with its entries enabled for the current selection (not shown).
    QMenu *contextMenu();

public slots:
    /// Opens the name editor on the current node.
    void renameCurrent();

signals:
    /// Why an edit was refused, for the status bar.
    void editRefused(const QString &message);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void onViewSelectionChanged();
    void onDocumentSelectionChanged();
    void onRowsInserted(const QModelIndex &parent, int first, int last);
    void restoreExpanded(const QModelIndex &index);
    void updateActions();
    std::vector<doc::NodeId> selectedIds() const;

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    OutlinerModel *m_model = nullptr;
    QTreeView *m_view = nullptr;
    QMenu *m_menu = nullptr;
    NodeEditActions *m_editActions = nullptr;
    QAction *m_rename = nullptr;
    /// Expanded nodes by id, so a subtree that comes back (undo of a delete) opens as it was.
    std::unordered_set<doc::NodeId> m_expanded;
    bool m_syncing = false; ///< copying one selection into the other: no echo back
};

} // namespace fourveo::ui
