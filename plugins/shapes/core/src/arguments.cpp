#include "arguments.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace fourveo::shapes::detail {

namespace {

std::string shortest(double value) {
    char buffer[64];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

} // namespace

void requirePositive(const char *function, const char *argument, double value) {
    if (!std::isfinite(value) || value <= 0.0) {
        throw std::invalid_argument(std::string(function) + ": " + argument +
                                    " must be a finite number > 0, got " + shortest(value));
    }
}

void requireRange(const char *function, const char *argument, long long value, long long minimum,
                  long long maximum) {
    if (value < minimum || value > maximum) {
        throw std::invalid_argument(std::string(function) + ": " + argument + " must be in [" +
                                    std::to_string(minimum) + ", " + std::to_string(maximum) +
                                    "], got " + std::to_string(value));
    }
}

} // namespace fourveo::shapes::detail
