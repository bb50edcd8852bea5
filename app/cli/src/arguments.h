#pragma once
// Command-line parsing shared by every fourveo-cli command.
//
// Options take `--opt value` and `--opt=value`. A value always comes from the next argument when
// no '=' is given, so negative numbers work in both forms (`--w -0.5`, `--w=-0.5`). An argument
// that starts with '-' and a digit or '.' is a positional value, not an option.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fourveo::cli {

struct OptionSpec {
    std::string name;       ///< long name without dashes, e.g. "translate"
    char shortName = 0;     ///< e.g. 'o' for -o, 0 for none
    std::string valueName;  ///< empty for a flag, e.g. "x,y,z,w" for a value
    std::string help;
    bool takesValue() const { return !valueName.empty(); }
};

class Arguments {
public:
    std::vector<std::string> positionals;

    bool has(const std::string &name) const { return m_values.count(name) != 0; }
    std::optional<std::string> value(const std::string &name) const;
    void set(const std::string &name, std::string value) { m_values[name] = std::move(value); }

private:
    std::map<std::string, std::string> m_values; ///< flags map to ""
};

/// Parses `args` (the words after the command name). Returns false with a message for an unknown
/// option, a missing value, a value given to a flag, or an option given twice.
bool parseArguments(const std::vector<std::string> &args, const std::vector<OptionSpec> &specs,
                    Arguments &out, std::string *error);

/// The options block of a command's --help.
std::string formatOptions(const std::vector<OptionSpec> &specs);

/// Parses a whole string as a finite double (C locale, no trailing characters).
bool parseNumber(const std::string &text, double &out);
/// Shortest round-trip text of a number ("2", "0.5", "1e-07").
std::string formatNumber(double value);
/// Splits "a,b,c" at commas (empty parts kept, so they can be reported).
std::vector<std::string> splitList(const std::string &text, char separator = ',');

} // namespace fourveo::cli
