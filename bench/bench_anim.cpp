// Curve evaluation throughput: a 100-key curve evaluated at random frames (the brief's target
// is ≥ 10M evaluations/s). items_per_second is evaluations per second.
#include <fourveo/anim/curve.h>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using namespace fourveo::anim;

Curve hundredKeyCurve(bool weighted, TangentType type) {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> gap(1.0, 10.0);
    std::uniform_real_distribution<double> value(-10.0, 10.0);
    std::uniform_real_distribution<double> lengthFactor(0.2, 2.0);
    Curve curve;
    curve.setWeighted(weighted);
    double frame = 0.0;
    for (int i = 0; i < 100; ++i) {
        curve.setKey(frame, value(rng), type, type);
        frame += gap(rng);
    }
    if (type == TangentType::Fixed) {
        // Uneven tangent lengths: weighted spans need the Bezier root solve.
        for (std::size_t i = 0; i < curve.size(); ++i) {
            curve.setInTangent(i, lengthFactor(rng) * 5.0, value(rng));
            curve.setOutTangent(i, lengthFactor(rng) * 5.0, value(rng));
        }
    }
    return curve;
}

std::vector<double> randomFrames(const Curve &curve, double margin) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> frame(curve.keys().front().frame - margin,
                                                 curve.keys().back().frame + margin);
    std::vector<double> frames(4096);
    for (double &f : frames)
        f = frame(rng);
    return frames;
}

void runEvaluations(benchmark::State &state, const Curve &curve,
                    const std::vector<double> &frames) {
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(evaluateCurve(curve, frames[i]));
        i = (i + 1) & (frames.size() - 1);
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_AnimEvaluateHermite100(benchmark::State &state) {
    const Curve curve = hundredKeyCurve(false, TangentType::Auto);
    runEvaluations(state, curve, randomFrames(curve, 0.0));
}
BENCHMARK(BM_AnimEvaluateHermite100);

void BM_AnimEvaluateWeightedBezier100(benchmark::State &state) {
    const Curve curve = hundredKeyCurve(true, TangentType::Fixed);
    runEvaluations(state, curve, randomFrames(curve, 0.0));
}
BENCHMARK(BM_AnimEvaluateWeightedBezier100);

void BM_AnimEvaluateCycleWithOffset100(benchmark::State &state) {
    Curve curve = hundredKeyCurve(false, TangentType::Auto);
    curve.setPreInfinity(InfinityType::CycleWithOffset);
    curve.setPostInfinity(InfinityType::CycleWithOffset);
    runEvaluations(state, curve, randomFrames(curve, 2000.0));
}
BENCHMARK(BM_AnimEvaluateCycleWithOffset100);

} // namespace
