// Projections of a prepared mesh: cell faces as triangles and feature edges as segments, after
// the object-to-view transform, parallel (drop w) or perspective (p' = xyz·d/(d − w)).
#include <fourveo/mesh/projection.h>

#include "parallel.h"
#include "prepared_mesh_data.h"
#include "projection_data.h"

#include <fourveo/math/view.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace fourveo {

namespace {

constexpr std::size_t kGrain = 1 << 14;

/// Keeps the elements for which keep(i) holds, in order, writing element i to slot j with
/// write(i, j); returns how many were kept. Blocks are counted, then written, in parallel.
template <typename Keep, typename Write>
std::size_t filterInOrder(int participants, std::size_t n, std::vector<std::uint8_t> &flags,
                          const Keep &keep, const Write &write) {
    flags.resize(n);
    const std::size_t blocks = (n + kGrain - 1) / kGrain;
    std::vector<std::size_t> base(blocks + 1, 0);
    detail::parallelFor(participants, n, kGrain, [&](std::size_t b, std::size_t e) {
        std::size_t count = 0;
        for (std::size_t i = b; i < e; ++i) {
            flags[i] = keep(i) ? 1 : 0;
            count += flags[i];
        }
        base[b / kGrain + 1] = count;
    });
    for (std::size_t k = 0; k < blocks; ++k)
        base[k + 1] += base[k];
    return base[blocks] == 0 ? 0
                             : (detail::parallelFor(participants, n, kGrain,
                                                    [&](std::size_t b, std::size_t e) {
                                                        std::size_t j = base[b / kGrain];
                                                        for (std::size_t i = b; i < e; ++i)
                                                            if (flags[i])
                                                                write(i, j++);
                                                    }),
                                base[blocks]);
}

/// Copies `from` into `to` (already as long), split between threads.
template <typename T>
void copyWhole(int participants, const std::vector<T> &from, std::vector<T> &to) {
    detail::parallelFor(participants, from.size(), kGrain, [&](std::size_t b, std::size_t e) {
        std::copy(from.begin() + std::ptrdiff_t(b), from.begin() + std::ptrdiff_t(e),
                  to.begin() + std::ptrdiff_t(b));
    });
}

} // namespace

void project(const PreparedMesh &mesh, const Mat5 &objectToView, const ProjectionOptions &options,
             TriMesh3 &out) {
    const PreparedMeshData &d = mesh.data();
    const detail::ProjectionData &pd = detail::projectionData(d);
    const TetMesh4 &m = d.mesh;
    const int participants = detail::resolveThreads(options.slice.threads);
    const bool perspective = options.kind == ProjectionKind::Perspective;
    const double eye = options.eyeDistance;
    // A perspective eye that is not above the 3D world (d ≤ 0, or not finite) sees nothing.
    const bool eyeValid = !perspective || (eye > 0 && std::isfinite(eye));
    const bool wantNormals = options.faceNormals;
    const bool wantTex = options.slice.texcoords && !m.texcoords.empty();
    const Mat4 L = objectToView.topLeftCorner<4, 4>();
    const Vec4 T = objectToView.topRightCorner<4, 1>();

    // The key of the whole lists (TriMesh3::topologyKey). When `out` holds them already (the
    // last frame's projection of this mesh), they are not copied again.
    const std::uint64_t wholeKey = pd.id << 1 | 1;
    const bool holdsWhole = out.topologyKey == wholeKey &&
                            out.triangles.size() == pd.faces.size() &&
                            out.segments.size() == pd.edges.size();
    out.topologyKey = 0;

    const std::size_t nv = pd.vertices.size();
    out.positions.resize(nv);
    out.w.resize(nv); // view w before projecting, for a depth cue
    std::vector<std::uint8_t> clipped(nv, 0);
    std::atomic<bool> anyClipped{false};
    detail::parallelFor(participants, nv, kGrain, [&](std::size_t b, std::size_t e) {
        bool any = false;
        for (std::size_t i = b; i < e; ++i) {
            const Vec4 &p = m.positions[pd.vertices[i]];
            Vec4 v;
            for (int r = 0; r < 4; ++r)
                v[r] = L(r, 0) * p[0] + L(r, 1) * p[1] + L(r, 2) * p[2] + L(r, 3) * p[3] + T[r];
            out.w[i] = v.w();
            if (!perspective) {
                out.positions[i] = v.head<3>();
                continue;
            }
            const double denom = eye - v.w();
            if (!eyeValid || denom <= kPerspectiveNearEpsilon) {
                clipped[i] = 1;
                any = true;
                out.positions[i] = Vec3::Zero();
            } else {
                out.positions[i] = v.head<3>() * (eye / denom);
            }
        }
        if (any)
            anyClipped.store(true, std::memory_order_relaxed);
    });

    std::vector<std::uint8_t> flags;
    const auto &P = out.positions;
    // (p1 − p0) × (p2 − p0), written out: this runs once or twice per face of a large mesh.
    auto faceNormal = [&](const std::array<Index, 3> &f) {
        const double *p0 = P[f[0]].data(), *p1 = P[f[1]].data(), *p2 = P[f[2]].data();
        const double ux = p1[0] - p0[0], uy = p1[1] - p0[1], uz = p1[2] - p0[2];
        const double vx = p2[0] - p0[0], vy = p2[1] - p0[1], vz = p2[2] - p0[2];
        return std::array<double, 3>{uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    };
    std::size_t faceCount = 0;
    if (options.cellFaces && eyeValid) {
        out.triangles.resize(pd.faces.size());
        if (wantNormals)
            out.normals.resize(pd.faces.size());
        if (!wantNormals && !options.dropDegenerateFaces && !anyClipped.load()) {
            if (!holdsWhole)
                copyWhole(participants, pd.faces, out.triangles);
            faceCount = pd.faces.size();
        } else {
            const bool dropDegenerate = options.dropDegenerateFaces;
            faceCount = filterInOrder(
                participants, pd.faces.size(), flags,
                [&](std::size_t i) {
                    const auto &f = pd.faces[i];
                    if (clipped[f[0]] | clipped[f[1]] | clipped[f[2]])
                        return false;
                    if (!dropDegenerate)
                        return true;
                    const auto n = faceNormal(f); // zero-area projections are dropped
                    return !(n[0] == 0 && n[1] == 0 && n[2] == 0);
                },
                [&](std::size_t i, std::size_t j) {
                    out.triangles[j] = pd.faces[i];
                    if (wantNormals) {
                        const auto n = faceNormal(pd.faces[i]);
                        out.normals[j] = Vec3(n[0], n[1], n[2]).normalized();
                    }
                });
        }
    }
    out.triangles.resize(faceCount);
    out.normals.resize(wantNormals ? faceCount : 0);
    out.triangleNormals.resize(wantNormals ? faceCount : 0);
    for (std::size_t j = 0; j < out.triangleNormals.size(); ++j) {
        const Index n = static_cast<Index>(j);
        out.triangleNormals[j] = {n, n, n};
    }
    // Faces without normals next to a cross-section with normals: every face corner refers to
    // one zero normal, so the section's normal indices, appended below, stay aligned.
    const bool sliceNormals = options.withSlice && options.slice.normals;
    if (!wantNormals && sliceNormals && faceCount > 0) {
        out.normals.assign(1, Vec3::Zero());
        out.triangleNormals.assign(faceCount, {0, 0, 0});
    }

    std::size_t edgeCount = 0;
    if (options.edges && eyeValid) {
        out.segments.resize(pd.edges.size());
        if (!anyClipped.load()) {
            // Nothing clipped: every edge stays, in order.
            if (!holdsWhole)
                copyWhole(participants, pd.edges, out.segments);
            edgeCount = pd.edges.size();
        } else {
            edgeCount = filterInOrder(
                participants, pd.edges.size(), flags,
                [&](std::size_t i) { return !(clipped[pd.edges[i][0]] | clipped[pd.edges[i][1]]); },
                [&](std::size_t i, std::size_t j) { out.segments[j] = pd.edges[i]; });
        }
    }
    out.segments.resize(edgeCount);

    if (wantTex) {
        out.texcoords.resize(nv);
        for (std::size_t i = 0; i < nv; ++i)
            out.texcoords[i] = m.texcoords[pd.vertices[i]];
    } else {
        out.texcoords.clear();
    }

    // Drop vertices no kept element uses (clipped ones, or those of a kind not asked for).
    const bool complete = !anyClipped.load() && faceCount == pd.faces.size() && options.cellFaces &&
                          edgeCount == pd.edges.size() && options.edges && eyeValid;
    if (!complete) {
        std::vector<Index> newIndex(nv, 0);
        for (const auto &t : out.triangles)
            for (Index v : t)
                newIndex[v] = 1;
        for (const auto &s : out.segments)
            for (Index v : s)
                newIndex[v] = 1;
        Index n = 0;
        for (std::size_t i = 0; i < nv; ++i) {
            if (!newIndex[i])
                continue;
            newIndex[i] = n;
            out.positions[n] = out.positions[i];
            out.w[n] = out.w[i];
            if (wantTex)
                out.texcoords[n] = out.texcoords[i];
            ++n;
        }
        out.positions.resize(n);
        out.w.resize(n);
        if (wantTex)
            out.texcoords.resize(n);
        for (auto &t : out.triangles)
            for (Index &v : t)
                v = newIndex[v];
        for (auto &s : out.segments)
            for (Index &v : s)
                v = newIndex[v];
    }

    out.triangleGroup.clear();
    if (!options.withSlice) {
        // Every face and edge, in the prepared order, indexing the prepared vertices: the whole
        // topology (also when the faces went through the filter and none was dropped).
        if (complete)
            out.topologyKey = wholeKey;
        return;
    }
    // The cross-section at view w = W, projected like everything else (it lies at w = W, so a
    // perspective projection scales it by d/(d − W)), as triangle group 1.
    thread_local TriMesh3 cut;
    slice(mesh, objectToView, options.slice, cut);
    double scale = 1.0;
    if (perspective) {
        const double denom = eye - options.slice.w;
        if (!eyeValid || denom <= kPerspectiveNearEpsilon)
            cut.clear();
        else
            scale = eye / denom;
    }
    out.triangleGroup.assign(out.triangles.size(), 0);
    const Index vertexOffset = static_cast<Index>(out.positions.size());
    const Index normalOffset = static_cast<Index>(out.normals.size());
    for (const Vec3 &p : cut.positions)
        out.positions.push_back(p * scale);
    out.w.resize(out.positions.size(), options.slice.w);
    for (const auto &t : cut.triangles)
        out.triangles.push_back({t[0] + vertexOffset, t[1] + vertexOffset, t[2] + vertexOffset});
    out.triangleGroup.resize(out.triangles.size(), 1);
    if (wantTex) {
        if (cut.texcoords.size() == cut.positions.size())
            out.texcoords.insert(out.texcoords.end(), cut.texcoords.begin(), cut.texcoords.end());
        else
            out.texcoords.resize(out.positions.size(), Vec3::Zero());
    }
    if (sliceNormals) {
        out.normals.insert(out.normals.end(), cut.normals.begin(), cut.normals.end());
        for (const auto &t : cut.triangleNormals)
            out.triangleNormals.push_back(
                {t[0] + normalOffset, t[1] + normalOffset, t[2] + normalOffset});
    }
}

TriMesh3 project(const PreparedMesh &mesh, const Mat5 &objectToView,
                 const ProjectionOptions &options) {
    TriMesh3 out;
    project(mesh, objectToView, options, out);
    return out;
}

} // namespace fourveo
