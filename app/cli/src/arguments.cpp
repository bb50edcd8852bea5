#include "arguments.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

namespace fourveo::cli {

std::optional<std::string> Arguments::value(const std::string &name) const
{
    const auto it = m_values.find(name);
    if (it == m_values.end())
        return std::nullopt;
    return it->second;
}

namespace {

bool looksLikeNumber(const std::string &arg)
{
    return arg.size() >= 2 && arg[0] == '-' &&
           (std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.');
}

const OptionSpec *findLong(const std::vector<OptionSpec> &specs, const std::string &name)
{
    for (const auto &spec : specs) {
        if (spec.name == name)
            return &spec;
    }
    return nullptr;
}

const OptionSpec *findShort(const std::vector<OptionSpec> &specs, char name)
{
    for (const auto &spec : specs) {
        if (spec.shortName != 0 && spec.shortName == name)
            return &spec;
    }
    return nullptr;
}

} // namespace

bool parseArguments(const std::vector<std::string> &args, const std::vector<OptionSpec> &specs,
                    Arguments &out, std::string *error)
{
    std::set<std::string> seen;
    bool optionsEnded = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string &arg = args[i];
        if (optionsEnded || arg.empty() || arg[0] != '-' || arg == "-" || looksLikeNumber(arg)) {
            out.positionals.push_back(arg);
            continue;
        }
        if (arg == "--") {
            optionsEnded = true;
            continue;
        }
        const OptionSpec *spec = nullptr;
        std::string shown;
        std::optional<std::string> inlineValue;
        if (arg.rfind("--", 0) == 0) {
            const auto eq = arg.find('=');
            const std::string name = arg.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
            if (eq != std::string::npos)
                inlineValue = arg.substr(eq + 1);
            spec = findLong(specs, name);
            shown = "--" + name;
        } else {
            spec = arg.size() >= 2 ? findShort(specs, arg[1]) : nullptr;
            shown = arg.substr(0, 2);
            if (arg.size() > 2)
                inlineValue = arg.substr(arg[2] == '=' ? 3 : 2);
        }
        if (!spec) {
            *error = "unknown option '" + shown + "'";
            return false;
        }
        if (!seen.insert(spec->name).second) {
            *error = "option '--" + spec->name + "' is given twice";
            return false;
        }
        if (!spec->takesValue()) {
            if (inlineValue) {
                *error = "option '--" + spec->name + "' takes no value";
                return false;
            }
            out.set(spec->name, "");
            continue;
        }
        if (!inlineValue) {
            if (i + 1 >= args.size()) {
                *error = "option '" + shown + "' needs a value (" + spec->valueName + ")";
                return false;
            }
            inlineValue = args[++i];
        }
        out.set(spec->name, *inlineValue);
    }
    return true;
}

std::string formatOptions(const std::vector<OptionSpec> &specs)
{
    std::vector<std::string> left;
    std::size_t width = 0;
    for (const auto &spec : specs) {
        std::string l = spec.shortName ? std::string("-") + spec.shortName + ", " : "    ";
        l += "--" + spec.name;
        if (spec.takesValue())
            l += " " + spec.valueName;
        width = std::max(width, l.size());
        left.push_back(std::move(l));
    }
    std::string text;
    for (std::size_t i = 0; i < specs.size(); ++i)
        text += "  " + left[i] + std::string(width - left[i].size() + 2, ' ') + specs[i].help + "\n";
    return text;
}

bool parseNumber(const std::string &text, double &out)
{
    const char *begin = text.data();
    const char *end = begin + text.size();
    if (begin != end && *begin == '+')
        ++begin;
    double value = 0;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end || begin == end || !std::isfinite(value))
        return false;
    out = value;
    return true;
}

std::string formatNumber(double value)
{
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

std::vector<std::string> splitList(const std::string &text, char separator)
{
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const auto pos = text.find(separator, start);
        parts.push_back(text.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
        if (pos == std::string::npos)
            break;
        start = pos + 1;
    }
    return parts;
}

} // namespace fourveo::cli
