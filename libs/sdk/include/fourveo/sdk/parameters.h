#pragma once
// Typed, declared parameters: a generator or a format lists what it takes, with defaults, ranges
// and labels, so a UI (or the CLI's help) can be generated from the declaration alone.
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
    double defaultValue = 0.0;
    double minimum = 0.0;
    double maximum = 0.0;
    std::string defaultText;          ///< for String and Choice
    std::vector<std::string> choices; ///< for Choice
};

/// Values by parameter id, as text (the CLI's name=value); missing ids take their default.
using ParameterValues = std::map<std::string, std::string>;

/// A fully resolved set of values: every declared parameter present, checked against its range.
class ResolvedParameters {
public:
    double number(const std::string &id) const;
    int integer(const std::string &id) const { return static_cast<int>(number(id)); }
    bool flag(const std::string &id) const { return number(id) != 0.0; }
    const std::string &text(const std::string &id) const;

    std::map<std::string, double> numbers;
    std::map<std::string, std::string> texts;
};

/// Checks `values` against `specs`: unknown ids, unparsable numbers, values out of range and
/// non-integers for Int parameters give false with a message naming the parameter.
bool resolveParameters(const std::vector<ParameterSpec> &specs, const ParameterValues &values,
                       ResolvedParameters &out, std::string *error);

} // namespace fourveo::sdk
