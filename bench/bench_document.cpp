// Scene evaluation: a scene of 1,000 animated nodes (each with 10 keyed channels) evaluated at
// one frame; the brief's target is ≤ 1 ms. Also saving such a scene to text. Time per iteration is
// the figure; items_per_second counts nodes.
#include "bench_shape_source.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>

#include <benchmark/benchmark.h>

#include <QUndoStack>

#include <memory>
#include <random>

namespace {

using namespace fourveo;
using namespace fourveo::doc;

constexpr int kNodes = 1000;

/// 100 groups of one group node and 9 shapes below it (a three-level tree), every node with
/// 10 keyed channels of 4 keys each: translate x y z w, rotate xy xw yz zw, scale x and w.
std::unique_ptr<Scene> animatedScene() {
    auto scene = std::make_unique<Scene>();
    scene->setShapeSource(&bench::benchShapeSource());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> value(-3.0, 3.0);
    const Channel channels[] = {Channel::Tx,  Channel::Ty,  Channel::Tz,  Channel::Tw, Channel::Rxy,
                                Channel::Rxw, Channel::Ryz, Channel::Rzw, Channel::Sx, Channel::Sw};
    NodeId group = kNoNode;
    for (int i = 0; i < kNodes; ++i) {
        AddNodeCommand *add = i % 10 == 0
                                  ? new AddNodeCommand(*scene, NodeType::Group, "group")
                                  : new AddNodeCommand(*scene, NodeType::Shape4, "cube", group,
                                                       ShapeSpec{"hypercube", {{"size", 1.0}}});
        const NodeId id = add->nodeId();
        scene->push(add);
        if (i % 10 == 0)
            group = id;
        std::vector<KeySpec> keys;
        for (Channel c : channels)
            for (int k = 0; k < 4; ++k)
                keys.push_back(
                    {id, c, 1.0 + 30.0 * k, value(rng) + (c >= Channel::Sx ? 4.0 : 0.0)});
        scene->push(new SetKeysCommand(*scene, keys));
    }
    scene->undoStack()->clear();
    return scene;
}

void BM_DocumentEvaluate1000AnimatedNodes(benchmark::State &state) {
    const auto scene = animatedScene();
    EvaluatedScene out;
    double frame = 1.0;
    for (auto _ : state) {
        evaluate(*scene, frame, out);
        benchmark::DoNotOptimize(out.nodes.data());
        frame = frame >= 91.0 ? 1.0 : frame + 0.37;
    }
    state.SetItemsProcessed(state.iterations() * kNodes);
}
BENCHMARK(BM_DocumentEvaluate1000AnimatedNodes)->Unit(benchmark::kMicrosecond);

// The same with a fresh result every time (allocation included), as a one-off caller sees it.
void BM_DocumentEvaluate1000AnimatedNodesFresh(benchmark::State &state) {
    const auto scene = animatedScene();
    double frame = 1.0;
    for (auto _ : state) {
        EvaluatedScene out = evaluate(*scene, frame);
        benchmark::DoNotOptimize(out.nodes.data());
        frame = frame >= 91.0 ? 1.0 : frame + 0.37;
    }
    state.SetItemsProcessed(state.iterations() * kNodes);
}
BENCHMARK(BM_DocumentEvaluate1000AnimatedNodesFresh)->Unit(benchmark::kMicrosecond);

void BM_DocumentSerialize1000AnimatedNodes(benchmark::State &state) {
    const auto scene = animatedScene();
    std::size_t bytes = 0;
    for (auto _ : state) {
        const std::string text = serializeScene(*scene);
        bytes += text.size();
        benchmark::DoNotOptimize(text.data());
    }
    state.SetBytesProcessed(std::int64_t(bytes));
}
BENCHMARK(BM_DocumentSerialize1000AnimatedNodes)->Unit(benchmark::kMillisecond);

} // namespace
