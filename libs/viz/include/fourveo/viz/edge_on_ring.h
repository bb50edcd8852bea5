#pragma once
// A rotation ring seen edge-on. When a ring's plane is perpendicular to the hyperplane (the xw,
// yw and zw rings of an unturned node, paper 4.3.2) or lies along the 3D camera's line of sight,
// its 32 points fall on a line on screen. The two halves of the ring lie on top of each other
// there, so a drag along the ring's tangent cannot tell which way it goes. Such a ring is
// grabbed anywhere near its line instead, and turned by dragging across the line: the drag's
// part along the line's screen perpendicular, over the ring's radius in pixels, is the angle (a
// wheel seen from the side: its rim follows the mouse).
//
// Which side of the line is positive is fixed by the plane, not by which of its axes happens to
// show: a positive turn takes the end of the line that `EdgeOnRing::end` points to towards the
// direction the screen does not show (above the hyperplane, +w, or else towards the viewer), and
// dragging counterclockwise around the centre at that end is positive, as at the first axis's end
// of a ring seen face-on. A node turned in the ring's own plane keeps the same positive side.
//
// Plain geometry in pixels (y down, as Qt mouse events), tested without GL.
#include <fourveo/viz/camera3.h>
#include <fourveo/viz/handles.h>

#include <optional>

namespace fourveo::viz {

/// A ring is edge-on when its points on screen lie in a band narrower than this (pixels): the
/// halves are then closer than the grab distance and cannot be told apart.
constexpr double kEdgeOnBandPixels = 12.0;
/// An edge-on ring is grabbed this far (pixels) from its line (other handles: kHandleGrabPixels).
constexpr double kEdgeOnGrabPixels = 16.0;
/// A ring shorter than this on screen (pixels from its centre) is seen end-on, as a dot: it is
/// no line to drag across.
constexpr double kEdgeOnMinRadiusPixels = 4.0;

struct EdgeOnRing {
    int plane = 0;              ///< index of fourveo::Plane
    Vec2 centre = Vec2::Zero(); ///< the ring's centre on screen
    /// Unit direction of the line on screen, towards the end a positive turn takes out of view.
    Vec2 end = Vec2(1, 0);
    double from = 0.0, to = 0.0; ///< the line is centre + t·end for t in [from, to]
    /// Unit screen direction across the line: a drag this way is a positive turn (a towards b).
    Vec2 positive = Vec2(0, -1);
    /// Pixels: half the line's length (the ring's radius on screen; in perspective its near
    /// half is the longer one).
    double radius = 1.0;
};

/// `circle` as computeHandles built it from `axes`, seen through `camera` in a width × height
/// viewport, when it shows as a line; nullopt when it shows as a circle or an ellipse (wider
/// than kEdgeOnBandPixels), as a dot, or partly behind the camera.
std::optional<EdgeOnRing> edgeOnRing(const RotationCircle &circle, const NodeAxes &axes,
                                     const Camera3 &camera, double width, double height);

/// Pixels from `p` to the ring's line segment.
double distanceTo(const EdgeOnRing &ring, const Vec2 &p);
/// The point of the ring's line segment nearest `p`.
Vec2 footOn(const EdgeOnRing &ring, const Vec2 &p);

/// The turn in radians (positive: a towards b) of a drag by `pixelDelta`: its part along
/// ring.positive over ring.radius.
double edgeOnTurn(const EdgeOnRing &ring, const Vec2 &pixelDelta);

/// What the viewport draws while an edge-on ring is dragged (pixels): a guide across the line
/// through the grabbed point with "+" beyond its positive end and "−" beyond the other, and an
/// arrowhead at the drag's place along it, pointing the way the ring turns.
struct TurnIndicator {
    int plane = 0;
    Vec2 guideFrom = Vec2::Zero(), guideTo = Vec2::Zero();    ///< guideTo is on the positive side
    Vec2 plusLabel = Vec2::Zero(), minusLabel = Vec2::Zero(); ///< centres of the signs
    double labelSize = 9.0;                                   ///< pixels
    /// False until the drag has moved across the line (the turn has no direction yet).
    bool arrow = false;
    Vec2 arrowTip = Vec2::Zero();
    Vec2 arrowDirection = Vec2::Zero(); ///< unit, ±ring.positive: the way the ring turns
    double radians = 0.0;               ///< edgeOnTurn of the drag
};

/// The indicator of a drag on `ring` pressed at `press`, the mouse now at `now`.
TurnIndicator turnIndicator(const EdgeOnRing &ring, const Vec2 &press, const Vec2 &now);

} // namespace fourveo::viz
