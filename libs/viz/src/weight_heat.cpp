#include <fourveo/viz/weight_heat.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace fourveo::viz {

doc::Color4 heatColor(double weight) {
    // The ramp's stops, every quarter.
    static constexpr std::array<std::array<double, 3>, 5> kStops{{
        {0.0, 0.0, 0.0}, // black: no influence
        {0.0, 0.0, 1.0}, // blue
        {1.0, 0.0, 0.0}, // red
        {1.0, 1.0, 0.0}, // yellow
        {1.0, 1.0, 1.0}, // white: the joint alone
    }};
    const double w = std::isnan(weight) ? 0.0 : std::clamp(weight, 0.0, 1.0);
    const double x = w * 4.0;
    const int i = std::min(3, int(x));
    const double t = x - i;
    const auto &a = kStops[std::size_t(i)], &b = kStops[std::size_t(i) + 1];
    return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]), 1.0};
}

} // namespace fourveo::viz
