#pragma once
// The node edits the Edit menu and the outliner's context menu both offer — Delete, Duplicate,
// Group, Ungroup, Hide, Show and Hide / Show Selection — as one set of QActions on the studio's
// selection. The main window puts them in its Edit menu (with the keymap's shortcuts), the
// outliner in its context menu; both trigger the same action, so the two can never disagree.
// The edits themselves are the document's (doc::groupNodes, doc::ungroupNodes,
// doc::setNodesVisible, the node commands); a refusal comes out of editRefused().
#include <fourveo/document/types.h>

#include <QObject>

#include <array>
#include <vector>

class QAction;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

namespace fourveo::ui {

class NodeEditActions : public QObject {
    Q_OBJECT
public:
    enum class Kind { Delete, Duplicate, Group, Ungroup, Hide, Show, ToggleVisibility };

    NodeEditActions(doc::Scene &scene, doc::SelectionModel &selection, QObject *parent = nullptr);

    QAction *action(Kind kind) const { return m_actions[std::size_t(kind)]; }

public slots:
    void deleteSelected();
    /// Copies the selected nodes and selects the copies.
    void duplicateSelected();
    /// Puts the selected nodes under a new group and selects it.
    void groupSelected();
    /// Dissolves the selected groups (other nodes stay) and selects their former children.
    void ungroupSelected();
    /// Maya's H: hides the selection when any of it is shown, else shows it.
    void toggleSelectedVisibility();
    void setSelectedVisible(bool visible);
    /// Enables each action for the current selection (done on every selection or scene change).
    void updateEnabled();

signals:
    /// Why an edit was refused, for the status bar.
    void editRefused(const QString &message);

private:
    QAction *make(Kind kind, const QString &text, void (NodeEditActions::*slot)());
    /// Emits editRefused with "`what`: `error`" when `ok` is false.
    bool report(bool ok, const QString &what, const std::string &error);

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    std::array<QAction *, 7> m_actions{};
};

} // namespace fourveo::ui
