#include <fourveo/mesh/validate.h>

#include "tet_faces.h"

#include <fourveo/math/vector4.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace fourveo {

bool MeshReport::valid() const {
    return closed && oriented && outward && degenerateTets == 0 && invalidIndices == 0;
}

namespace detail {

namespace {

// cross4(e1, e2, e3) inline: this loop runs over every tetrahedron of every mesh read, and the
// call and its return through memory cost as much as the arithmetic.
inline Vec4 normalOf(const Vec4 &a, const Vec4 &b, const Vec4 &c) {
    const double ab01 = a[0] * b[1] - a[1] * b[0], ab02 = a[0] * b[2] - a[2] * b[0];
    const double ab03 = a[0] * b[3] - a[3] * b[0], ab12 = a[1] * b[2] - a[2] * b[1];
    const double ab13 = a[1] * b[3] - a[3] * b[1], ab23 = a[2] * b[3] - a[3] * b[2];
    // n_i = det[a, b, c, e_i], the cofactors of the last column (as cross4 in libs/math).
    return Vec4(-(c[3] * ab12 - c[2] * ab13 + c[1] * ab23), c[3] * ab02 - c[2] * ab03 + c[0] * ab23,
                -(c[3] * ab01 - c[1] * ab03 + c[0] * ab13),
                c[2] * ab01 - c[1] * ab02 + c[0] * ab12);
}

// Whether a tetrahedron with |n|² = normal2 and longest squared edge longest2 has a 3-volume
// |n| / 6 of at least tolerance · longest³ and above 0. Squared, without the two square roots,
// where the squares cannot overflow; NaN is never solid.
inline bool isSolid(double normal2, double longest2, double tolerance) {
    if (tolerance >= 0.0 && longest2 < 1e100)
        return normal2 >= 36.0 * tolerance * tolerance * longest2 * longest2 * longest2 &&
               normal2 > 0.0;
    const double volume3 = std::sqrt(normal2) / 6.0;
    return volume3 >= tolerance * longest2 * std::sqrt(longest2) && volume3 > 0.0;
}

// Classifies tetrahedra [first, last) and returns the sum of their volume terms.
double classifyRange(const TetMesh4 &mesh, double tolerance, std::size_t first, std::size_t last,
                     std::uint8_t *state) {
    const std::size_t nv = mesh.positions.size();
    double sum = 0.0;
    for (std::size_t t = first; t < last; ++t) {
        const Tet &k = mesh.tets[t];
        if (k[0] >= nv || k[1] >= nv || k[2] >= nv || k[3] >= nv) {
            state[t] = 1;
            continue;
        }
        if (k[0] == k[1] || k[0] == k[2] || k[0] == k[3] || k[1] == k[2] || k[1] == k[3] ||
            k[2] == k[3]) {
            state[t] = 2;
            continue;
        }
        const Vec4 &v0 = mesh.positions[k[0]];
        const Vec4 &v1 = mesh.positions[k[1]];
        const Vec4 &v2 = mesh.positions[k[2]];
        const Vec4 &v3 = mesh.positions[k[3]];
        const Vec4 e1 = v1 - v0, e2 = v2 - v0, e3 = v3 - v0;
        const Vec4 n = normalOf(e1, e2, e3);
        // |cross4(e1, e2, e3)|² is the Gram determinant of the edges, so the 3-volume is |n| / 6.
        const double longest2 =
            std::max({e1.squaredNorm(), e2.squaredNorm(), e3.squaredNorm(), (v2 - v1).squaredNorm(),
                      (v3 - v1).squaredNorm(), (v3 - v2).squaredNorm()});
        if (!isSolid(n.squaredNorm(), longest2, tolerance)) {
            state[t] = 2;
            continue;
        }
        // det[e1, e2, e3, v0] = v0 · cross4(e1, e2, e3) (TetMesh4::signedVolumeTerm).
        sum += v0.dot(n) / 24.0;
        state[t] = 0;
    }
    return sum;
}

} // namespace

std::vector<std::uint8_t> classifyTets(const TetMesh4 &mesh, double tolerance, double *volume) {
    const std::size_t nt = mesh.tets.size();
    std::vector<std::uint8_t> state(nt);
    // Fixed blocks summed in block order: the volume does not depend on the thread count.
    constexpr std::size_t kBlock = std::size_t(1) << 16;
    const std::size_t blocks = (nt + kBlock - 1) / kBlock;
    std::vector<double> sums(blocks, 0.0);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t b; (b = next.fetch_add(1)) < blocks;)
            sums[b] = classifyRange(mesh, tolerance, b * kBlock, std::min(nt, (b + 1) * kBlock),
                                    state.data());
    };
    const std::size_t threads =
        std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), blocks);
    std::vector<std::thread> pool;
    for (std::size_t i = 1; i < threads; ++i)
        pool.emplace_back(work);
    work();
    for (std::thread &t : pool)
        t.join();
    double sum = 0.0;
    for (double s : sums)
        sum += s;
    if (volume)
        *volume = sum;
    return state;
}

} // namespace detail

MeshReport validateMesh(const TetMesh4 &mesh, double degenerateTolerance) {
    MeshReport report;
    report.vertexCount = mesh.positions.size();
    report.tetCount = mesh.tets.size();
    if (!mesh.positions.empty()) {
        Vec4 lo = mesh.positions.front(), hi = lo;
        for (const Vec4 &p : mesh.positions) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        report.boundsMin = lo;
        report.boundsMax = hi;
    }

    std::vector<std::uint8_t> state =
        detail::classifyTets(mesh, degenerateTolerance, &report.volume);
    // The tetrahedra face matching leaves out; empty (none) in the common case, which spares a
    // byte per tetrahedron of fresh memory.
    std::vector<std::uint8_t> skip;
    for (std::size_t t = 0; t < state.size(); ++t) {
        if (state[t] == 0)
            continue;
        bool skipped = true;
        if (state[t] == 1) {
            ++report.invalidIndices;
        } else {
            ++report.degenerateTets;
            // A flat tetrahedron with distinct vertices still joins the surface: its faces take
            // part in matching. Repeated vertices have no proper faces.
            const Tet &k = mesh.tets[t];
            skipped = k[0] == k[1] || k[0] == k[2] || k[0] == k[3] || k[1] == k[2] ||
                      k[1] == k[3] || k[2] == k[3];
            // Flat tetrahedra with distinct vertices are not summed by classifyTets; their
            // share of the volume is (nearly) zero but add it for an exact total.
            if (!skipped)
                report.volume += mesh.signedVolumeTerm(t);
        }
        if (skipped) {
            if (skip.empty())
                skip.assign(state.size(), 0);
            skip[t] = 1;
        }
    }

    const detail::FaceMatch faces = detail::matchFaces(mesh, skip, false);
    report.boundaryFaces = faces.boundaryFaces;
    report.nonManifoldFaces = faces.nonManifoldFaces;
    report.misorientedFaces = faces.misorientedFaces;
    report.closed = faces.faceCount > 0 && faces.boundaryFaces == 0 && faces.nonManifoldFaces == 0;
    report.oriented = faces.misorientedFaces == 0;
    report.outward = report.closed && report.oriented && report.volume > 0.0;
    return report;
}

} // namespace fourveo
