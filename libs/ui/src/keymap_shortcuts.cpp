#include <fourveo/ui/keymap_shortcuts.h>

namespace fourveo::ui {

namespace {

QList<QKeySequence> keys(std::initializer_list<const char *> texts) {
    QList<QKeySequence> out;
    for (const char *t : texts)
        out << QKeySequence(QString::fromLatin1(t));
    return out;
}

QList<QKeySequence> maya(StudioAction action) {
    switch (action) {
    case StudioAction::SelectAll:
        return keys({"Ctrl+A"});
    case StudioAction::Delete:
        return keys({"Del", "Backspace"});
    case StudioAction::Duplicate:
        return keys({"Ctrl+D"});
    case StudioAction::Hide:
        return keys({"H"});
    case StudioAction::SetKey:
        return keys({"S"});
    case StudioAction::DeleteKeys:
        return {};
    case StudioAction::Play:
        return keys({"Alt+V", "Space"});
    case StudioAction::StepBack:
        return keys({"Alt+,"});
    case StudioAction::StepForward:
        return keys({"Alt+."});
    case StudioAction::PreviousKey:
        return keys({","});
    case StudioAction::NextKey:
        return keys({"."});
    case StudioAction::GoToStart:
        return keys({"Shift+Alt+V"});
    case StudioAction::GoToEnd:
        return {};
    }
    return {};
}

QList<QKeySequence> blender(StudioAction action) {
    switch (action) {
    case StudioAction::SelectAll:
        return keys({"A"});
    case StudioAction::Delete:
        return keys({"X", "Del"});
    case StudioAction::Duplicate:
        return keys({"Shift+D"});
    case StudioAction::Hide:
        return keys({"H"});
    case StudioAction::SetKey:
        return keys({"S"});
    case StudioAction::DeleteKeys:
        return keys({"Alt+I"});
    case StudioAction::Play:
        return keys({"Space"});
    case StudioAction::StepBack:
        return keys({"Left"});
    case StudioAction::StepForward:
        return keys({"Right"});
    case StudioAction::PreviousKey:
        return keys({"Down"});
    case StudioAction::NextKey:
        return keys({"Up"});
    case StudioAction::GoToStart:
        return keys({"Shift+Left"});
    case StudioAction::GoToEnd:
        return keys({"Shift+Right"});
    }
    return {};
}

} // namespace

QList<QKeySequence> shortcutsFor(KeymapChoice keymap, StudioAction action) {
    return keymap == KeymapChoice::Blender ? blender(action) : maya(action);
}

} // namespace fourveo::ui
