#include <fourveo/viz/axis_indicator.h>

#include <fourveo/viz/handles.h>

namespace fourveo::viz {

std::array<IndicatorAxis, 4> computeAxisIndicator(const Mat5 &view) {
    static constexpr char kLabels[4] = {'x', 'y', 'z', 'w'};
    std::array<IndicatorAxis, 4> out{};
    for (int a = 0; a < 4; ++a) {
        IndicatorAxis &axis = out[a];
        axis.axis = a;
        axis.label = kLabels[a];
        axis.color = axisColor(a);
        // A world direction goes to view space by the linear part only (no translation).
        const Vec4 v = view.topLeftCorner<4, 4>().col(a);
        const double n = v.norm();
        if (!(n > 1e-300) || !std::isfinite(n))
            continue;
        const Vec4 unit = v / n;
        const double length = unit.head<3>().norm();
        axis.length = std::min(1.0, length);
        axis.viewW = unit.w();
        axis.direction = length > 1e-12 ? Vec3(unit.head<3>() / length) : Vec3::Zero();
    }
    return out;
}

std::vector<std::array<Vec2, 2>> labelStrokes(char label) {
    const auto at = [](double x, double y) { return Vec2(x, y); };
    switch (label) {
    case 'x':
        return {{at(-0.5, -0.5), at(0.5, 0.5)}, {at(-0.5, 0.5), at(0.5, -0.5)}};
    case 'y':
        return {{at(-0.5, 0.5), at(0, 0)}, {at(0.5, 0.5), at(0, 0)}, {at(0, 0), at(0, -0.5)}};
    case 'z':
        return {{at(-0.5, 0.5), at(0.5, 0.5)},
                {at(0.5, 0.5), at(-0.5, -0.5)},
                {at(-0.5, -0.5), at(0.5, -0.5)}};
    case 'w':
        return {{at(-0.5, 0.5), at(-0.25, -0.5)},
                {at(-0.25, -0.5), at(0, 0.2)},
                {at(0, 0.2), at(0.25, -0.5)},
                {at(0.25, -0.5), at(0.5, 0.5)}};
    case '+':
        return {{at(-0.5, 0), at(0.5, 0)}, {at(0, -0.5), at(0, 0.5)}};
    case '-':
        return {{at(-0.5, 0), at(0.5, 0)}};
    default:
        return {};
    }
}

} // namespace fourveo::viz
