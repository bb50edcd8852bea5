#pragma once
// Edit > Preferences: the few studio settings a user picks once (keymap, autosave, language),
// kept in the application's QSettings. libs/ui does not expose libs/viz, so the keymap is this
// layer's own enum; the main window maps it to viz::KeymapPreset.
#include <QString>
#include <QStringList>

class QSettings;

namespace fourveo::ui {

enum class KeymapChoice { Maya, Blender };

struct Preferences {
    static constexpr int kDefaultAutosaveMinutes = 3;
    static constexpr int kMaxAutosaveMinutes = 120;

    KeymapChoice keymap = KeymapChoice::Maya;
    /// 0 turns autosave off; otherwise 1..kMaxAutosaveMinutes.
    int autosaveMinutes = kDefaultAutosaveMinutes;
    /// "" follows the system locale; otherwise one of supportedLanguages(). Read at start-up only.
    QString language;

    bool operator==(const Preferences &) const = default;
};

/// The language codes the studio ships ("en", "de"), in the order the dialog lists them.
const QStringList &supportedLanguages();

/// Reads the preferences; a missing key gives its default, and an unknown or out-of-range value
/// gives its default with a warning naming the settings file and key.
Preferences loadPreferences(const QSettings &settings);
void savePreferences(QSettings &settings, const Preferences &preferences);

} // namespace fourveo::ui
