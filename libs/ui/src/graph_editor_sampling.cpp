#include <fourveo/ui/graph_editor_sampling.h>

#include <fourveo/anim/curve.h>

#include <algorithm>
#include <cmath>

namespace fourveo::ui {

namespace {
constexpr double kMaxSamples = 20000.0;
// Close enough to a key to look like the same frame, far enough for a step to show its jump.
constexpr double kJumpGap = 1e-6;

/// Samples [from, to] of `curve` into `out`: the regular grid plus the `extra` frames inside.
void sampleRange(const anim::Curve &curve, double from, double to, double step,
                 const std::vector<double> &extra, CurvePolyline &out) {
    std::vector<double> frames;
    const auto count = static_cast<long>(std::floor((to - from) / step));
    frames.reserve(static_cast<std::size_t>(count) + extra.size() + 2);
    for (long i = 0; i <= count; ++i)
        frames.push_back(from + double(i) * step);
    frames.push_back(to);
    for (const double f : extra)
        if (f >= from && f <= to)
            frames.push_back(f);
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    out.points.reserve(frames.size());
    for (const double f : frames)
        out.points.emplace_back(f, anim::evaluateCurve(curve, f));
}
} // namespace

std::vector<CurvePolyline> sampleCurve(const anim::Curve &curve, double frameFrom, double frameTo,
                                       double step) {
    std::vector<CurvePolyline> parts;
    if (curve.empty() || !std::isfinite(frameFrom) || !std::isfinite(frameTo) ||
        !std::isfinite(step) || frameTo <= frameFrom)
        return parts;
    step = std::max({step, (frameTo - frameFrom) / kMaxSamples, 1e-9});

    const double first = curve.keys().front().frame;
    const double last = curve.keys().back().frame;
    std::vector<double> keyFrames;
    keyFrames.reserve(curve.size() * 3);
    for (const anim::Key &key : curve.keys()) {
        keyFrames.push_back(key.frame - kJumpGap);
        keyFrames.push_back(key.frame);
        keyFrames.push_back(key.frame + kJumpGap);
    }
    // Infinity parts: a cycling curve repeats its steps, and those are drawn at pixel density.
    if (frameFrom < first) {
        CurvePolyline pre{{}, true};
        sampleRange(curve, frameFrom, std::min(first, frameTo), step, {}, pre);
        parts.push_back(std::move(pre));
    }
    const double keyedFrom = std::max(first, frameFrom);
    const double keyedTo = std::min(last, frameTo);
    if (keyedFrom <= keyedTo) {
        CurvePolyline keyed;
        if (keyedFrom == keyedTo) {
            keyed.points.emplace_back(keyedFrom, anim::evaluateCurve(curve, keyedFrom));
        } else {
            std::vector<double> inside;
            for (const double f : keyFrames)
                if (f > keyedFrom && f < keyedTo)
                    inside.push_back(f);
            sampleRange(curve, keyedFrom, keyedTo, step, inside, keyed);
        }
        parts.push_back(std::move(keyed));
    }
    if (frameTo > last) {
        CurvePolyline post{{}, true};
        sampleRange(curve, std::max(last, frameFrom), frameTo, step, {}, post);
        parts.push_back(std::move(post));
    }
    return parts;
}

} // namespace fourveo::ui
