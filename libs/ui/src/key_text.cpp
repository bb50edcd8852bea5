#include "key_text.h"

#include <QAction>
#include <QCoreApplication>
#include <QStringList>

namespace fourveo::ui {

namespace {

/// The property that holds an action's tip without its keys.
constexpr const char *kTipProperty = "fourveoTipWithoutKeys";

void updateTips(QAction *action) {
    const QString text = action->property(kTipProperty).toString();
    const QList<QKeySequence> keys = action->shortcuts();
    const QString tip =
        keys.isEmpty()
            ? text
            : QCoreApplication::translate("fourveo::ui::keys", "%1 (%2)").arg(text, keysText(keys));
    // Setting the same tip again emits nothing, so the update below does not run again.
    if (action->toolTip() != tip)
        action->setToolTip(tip);
    if (action->statusTip() != tip)
        action->setStatusTip(tip);
}

} // namespace

QString keysText(const QList<QKeySequence> &keys) {
    QStringList names;
    for (const QKeySequence &k : keys)
        names << k.toString(QKeySequence::NativeText);
    return names.join(QCoreApplication::translate("fourveo::ui::keys", " or "));
}

void showShortcutsInTips(QAction *action, const QString &text) {
    const bool watched = action->property(kTipProperty).isValid();
    action->setProperty(kTipProperty, text);
    if (!watched)
        QObject::connect(action, &QAction::changed, action, [action] { updateTips(action); });
    updateTips(action);
}

} // namespace fourveo::ui
