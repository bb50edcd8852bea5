#pragma once
// Keys in the studio's number fields (the channel box's cells, the timeline's and the graph
// editor's fields), as in Maya: a field is being edited once something is typed into it. Until
// then the studio's shortcuts work with the focus in it — S keys, Ctrl+Z undoes the document —
// and a shortcut's letter never lands in the field (no "0s"). Esc gives up what was typed.
#include <functional>

class QLineEdit;
class QWidget;

namespace fourveo::ui {

/// Filters the keys that reach `field` for as long as it lives; `edit` is its text (the field
/// itself, or a spin box's line edit: a spin box hands keys to its line edit directly, so the
/// filter must sit on the spin box). `revert` (may be empty) runs on Esc, to show the field's
/// value again; the field is then no longer being edited.
void installNumberFieldKeys(QWidget *field, QLineEdit *edit, std::function<void()> revert = {});

} // namespace fourveo::ui
