#include "timeline_number_field.h"

#include "locale_number.h"
#include "number_field_keys.h"

#include <QLineEdit>
#include <QSignalBlocker>

#include <algorithm>

namespace fourveo::ui {

TimelineNumberField::TimelineNumberField(double minimum, double maximum, int decimals,
                                         QWidget *parent)
    : QDoubleSpinBox(parent) {
    setDecimals(decimals);
    setRange(minimum, maximum);
    // The document changes on editingFinished only: one step per edit, not one per keystroke.
    setKeyboardTracking(false);
    setAccelerated(true);
    // The studio's shortcuts work while the field has the focus and nothing is typed; Esc gives
    // up what was typed (number_field_keys.h).
    installNumberFieldKeys(this, lineEdit(),
                           [this] { lineEdit()->setText(textFromValue(value())); });
}

void TimelineNumberField::showValue(double value) {
    const QSignalBlocker block(this);
    setValue(value);
}

QSize TimelineNumberField::sizeHint() const {
    return narrowed(QDoubleSpinBox::sizeHint());
}

QSize TimelineNumberField::minimumSizeHint() const {
    return narrowed(QDoubleSpinBox::minimumSizeHint());
}

QSize TimelineNumberField::narrowed(QSize size) const {
    // The spin box sizes itself for its range's longest text; swap that text for the sample.
    const QFontMetrics metrics = fontMetrics();
    const int longest = std::max(metrics.horizontalAdvance(textFromValue(minimum())),
                                 metrics.horizontalAdvance(textFromValue(maximum())));
    const int sample = metrics.horizontalAdvance(QStringLiteral("-00000.00"));
    if (longest > sample)
        size.setWidth(size.width() - longest + sample);
    return size;
}

QString TimelineNumberField::textFromValue(double value) const {
    return formatNumber(value, decimals(), locale());
}

double TimelineNumberField::valueFromText(const QString &text) const {
    // QDoubleSpinBox would take "2.25" in German as 225 (the '.' groups thousands there).
    if (const std::optional<double> value = parseNumber(text, locale()))
        return *value;
    return QDoubleSpinBox::valueFromText(text);
}

QValidator::State TimelineNumberField::validate(QString &text, int &pos) const {
    if (const std::optional<double> value = parseNumber(text, locale()))
        if (*value >= minimum() && *value <= maximum())
            return QValidator::Acceptable;
    return QDoubleSpinBox::validate(text, pos);
}

} // namespace fourveo::ui
