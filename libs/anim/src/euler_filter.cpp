#include <fourveo/anim/curve.h>
#include <fourveo/anim/euler_filter.h>

#include <cmath>
#include <vector>

namespace fourveo::anim {

namespace {

// The shift (a multiple of 360) that brings `value` within 180 of `previous`.
double unwrapShift(double previous, double value) {
    const double difference = previous - value;
    if (std::abs(difference) <= 180.0)
        return 0.0;
    return 360.0 * std::round(difference / 360.0);
}

} // namespace

void eulerFilterDegrees(std::span<double> degrees) {
    for (std::size_t i = 1; i < degrees.size(); ++i)
        degrees[i] += unwrapShift(degrees[i - 1], degrees[i]);
}

int eulerFilter(Curve &curve) {
    std::vector<Key> keys = curve.keys();
    int shifted = 0;
    for (std::size_t i = 1; i < keys.size(); ++i) {
        const double shift = unwrapShift(keys[i - 1].value, keys[i].value);
        if (shift != 0.0) {
            keys[i].value += shift;
            ++shifted;
        }
    }
    if (shifted > 0)
        curve.setKeys(std::move(keys));
    return shifted;
}

} // namespace fourveo::anim
