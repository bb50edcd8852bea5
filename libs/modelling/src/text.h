#pragma once
// Numbers and points in messages, in the shortest form that reads back the same.
#include <fourveo/math/types.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace fourveo::modelling::detail {

inline std::string number(double value) {
    std::array<char, 32> buffer{};
    auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

inline std::string point(const Vec3 &p) {
    return "(" + number(p.x()) + ", " + number(p.y()) + ", " + number(p.z()) + ")";
}

// A computed value, to 6 digits, and 0 when it is below 1e-12 of `scale` (rounding noise).
inline std::string roughNumber(double value, double scale) {
    if (std::abs(value) <= 1e-12 * scale)
        return "0";
    std::array<char, 32> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%.6g", value);
    return buffer.data();
}

inline std::string roughPoint(const Vec3 &p, double scale) {
    return "(" + roughNumber(p.x(), scale) + ", " + roughNumber(p.y(), scale) + ", " +
           roughNumber(p.z(), scale) + ")";
}

inline bool fail(std::string *error, const std::string &message) {
    if (error)
        *error = message;
    return false;
}

} // namespace fourveo::modelling::detail
