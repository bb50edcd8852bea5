#pragma once
// Keys of an animation curve, as Maya stores them: a time in frames, a value, and an in and an
// out tangent, each with a type and a vector (x in frames, y in value units) pointing away from
// the key (the in vector points back in time when negated: the in control point is
// key − in/3, the out control point key + out/3).
#include <cstdint>
#include <optional>
#include <string_view>

namespace fourveo::anim {

/// How a tangent's vector is derived from the neighbouring keys (tangents.h gives the rules).
enum class TangentType : std::uint8_t {
    Auto,        ///< Maya's clamped auto: spline slope clamped so the curve never overshoots
    Spline,      ///< Catmull-Rom-like slope (v_next − v_prev) / (t_next − t_prev)
    Linear,      ///< points at the neighbouring key on its side
    Flat,        ///< zero slope
    Stepped,     ///< out side: hold the key's value until the next key
    SteppedNext, ///< out side: jump to the next key's value right after the key
    Fixed,       ///< the vector is the user's; edits never recompute it (Maya's fixed / free)
};

/// What the curve does before its first and after its last key.
enum class InfinityType : std::uint8_t {
    Constant,        ///< the end key's value
    Linear,          ///< along the end key's outer tangent
    Cycle,           ///< repeat the keyed range
    CycleWithOffset, ///< repeat, shifted by (last value − first value) per cycle
    Oscillate,       ///< repeat, every other cycle mirrored in time
};

struct Tangent {
    TangentType type = TangentType::Auto;
    double x = 0.0; ///< frames, ≥ 0
    double y = 0.0; ///< value units
};

struct Key {
    double frame = 0.0;
    double value = 0.0;
    Tangent in;
    Tangent out;
    /// Maya's Break Tangents: the in and out handles are edited on their own. Unified keys (the
    /// default) turn the other handle with the one dragged, so the curve stays smooth there.
    /// Evaluation does not read it.
    bool broken = false;
};

/// The nearest whole frame (halves round away from zero). The editing layer snaps new and moved
/// keys with this by default, as Maya does.
double snapToFrame(double frame);

/// Stable lower-case names for files and the UI: "auto", "spline", "linear", "flat", "stepped",
/// "stepped-next", "fixed"; and "constant", "linear", "cycle", "cycle-with-offset", "oscillate".
std::string_view tangentTypeName(TangentType type);
std::optional<TangentType> tangentTypeFromName(std::string_view name);
std::string_view infinityTypeName(InfinityType type);
std::optional<InfinityType> infinityTypeFromName(std::string_view name);

} // namespace fourveo::anim
