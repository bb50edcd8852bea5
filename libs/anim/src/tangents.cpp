// Tangent vectors from tangent types (see tangents.h for the rules and the one deliberate
// difference from AnimX's clamped auto).
#include <fourveo/anim/tangents.h>

#include <algorithm>
#include <cmath>

namespace fourveo::anim {

namespace {

double chordSlope(const Key &a, const Key &b) {
    return (b.value - a.value) / (b.frame - a.frame);
}

enum class Side { In, Out };

// The length of the span on `side`; an end key copies the other side, a lone key uses 1 frame.
double tangentLength(const Key *prev, const Key &key, const Key *next, Side side) {
    const double inLength = prev ? key.frame - prev->frame : 0.0;
    const double outLength = next ? next->frame - key.frame : 0.0;
    if (!prev && !next)
        return 1.0;
    if (side == Side::In)
        return prev ? inLength : outLength;
    return next ? outLength : inLength;
}

// The chord towards the neighbour on `side`, or the other chord at an end.
double linearSlope(const Key *prev, const Key &key, const Key *next, Side side) {
    if (side == Side::In && prev)
        return chordSlope(*prev, key);
    if (side == Side::Out && next)
        return chordSlope(key, *next);
    if (prev)
        return chordSlope(*prev, key);
    if (next)
        return chordSlope(key, *next);
    return 0.0;
}

double slopeFor(TangentType type, const Key *prev, const Key &key, const Key *next, Side side) {
    switch (type) {
    case TangentType::Auto:
        return autoTangentSlope(prev, key, next);
    case TangentType::Spline:
        return splineTangentSlope(prev, key, next);
    case TangentType::Linear:
        return linearSlope(prev, key, next, side);
    case TangentType::Flat:
    case TangentType::Stepped:
    case TangentType::SteppedNext:
    case TangentType::Fixed:
        break;
    }
    return 0.0;
}

void updateTangent(Tangent &tangent, const Key *prev, const Key &key, const Key *next, Side side) {
    if (tangent.type == TangentType::Fixed)
        return;
    tangent.x = tangentLength(prev, key, next, side);
    tangent.y = slopeFor(tangent.type, prev, key, next, side) * tangent.x;
}

} // namespace

double autoTangentSlope(const Key *prev, const Key &key, const Key *next) {
    if (!prev || !next)
        return 0.0;
    const double prevSlope3 = 3.0 * chordSlope(*prev, key);
    const double nextSlope3 = 3.0 * chordSlope(key, *next);
    // Both chords rise, or both fall, strictly; anything else is an extreme or a plateau.
    const bool rising = prevSlope3 > 0.0 && nextSlope3 > 0.0;
    const bool falling = prevSlope3 < 0.0 && nextSlope3 < 0.0;
    if (!rising && !falling)
        return 0.0;
    // With both chords of one sign the spline slope has that sign too. Clamping it to 3× each
    // chord slope keeps P1 = key + out/3 and P2 = key − in/3 within the spans' value ranges.
    const double target = chordSlope(*prev, *next);
    if (rising)
        return std::min({target, prevSlope3, nextSlope3});
    return std::max({target, prevSlope3, nextSlope3});
}

double splineTangentSlope(const Key *prev, const Key &key, const Key *next) {
    if (prev && next)
        return chordSlope(*prev, *next);
    if (prev)
        return chordSlope(*prev, key);
    if (next)
        return chordSlope(key, *next);
    return 0.0;
}

void updateTangents(std::span<Key> keys) {
    const std::size_t n = keys.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Key *prev = i > 0 ? &keys[i - 1] : nullptr;
        const Key *next = i + 1 < n ? &keys[i + 1] : nullptr;
        Key &key = keys[i];
        updateTangent(key.in, prev, key, next, Side::In);
        updateTangent(key.out, prev, key, next, Side::Out);
    }
}

bool unifiedTangents(const Key &key, Tangent &in, Tangent &out) {
    if (!(key.in.x > 0.0) || !(key.out.x > 0.0))
        return false;
    const double inAngle = std::atan2(key.in.y, key.in.x);
    const double outAngle = std::atan2(key.out.y, key.out.x);
    if (inAngle == outAngle)
        return false;
    // Both angles lie in (−π/2, π/2) (x > 0), so their mean is the direction between them.
    const double angle = 0.5 * (inAngle + outAngle);
    const double inLength = std::hypot(key.in.x, key.in.y);
    const double outLength = std::hypot(key.out.x, key.out.y);
    in = {TangentType::Fixed, inLength * std::cos(angle), inLength * std::sin(angle)};
    out = {TangentType::Fixed, outLength * std::cos(angle), outLength * std::sin(angle)};
    return true;
}

Tangent followingTangent(const Tangent &dragged, const Tangent &other) {
    const double length = std::hypot(dragged.x, dragged.y);
    const double otherLength = std::hypot(other.x, other.y);
    if (!(length > 0.0))
        return other;
    const double scale = (otherLength > 0.0 ? otherLength : length) / length;
    return {TangentType::Fixed, dragged.x * scale, dragged.y * scale};
}

} // namespace fourveo::anim
