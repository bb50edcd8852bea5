#include <fourveo/rig/automatic_weights.h>

#include "rig_text.h"
#include "tet_bvh.h"

#include <fourveo/math/vector4.h>
#include <fourveo/mesh/parallel_for.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace fourveo::rig {

namespace {

using detail::setRigError;

Vec4 closestPointOnSegment(const BoneSegment &bone, const Vec4 &x) {
    const Vec4 d = bone.end - bone.start;
    const double d2 = d.squaredNorm();
    if (!(d2 > 0.0))
        return bone.start;
    const double t = std::clamp((x - bone.start).dot(d) / d2, 0.0, 1.0);
    return bone.start + t * d;
}

bool checkBones(std::span<const BoneSegment> bones, std::string *error) {
    if (bones.empty()) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "there are no bones"));
        return false;
    }
    for (std::size_t b = 0; b < bones.size(); ++b) {
        if (!bones[b].start.allFinite() || !bones[b].end.allFinite()) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig", "bone %1 (joint %2) has non-finite ends"),
                        {std::to_string(b), std::to_string(bones[b].joint)});
            return false;
        }
    }
    return true;
}

bool checkMesh(const TetMesh4 &mesh, bool checkTets, std::string *error) {
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        if (!mesh.positions[v].allFinite()) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig", "vertex %1 has a non-finite position"),
                        {std::to_string(v)});
            return false;
        }
    }
    if (!checkTets)
        return true;
    for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
        const Tet &tet = mesh.tets[t];
        for (int k = 0; k < 4; ++k) {
            if (tet[k] >= mesh.vertexCount()) {
                setRigError(
                    error,
                    QT_TRANSLATE_NOOP("fourveo::rig", "tetrahedron %1: vertex %2 is past the mesh"),
                    {std::to_string(t), std::to_string(tet[k])});
                return false;
            }
            for (int k2 = 0; k2 < k; ++k2) {
                if (tet[k] == tet[k2]) {
                    setRigError(
                        error,
                        QT_TRANSLATE_NOOP("fourveo::rig", "tetrahedron %1 repeats vertex %2"),
                        {std::to_string(t), std::to_string(tet[k])});
                    return false;
                }
            }
        }
    }
    return true;
}

// Every triangle of a closed 3-manifold boundary belongs to exactly two tetrahedra.
bool checkClosedManifold(const TetMesh4 &mesh, std::string *error) {
    if (mesh.tets.empty()) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "the boundary has no tetrahedra"));
        return false;
    }
    std::vector<std::array<Index, 3>> faces;
    faces.reserve(4 * mesh.tetCount());
    for (const Tet &t : mesh.tets) {
        for (int skip = 0; skip < 4; ++skip) {
            std::array<Index, 3> f{};
            for (int k = 0, n = 0; k < 4; ++k)
                if (k != skip)
                    f[n++] = t[k];
            std::sort(f.begin(), f.end());
            faces.push_back(f);
        }
    }
    std::sort(faces.begin(), faces.end());
    for (std::size_t i = 0; i < faces.size();) {
        std::size_t j = i;
        while (j < faces.size() && faces[j] == faces[i])
            ++j;
        if (j - i != 2) {
            setRigError(error,
                        QT_TRANSLATE_NOOP("fourveo::rig",
                                          "the boundary is not a closed manifold: triangle "
                                          "(%1, %2, %3) belongs to %4 tetrahedra instead of 2"),
                        {std::to_string(faces[i][0]), std::to_string(faces[i][1]),
                         std::to_string(faces[i][2]), std::to_string(j - i)});
            return false;
        }
        i = j;
    }
    return true;
}

// The cotangent weights of one tetrahedron: for each edge ij, (1/6) l_kl cot θ_kl with kl the
// opposite edge and θ_kl the dihedral angle at it, from dot products only (intrinsic).
constexpr std::array<std::array<int, 4>, 6> kEdges{{
    {0, 1, 2, 3},
    {0, 2, 1, 3},
    {0, 3, 1, 2},
    {1, 2, 0, 3},
    {1, 3, 0, 2},
    {2, 3, 0, 1},
}};

double cotangentWeight(const Vec4 &pi, const Vec4 &pj, const Vec4 &pk, const Vec4 &pl) {
    const Vec4 e = pl - pk;
    const double length = e.norm();
    if (!(length > 0.0))
        return 0.0;
    const Vec4 unit = e / length;
    Vec4 ui = pi - pk;
    ui -= ui.dot(unit) * unit;
    Vec4 uj = pj - pk;
    uj -= uj.dot(unit) * unit;
    const double dot = ui.dot(uj);
    const double sin2 = ui.squaredNorm() * uj.squaredNorm() - dot * dot;
    if (!(sin2 > 1e-24 * ui.squaredNorm() * uj.squaredNorm()))
        return 0.0; // a flat tetrahedron: no stiffness rather than an infinite one
    return length * dot / std::sqrt(sin2) / 6.0;
}

// The triplets of −L (each edge's cotangent weight w_ij at ij and ji as −w, at ii and jj as
// +w; setFromTriplets adds them up) and the lumped mass of every vertex.
void stiffnessTriplets(const TetMesh4 &mesh, std::vector<Eigen::Triplet<double>> &triplets,
                       std::vector<double> &mass) {
    triplets.reserve(triplets.size() + mesh.tetCount() * 24 + mesh.vertexCount());
    for (const Tet &t : mesh.tets) {
        const Vec4 &p0 = mesh.positions[t[0]];
        const double vol =
            cross4(mesh.positions[t[1]] - p0, mesh.positions[t[2]] - p0, mesh.positions[t[3]] - p0)
                .norm() /
            6.0;
        for (Index v : t)
            mass[v] += 0.25 * vol;
        for (const auto &e : kEdges) {
            const Index i = t[e[0]], j = t[e[1]];
            const double w = cotangentWeight(mesh.positions[i], mesh.positions[j],
                                             mesh.positions[t[e[2]]], mesh.positions[t[e[3]]]);
            triplets.emplace_back(i, j, -w);
            triplets.emplace_back(j, i, -w);
            triplets.emplace_back(i, i, w);
            triplets.emplace_back(j, j, w);
        }
    }
}

// A fill-reducing order for a sparse symmetric matrix whose unknowns sit at `positions`:
// recursive coordinate bisection (median along the widest side of the box), the vertices of the
// upper half adjacent to the lower half as the separator, numbered last (George's nested
// dissection with geometric separators). Returns the new index of every unknown.
std::vector<Index> nestedDissection(const std::vector<Vec4> &positions,
                                    const Eigen::SparseMatrix<double> &a) {
    const std::size_t n = positions.size();
    std::vector<Index> order; // old indices in elimination order
    order.reserve(n);
    std::vector<std::uint32_t> stamp(n, 0);
    std::uint32_t nextStamp = 0;
    std::vector<Index> all(n);
    for (std::size_t v = 0; v < n; ++v)
        all[v] = static_cast<Index>(v);
    // An explicit stack of tasks: a range to dissect, or a separator to emit after both halves.
    struct Task {
        std::vector<Index> vertices;
        bool emit = false;
    };
    std::vector<Task> stack;
    stack.push_back({std::move(all), false});
    while (!stack.empty()) {
        Task task = std::move(stack.back());
        stack.pop_back();
        std::vector<Index> &s = task.vertices;
        if (task.emit || s.size() <= 64) {
            order.insert(order.end(), s.begin(), s.end());
            continue;
        }
        Vec4 lo = positions[s[0]], hi = lo;
        for (Index v : s) {
            lo = lo.cwiseMin(positions[v]);
            hi = hi.cwiseMax(positions[v]);
        }
        int axis = 0;
        (hi - lo).maxCoeff(&axis);
        const std::size_t mid = s.size() / 2;
        std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(mid), s.end(),
                         [&](Index x, Index y) {
                             return positions[x][axis] < positions[y][axis] ||
                                    (positions[x][axis] == positions[y][axis] && x < y);
                         });
        ++nextStamp; // marks the lower half
        for (std::size_t k = 0; k < mid; ++k)
            stamp[s[k]] = nextStamp;
        std::vector<Index> lower(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(mid));
        std::vector<Index> upper, separator;
        for (std::size_t k = mid; k < s.size(); ++k) {
            const Index v = s[k];
            bool touches = false;
            for (Eigen::SparseMatrix<double>::InnerIterator it(a, v); it && !touches; ++it)
                touches = stamp[static_cast<std::size_t>(it.row())] == nextStamp;
            (touches ? separator : upper).push_back(v);
        }
        // Emitted last: the separator, after both halves (the stack pops in reverse).
        stack.push_back({std::move(separator), true});
        stack.push_back({std::move(upper), false});
        stack.push_back({std::move(lower), false});
    }
    std::vector<Index> renumber(n);
    for (std::size_t k = 0; k < n; ++k)
        renumber[order[k]] = static_cast<Index>(k);
    return renumber;
}

} // namespace

bool cotangentLaplacian(const TetMesh4 &mesh, Eigen::SparseMatrix<double> &laplacian,
                        std::vector<double> *lumpedMass, std::string *error) {
    if (!checkMesh(mesh, true, error))
        return false;
    std::vector<double> mass(mesh.vertexCount(), 0.0);
    std::vector<Eigen::Triplet<double>> triplets;
    stiffnessTriplets(mesh, triplets, mass);
    const auto n = static_cast<Eigen::Index>(mesh.vertexCount());
    Eigen::SparseMatrix<double> minusL(n, n);
    minusL.setFromTriplets(triplets.begin(), triplets.end());
    laplacian = -minusL;
    if (lumpedMass)
        *lumpedMass = std::move(mass);
    return true;
}

bool boneHeatWeights(const TetMesh4 &mesh, std::span<const BoneSegment> bones, SkinWeights &out,
                     const BoneHeatOptions &options, const WeightsProgress &progress,
                     std::string *error) {
    auto report = [&](double fraction) {
        if (progress && !progress(fraction)) {
            setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "cancelled"));
            return false;
        }
        return true;
    };
    if (!report(0.0))
        return false;
    if (options.maxInfluences < 1) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "maximum influences %1 is below 1"),
                    {std::to_string(options.maxInfluences)});
        return false;
    }
    if (!(options.pruneBelow >= 0.0)) {
        setRigError(error,
                    QT_TRANSLATE_NOOP("fourveo::rig", "the prune threshold is negative or NaN"));
        return false;
    }
    if (!checkBones(bones, error) || !checkMesh(mesh, true, error) ||
        !checkClosedManifold(mesh, error))
        return false;
    const std::size_t n = mesh.vertexCount();
    if (!report(0.05))
        return false;

    // Mass and the cotangent stiffness, as triplets of −L.
    std::vector<double> mass(n, 0.0);
    std::vector<Eigen::Triplet<double>> triplets;
    stiffnessTriplets(mesh, triplets, mass);
    if (!report(0.1))
        return false;

    // The nearest visible bones of every vertex, in batches so that progress and cancel are
    // seen from the calling thread.
    double scale = 0.0;
    {
        Vec4 lo = mesh.positions.empty() ? Vec4::Zero() : mesh.positions[0];
        Vec4 hi = lo;
        for (const Vec4 &p : mesh.positions) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        scale = (hi - lo).norm();
    }
    const double floorD2 = std::pow(1e-9 * std::max(scale, 1e-300), 2);
    const detail::TetBvh bvh(mesh);
    std::vector<double> heat(n, 0.0);
    std::vector<std::vector<JointIndex>> nearest(n); // the joints of the nearest visible bones
    std::vector<std::size_t> blind;                  // vertices that see no bone, per batch
    const std::size_t batches = std::min<std::size_t>(20, std::max<std::size_t>(1, n / 64));
    for (std::size_t batch = 0; batch < batches; ++batch) {
        const std::size_t begin = n * batch / batches, end = n * (batch + 1) / batches;
        parallelFor(options.threads, end - begin, 64, [&](std::size_t b0, std::size_t b1) {
            std::vector<std::pair<double, std::size_t>> order(bones.size());
            for (std::size_t v = begin + b0; v < begin + b1; ++v) {
                const Vec4 &x = mesh.positions[v];
                for (std::size_t b = 0; b < bones.size(); ++b)
                    order[b] = {(closestPointOnSegment(bones[b], x) - x).squaredNorm(), b};
                std::sort(order.begin(), order.end());
                double best = -1.0;
                for (const auto &[d2, b] : order) {
                    if (best >= 0.0 && d2 > best * (1.0 + 2e-9) + floorD2)
                        break; // past the ties of the nearest visible bone
                    if (bvh.segmentHits(x, closestPointOnSegment(bones[b], x),
                                        static_cast<Index>(v)))
                        continue;
                    if (best < 0.0)
                        best = d2;
                    nearest[v].push_back(bones[b].joint);
                }
                if (best >= 0.0)
                    heat[v] = 1.0 / std::max(best, floorD2);
            }
        });
        for (std::size_t v = begin; v < end; ++v) {
            if (nearest[v].empty()) {
                setRigError(error,
                            QT_TRANSLATE_NOOP("fourveo::rig",
                                              "vertex %1 sees no bone (every segment to a bone "
                                              "crosses the boundary): bone heat needs the bones "
                                              "inside the solid"),
                            {std::to_string(v)});
                return false;
            }
        }
        if (!report(0.1 + 0.2 * double(batch + 1) / double(batches)))
            return false;
    }

    // (−L + M H): a vertex in no tetrahedron (mass 0) is decoupled and takes its bone's weight.
    for (std::size_t v = 0; v < n; ++v)
        triplets.emplace_back(v, v, mass[v] > 0.0 ? mass[v] * heat[v] : 1.0);
    // The unknowns are renumbered by a nested dissection of the vertex positions before the
    // factorisation: on these 3-manifolds it fills the factor far less than Eigen's AMD.
    Eigen::SparseMatrix<double> a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    a.setFromTriplets(triplets.begin(), triplets.end());
    const std::vector<Index> renumber = nestedDissection(mesh.positions, a);
    for (auto &t : triplets)
        t = Eigen::Triplet<double>(renumber[static_cast<std::size_t>(t.row())],
                                   renumber[static_cast<std::size_t>(t.col())], t.value());
    a.setFromTriplets(triplets.begin(), triplets.end());
    triplets = {};
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower,
                          Eigen::NaturalOrdering<Eigen::SparseMatrix<double>::StorageIndex>>
        solver(a);
    if (solver.info() != Eigen::Success) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig",
                                             "the heat equation's factorisation failed (the "
                                             "boundary's Laplacian is degenerate)"));
        return false;
    }
    if (!report(0.8))
        return false;

    // One solve per joint; each vertex keeps its heaviest influences as they come.
    std::vector<JointIndex> joints;
    for (const BoneSegment &b : bones)
        joints.push_back(b.joint);
    std::sort(joints.begin(), joints.end());
    joints.erase(std::unique(joints.begin(), joints.end()), joints.end());
    std::vector<std::vector<Influence>> lists(n);
    Eigen::VectorXd rhs(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < joints.size(); ++k) {
        const JointIndex joint = joints[k];
        for (std::size_t v = 0; v < n; ++v) {
            const auto &near = nearest[v];
            const double share =
                double(std::count(near.begin(), near.end(), joint)) / double(near.size());
            rhs[static_cast<Eigen::Index>(renumber[v])] =
                (mass[v] > 0.0 ? mass[v] * heat[v] : 1.0) * share;
        }
        const Eigen::VectorXd w = solver.solve(rhs);
        if (solver.info() != Eigen::Success || !w.allFinite()) {
            setRigError(
                error,
                QT_TRANSLATE_NOOP("fourveo::rig", "the heat equation's solve failed for joint %1"),
                {std::to_string(joint)});
            return false;
        }
        for (std::size_t v = 0; v < n; ++v) {
            const double x = std::clamp(w[static_cast<Eigen::Index>(renumber[v])], 0.0, 1.0);
            if (x > 0.0)
                lists[v].push_back({joint, x});
        }
        if (!report(0.8 + 0.2 * double(k + 1) / double(joints.size())))
            return false;
    }

    // Prune (the heaviest stays), keep N, normalise. A vertex whose weights all clamped to 0
    // takes its nearest visible bones'.
    for (std::size_t v = 0; v < n; ++v) {
        auto &row = lists[v];
        std::sort(row.begin(), row.end(), [](const Influence &x, const Influence &y) {
            return x.weight > y.weight || (x.weight == y.weight && x.joint < y.joint);
        });
        std::size_t keep = row.empty() ? 0 : 1;
        while (keep < row.size() && row[keep].weight >= options.pruneBelow)
            ++keep;
        row.resize(keep);
        if (row.empty())
            for (JointIndex j : nearest[v])
                row.push_back({j, 1.0});
    }
    SkinWeights result;
    if (!buildSkinWeights(lists, options.maxInfluences, result, error))
        return false;
    out = std::move(result);
    return true;
}

bool closestDistanceWeights(const TetMesh4 &mesh, std::span<const BoneSegment> bones,
                            SkinWeights &out, int maxInfluences, double dropoff,
                            std::string *error) {
    if (maxInfluences < 1) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "maximum influences %1 is below 1"),
                    {std::to_string(maxInfluences)});
        return false;
    }
    if (!(dropoff > 0.0) || !std::isfinite(dropoff)) {
        setRigError(error, QT_TRANSLATE_NOOP("fourveo::rig", "the dropoff must be positive"));
        return false;
    }
    if (!checkBones(bones, error) || !checkMesh(mesh, false, error))
        return false;
    Vec4 lo = mesh.positions.empty() ? Vec4::Zero() : mesh.positions[0];
    Vec4 hi = lo;
    for (const Vec4 &p : mesh.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const double tiny = 1e-9 * std::max((hi - lo).norm(), 1e-300);
    std::vector<std::vector<Influence>> lists(mesh.vertexCount());
    std::map<JointIndex, double> nearestOfJoint;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        const Vec4 &x = mesh.positions[v];
        nearestOfJoint.clear();
        for (const BoneSegment &b : bones) {
            const double d = (closestPointOnSegment(b, x) - x).norm();
            auto [it, inserted] = nearestOfJoint.try_emplace(b.joint, d);
            if (!inserted)
                it->second = std::min(it->second, d);
        }
        std::vector<std::pair<double, JointIndex>> order;
        for (const auto &[joint, d] : nearestOfJoint)
            order.push_back({d, joint});
        std::sort(order.begin(), order.end());
        if (order.size() > static_cast<std::size_t>(maxInfluences))
            order.resize(static_cast<std::size_t>(maxInfluences));
        if (order.front().first <= tiny) {
            lists[v].push_back({order.front().second, 1.0});
            continue;
        }
        // (1/d)^dropoff relative to the nearest, so that it neither overflows nor underflows.
        for (const auto &[d, joint] : order)
            lists[v].push_back({joint, std::pow(order.front().first / d, dropoff)});
    }
    SkinWeights result;
    if (!buildSkinWeights(lists, maxInfluences, result, error))
        return false;
    out = std::move(result);
    return true;
}

} // namespace fourveo::rig
