#pragma once
// The maths of dragging a transform handle, as pure functions. A drag is measured from where
// it started (not event to event), so it never drifts: the viewport keeps the node's channel
// values and the handles of the press, and on every mouse move turns the movement since the
// press into an amount (a distance along an axis, an angle in a plane), optionally snaps it
// (Ctrl) and computes the new channel values from the start values.
//
// Two ways to measure the amount, both here:
// - rays: the mouse ray at the press and now against the handle's 3D line; the grabbed point
//   stays under the cursor (exact, also in perspective), but only for handles that are long
//   enough on screen;
// - screen: the pixel delta projected on the handle's on-screen direction, with a fallback to
//   vertical mouse motion for handles seen end-on (a w handle of an unrotated object has zero
//   length in the 3D world and still drags).
#include <fourveo/viz/handles.h>

#include <fourveo/math/transform.h>
#include <fourveo/math/types.h>

#include <optional>

namespace fourveo::viz {

using Vec2 = Eigen::Vector2d;

struct Ray3 {
    Vec3 origin = Vec3::Zero();
    Vec3 direction{0, 0, -1}; ///< need not be unit length
};

/// Below this 3D length (fraction of the full handle) rays give no usable drag on an axis.
constexpr double kMinRayDragLength = 0.2;
/// A handle moving less than this fraction of the fallback rate on screen drags vertically.
constexpr double kMinScreenDragRate = 0.2;
/// Scale factors never go below this (a drag does not flip or collapse an axis).
constexpr double kMinScaleFactor = 1e-3;

/// Parameter s of the point origin + s·direction on a line closest to the ray; nullopt when the
/// ray is (nearly) parallel to the line or the direction is zero.
std::optional<double> closestLineParameter(const Vec3 &lineOrigin, const Vec3 &lineDirection,
                                           const Ray3 &ray);

/// The distance the node moves along its unit 4D view-space axis so that the point grabbed on
/// the handle at `start` follows the mouse to `now`: the 3D movement along handle.direction
/// divided by handle.length (moving t along the 4D axis moves the 3D handle by t·length).
/// Nullopt for a disabled handle, one shorter than kMinRayDragLength, or parallel rays: then
/// use screenDragAmount.
std::optional<double> axisDragDistance(const AxisHandle &handle, const Vec3 &origin,
                                       const Ray3 &start, const Ray3 &now);

/// A 1D drag amount from the mouse movement in pixels. `pixelsPerUnit` is the on-screen
/// movement (pixels) of the grabbed point per unit of the amount: for an axis,
/// toScreen(origin + length·direction) − toScreen(origin) (one 4D unit along the axis); for a
/// circle, the tangent of the grabbed vertex (circleTangent) taken to the screen, per radian.
/// The amount is delta·p/|p|². When |p| is below kMinScreenDragRate / fallbackUnitsPerPixel
/// (the handle is seen end-on), it is upward motion instead: −delta.y·fallbackUnitsPerPixel.
/// Zero for non-finite input.
double screenDragAmount(const Vec2 &pixelDelta, const Vec2 &pixelsPerUnit,
                        double fallbackUnitsPerPixel);

/// New translate channels (parent space) when the node moves `distance` view units along the
/// handle axis `axis`: start + distance / viewScale[axis] · frame·e_axis (the node's rotated
/// axis in Object orientation, the world's axis in World). For an unrotated node under an
/// identity parent, dragging x by d adds d to translate x in either. Returns `start` when the
/// axis has collapsed (viewScale 0) or the axis is disabled (w of a 3D object).
Vec4 translateAfterDrag(const NodeAxes &axes, const Vec4 &startTranslate, int axis,
                        double distance);

/// The factor a scale handle of length `size` gives when its cube moves `distance` along the
/// handle's 4D axis: (size + distance) / size, at least kMinScaleFactor.
double scaleFactorFromDrag(double distance, double size);
/// startScale with component `axis` multiplied by `factor` (clamped to kMinScaleFactor).
Vec4 scaleAfterDrag(const Vec4 &startScale, int axis, double factor);

/// New rotation angles (radians, channel order) after turning the node by `deltaRadians` in its
/// own rotated plane `plane` (the plane its rotation circle shows): R' = R·R_plane(δ). Each
/// angle is the equivalent nearest to its start value, so channels do not jump by 2π. For an
/// unrotated node only that plane's angle changes, by exactly δ.
PlaneAngles rotateAfterDrag(const PlaneAngles &startRadians, Plane plane, double deltaRadians);

/// `angle` plus a whole number of turns, as close to `reference` as possible.
double nearestEquivalentAngle(double angle, double reference);

/// Ctrl-snapping of a drag amount (relative: the node keeps its offset from the grid and moves
/// in whole increments).
struct SnapIncrements {
    double translate = 0.25; ///< view units along the axis
    double rotateDegrees = 15.0;
    double scale = 0.1; ///< steps of the factor: 1.0, 1.1, 1.2, ...
};
/// The multiple of `increment` nearest to `value`; `value` when increment is not > 0 or either
/// is not finite.
double snapToIncrement(double value, double increment);
/// A scale factor snapped so that factor − 1 is a multiple of `increment` (at least
/// kMinScaleFactor).
double snapScaleFactor(double factor, double increment);

} // namespace fourveo::viz
