#pragma once
// Small helpers shared by the anim tests.
#include <fourveo/anim/curve.h>

#include <QTest>

#include <cmath>
#include <random>
#include <vector>

namespace fourveo::anim::test {

/// A curve through (frame, value) pairs with the same tangent type everywhere.
inline Curve curveThrough(const std::vector<std::pair<double, double>> &points, TangentType type,
                          bool weighted = false) {
    Curve c;
    c.setWeighted(weighted);
    for (const auto &[frame, value] : points) {
        if (!c.setKey(frame, value, type, type))
            qFatal("key rejected");
    }
    return c;
}

/// n keys at increasing random frames (gaps 0.5..20) with random values in [-50, 50].
inline std::vector<std::pair<double, double>> randomPoints(std::mt19937 &rng, int n) {
    std::uniform_real_distribution<double> gap(0.5, 20.0);
    std::uniform_real_distribution<double> value(-50.0, 50.0);
    std::vector<std::pair<double, double>> points;
    double frame = -100.0;
    for (int i = 0; i < n; ++i) {
        frame += gap(rng);
        points.emplace_back(frame, value(rng));
    }
    return points;
}

inline bool near(double a, double b, double tolerance) {
    return std::abs(a - b) <= tolerance;
}

} // namespace fourveo::anim::test
