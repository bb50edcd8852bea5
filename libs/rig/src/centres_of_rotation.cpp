#include <fourveo/rig/centres_of_rotation.h>

#include "rig_text.h"

#include <fourveo/math/vector4.h>
#include <fourveo/mesh/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace fourveo::rig {

namespace {

// One tetrahedron in the group of a joint pair (j < k): its mean weights of j and k, and
// w_tj·w_tk·vol_t and that times the centroid, the factors of every term it contributes.
struct PairEntry {
    double a = 0.0, b = 0.0; ///< w_tj, w_tk
    double m = 0.0;          ///< w_tj w_tk vol_t
    Vec4 mx = Vec4::Zero();  ///< m · x_t
    // For a bin of several tetrahedra: Σ m (a − ā) x and Σ m (b − b̄) x, the first moments that
    // correct the numerator to first order in the spread (the denominator has none: ā and b̄
    // are m-weighted means).
    Vec4 mxa = Vec4::Zero();
    Vec4 mxb = Vec4::Zero();
};

// Squares per unit of weight in a group's (w_tj, w_tk) plane (see the binning below).
constexpr std::uint32_t kBins = 256;

std::uint64_t pairKey(JointIndex j, JointIndex k) {
    return (static_cast<std::uint64_t>(std::min(j, k)) << 32) | std::max(j, k);
}

} // namespace

bool computeCentresOfRotation(const TetMesh4 &mesh, const SkinWeights &weights,
                              std::vector<Vec4> &centres, int threads, double sigma,
                              std::string *error) {
    if (!(sigma > 0.0) || !std::isfinite(sigma)) {
        detail::setRigError(
            error,
            QT_TRANSLATE_NOOP("fourveo::rig", "the similarity width sigma must be positive"));
        return false;
    }
    JointIndex maxJoint = 0;
    for (const Influence &inf : weights.entries)
        maxJoint = std::max(maxJoint, inf.joint);
    if (!weights.validate(mesh.vertexCount(), std::size_t(maxJoint) + 1, error))
        return false;
    for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
        for (Index v : mesh.tets[t]) {
            if (v >= mesh.vertexCount()) {
                detail::setRigError(
                    error,
                    QT_TRANSLATE_NOOP("fourveo::rig", "tetrahedron %1: vertex %2 is past the mesh"),
                    {std::to_string(t), std::to_string(v)});
                return false;
            }
        }
    }

    // Group the tetrahedra by the joint pairs of their mean weights.
    std::unordered_map<std::uint64_t, std::uint32_t> groupOf;
    std::vector<std::vector<PairEntry>> groups;
    std::vector<Influence> mean;
    for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
        const Tet &tet = mesh.tets[t];
        const Vec4 &p0 = mesh.positions[tet[0]];
        const double vol = cross4(mesh.positions[tet[1]] - p0, mesh.positions[tet[2]] - p0,
                                  mesh.positions[tet[3]] - p0)
                               .norm() /
                           6.0;
        if (!(vol > 0.0))
            continue; // a flat tetrahedron weighs nothing
        const Vec4 x =
            0.25 * (p0 + mesh.positions[tet[1]] + mesh.positions[tet[2]] + mesh.positions[tet[3]]);
        mean.clear();
        for (Index v : tet)
            for (const Influence &inf : weights.influences(v))
                mean.push_back({inf.joint, 0.25 * inf.weight});
        std::sort(mean.begin(), mean.end(),
                  [](const Influence &l, const Influence &r) { return l.joint < r.joint; });
        std::size_t n = 0;
        for (const Influence &inf : mean) {
            if (n > 0 && mean[n - 1].joint == inf.joint)
                mean[n - 1].weight += inf.weight;
            else
                mean[n++] = inf;
        }
        for (std::size_t j = 0; j < n; ++j) {
            for (std::size_t k = j + 1; k < n; ++k) {
                const std::uint64_t key = pairKey(mean[j].joint, mean[k].joint);
                auto [it, inserted] =
                    groupOf.try_emplace(key, static_cast<std::uint32_t>(groups.size()));
                if (inserted)
                    groups.emplace_back();
                const double m = mean[j].weight * mean[k].weight * vol;
                if (!(m > 0.0))
                    continue; // a zero weight listed in the table

                groups[it->second].push_back({mean[j].weight, mean[k].weight, m, m * x});
            }
        }
    }

    // Tetrahedra of a group whose (w_tj, w_tk) fall in the same square of side 1 / kBins are
    // merged into one entry: their m and m·x add up (exactly), and the Gaussian is evaluated at
    // their m-weighted mean (a, b), so the error is of second order in the square's size.
    for (std::vector<PairEntry> &group : groups) {
        std::unordered_map<std::uint32_t, std::uint32_t> binOf;
        std::vector<PairEntry> binned;
        for (const PairEntry &e : group) {
            const auto ia = static_cast<std::uint32_t>(std::min(e.a, 1.0) * kBins);
            const auto ib = static_cast<std::uint32_t>(std::min(e.b, 1.0) * kBins);
            auto [it, inserted] =
                binOf.try_emplace(ia * (kBins + 1) + ib, static_cast<std::uint32_t>(binned.size()));
            if (inserted)
                binned.push_back({0.0, 0.0, 0.0, Vec4::Zero()});
            PairEntry &bin = binned[it->second];
            bin.a += e.m * e.a; // Σ m a for now, divided by Σ m below
            bin.b += e.m * e.b;
            bin.m += e.m;
            bin.mx += e.mx;
            bin.mxa += e.a * e.mx; // Σ m a x for now, less ā Σ m x below
            bin.mxb += e.b * e.mx;
        }
        for (PairEntry &bin : binned) {
            bin.a /= bin.m;
            bin.b /= bin.m;
            bin.mxa -= bin.a * bin.mx;
            bin.mxb -= bin.b * bin.mx;
        }
        group = std::move(binned);
    }

    std::vector<Vec4> result(mesh.vertexCount());
    const double inverseSigma2 = 1.0 / (sigma * sigma);
    parallelFor(threads, mesh.vertexCount(), 256, [&](std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
            const auto row = weights.influences(v);
            Vec4 numerator = Vec4::Zero();
            double denominator = 0.0;
            for (std::size_t j = 0; j < row.size(); ++j) {
                for (std::size_t k = j + 1; k < row.size(); ++k) {
                    const auto it = groupOf.find(pairKey(row[j].joint, row[k].joint));
                    if (it == groupOf.end())
                        continue;
                    // wj, wk in the order of the key (lower joint first), like a and b.
                    const bool ordered = row[j].joint < row[k].joint;
                    const double wj = ordered ? row[j].weight : row[k].weight;
                    const double wk = ordered ? row[k].weight : row[j].weight;
                    const double wjk = wj * wk;
                    for (const PairEntry &e : groups[it->second]) {
                        const double d = wj * e.b - wk * e.a;
                        const double s = wjk * std::exp(-d * d * inverseSigma2);
                        // g = −d²/σ²: ∂g/∂a = 2 wk d / σ², ∂g/∂b = −2 wj d / σ².
                        const double ga = 2.0 * wk * d * inverseSigma2;
                        const double gb = -2.0 * wj * d * inverseSigma2;
                        numerator += s * (e.mx + ga * e.mxa + gb * e.mxb);
                        denominator += s * e.m;
                    }
                }
            }
            result[v] = denominator > 0.0 && std::isfinite(denominator)
                            ? Vec4(numerator / denominator)
                            : mesh.positions[v];
        }
    });
    centres = std::move(result);
    return true;
}

} // namespace fourveo::rig
