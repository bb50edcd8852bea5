#pragma once
// The Euler filter: removes the ±360° jumps that keyed angles pick up (e.g. from matrix
// decomposition), as Maya's and Blender's filters do for rotation channels.
#include <span>

namespace fourveo::anim {

class Curve;

/// Shifts each value by a multiple of 360 so it lies within 180 of the (already filtered) value
/// before it; a value already within 180 is left alone. The first value never moves.
void eulerFilterDegrees(std::span<double> degrees);

/// The same on the key values of an angle curve in degrees. Tangent vectors are relative and
/// keep their shape; non-fixed tangents are recomputed. Returns the number of keys shifted.
int eulerFilter(Curve &curve);

} // namespace fourveo::anim
