// evaluateCurve: Maya's curve evaluation (the maths of Autodesk AnimX's evaluateCurve and
// evaluateInfinity, written afresh). Hot path: no allocation, a binary search for the span.
//
// Deliberate differences from AnimX, none of which changes a value by more than rounding on
// curves Maya can make: times stay doubles (AnimX rounds Bezier span times to float and folded
// infinity times to ticks), and a one-key curve with linear infinity follows the key's tangent
// (AnimX returns 0 there), with cycling infinities it holds the key's value.
#include <fourveo/anim/curve.h>
#include <fourveo/anim/infinity.h>
#include <fourveo/anim/segment.h>

#include <algorithm>
#include <cmath>

namespace fourveo::anim {

namespace {

constexpr double kKeyTolerance = 1e-10; // a frame this close to a key gets the key's value

// The slope of a tangent; a vertical one (x ≈ 0) is Maya's ±90° angle, tan(±π/2).
double tangentSlope(const Tangent &t) {
    if (std::abs(t.x) > kKeyTolerance)
        return t.y / t.x;
    if (std::abs(t.y) <= kKeyTolerance)
        return 0.0;
    const double quarterTurn = std::tan(std::acos(0.0));
    return t.y > 0.0 ? quarterTurn : -quarterTurn;
}

// The value within [first, last] (constant outside), without infinity.
double evaluateInside(const Key *keys, std::size_t count, bool weighted, double frame) {
    const Key &first = keys[0];
    const Key &last = keys[count - 1];
    if (!(frame > first.frame)) // also catches NaN
        return first.value;
    if (!(frame < last.frame))
        return last.value;
    // The first key at or after `frame`: index ≥ 1 here, since frame > first.frame.
    const Key *next = std::lower_bound(keys + 1, keys + count, frame,
                                       [](const Key &k, double f) { return k.frame < f; });
    if (std::abs(next->frame - frame) <= kKeyTolerance)
        return next->value;
    return evaluateSpan(*(next - 1), *next, weighted, frame);
}

double evaluateInfinity(const Curve &curve, bool pre, double frame) {
    const std::vector<Key> &keys = curve.keys();
    const Key &first = keys.front();
    const Key &last = keys.back();
    const InfinityType type = pre ? curve.preInfinity() : curve.postInfinity();
    if (type == InfinityType::Linear) {
        if (pre)
            return first.value - (first.frame - frame) * tangentSlope(first.in);
        return last.value + (frame - last.frame) * tangentSlope(last.out);
    }
    const InfinityMapping m =
        mapInfinity(type, pre, first.frame, last.frame, first.value, last.value, frame);
    return evaluateInside(keys.data(), keys.size(), curve.isWeighted(), m.frame) + m.valueOffset;
}

} // namespace

double evaluateCurve(const Curve &curve, double frame) {
    const std::vector<Key> &keys = curve.keys();
    if (keys.empty())
        return 0.0;
    if (frame < keys.front().frame && curve.preInfinity() != InfinityType::Constant)
        return evaluateInfinity(curve, true, frame);
    if (frame > keys.back().frame && curve.postInfinity() != InfinityType::Constant)
        return evaluateInfinity(curve, false, frame);
    return evaluateInside(keys.data(), keys.size(), curve.isWeighted(), frame);
}

} // namespace fourveo::anim
