#include "locale_number.h"

#include <QLocale>

namespace fourveo::ui {

namespace {

QLocale withoutGroups(QLocale locale) {
    locale.setNumberOptions(locale.numberOptions() | QLocale::OmitGroupSeparator |
                            QLocale::RejectGroupSeparator);
    return locale;
}

} // namespace

QString formatNumber(double value, int decimals, const QLocale &shown) {
    const QLocale locale = withoutGroups(shown);
    QString text = locale.toString(value, 'f', decimals);
    const QString point = locale.decimalPoint();
    if (text.contains(point)) {
        while (text.endsWith(locale.zeroDigit()))
            text.chop(1);
        if (text.endsWith(point))
            text.chop(point.size());
    }
    // A value that rounds to zero from below reads "-0" (or "−0"): show it as zero.
    const QString zero = locale.toString(0);
    if (text.size() > zero.size() && text.endsWith(zero) &&
        text.first(text.size() - zero.size()) == locale.negativeSign())
        return zero;
    return text;
}

QString formatSignificant(double value, int digits, const QLocale &locale) {
    return withoutGroups(locale).toString(value, 'g', digits);
}

std::optional<double> parseNumber(const QString &text, const QLocale &locale) {
    const QString typed = text.trimmed();
    bool ok = false;
    const double local = withoutGroups(locale).toDouble(typed, &ok);
    if (ok)
        return local;
    const double c = withoutGroups(QLocale::c()).toDouble(typed, &ok);
    return ok ? std::optional<double>(c) : std::nullopt;
}

} // namespace fourveo::ui
