#pragma once
// Numbers and points in messages, in the shortest form that reads back the same.
#include <fourveo/math/types.h>

#include <array>
#include <charconv>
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

inline bool fail(std::string *error, const std::string &message) {
    if (error)
        *error = message;
    return false;
}

} // namespace fourveo::modelling::detail
