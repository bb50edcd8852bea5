#include <fourveo/ui/graph_editor_view.h>

#include "locale_number.h"

#include <fourveo/anim/curve.h>

#include <QFontMetrics>

#include <algorithm>
#include <cmath>

namespace fourveo::ui {

namespace {
constexpr double kMinSpan = 1e-6;
constexpr double kMaxSpan = 1e9;

bool usableFactor(double factor) {
    return std::isfinite(factor) && factor > 0.0;
}
} // namespace

ValueMapping ValueMapping::normalising(const anim::Curve &curve) {
    if (curve.empty())
        return {};
    double lo = curve.key(0).value;
    double hi = lo;
    for (const anim::Key &key : curve.keys()) {
        lo = std::min(lo, key.value);
        hi = std::max(hi, key.value);
    }
    const double half = 0.5 * (hi - lo);
    // A flat curve has no range to normalise; dividing by it would blow its tangents up.
    return {0.5 * (lo + hi), half > 1e-12 ? half : 1.0};
}

double GraphView::frameToPixel(double frame) const {
    return pixels.left() + (frame - frameMin) / framesPerPixel();
}

double GraphView::valueToPixel(double value) const {
    return pixels.bottom() - (value - valueMin) / valuesPerPixel();
}

double GraphView::pixelToFrame(double x) const {
    return frameMin + (x - pixels.left()) * framesPerPixel();
}

double GraphView::pixelToValue(double y) const {
    return valueMin + (pixels.bottom() - y) * valuesPerPixel();
}

void GraphView::zoomAbout(const QPointF &pixel, double factorX, double factorY) {
    const QPointF fixed = toGraph(pixel);
    if (usableFactor(factorX)) {
        const double span = (frameMax - frameMin) / factorX;
        if (span >= kMinSpan && span <= kMaxSpan) {
            // The fixed point keeps its fraction of the window.
            const double t = (fixed.x() - frameMin) / (frameMax - frameMin);
            frameMin = fixed.x() - t * span;
            frameMax = frameMin + span;
        }
    }
    if (usableFactor(factorY)) {
        const double span = (valueMax - valueMin) / factorY;
        if (span >= kMinSpan && span <= kMaxSpan) {
            const double t = (fixed.y() - valueMin) / (valueMax - valueMin);
            valueMin = fixed.y() - t * span;
            valueMax = valueMin + span;
        }
    }
}

void GraphView::pan(const QPointF &pixelDelta) {
    const double df = -pixelDelta.x() * framesPerPixel();
    const double dv = pixelDelta.y() * valuesPerPixel(); // pixels grow downwards
    frameMin += df;
    frameMax += df;
    valueMin += dv;
    valueMax += dv;
}

void GraphView::frameRect(const QRectF &graph, double marginPixels) {
    double f0 = graph.left(), f1 = graph.right();
    double v0 = graph.top(), v1 = graph.bottom(); // QRectF: top is the smaller y
    if (v0 > v1)
        std::swap(v0, v1);
    if (f1 - f0 < kMinSpan) {
        f0 -= 1.0;
        f1 += 1.0;
    }
    if (v1 - v0 < kMinSpan) {
        v0 -= 1.0;
        v1 += 1.0;
    }
    // Keep at least a quarter of the widget for the rectangle itself on small widgets.
    const double mx = std::clamp(marginPixels, 0.0, pixels.width() * 0.375);
    const double my = std::clamp(marginPixels, 0.0, pixels.height() * 0.375);
    const double fpp = (f1 - f0) / (pixels.width() - 2.0 * mx);
    const double vpp = (v1 - v0) / (pixels.height() - 2.0 * my);
    frameMin = f0 - mx * fpp;
    frameMax = f1 + mx * fpp;
    valueMin = v0 - my * vpp;
    valueMax = v1 + my * vpp;
}

double gridStep(double unitsPerPixel, double minPixels) {
    const double minUnits = std::abs(unitsPerPixel) * std::max(minPixels, 1.0);
    if (!std::isfinite(minUnits) || minUnits <= 0.0)
        return 1.0;
    const double power = std::pow(10.0, std::floor(std::log10(minUnits)));
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= minUnits)
            return m * power;
    return 10.0 * power;
}

std::vector<double> gridLines(double from, double to, double step, int limit) {
    // Counted by index: far from 0, adding a tiny step to a large number would not move it.
    std::vector<double> lines;
    const double first = std::ceil(from / step);
    if (!std::isfinite(first))
        return lines;
    for (int i = 0; i < limit; ++i) {
        const double at = (first + i) * step;
        if (at > to)
            break;
        lines.push_back(std::abs(at) < step * 1e-6 ? 0.0 : at);
    }
    return lines;
}

double frameGridStep(const GraphView &view) {
    return gridStep(view.framesPerPixel(), 60.0);
}

double valueGridStep(const GraphView &view) {
    return gridStep(view.valuesPerPixel(), 40.0);
}

std::vector<AxisLabel> axisLabels(const GraphView &view, const QFontMetrics &metrics) {
    // About 30 lines at most on a large screen, so 200 is only a guard.
    std::vector<AxisLabel> labels;
    const double band = metrics.height() + 4.0; // the frames' numbers live above this
    for (const double f : gridLines(view.frameMin, view.frameMax, frameGridStep(view), 200)) {
        const QString text = formatSignificant(f, 6);
        const QPointF baseline(view.frameToPixel(f) + 3.0, metrics.ascent() + 2.0);
        labels.push_back({text,
                          QRectF(baseline.x(), baseline.y() - metrics.ascent(),
                                 metrics.horizontalAdvance(text), metrics.height()),
                          baseline});
    }
    for (const double v : gridLines(view.valueMin, view.valueMax, valueGridStep(view), 200)) {
        const QString text = formatSignificant(v, 6);
        const QPointF baseline(3.0, view.valueToPixel(v) - 3.0);
        const QRectF rect(baseline.x(), baseline.y() - metrics.ascent(),
                          metrics.horizontalAdvance(text), metrics.height());
        if (rect.top() < band)
            continue;
        labels.push_back({text, rect, baseline});
    }
    return labels;
}

} // namespace fourveo::ui
