#pragma once
// Checks on skin weight tables shared by the rig tests.
#include <fourveo/rig/skin_weights.h>

#include <cmath>

namespace fourveo::rig::test {

/// Every vertex's weights sum to 1 within `tolerance`.
inline bool sumsToOne(const SkinWeights &w, double tolerance = 1e-12) {
    for (std::size_t v = 0; v < w.vertexCount(); ++v) {
        double sum = 0.0;
        for (const Influence &inf : w.influences(v))
            sum += inf.weight;
        if (std::abs(sum - 1.0) > tolerance)
            return false;
    }
    return true;
}

} // namespace fourveo::rig::test
