#pragma once
// Argument checks shared by the generators: bad input throws std::invalid_argument with a
// message naming the function and the argument, before anything is allocated.
#include <string>

namespace fourveo::shapes::detail {

/// Throws unless `value` is finite and > 0.
void requirePositive(const char *function, const char *argument, double value);
/// Throws unless minimum ≤ value ≤ maximum.
void requireRange(const char *function, const char *argument, long long value, long long minimum,
                  long long maximum);

} // namespace fourveo::shapes::detail
