#include <fourveo/parameters/parameters.h>

#include <array>
#include <charconv>
#include <cmath>
#include <optional>

namespace fourveo::sdk {

double ResolvedParameters::number(const std::string &id) const {
    auto it = numbers.find(id);
    return it == numbers.end() ? 0.0 : it->second;
}

const std::string &ResolvedParameters::text(const std::string &id) const {
    static const std::string empty;
    auto it = texts.find(id);
    return it == texts.end() ? empty : it->second;
}

namespace {

std::string formatNumber(double value) {
    std::array<char, 32> buffer{};
    auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

// The whole text must be one finite number; from_chars never looks at the locale.
std::optional<double> parseNumber(const std::string &text) {
    const char *begin = text.data();
    const char *end = begin + text.size();
    if (begin != end && *begin == '+') // from_chars refuses a leading '+', people type it
        ++begin;
    double value = 0.0;
    auto result = std::from_chars(begin, end, value);
    if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<bool> parseBool(const std::string &text) {
    if (text == "1" || text == "true" || text == "yes" || text == "on")
        return true;
    if (text == "0" || text == "false" || text == "no" || text == "off")
        return false;
    return std::nullopt;
}

std::string joined(const std::vector<std::string> &items) {
    std::string out;
    for (const auto &item : items) {
        if (!out.empty())
            out += ", ";
        out += item;
    }
    return out;
}

bool fail(std::string *error, const std::string &message) {
    if (error)
        *error = message;
    return false;
}

// Checks one Int or Double value (given or default) against its type and range.
bool checkNumber(const ParameterSpec &spec, double value, std::string *error) {
    const std::string name = "parameter '" + spec.id + "'";
    if (spec.type == ParameterType::Int && value != std::floor(value))
        return fail(error, name + ": " + formatNumber(value) + " is not an integer");
    if (spec.minimum < spec.maximum && (value < spec.minimum || value > spec.maximum))
        return fail(error, name + ": " + formatNumber(value) + " is out of range [" +
                               formatNumber(spec.minimum) + ", " + formatNumber(spec.maximum) +
                               "]");
    return true;
}

bool resolveOne(const ParameterSpec &spec, const std::string *given, ResolvedParameters &out,
                std::string *error) {
    const std::string name = "parameter '" + spec.id + "'";
    switch (spec.type) {
    case ParameterType::Int:
    case ParameterType::Double: {
        double value = spec.defaultValue;
        if (given) {
            auto parsed = parseNumber(*given);
            if (!parsed)
                return fail(error, name + ": '" + *given + "' is not a number");
            value = *parsed;
        }
        if (!checkNumber(spec, value, error))
            return false;
        out.numbers[spec.id] = value;
        return true;
    }
    case ParameterType::Bool: {
        bool value = spec.defaultValue != 0.0;
        if (given) {
            auto parsed = parseBool(*given);
            if (!parsed)
                return fail(error, name + ": '" + *given +
                                       "' is not a boolean (use true/false, yes/no, on/off, 1/0)");
            value = *parsed;
        }
        out.numbers[spec.id] = value ? 1.0 : 0.0;
        return true;
    }
    case ParameterType::String:
        out.texts[spec.id] = given ? *given : spec.defaultText;
        return true;
    case ParameterType::Choice: {
        std::string value = given ? *given : spec.defaultText;
        if (!given && value.empty() && !spec.choices.empty())
            value = spec.choices.front();
        for (std::size_t i = 0; i < spec.choices.size(); ++i) {
            if (spec.choices[i] == value) {
                out.texts[spec.id] = value;
                out.numbers[spec.id] = static_cast<double>(i);
                return true;
            }
        }
        return fail(error, name + ": '" + value + "' is not one of: " + joined(spec.choices));
    }
    }
    return fail(error, name + ": unknown parameter type");
}

} // namespace

bool resolveParameters(const std::vector<ParameterSpec> &specs, const ParameterValues &values,
                       ResolvedParameters &out, std::string *error) {
    for (const auto &[id, text] : values) {
        bool known = false;
        for (const auto &spec : specs)
            known = known || spec.id == id;
        if (!known) {
            std::vector<std::string> ids;
            for (const auto &spec : specs)
                ids.push_back(spec.id);
            return fail(error, "unknown parameter '" + id + "'" +
                                   (ids.empty() ? std::string(" (this takes no parameters)")
                                                : " (known: " + joined(ids) + ")"));
        }
    }
    // Resolve into a copy so a failure leaves `out` as it was.
    ResolvedParameters resolved;
    for (const auto &spec : specs) {
        auto it = values.find(spec.id);
        if (!resolveOne(spec, it == values.end() ? nullptr : &it->second, resolved, error))
            return false;
    }
    out = std::move(resolved);
    return true;
}

} // namespace fourveo::sdk
