#pragma once
// One editing widget for a declared parameter (sdk::ParameterSpec): a spin box for Double and
// Int, a check box for Bool, a combo box for Choice. Shared by the shape parameters of the
// attribute editor and the option boxes that take parameters (Make 4D from 3D).
#include <fourveo/parameters/parameters.h>

#include <functional>

class QObject;
class QWidget;

namespace fourveo::ui {

/// The field for `spec` (nullptr for String parameters, which these forms do not take), named
/// "param_<id>", with the description as tool tip and the spec's range (a wide one when the
/// spec has none). `edited` runs with the new number when the user finishes an edit (a Choice
/// gives its entry's index, a Bool 0 or 1); it is connected with `context` as the receiver, so
/// `QObject::disconnect(field, nullptr, context, nullptr)` silences it (a field losing focus as
/// its form is destroyed must not edit anything).
QWidget *createParameterField(const sdk::ParameterSpec &spec, QWidget *parent, QObject *context,
                              std::function<void(double)> edited);

/// Shows `value` in a field made by createParameterField without calling its `edited`.
void showParameterValue(QWidget *field, double value);

/// The number a field shows.
double parameterFieldValue(const QWidget *field);

} // namespace fourveo::ui
