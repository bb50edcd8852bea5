#pragma once
// The timeline's number fields (frames, fps): a spin box that shows whole numbers without
// decimals (Maya's "1", "120") and other values with as many decimals as they need, in the
// locale's format ("1,5" in German); it reads a '.' typed by habit as the decimal point too.
#include <QDoubleSpinBox>

namespace fourveo::ui {

class TimelineNumberField : public QDoubleSpinBox {
    Q_OBJECT
public:
    /// `decimals`: the most decimals a value keeps.
    TimelineNumberField(double minimum, double maximum, int decimals, QWidget *parent = nullptr);

    /// Shows `value` without emitting valueChanged (the document changed, not the user).
    void showValue(double value);

    /// As wide as "-00000.00" whatever the range, so the fields leave the time slider room.
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    QString textFromValue(double value) const override;
    double valueFromText(const QString &text) const override;
    QValidator::State validate(QString &text, int &pos) const override;

private:
    QSize narrowed(QSize size) const;
};

} // namespace fourveo::ui
