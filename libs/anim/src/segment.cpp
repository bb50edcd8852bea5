// The span interpolators. Hermite and the weighted Bezier with Maya's monotonic correction follow
// the maths of Autodesk AnimX (Tbezier, interpolators), written afresh.
#include <fourveo/anim/segment.h>

#include <cmath>

namespace fourveo::anim {

namespace {

constexpr double kEpsilon = 1e-10; // Maya's "equivalent" tolerance
constexpr double kOneThird = 1.0 / 3.0;

bool equivalent(double a, double b, double tolerance = kEpsilon) {
    return std::abs(a - b) <= tolerance;
}

// In symmetric form, x1 = X1 (the first inner control's distance from the span start) and
// x2 = 1 − X2 (the second's distance from the span end), both normalised by the span: when one of
// them exceeds 1, the cubic x(u) is monotonic only inside x1² + x2² + x1·x2 − 2(x1 + x2) + 1 ≤ 0.
// Moves x2 (keeping x1) to just inside that ellipse, or both to its corner (4/3, 1/3) when no x2
// works for this x1 (x1 ≥ 4/3).
void constrainInsideEllipse(double &x1, double &x2) {
    if (x1 + kEpsilon < 4.0 / 3.0) {
        // For fixed x1 the boundary is x2² + (x1 − 2)·x2 + (x1 − 1)² = 0.
        const double b = x1 - 2.0;
        const double c = x1 - 1.0;
        const double disc = std::sqrt(b * b - 4.0 * c * c);
        const double upper = 0.5 * (-b + disc);
        const double lower = 0.5 * (-b - disc);
        if (x2 + kEpsilon > upper)
            x2 = upper - kEpsilon;
        else if (x2 < lower + kEpsilon)
            x2 = lower + kEpsilon;
    } else {
        x1 = 4.0 / 3.0 - kEpsilon;
        x2 = kOneThird - kEpsilon;
    }
}

// Monotonic correction in normalised coordinates (X1, X2 ∈ the span's [0, 1]).
void monotonicNormalised(double &nx1, double &nx2) {
    if (nx1 < 0.0)
        nx1 = 0.0;
    if (nx2 > 1.0)
        nx2 = 1.0;
    if (nx1 <= 1.0 && nx2 >= 0.0)
        return; // any inner controls within [0, 1] give a monotonic cubic
    double x1 = nx1;
    double x2 = 1.0 - nx2;
    if (x1 < 0.0)
        x1 = 0.0;
    if (x2 < 0.0)
        x2 = 0.0;
    if (x1 > 1.0 || x2 > 1.0) {
        const double d = x1 * (x1 - 2.0 + x2) + x2 * (x2 - 2.0) + 1.0;
        if (d + kEpsilon > 0.0)
            constrainInsideEllipse(x1, x2);
    }
    nx1 = x1;
    nx2 = 1.0 - x2;
}

// The normalised Bezier x(u) with controls (0, a, b, 1) in power form: x = ((A·u + B)·u + C)·u.
struct PowerX {
    double a3, a2, a1;
    double value(double u) const { return ((a3 * u + a2) * u + a1) * u; }
    double slope(double u) const { return (3.0 * a3 * u + 2.0 * a2) * u + a1; }
};

PowerX powerX(double nx1, double nx2) {
    const double e = nx1;
    const double f = nx2 - nx1;
    const double g = 1.0 - nx2;
    return {g - f - (f - e), 3.0 * (f - e), 3.0 * e};
}

// The u ∈ [0, 1] with x(u) = s for a non-decreasing x: Newton steps kept inside a shrinking
// bracket, falling back to bisection, so it always converges.
double solveMonotonic(const PowerX &x, double s) {
    double lo = 0.0;
    double hi = 1.0;
    double u = s;
    for (int iteration = 0; iteration < 64; ++iteration) {
        const double error = x.value(u) - s;
        if (std::abs(error) <= 1e-15)
            return u;
        if (error > 0.0)
            hi = u;
        else
            lo = u;
        const double slope = x.slope(u);
        double next = slope > 0.0 ? u - error / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (next == u || hi - lo <= 1e-16)
            return next;
        u = next;
    }
    return u;
}

} // namespace

SpanMethod spanMethod(const Key &prev, const Key &next) {
    if (prev.out.type == TangentType::Linear && next.in.type == TangentType::Linear)
        return SpanMethod::Linear;
    if (prev.out.type == TangentType::Stepped)
        return SpanMethod::Step;
    if (prev.out.type == TangentType::SteppedNext)
        return SpanMethod::StepNext;
    return SpanMethod::Curve;
}

SpanControls spanControls(const Key &prev, const Key &next) {
    return {prev.frame,
            prev.value,
            prev.frame + prev.out.x * kOneThird,
            prev.value + prev.out.y * kOneThird,
            next.frame - next.in.x * kOneThird,
            next.value - next.in.y * kOneThird,
            next.frame,
            next.value};
}

double evaluateHermiteSpan(const SpanControls &s, double frame) {
    const double dx = s.x3 - s.x0;
    const double dy = s.y3 - s.y0;
    const double tx0 = s.x1 - s.x0;
    const double ty0 = s.y1 - s.y0;
    const double tx1 = s.x3 - s.x2;
    const double ty1 = s.y3 - s.y2;
    const double u = frame - s.x0;
    // Both tangents along the chord: a straight line, exactly (Maya's relative tolerance).
    constexpr double kParallel = 2e-7;
    if (equivalent(dx * ty0, dy * tx0, std::abs(kParallel * dx * ty0)) &&
        equivalent(dx * ty1, dy * tx1, std::abs(kParallel * dx * ty1)))
        return s.y0 + u * (dy / dx);
    const double m1 = tx0 != 0.0 ? ty0 / tx0 : 0.0;
    const double m2 = tx1 != 0.0 ? ty1 / tx1 : 0.0;
    const double c3 = (dx * (m1 + m2) - 2.0 * dy) / (dx * dx * dx);
    const double c2 = (3.0 * dy - dx * (2.0 * m1 + m2)) / (dx * dx);
    return s.y0 + u * (m1 + u * (c2 + u * c3));
}

void makeBezierMonotonic(SpanControls &s) {
    const double range = s.x3 - s.x0;
    if (!(range > 0.0))
        return;
    const double oldX1 = (s.x1 - s.x0) / range;
    const double oldX2 = (s.x2 - s.x0) / range;
    double nx1 = oldX1;
    double nx2 = oldX2;
    monotonicNormalised(nx1, nx2);
    // A control point pulled in keeps its tangent's direction: y scales with x.
    if (nx1 != oldX1) {
        s.x1 = s.x0 + nx1 * range;
        if (!equivalent(oldX1, 0.0))
            s.y1 = s.y0 + (s.y1 - s.y0) * nx1 / oldX1;
    }
    if (nx2 != oldX2) {
        s.x2 = s.x0 + nx2 * range;
        if (!equivalent(oldX2, 1.0))
            s.y2 = s.y3 - (s.y3 - s.y2) * (1.0 - nx2) / (1.0 - oldX2);
    }
}

double evaluateBezierSpan(SpanControls s, double frame) {
    const double range = s.x3 - s.x0;
    if (!(range > 0.0))
        return s.y0;
    // Controls at the thirds make x(u) linear: u is the normalised time (decided before the
    // correction, as Maya does; such controls never need correcting).
    const bool linearTime = equivalent((s.x1 - s.x0) / range, kOneThird, 1e-6) &&
                            equivalent((s.x2 - s.x0) / range, 2.0 * kOneThird, 1e-6);
    makeBezierMonotonic(s);
    double t = 0.0;
    if (equivalent(frame, s.x0))
        t = 0.0;
    else if (equivalent(frame, s.x3))
        t = 1.0;
    else
        t = (frame - s.x0) / range;
    double u = t;
    if (!linearTime)
        u = solveMonotonic(powerX((s.x1 - s.x0) / range, (s.x2 - s.x0) / range), t);
    // y(u) of the Bezier (y0, y1, y2, y3) in power form.
    const double e = s.y1 - s.y0;
    const double f = s.y2 - s.y1;
    const double g = s.y3 - s.y2;
    const double c3 = g - f - (f - e);
    const double c2 = 3.0 * (f - e);
    const double c1 = 3.0 * e;
    return ((c3 * u + c2) * u + c1) * u + s.y0;
}

double evaluateSpan(const Key &prev, const Key &next, bool weighted, double frame) {
    switch (spanMethod(prev, next)) {
    case SpanMethod::Linear: {
        const double u = (frame - prev.frame) / (next.frame - prev.frame);
        return prev.value + u * (next.value - prev.value);
    }
    case SpanMethod::Step:
        return prev.value;
    case SpanMethod::StepNext:
        return next.value;
    case SpanMethod::Curve:
        break;
    }
    const SpanControls controls = spanControls(prev, next);
    return weighted ? evaluateBezierSpan(controls, frame) : evaluateHermiteSpan(controls, frame);
}

} // namespace fourveo::anim
