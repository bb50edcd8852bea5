// Cycling infinities: fold a frame outside the keyed range back into it (Maya's rule, as in
// Autodesk AnimX's evaluateInfinity).
#include <fourveo/anim/infinity.h>

#include <cmath>

namespace fourveo::anim {

InfinityMapping mapInfinity(InfinityType type, bool pre, double first, double last,
                            double firstValue, double lastValue, double frame) {
    const double range = last - first;
    if (!(range > 0.0))
        return {first, 0.0};
    // Whole ranges between the frame and the end key, and the fraction of the current one.
    double whole = 0.0;
    const double ratio = (frame - (pre ? first : last)) / range;
    const double fraction = std::abs(std::modf(ratio, &whole));
    const double into = range * fraction;
    // n counts the cycles from the end key (the first repeat is n = 1).
    const double n = std::abs(whole) + 1.0;
    const bool odd = std::fmod(n, 2.0) != 0.0;
    switch (type) {
    case InfinityType::Cycle:
        return {pre ? last - into : first + into, 0.0};
    case InfinityType::CycleWithOffset: {
        const double offset = n * (lastValue - firstValue);
        return {pre ? last - into : first + into, pre ? -offset : offset};
    }
    case InfinityType::Oscillate:
        // Odd cycles run backwards (mirrored at the end key), even ones forwards.
        if (pre)
            return {odd ? first + into : last - into, 0.0};
        return {odd ? last - into : first + into, 0.0};
    case InfinityType::Constant:
    case InfinityType::Linear:
        break;
    }
    return {pre ? first : last, 0.0};
}

} // namespace fourveo::anim
