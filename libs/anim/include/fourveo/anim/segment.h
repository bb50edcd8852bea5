#pragma once
// One span of a curve between two keys: the span's method and the two interpolators Maya uses,
// as free functions so they are tested beside the curve (see curve_evaluate.cpp).
#include <fourveo/anim/key.h>

namespace fourveo::anim {

/// The Bezier control polygon of a span: P0 = prev key, P1 = prev + out/3, P2 = next − in/3,
/// P3 = next key; x in frames.
struct SpanControls {
    double x0, y0, x1, y1, x2, y2, x3, y3;
};

enum class SpanMethod : unsigned char {
    Curve,    ///< Hermite (non-weighted curve) or Bezier (weighted)
    Linear,   ///< the prev key's out and the next key's in tangent are both Linear
    Step,     ///< the prev key's out tangent is Stepped: hold prev's value
    StepNext, ///< the prev key's out tangent is SteppedNext: next's value
};

SpanMethod spanMethod(const Key &prev, const Key &next);
SpanControls spanControls(const Key &prev, const Key &next);

/// Non-weighted: the cubic Hermite through P0 and P3 with slopes m1 = slope(P0→P1) and
/// m2 = slope(P2→P3) (0 for a vertical tangent); a straight line when both tangents lie along
/// the chord (relative tolerance 2e-7, as Maya).
double evaluateHermiteSpan(const SpanControls &span, double frame);

/// Maya's monotonic correction of a weighted span, so that x(u) never decreases and the curve
/// never goes back in time: with X1, X2 the inner control x normalised to [0, 1] by the span, X1
/// is clamped to ≥ 0 and X2 to ≤ 1; when X1 > 1 or X2 < 0 they are pulled inside the ellipse
/// X1² + X2'² + X1·X2' − 2(X1 + X2') + 1 ≤ 0 (X2' = 1 − X2), keeping X1 where possible. A
/// moved control point's y is scaled along its tangent so the tangent direction is kept.
void makeBezierMonotonic(SpanControls &span);

/// Weighted: corrects the span (makeBezierMonotonic), solves x(u) = frame for the Bezier
/// parameter u ∈ [0, 1] (u = the normalised time when the inner controls sit at the thirds) and
/// returns y(u).
double evaluateBezierSpan(SpanControls span, double frame);

/// The value inside the span [prev.frame, next.frame] of a weighted or non-weighted curve.
double evaluateSpan(const Key &prev, const Key &next, bool weighted, double frame);

} // namespace fourveo::anim
