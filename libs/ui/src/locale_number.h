#pragma once
// Numbers where the user reads and types them (the channel box, the graph editor's fields and
// axes): in the locale's format, QLocale() ("1,5" in German, which the studio's language sets).
// A widget passes its own locale() (QLocale() unless it was given another). Files, the CLI and the
// plugins' declarations keep the C locale; they never come through here.
#include <QLocale>
#include <QString>

#include <optional>

namespace fourveo::ui {

/// `value` with at most `decimals` decimals in QLocale()'s format, trailing zeros and group
/// separators left out, and "-0" shown as "0": 1.5 is "1,5" in German and "1.5" in English.
QString formatNumber(double value, int decimals, const QLocale &locale = QLocale());

/// `value` with `digits` significant digits in QLocale()'s format and no group separators, as
/// QString::number(value, 'g', digits) in C: the graph editor's axis numbers.
QString formatSignificant(double value, int digits, const QLocale &locale = QLocale());

/// What the user typed, read in QLocale()'s format ("2,25" in German) or, typed by habit, in
/// the C locale's ("2.25") when the locale reads it as nothing. Group separators are never
/// read, so "1.500" in German is 1.5, not 1500, and "1,5" in English is refused.
std::optional<double> parseNumber(const QString &text, const QLocale &locale = QLocale());

} // namespace fourveo::ui
