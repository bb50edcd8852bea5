#pragma once
// Typed, declared parameters: a generator or a format lists what it takes, with defaults, ranges
// and labels, so a UI (or the CLI's help) can be generated from the declaration alone.
// Part of the plugin SDK (namespace sdk; fourveo/sdk/interfaces.h includes it) but a plain C++
// target of its own, so libraries without Qt (libs/modelling) declare parameters too.
#include <map>
#include <string>
#include <vector>

namespace fourveo::sdk {

enum class ParameterType { Int, Double, Bool, String, Choice };

struct ParameterSpec {
    std::string id;    ///< machine name, used on the command line: name=value
    std::string label; ///< shown in a UI
    std::string description;
    ParameterType type = ParameterType::Double;
    double defaultValue = 0.0; ///< for Int, Double and Bool (0 or 1)
    /// Inclusive range for Int and Double; it applies only when minimum < maximum.
    double minimum = 0.0;
    double maximum = 0.0;
    std::string defaultText;          ///< for String and Choice (empty Choice: the first choice)
    std::vector<std::string> choices; ///< for Choice
};

/// Values by parameter id, as text (the CLI's name=value); missing ids take their default.
using ParameterValues = std::map<std::string, std::string>;

/// A fully resolved set of values: every declared parameter present, checked against its range.
/// Int, Double and Bool live in `numbers`; String and Choice in `texts`, and a Choice also stores
/// the index of the chosen entry in `numbers`. Asking for an id that was not declared gives 0 or
/// an empty string.
class ResolvedParameters {
public:
    double number(const std::string &id) const;
    int integer(const std::string &id) const { return static_cast<int>(number(id)); }
    bool flag(const std::string &id) const { return number(id) != 0.0; }
    const std::string &text(const std::string &id) const;

    std::map<std::string, double> numbers;
    std::map<std::string, std::string> texts;
};

/// Checks `values` against `specs`: unknown ids, unparsable numbers, values out of range,
/// non-integers for Int parameters and unknown Choice entries give false with a message naming
/// the parameter, and leave `out` unchanged. Numbers use the C locale ("0.5", "1e-3").
/// Bool accepts 1/0, true/false, yes/no, on/off.
bool resolveParameters(const std::vector<ParameterSpec> &specs, const ParameterValues &values,
                       ResolvedParameters &out, std::string *error);

} // namespace fourveo::sdk
