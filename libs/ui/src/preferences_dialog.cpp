#include <fourveo/ui/preferences_dialog.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace fourveo::ui {

PreferencesDialog::PreferencesDialog(const Preferences &preferences, QWidget *parent)
    : QDialog(parent)
    , m_keymap(new QComboBox)
    , m_autosave(new QSpinBox)
    , m_language(new QComboBox)
    , m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel)) {
    setWindowTitle(tr("Preferences"));

    m_keymap->addItem(tr("Maya"), int(KeymapChoice::Maya));
    m_keymap->addItem(tr("Blender"), int(KeymapChoice::Blender));
    m_keymap->setCurrentIndex(std::max(0, m_keymap->findData(int(preferences.keymap))));

    m_autosave->setRange(0, Preferences::kMaxAutosaveMinutes);
    m_autosave->setSpecialValueText(tr("Off"));
    m_autosave->setSuffix(tr(" min"));
    m_autosave->setValue(preferences.autosaveMinutes);

    // Language names are written in their own language, so a user who cannot read the current
    // one still finds theirs; translators keep them as they are.
    m_language->addItem(tr("System"), QString());
    //: The language's own name: keep it untranslated.
    m_language->addItem(tr("English"), QStringLiteral("en"));
    //: The language's own name: keep it untranslated.
    m_language->addItem(tr("Deutsch"), QStringLiteral("de"));
    // A code the list does not offer shows as System, which is what the studio would use.
    m_language->setCurrentIndex(std::max(0, m_language->findData(preferences.language)));

    auto *languageNote = new QLabel(tr("The language applies at the next start."));
    languageNote->setWordWrap(true);

    auto *form = new QFormLayout;
    form->addRow(tr("Keymap"), m_keymap);
    form->addRow(tr("Autosave every"), m_autosave);
    form->addRow(tr("Language"), m_language);
    form->addRow(QString(), languageNote);

    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_buttons);
}

Preferences PreferencesDialog::preferences() const {
    Preferences p;
    p.keymap = KeymapChoice(m_keymap->currentData().toInt());
    p.autosaveMinutes = m_autosave->value();
    p.language = m_language->currentData().toString();
    return p;
}

} // namespace fourveo::ui
