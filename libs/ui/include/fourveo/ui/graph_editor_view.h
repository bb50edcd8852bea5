#pragma once
// The graph editor's view transform, kept free of widgets so it is tested alone: a window of
// the graph (frames across, values up) shown in a pixel rectangle (y down), with Maya's zoom
// about the cursor, panning, framing a rectangle with pixel margins, and the "normalised"
// display that maps each curve's key value range to −1..1.
#include <QPointF>
#include <QRectF>
#include <QString>

#include <vector>

class QFontMetrics;

namespace fourveo::anim {
class Curve;
}

namespace fourveo::ui {

/// How one curve's values are shown: display = (value − centre) / scale. Identity by default;
/// normalising() maps the curve's key value range onto −1..1.
struct ValueMapping {
    double centre = 0.0;
    double scale = 1.0; ///< > 0

    double toDisplay(double value) const { return (value - centre) / scale; }
    double fromDisplay(double display) const { return display * scale + centre; }

    /// Keys between min and max value map to −1..1. A curve whose keys share one value (or an
    /// empty one) is only shifted so that value shows at 0.
    static ValueMapping normalising(const anim::Curve &curve);
};

struct GraphView {
    /// Where the graph is drawn, in widget pixels.
    QRectF pixels{0.0, 0.0, 400.0, 300.0};
    /// The graph window shown in `pixels`: frames left to right, display values bottom to top.
    double frameMin = 0.0;
    double frameMax = 100.0;
    double valueMin = -1.0;
    double valueMax = 1.0;

    double framesPerPixel() const { return (frameMax - frameMin) / pixels.width(); }
    double valuesPerPixel() const { return (valueMax - valueMin) / pixels.height(); }

    double frameToPixel(double frame) const;
    double valueToPixel(double value) const;
    QPointF toPixel(double frame, double value) const {
        return {frameToPixel(frame), valueToPixel(value)};
    }
    double pixelToFrame(double x) const;
    double pixelToValue(double y) const;
    /// (frame, value) under a pixel.
    QPointF toGraph(const QPointF &pixel) const {
        return {pixelToFrame(pixel.x()), pixelToValue(pixel.y())};
    }

    /// Zooms by `factorX` across and `factorY` up (> 1 zooms in) keeping the graph point under
    /// `pixel` where it is. Non-positive or non-finite factors, and zooms that would make the
    /// window narrower than 1e-6 or wider than 1e9 units, leave that axis alone.
    void zoomAbout(const QPointF &pixel, double factorX, double factorY);
    /// Moves the graph with the mouse by `pixelDelta` (dragging right shows earlier frames).
    void pan(const QPointF &pixelDelta);
    /// Fits `graph` (x frames, y display values, normalized or not) inside `pixels` less
    /// `marginPixels` on every side. A rectangle of zero width or height is padded by one unit
    /// on each side of that axis, so a single key is framed in the middle.
    void frameRect(const QRectF &graph, double marginPixels);
};

/// A round grid spacing (1, 2 or 5 times a power of ten) of at least `minPixels` pixels at
/// `unitsPerPixel`.
double gridStep(double unitsPerPixel, double minPixels);

/// The multiples of `step` inside [from, to], at most `limit` of them.
std::vector<double> gridLines(double from, double to, double step, int limit);

/// The grid's frame steps (at least 60 pixels apart) and value steps (40) in `view`.
double frameGridStep(const GraphView &view);
double valueGridStep(const GraphView &view);

/// A number of the graph's grid and the box its text takes, in widget pixels.
struct AxisLabel {
    QString text;
    QRectF rect;
    QPointF baseline; ///< where the text is drawn from
};
/// The grid's numbers: frames along the top, right of their lines; values down the left, above
/// theirs. None lies over another: a value whose number would reach into the frames' band at
/// the top is left out (the corner where "400" met "0").
std::vector<AxisLabel> axisLabels(const GraphView &view, const QFontMetrics &metrics);

} // namespace fourveo::ui
