#pragma once
// Edit > Preferences: keymap, autosave interval and language; OK keeps the edits, Cancel drops
// them. The caller saves preferences() and applies them (the language at the next start).
#include <fourveo/ui/preferences.h>

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QSpinBox;

namespace fourveo::ui {

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(const Preferences &preferences, QWidget *parent = nullptr);

    /// The values as the fields show them now.
    Preferences preferences() const;

    QComboBox *keymapBox() const { return m_keymap; }
    QSpinBox *autosaveBox() const { return m_autosave; }
    QComboBox *languageBox() const { return m_language; }
    QDialogButtonBox *buttonBox() const { return m_buttons; }

private:
    QComboBox *m_keymap;
    QSpinBox *m_autosave;
    QComboBox *m_language;
    QDialogButtonBox *m_buttons;
};

} // namespace fourveo::ui
