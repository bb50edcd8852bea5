#pragma once
// A frame's geometry against the numbers OBJ and USD files hold (single-precision floats, at most
// ±3.4e38; see fourveo/mesh/float_range.h). An export checks every frame before it writes one,
// so a transform that overflows (a `tx` of 4e38, a scale of 1e300) is refused with the object,
// the frame and the value named, and no file of the sequence is written.
#include <fourveo/viz/frame_geometry.h>

#include <optional>
#include <string>

namespace fourveo::doc {
class Scene;
}

namespace fourveo::viz {

/// The refusal for the first number of `geometry` that no float holds, or empty when all fit:
/// "frame 12: object 'Tesseract': vertex 3 has x = 4e+38 in view space, which single precision
/// cannot hold …" (translated, context fourveo::viz); without `frame`, from "object" on (for a
/// caller that reports the frame itself).
std::string checkFrameGeometryRange(const doc::Scene &scene, std::optional<double> frame,
                                    const FrameGeometry &geometry);

/// The same refusal for an evaluated frame, before its geometry is computed: each object's
/// bounding box under its transform bounds what a slice or projection makes of it (16 corners a
/// shape, whatever its size). Only when a bound does not fit is the frame's geometry computed
/// (into `scratch`) and checked exactly.
std::string checkFrameRange(const doc::Scene &scene, double frame,
                            const doc::EvaluatedScene &evaluated,
                            const FrameGeometryOptions &options, FrameGeometry &scratch);

} // namespace fourveo::viz
