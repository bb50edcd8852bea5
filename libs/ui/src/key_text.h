#pragma once
// Keys where the studio names them in its own texts (tool tips, the graph editor's buttons), in
// the words the menus use: QKeySequence's native text, which Qt's catalogue translates ("Entf",
// "Strg+Z", "Leertaste" in German).
#include <QKeySequence>
#include <QList>
#include <QString>

class QAction;

namespace fourveo::ui {

/// "Alt+V or Space": each key sequence's native text, joined by a translated "or".
QString keysText(const QList<QKeySequence> &keys);

/// Gives `action` the tool tip and status tip "`text` (its keys)", or `text` alone while it has
/// none, and keeps them so when its shortcuts change (the keymap preference) or its text does
/// (QAction::setText resets a tool tip that was never set apart from it).
void showShortcutsInTips(QAction *action, const QString &text);

} // namespace fourveo::ui
