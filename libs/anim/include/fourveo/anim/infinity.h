#pragma once
// Pre and post infinity of the cycling kinds, as a map from a frame outside the keyed range
// [first, last] to a frame inside it plus a value offset (curve_evaluate.cpp adds the Linear and
// Constant kinds).
#include <fourveo/anim/key.h>

namespace fourveo::anim {

struct InfinityMapping {
    double frame;       ///< inside [first, last]
    double valueOffset; ///< add to the curve's value at `frame`
};

/// For Cycle, CycleWithOffset and Oscillate: with range = last − first and n the number of
/// whole ranges between `frame` and the end key plus one, Cycle repeats the range, Oscillate
/// mirrors every odd n, and CycleWithOffset adds ±n·(lastValue − firstValue). `pre` selects the
/// side (frame < first). A zero range maps to `first` with no offset. Other types map to the end
/// key's frame.
InfinityMapping mapInfinity(InfinityType type, bool pre, double first, double last,
                            double firstValue, double lastValue, double frame);

} // namespace fourveo::anim
