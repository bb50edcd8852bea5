#include <fourveo/ui/preferences.h>

#include <QSettings>
#include <QStringList>
#include <QtDebug>

namespace fourveo::ui {

namespace {

// Keymaps are stored by name, not by enum value, so the file stays readable and reordering the
// enum cannot silently swap a user's keymap.
const char *const kKeymapKey = "preferences/keymap";
const char *const kAutosaveKey = "preferences/autosaveMinutes";
const char *const kLanguageKey = "preferences/language";

QString keymapName(KeymapChoice keymap) {
    return keymap == KeymapChoice::Blender ? QStringLiteral("blender") : QStringLiteral("maya");
}

void warnBadValue(const QSettings &settings, const char *key, const QVariant &value,
                  const QString &fallback) {
    qWarning().noquote() << QStringLiteral("%1: %2: unexpected value \"%3\", using %4")
                                .arg(settings.fileName(), QLatin1String(key), value.toString(),
                                     fallback);
}

} // namespace

const QStringList &supportedLanguages() {
    static const QStringList languages{QStringLiteral("en"), QStringLiteral("de")};
    return languages;
}

Preferences loadPreferences(const QSettings &settings) {
    Preferences p;
    const Preferences defaults;

    if (const QVariant v = settings.value(QLatin1String(kKeymapKey)); v.isValid()) {
        const QString name = v.toString().trimmed().toLower();
        if (name == keymapName(KeymapChoice::Maya))
            p.keymap = KeymapChoice::Maya;
        else if (name == keymapName(KeymapChoice::Blender))
            p.keymap = KeymapChoice::Blender;
        else
            warnBadValue(settings, kKeymapKey, v, keymapName(defaults.keymap));
    }

    if (const QVariant v = settings.value(QLatin1String(kAutosaveKey)); v.isValid()) {
        // INI files hand back strings: parse them instead of trusting QVariant::toInt's 0.
        bool ok = false;
        const int minutes = v.toString().trimmed().toInt(&ok);
        if (ok && minutes >= 0 && minutes <= Preferences::kMaxAutosaveMinutes)
            p.autosaveMinutes = minutes;
        else
            warnBadValue(settings, kAutosaveKey, v, QString::number(defaults.autosaveMinutes));
    }

    if (const QVariant v = settings.value(QLatin1String(kLanguageKey)); v.isValid()) {
        const QString code = v.toString().trimmed();
        if (code.isEmpty() || supportedLanguages().contains(code))
            p.language = code;
        else
            warnBadValue(settings, kLanguageKey, v, QStringLiteral("the system language"));
    }
    return p;
}

void savePreferences(QSettings &settings, const Preferences &preferences) {
    settings.setValue(QLatin1String(kKeymapKey), keymapName(preferences.keymap));
    settings.setValue(QLatin1String(kAutosaveKey), preferences.autosaveMinutes);
    settings.setValue(QLatin1String(kLanguageKey), preferences.language);
}

} // namespace fourveo::ui
