#include <fourveo/rig/centres_of_rotation.h>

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
};

std::uint64_t pairKey(JointIndex j, JointIndex k) {
    return (static_cast<std::uint64_t>(std::min(j, k)) << 32) | std::max(j, k);
}

} // namespace

bool computeCentresOfRotation(const TetMesh4 &mesh, const SkinWeights &weights,
                              std::vector<Vec4> &centres, int threads, double sigma,
                              std::string *error) {
    if (!(sigma > 0.0) || !std::isfinite(sigma)) {
        if (error)
            *error = "the similarity width sigma must be positive";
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
                if (error)
                    *error = "tetrahedron " + std::to_string(t) + ": vertex " + std::to_string(v) +
                             " is past the mesh";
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
                groups[it->second].push_back({mean[j].weight, mean[k].weight, m, m * x});
            }
        }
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
                        numerator += s * e.mx;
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
