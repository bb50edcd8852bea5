#pragma once
// The studio's shortcuts for each keymap preset (Preferences > Keymap). The viewports' own keys
// (Q W E R tools, [ ] and I J K L U O for 4D, G M P 1-4) are the same in both presets, so
// neither table uses them; the menus show whichever table is active.
#include <fourveo/ui/preferences.h>

#include <QKeySequence>
#include <QList>

namespace fourveo::ui {

/// The actions whose keys depend on the preset.
enum class StudioAction {
    SelectAll,
    Delete,
    Duplicate,
    Hide,
    SetKey,
    DeleteKeys,
    Play,
    StepBack,
    StepForward,
    PreviousKey,
    NextKey,
    GoToStart,
    GoToEnd,
};
constexpr int kStudioActionCount = int(StudioAction::GoToEnd) + 1;

/// Maya: Ctrl+A, Delete, Ctrl+D, H, S, Alt+V or Space, Alt+, / Alt+., , / . for the keys,
/// Shift+Alt+V to the start. Blender: A, X or Delete, Shift+D, H, S (I turns the 4D view),
/// Alt+I, Space, Left / Right, Down / Up for the keys, Shift+Left / Shift+Right.
/// An action may have no key in a preset (an empty list).
QList<QKeySequence> shortcutsFor(KeymapChoice keymap, StudioAction action);

} // namespace fourveo::ui
