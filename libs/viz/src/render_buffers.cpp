#include <fourveo/viz/render_buffers.h>

#include <fourveo/mesh/parallel_for.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <thread>

namespace fourveo::viz {

namespace {

constexpr std::uint32_t kUnset = 0xffffffffu;
/// Below this many elements a thread costs more than it saves.
constexpr std::size_t kMinShare = 1 << 15;

/// The mesh drawn solid: the cross-section of a "both" view, a slice, a 3D object; none for a
/// projection.
const TriMesh3 *solidMesh(const ObjectGeometry &object) {
    if (object.is3D || object.mode == GeometryMode::Slice)
        return &object.mesh;
    return object.mode == GeometryMode::Both ? &object.section : nullptr;
}

inline float *putVec3(float *dst, const Vec3 &v) {
    dst[0] = static_cast<float>(v.x());
    dst[1] = static_cast<float>(v.y());
    dst[2] = static_cast<float>(v.z());
    return dst + 3;
}

inline float *putColor(float *dst, const std::array<float, 4> &c) {
    std::copy(c.begin(), c.end(), dst);
    return dst + 4;
}

std::array<float, 4> toFloat(const doc::Color4 &c) {
    return {float(c[0]), float(c[1]), float(c[2]), float(c[3])};
}

void buildSolid(const ObjectGeometry &object, ObjectBuffers &out) {
    static const TriMesh3 none;
    const TriMesh3 *solid = solidMesh(object);
    const TriMesh3 &mesh = solid ? *solid : none;
    const std::size_t nv = mesh.positions.size(), nt = mesh.triangles.size();
    const bool smooth = !mesh.normals.empty() && mesh.triangleNormals.size() == nt;
    auto &corners = out.scratch.corners;
    corners.clear();
    out.solidIndices.clear();
    if (smooth) {
        // One vertex per (position, normal) pair. A normal index is nearly always used with one
        // position (smooth normals belong to a cut edge), so the pair is found through the normal
        // alone; a normal shared by several positions (flat) gets a vertex per position it meets
        // last-wins, still correct, only less shared. The table covers only the normals the
        // triangles use.
        const std::size_t nn = mesh.normals.size();
        std::size_t lo = nn, hi = 0;
        for (std::size_t i = 0; i < nt; ++i)
            for (const Index n : mesh.triangleNormals[i]) {
                lo = std::min<std::size_t>(lo, n);
                hi = std::max<std::size_t>(hi, n);
            }
        const std::size_t span = lo <= hi ? hi - lo + 1 : 0;
        out.scratch.normalOwner.assign(span, kUnset);
        out.scratch.normalVertex.resize(span);
        std::uint32_t *owner = out.scratch.normalOwner.data();
        std::uint32_t *vertexOf = out.scratch.normalVertex.data();
        for (std::size_t i = 0; i < nt; ++i) {
            const auto &t = mesh.triangles[i];
            const auto &n = mesh.triangleNormals[i];
            if (t[0] >= nv || t[1] >= nv || t[2] >= nv || n[0] >= nn || n[1] >= nn || n[2] >= nn)
                continue;
            for (int c = 0; c < 3; ++c) {
                const std::size_t k = n[c] - lo;
                if (owner[k] != t[c]) {
                    owner[k] = t[c];
                    vertexOf[k] = static_cast<std::uint32_t>(corners.size());
                    corners.push_back({t[c], n[c]});
                }
                out.solidIndices.push_back(vertexOf[k]);
            }
        }
    } else {
        for (std::size_t i = 0; i < nt; ++i) {
            const auto &t = mesh.triangles[i];
            if (t[0] >= nv || t[1] >= nv || t[2] >= nv)
                continue;
            for (int c = 0; c < 3; ++c) {
                out.solidIndices.push_back(static_cast<std::uint32_t>(corners.size()));
                corners.push_back({t[c], static_cast<std::uint32_t>(i)}); // i: its face
            }
        }
    }

    const std::array<float, 4> color = toFloat(object.color);
    // Per-position colours (the heat of Paint Skin Weights) replace the object's where present.
    const std::vector<doc::Color4> &own =
        solid == &object.section ? object.sectionColors : object.colors;
    const bool perVertex = solid && !own.empty() && own.size() == nv;
    out.solidVertices.resize(corners.size() * kSolidStride);
    float *dst = out.solidVertices.data();
    for (std::size_t v = 0; v < corners.size(); ++v) {
        const auto [p, n] = corners[v];
        dst = putVec3(dst, mesh.positions[p]);
        if (smooth) {
            dst = putVec3(dst, mesh.normals[n]);
        } else if (v % 3 == 0) {
            // Flat: the face normal, written once per face and copied to its other corners.
            const auto &t = mesh.triangles[n];
            const Vec3 e = (mesh.positions[t[1]] - mesh.positions[t[0]])
                               .cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
            const double length = e.norm();
            dst = putVec3(dst, length > 0 ? Vec3(e / length) : Vec3::Zero());
        } else {
            std::copy(dst - kSolidStride, dst - kSolidStride + 3, dst);
            dst += 3;
        }
        dst = putColor(dst, perVertex ? toFloat(own[p]) : color);
    }
}

constexpr int kMaxThreads = 64;

/// Runs fn(part, begin, end) over [0, n) in up to `threads` contiguous parts (the mesh
/// library's threads, parallel_for.h). The parts depend only on n and threads.
template <typename Fn>
void parallelRanges(std::size_t n, int threads, const Fn &fn) {
    const std::size_t parts = std::clamp<std::size_t>(n / kMinShare, 1, std::size_t(threads));
    if (parts == 1) {
        fn(std::size_t(0), std::size_t(0), n);
        return;
    }
    parallelFor(int(parts), parts, 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k)
            fn(k, n * k / parts, n * (k + 1) / parts);
    });
}

/// Copies `count` indices and returns 1 + the highest (0 for none).
std::uint32_t copyIndices(const std::uint32_t *src, std::uint32_t *dst, std::size_t count,
                          int threads) {
    std::array<std::uint32_t, kMaxThreads> partEnd{};
    parallelRanges(count, threads, [&](std::size_t part, std::size_t b, std::size_t e) {
        std::uint32_t m = 0;
        for (std::size_t i = b; i < e; ++i) {
            dst[i] = src[i];
            m = std::max(m, src[i]);
        }
        partEnd[part] = e > b ? m + 1 : 0;
    });
    return *std::max_element(partEnd.begin(), partEnd.end());
}

/// Projection vertices, face and line indices. The common case (every index in range, as
/// project() makes them) is straight copies split between threads, or no copy at all when the
/// mesh has the same whole topology as the last build (TriMesh3::topologyKey); a malformed mesh
/// drops the elements with an index out of range.
void buildProjection(const ObjectGeometry &object, const RenderBufferOptions &options,
                     ObjectBuffers &out, int threads) {
    // No clear() before the resizes below: resizing to about last frame's size writes nothing.
    if (object.is3D || object.mode == GeometryMode::Slice) {
        out.lineIndices.clear();
        out.faceIndices.clear();
        out.projectionVertices.clear();
        out.indexKey = 0;
        return;
    }
    const TriMesh3 &mesh = object.mesh;
    const std::size_t nv = mesh.positions.size(), nt = mesh.triangles.size();
    std::uint32_t used = 0; // 1 + the highest position index used
    const bool unchanged = mesh.topologyKey != 0 && mesh.topologyKey == out.indexKey &&
                           out.faceIndices.size() == 3 * nt &&
                           out.lineIndices.size() == 2 * mesh.segments.size() && out.indexEnd <= nv;
    if (unchanged) {
        used = out.indexEnd;
    } else {
        out.indexKey = 0;
        out.faceIndices.resize(3 * nt);
        out.lineIndices.resize(2 * mesh.segments.size());
        static_assert(sizeof(mesh.triangles[0]) == 3 * sizeof(std::uint32_t));
        static_assert(sizeof(mesh.segments[0]) == 2 * sizeof(std::uint32_t));
        used = std::max(copyIndices(reinterpret_cast<const std::uint32_t *>(mesh.triangles.data()),
                                    out.faceIndices.data(), 3 * nt, threads),
                        copyIndices(reinterpret_cast<const std::uint32_t *>(mesh.segments.data()),
                                    out.lineIndices.data(), 2 * mesh.segments.size(), threads));
        if (used <= nv) {
            out.indexKey = mesh.topologyKey;
            out.indexEnd = used;
        } else {
            out.faceIndices.clear();
            out.lineIndices.clear();
            used = 0;
            for (const auto &t : mesh.triangles) {
                if (t[0] >= nv || t[1] >= nv || t[2] >= nv)
                    continue;
                out.faceIndices.insert(out.faceIndices.end(), t.begin(), t.end());
                used = std::max({used, t[0] + 1, t[1] + 1, t[2] + 1});
            }
            for (const auto &s : mesh.segments) {
                if (s[0] >= nv || s[1] >= nv)
                    continue;
                out.lineIndices.insert(out.lineIndices.end(), s.begin(), s.end());
                used = std::max({used, s[0] + 1, s[1] + 1});
            }
        }
    }

    const bool cue = options.depthCue && mesh.w.size() == nv;
    // Heat colours are the colours themselves: no depth cue over them (it would shift the ramp).
    const bool perVertex = object.colors.size() == nv && nv > 0;
    const std::array<float, 4> base = toFloat(object.color);
    out.projectionVertices.resize(std::size_t(used) * kLineStride);
    parallelRanges(used, threads, [&](std::size_t, std::size_t b, std::size_t e) {
        float *dst = out.projectionVertices.data() + b * kLineStride;
        for (std::size_t i = b; i < e; ++i) {
            dst = putVec3(dst, mesh.positions[i]);
            dst = putColor(dst, perVertex ? toFloat(object.colors[i])
                                : cue     ? toFloat(depthCueColor(object.color, mesh.w[i], options))
                                          : base);
        }
    });
}

} // namespace

doc::Color4 depthCueColor(const doc::Color4 &base, double viewW, const RenderBufferOptions &o) {
    if (!std::isfinite(viewW) || viewW == 0)
        return base;
    const double t = o.depthCueRange > 0 ? std::min(std::abs(viewW) / o.depthCueRange, 1.0) : 1.0;
    const double s = t * std::clamp(o.depthCueStrength, 0.0, 1.0);
    const doc::Color4 &cue = viewW > 0 ? o.aboveColor : o.belowColor;
    return {base[0] + s * (cue[0] - base[0]), base[1] + s * (cue[1] - base[1]),
            base[2] + s * (cue[2] - base[2]), base[3]};
}

void buildObjectBuffers(const ObjectGeometry &object, const RenderBufferOptions &options,
                        ObjectBuffers &out, int threads) {
    out.id = object.id;
    buildSolid(object, out);
    buildProjection(object, options, out, std::clamp(threads, 1, kMaxThreads));
}

void buildRenderBuffers(const FrameGeometry &geometry, const RenderBufferOptions &options,
                        FrameBuffers &out, int threads) {
    const std::size_t n = geometry.objects.size();
    out.objects.resize(n); // keeps the leading entries and their buffers
    if (threads <= 0)
        threads = int(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, kMaxThreads);
    auto workOf = [&](std::size_t k) {
        const ObjectGeometry &o = geometry.objects[k];
        return o.mesh.triangles.size() + o.mesh.segments.size() + o.section.triangles.size();
    };
    std::size_t work = 0, largest = 0;
    for (std::size_t k = 0; k < n; ++k) {
        work += workOf(k);
        largest = std::max(largest, workOf(k));
    }
    // One object holding most of the work splits its own loops; otherwise whole objects go to
    // the threads in contiguous runs of about equal work. Small frames stay on this thread.
    if (threads == 1 || n < 2 || work < kMinShare || 2 * largest > work) {
        for (std::size_t k = 0; k < n; ++k)
            buildObjectBuffers(geometry.objects[k], options, out.objects[k], threads);
        return;
    }
    std::vector<std::pair<std::size_t, std::size_t>> runs;
    const std::size_t share = (work + threads - 1) / threads;
    for (std::size_t begin = 0; int(runs.size()) < threads && begin < n;) {
        std::size_t end = begin, sum = 0;
        while (end < n && (sum < share || end == begin || int(runs.size()) == threads - 1))
            sum += workOf(end++);
        runs.emplace_back(begin, end);
        begin = end;
    }
    parallelFor(threads, runs.size(), 1, [&](std::size_t first, std::size_t last) {
        for (std::size_t r = first; r < last; ++r)
            for (std::size_t k = runs[r].first; k < runs[r].second; ++k)
                buildObjectBuffers(geometry.objects[k], options, out.objects[k], 1);
    });
}

void buildGroundGrid(const GroundGridOptions &o, std::vector<float> &out) {
    out.clear();
    if (!std::isfinite(o.halfExtent) || !std::isfinite(o.spacing) || !(o.spacing > 0) ||
        !(o.halfExtent >= 0) || o.halfExtent / o.spacing > 5000)
        return;
    const long half = static_cast<long>(std::floor(o.halfExtent / o.spacing + 1e-9));
    const double h = o.halfExtent;
    const std::array<float, 4> minor = toFloat(o.minorColor), major = toFloat(o.majorColor);
    out.resize(std::size_t(2 * (2 * half + 1)) * 2 * kLineStride);
    float *dst = out.data();
    auto line = [&](const Vec3 &a, const Vec3 &b, const std::array<float, 4> &c) {
        dst = putColor(putVec3(dst, a), c);
        dst = putColor(putVec3(dst, b), c);
    };
    for (long k = -half; k <= half; ++k) {
        const double s = double(k) * o.spacing;
        const bool isMajor = o.majorEvery > 0 && k % o.majorEvery == 0;
        line(Vec3(-h, 0, s), Vec3(h, 0, s),
             k == 0    ? toFloat(o.xAxisColor)
             : isMajor ? major
                       : minor);
        line(Vec3(s, 0, -h), Vec3(s, 0, h),
             k == 0    ? toFloat(o.zAxisColor)
             : isMajor ? major
                       : minor);
    }
}

} // namespace fourveo::viz
