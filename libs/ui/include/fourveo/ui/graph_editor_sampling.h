#pragma once
// Curves as polylines for drawing: points (frame, anim::evaluateCurve) over a frame interval,
// split where the keyed range ends so the pre and post infinity parts can be drawn dashed.
#include <QPointF>

#include <vector>

namespace fourveo::anim {
class Curve;
}

namespace fourveo::ui {

struct CurvePolyline {
    std::vector<QPointF> points; ///< (frame, value), frames increasing
    bool infinity = false;       ///< before the first or after the last key
};

/// The curve over [frameFrom, frameTo] sampled every `step` frames (at most 20000 samples a
/// call: a coarser step is used beyond that), plus every key frame inside and the instants
/// just before and after each key, so steps are drawn as vertical jumps. Every point is
/// (f, evaluateCurve(curve, f)). Returns up to three parts: pre infinity, keys, post infinity;
/// none for an empty curve, an empty interval or a non-finite input.
std::vector<CurvePolyline> sampleCurve(const anim::Curve &curve, double frameFrom, double frameTo,
                                       double step);

} // namespace fourveo::ui
