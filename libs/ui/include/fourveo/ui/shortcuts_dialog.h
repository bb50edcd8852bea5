#pragma once
// Help > Keyboard Shortcuts: every binding of the active keymap — the menus' shortcuts (Set Key,
// playback, the edits) and the viewports' keys and mouse drags — grouped, in a list that a search
// field narrows to the rows whose action or keys contain what is typed.
#include <QDialog>
#include <QString>

#include <vector>

class QLineEdit;
class QTreeWidget;

namespace fourveo::ui {

struct ShortcutEntry {
    QString group;  ///< "Animate", "Camera", ...
    QString action; ///< what it does
    QString keys;   ///< as the user presses them ("S", "Alt+LMB drag")
};

class ShortcutsDialog : public QDialog {
    Q_OBJECT
public:
    ShortcutsDialog(const QString &keymapName, const std::vector<ShortcutEntry> &entries,
                    QWidget *parent = nullptr);

    QLineEdit *searchField() const { return m_search; }
    QTreeWidget *list() const { return m_list; }
    /// The rows the search leaves shown, as "action: keys".
    QStringList shownRows() const;

private:
    void applySearch(const QString &text);

    QLineEdit *m_search = nullptr;
    QTreeWidget *m_list = nullptr;
};

} // namespace fourveo::ui
