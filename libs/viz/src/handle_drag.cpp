#include <fourveo/viz/handle_drag.h>

#include <fourveo/math/angle_continuity.h>

#include <algorithm>
#include <cmath>

namespace fourveo::viz {

std::optional<double> closestLineParameter(const Vec3 &lineOrigin, const Vec3 &lineDirection,
                                           const Ray3 &ray) {
    // Minimise |o + s·d − (r + t·e)|² over s and t: the 2x2 normal equations.
    const Vec3 &d = lineDirection;
    const Vec3 &e = ray.direction;
    const Vec3 w = lineOrigin - ray.origin;
    const double a = d.dot(d), b = d.dot(e), c = e.dot(e);
    const double dd = d.dot(w), ee = e.dot(w);
    const double denom = a * c - b * b;
    // sin² of the angle between the line and the ray, relative: nearly parallel gives nothing.
    if (!(a > 0) || !(c > 0) || !(denom > 1e-12 * a * c) || !std::isfinite(denom))
        return std::nullopt;
    const double s = (b * ee - c * dd) / denom;
    if (!std::isfinite(s))
        return std::nullopt;
    return s;
}

std::optional<double> axisDragDistance(const AxisHandle &handle, const Vec3 &origin,
                                       const Ray3 &start, const Ray3 &now) {
    if (!handle.enabled || !(handle.length >= kMinRayDragLength))
        return std::nullopt;
    const auto s0 = closestLineParameter(origin, handle.direction, start);
    const auto s1 = closestLineParameter(origin, handle.direction, now);
    if (!s0 || !s1)
        return std::nullopt;
    // The 3D handle moves length units per unit along the 4D axis.
    return (*s1 - *s0) / handle.length;
}

double screenDragAmount(const Vec2 &pixelDelta, const Vec2 &pixelsPerUnit,
                        double fallbackUnitsPerPixel) {
    if (!pixelDelta.allFinite() || !pixelsPerUnit.allFinite() ||
        !std::isfinite(fallbackUnitsPerPixel))
        return 0.0;
    const double rate = pixelsPerUnit.norm();
    const bool endOn =
        fallbackUnitsPerPixel > 0 ? rate * fallbackUnitsPerPixel < kMinScreenDragRate : rate <= 0;
    if (endOn)
        return -pixelDelta.y() * std::max(0.0, fallbackUnitsPerPixel); // screen y points down
    return pixelDelta.dot(pixelsPerUnit) / (rate * rate);
}

Vec4 translateAfterDrag(const NodeAxes &axes, const Vec4 &startTranslate, int axis,
                        double distance) {
    if (axis < 0 || axis > 3 || (axes.is3D && axis == 3) || !std::isfinite(distance))
        return startTranslate;
    const double scale = axes.viewScale[axis];
    if (!(scale > 0.0))
        return startTranslate;
    // Moving `distance` along the unit view axis is distance/scale units of frame·e_axis.
    return startTranslate + (distance / scale) * axes.frame.col(axis);
}

double scaleFactorFromDrag(double distance, double size) {
    if (!(size > 0) || !std::isfinite(distance) || !std::isfinite(size))
        return 1.0;
    return std::max(kMinScaleFactor, (size + distance) / size);
}

Vec4 scaleAfterDrag(const Vec4 &startScale, int axis, double factor) {
    if (axis < 0 || axis > 3 || !std::isfinite(factor))
        return startScale;
    Vec4 out = startScale;
    out[axis] *= std::max(kMinScaleFactor, factor);
    return out;
}

double nearestEquivalentAngle(double angle, double reference) {
    if (!std::isfinite(angle) || !std::isfinite(reference))
        return angle;
    const double turn = 2.0 * kPi;
    return angle - turn * std::round((angle - reference) / turn);
}

PlaneAngles rotateAfterDrag(const PlaneAngles &startRadians, Plane plane, double deltaRadians) {
    if (!std::isfinite(deltaRadians))
        return startRadians;
    // R' = R·R_plane(δ): a turn in the node's own rotated plane, the one its circle shows. The
    // angles follow the turn from the start (rotationAnglesAlong), so a drag past a quarter
    // turn keeps turning the same channels instead of jumping to another angle set.
    const Rotor4 rotated =
        Rotor4::fromPlaneAngles(startRadians) * Rotor4::fromPlaneAngle(plane, deltaRadians);
    PlaneAngles out = rotationAnglesAlong(startRadians, rotated);
    for (int i = 0; i < kPlaneCount; ++i)
        out[i] = nearestEquivalentAngle(out[i], startRadians[i]);
    return out;
}

double snapToIncrement(double value, double increment) {
    if (!(increment > 0) || !std::isfinite(increment) || !std::isfinite(value))
        return value;
    return std::round(value / increment) * increment;
}

double snapScaleFactor(double factor, double increment) {
    if (!std::isfinite(factor))
        return factor;
    return std::max(kMinScaleFactor, 1.0 + snapToIncrement(factor - 1.0, increment));
}

} // namespace fourveo::viz
