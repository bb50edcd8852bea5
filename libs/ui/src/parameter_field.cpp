#include "parameter_field.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalBlocker>
#include <QSpinBox>

#include <utility>

namespace fourveo::ui {

namespace {

/// Range of a number the spec does not bound.
constexpr double kUnbounded = 1e6;

} // namespace

QWidget *createParameterField(const sdk::ParameterSpec &spec, QWidget *parent, QObject *context,
                              std::function<void(double)> edited) {
    const bool bounded = spec.minimum < spec.maximum;
    const double low = bounded ? spec.minimum : -kUnbounded;
    const double high = bounded ? spec.maximum : kUnbounded;
    auto notify = [edited = std::move(edited)](double value) {
        if (edited)
            edited(value);
    };
    QWidget *widget = nullptr;
    switch (spec.type) {
    case sdk::ParameterType::Double: {
        auto *box = new QDoubleSpinBox(parent);
        box->setDecimals(4);
        box->setRange(low, high);
        box->setSingleStep(0.1);
        box->setKeyboardTracking(false); // one edit when the typing ends, not per key
        QObject::connect(box, &QDoubleSpinBox::valueChanged, context, notify);
        widget = box;
        break;
    }
    case sdk::ParameterType::Int: {
        auto *box = new QSpinBox(parent);
        box->setRange(int(low), int(high));
        box->setKeyboardTracking(false);
        QObject::connect(box, &QSpinBox::valueChanged, context,
                         [notify](int value) { notify(value); });
        widget = box;
        break;
    }
    case sdk::ParameterType::Bool: {
        auto *box = new QCheckBox(parent);
        QObject::connect(box, &QCheckBox::clicked, context,
                         [notify](bool on) { notify(on ? 1.0 : 0.0); });
        widget = box;
        break;
    }
    case sdk::ParameterType::Choice: {
        auto *box = new QComboBox(parent);
        for (const std::string &choice : spec.choices)
            box->addItem(QString::fromStdString(choice));
        QObject::connect(box, &QComboBox::activated, context,
                         [notify](int index) { notify(index); });
        widget = box;
        break;
    }
    case sdk::ParameterType::String:
        return nullptr;
    }
    widget->setObjectName(QString::fromStdString("param_" + spec.id));
    widget->setToolTip(QString::fromStdString(spec.description));
    return widget;
}

void showParameterValue(QWidget *field, double value) {
    const QSignalBlocker blocker(field);
    if (auto *box = qobject_cast<QDoubleSpinBox *>(field))
        box->setValue(value);
    else if (auto *box = qobject_cast<QSpinBox *>(field))
        box->setValue(int(value));
    else if (auto *box = qobject_cast<QCheckBox *>(field))
        box->setChecked(value != 0.0);
    else if (auto *box = qobject_cast<QComboBox *>(field))
        box->setCurrentIndex(int(value));
}

double parameterFieldValue(const QWidget *field) {
    if (auto *box = qobject_cast<const QDoubleSpinBox *>(field))
        return box->value();
    if (auto *box = qobject_cast<const QSpinBox *>(field))
        return box->value();
    if (auto *box = qobject_cast<const QCheckBox *>(field))
        return box->isChecked() ? 1.0 : 0.0;
    if (auto *box = qobject_cast<const QComboBox *>(field))
        return box->currentIndex();
    return 0.0;
}

} // namespace fourveo::ui
