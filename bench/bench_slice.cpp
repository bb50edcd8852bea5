// Slicing and projection throughput on large meshes (the brief: a spatially sorted 1M-tet mesh
// with ~5% of its tetrahedra meeting w = 0, a ≥1M hypersphere, and 5M versions of both).
//
// Counters: Mtets/s is input tetrahedra per second; cut% the share of tetrahedra meeting the
// hyperplane; B/tet the bytes of mesh data one slice reads (each byte once; caches not modelled),
// divided by the input tetrahedra; GB/s that amount per second, to compare with
// memory/read_1GiB. Times are wall-clock (the slicer runs on a thread pool).
#include "prepared_mesh_data.h"

#include <fourveo/math/transform.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/projection.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/shapes/shapes.h>

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

namespace {

using namespace fourveo;

/// A grid of n⁴ tesseracts of edge 1, spacing 1.25, moved half a spacing along w when n is even
/// so that w = 0 runs through the middle of one layer (never through vertices).
TetMesh4 gridMesh(int n) {
    TetMesh4 m = shapes::makeHypercubeGrid(n, n, n, n, 1.0, 1.25);
    if (n % 2 == 0)
        for (Vec4 &p : m.positions)
            p.w() += 0.625;
    return m;
}

struct BenchMesh {
    PreparedMesh mesh;
    double cutFraction = 0; ///< of tetrahedra meeting w = 0 under the identity
};

const BenchMesh &benchMesh(const std::string &name) {
    static std::map<std::string, std::unique_ptr<BenchMesh>> cache;
    auto &slot = cache[name];
    if (slot)
        return *slot;
    TetMesh4 m;
    if (name == "grid1M")
        m = gridMesh(12); // 20736 tesseracts, 995328 tetrahedra
    else if (name == "grid5M")
        m = gridMesh(18); // 104976 tesseracts, 5038848 tetrahedra
    else if (name == "sphere1M")
        m = shapes::makeHypersphere(1.0, 28); // 1053696 tetrahedra
    else
        m = shapes::makeHypersphere(1.0, 48); // sphere5M: 5308416 tetrahedra
    slot = std::make_unique<BenchMesh>();
    slot->mesh = PreparedMesh(std::move(m));
    const TetMesh4 &t = slot->mesh.mesh();
    std::size_t cut = 0;
    for (const Tet &k : t.tets) {
        int above = 0;
        for (Index v : k)
            above += t.positions[v].w() >= 0;
        cut += above > 0 && above < 4;
    }
    slot->cutFraction = t.tetCount() ? double(cut) / t.tetCount() : 0;
    return *slot;
}

/// Bytes of mesh data one slice at w = W under `m` reads, following slice.cpp: every chunk and
/// block box (64 B each); for a chunk that may meet the hyperplane each local vertex position
/// (32 B) and foreign vertex id (4 B); for a block that may meet it the local vertex indices of
/// its tetrahedra (8 B each); for each cut tetrahedron its local edge indices (12 B) and, per
/// cut edge, its endpoints (4 B) and global id when foreign (4 B). Boxes are tested here by the
/// exact view w of their vertices (the kernel's test is the same, or wider by a rounding margin).
double bytesRead(const PreparedMeshData &d, const Mat5 &m, double W) {
    double bytes = double(d.chunks.size() + d.blocks.size()) * sizeof(Box4);
    const TetMesh4 &mesh = d.mesh;
    std::vector<std::uint8_t> up(mesh.vertexCount());
    for (std::size_t v = 0; v < up.size(); ++v)
        up[v] = transformPoint(m, mesh.positions[v]).w() >= W;
    auto meets = [&](Index t0, Index t1) {
        bool below = false, above = false;
        for (Index t = t0; t < t1; ++t)
            for (Index v : mesh.tets[t])
                (up[v] ? above : below) = true;
        return below && above;
    };
    for (const MeshChunk &ch : d.chunks) {
        if (!meets(ch.tetBegin, ch.tetEnd))
            continue;
        bytes += 32.0 * ch.localVertexCount() + 4.0 * (ch.foreignVertexEnd - ch.foreignVertexBegin);
        std::vector<std::uint8_t> seen(ch.localEdgeCount(), 0);
        for (Index b = ch.tetBegin; b < ch.tetEnd; b += kBlockTets) {
            const Index e = std::min<Index>(ch.tetEnd, b + kBlockTets);
            if (!meets(b, e))
                continue;
            bytes += 8.0 * (e - b);
            for (Index t = b; t < e; ++t) {
                int above = 0;
                for (Index v : mesh.tets[t])
                    above += up[v];
                if (above == 0 || above == 4)
                    continue;
                bytes += 12.0;
                for (int s = 0; s < 6; ++s) {
                    const Index le = d.localTetEdges[t][s];
                    const auto &ends = d.localEdgeEnds[ch.localEdgeBegin + le];
                    const Index a = d.globalVertex(ch, ends[0]), c = d.globalVertex(ch, ends[1]);
                    if (up[a] != up[c] && !seen[le]) {
                        seen[le] = 1;
                        bytes += 4.0 + (le >= ch.ownedEdgeCount() ? 4.0 : 0.0);
                    }
                }
            }
        }
    }
    return bytes;
}

void sliceBench(benchmark::State &state, const std::string &meshName, int threads, bool attributes,
                bool rotated) {
    const BenchMesh &bm = benchMesh(meshName);
    const std::size_t tets = bm.mesh.mesh().tetCount();
    Mat5 m = Mat5::Identity();
    if (rotated) // a small turn in three planes (the hypersphere's cut stays the same size)
        m = affineFromLinear(rotationMatrix({0.3, -0.2, 0.25, 0.1, -0.15, 0.2}));
    SliceOptions o;
    o.threads = threads;
    o.normals = attributes;
    o.texcoords = attributes;
    TriMesh3 out;
    slice(bm.mesh, m, o, out);
    for (auto _ : state) {
        slice(bm.mesh, m, o, out);
        benchmark::DoNotOptimize(out.triangles.data());
    }
    const double bytes = bytesRead(bm.mesh.data(), m, o.w);
    state.counters["Mtets/s"] =
        benchmark::Counter(tets / 1e6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["cut%"] = 100.0 * bm.cutFraction;
    state.counters["B/tet"] = bytes / tets;
    state.counters["GB/s"] =
        benchmark::Counter(bytes / 1e9, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["triangles"] = double(out.triangles.size());
    state.counters["vertices"] = double(out.positions.size());
}

void projectBench(benchmark::State &state, const std::string &meshName, int threads, bool normals) {
    const BenchMesh &bm = benchMesh(meshName);
    const std::size_t tets = bm.mesh.mesh().tetCount();
    const Mat5 m = affineFromLinear(rotationMatrix({0.3, -0.2, 0.25, 0.1, -0.15, 0.2}));
    ProjectionOptions o;
    o.slice.threads = threads;
    o.slice.normals = normals;
    TriMesh3 out;
    project(bm.mesh, m, o, out); // builds the cell faces and edges once
    for (auto _ : state) {
        project(bm.mesh, m, o, out);
        benchmark::DoNotOptimize(out.triangles.data());
    }
    state.counters["Mtets/s"] =
        benchmark::Counter(tets / 1e6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["triangles"] = double(out.triangles.size());
    state.counters["segments"] = double(out.segments.size());
}

void prepareBench(benchmark::State &state, int n) {
    const TetMesh4 m = gridMesh(n);
    for (auto _ : state) {
        PreparedMesh p(m);
        benchmark::DoNotOptimize(p.chunkCount());
    }
    state.counters["Mtets/s"] =
        benchmark::Counter(m.tetCount() / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

const bool registered = [] {
    for (const char *mesh : {"grid1M", "sphere1M", "grid5M", "sphere5M"}) {
        for (int threads : {1, 0}) {
            for (bool attributes : {false, true}) {
                const std::string name = std::string("slice/") + mesh +
                                         (threads ? "/threads:1" : "/threads:all") +
                                         (attributes ? "/normals+texcoords" : "/positions");
                benchmark::RegisterBenchmark(name.c_str(), sliceBench, mesh, threads, attributes,
                                             false)
                    ->UseRealTime()
                    ->Unit(benchmark::kMillisecond);
            }
        }
    }
    for (int threads : {1, 0})
        benchmark::RegisterBenchmark(
            (std::string("slice/sphere1M/rotated") + (threads ? "/threads:1" : "/threads:all"))
                .c_str(),
            sliceBench, "sphere1M", threads, false, true)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
    for (int threads : {1, 0})
        for (bool normals : {false, true})
            benchmark::RegisterBenchmark((std::string("project/grid1M") +
                                          (threads ? "/threads:1" : "/threads:all") +
                                          (normals ? "/normals" : "/plain"))
                                             .c_str(),
                                         projectBench, "grid1M", threads, normals)
                ->UseRealTime()
                ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("prepare/grid1M", prepareBench, 12)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
    return true;
}();

} // namespace
