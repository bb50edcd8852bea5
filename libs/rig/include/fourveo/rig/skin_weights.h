#pragma once
// Skin weights: which joints move each vertex, and how much. A sparse table in compressed rows
// (CSR): vertex v's influences are entries[offsets[v] .. offsets[v + 1]), each a joint index and a
// weight. The table every function here produces keeps three invariants the skinning relies on:
// per vertex the weights are sorted heaviest first (rotor blend aligns signs against the first),
// they sum to 1 (so a rigid pose of all joints moves the vertex rigidly), and there are at most
// maxInfluences of them (the cost per vertex is bounded). validate() checks a table read from
// elsewhere (a file, a paint tool) before anything uses it.
#include <fourveo/math/types.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fourveo::rig {

using JointIndex = std::uint32_t;

struct Influence {
    JointIndex joint = 0;
    double weight = 0.0;
    friend bool operator==(const Influence &, const Influence &) = default;
};

inline constexpr int kDefaultMaxInfluences = 4;

struct SkinWeights {
    /// vertexCount() + 1 entries, offsets[0] == 0, non-decreasing; empty for no vertices.
    std::vector<std::uint32_t> offsets;
    std::vector<Influence> entries;
    int maxInfluences = kDefaultMaxInfluences;

    std::size_t vertexCount() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    std::span<const Influence> influences(std::size_t vertex) const {
        return {entries.data() + offsets[vertex], entries.data() + offsets[vertex + 1]};
    }

    /// Checks the table against a mesh of `vertexCount` vertices and a skeleton of `jointCount`
    /// joints. Rejects, with a message naming the vertex (and the joint where there is one): a
    /// malformed offsets array, rows for vertices the mesh does not have or missing rows, a
    /// vertex without influences or with more than maxInfluences, an unknown or repeated joint,
    /// a negative, NaN or infinite weight, weights that sum to 0 or not to 1 (within 1e-9), and
    /// weights not sorted heaviest first. Example: "vertex 12: weight of joint 3 is NaN".
    bool validate(std::size_t vertexCount, std::size_t jointCount,
                  std::string *error = nullptr) const;

    friend bool operator==(const SkinWeights &, const SkinWeights &) = default;
};

/// Builds the table from one list per vertex: repeated joints are added up, the heaviest
/// `maxInfluences` kept (ties: the lower joint index first, so the result never depends on the
/// order of the list) and renormalised to sum 1; zero weights are dropped. Refuses, leaving `out`
/// unchanged, a weight that is negative or not finite, a vertex with no positive weight, or
/// maxInfluences < 1.
bool buildSkinWeights(const std::vector<std::vector<Influence>> &perVertex, int maxInfluences,
                      SkinWeights &out, std::string *error = nullptr);

/// Renormalises every vertex to sum 1 and re-sorts it heaviest first. Refuses (unchanged) a table
/// that is not valid apart from the sum and the order.
bool normalizeWeights(SkinWeights &weights, std::string *error = nullptr);

/// Drops the influences lighter than `threshold` (compared after normalising) and renormalises;
/// a vertex keeps at least its heaviest influence even when that is below the threshold. Refuses
/// (unchanged) what normalizeWeights() refuses, or a threshold that is negative or NaN.
bool pruneWeights(SkinWeights &weights, double threshold, std::string *error = nullptr);

/// normalizeWeights() on the listed vertices only (any order, repeats allowed); every other row
/// is kept bit for bit. Refuses (unchanged) what normalizeWeights() refuses and a vertex past the
/// table.
bool normalizeWeights(SkinWeights &weights, std::span<const std::uint32_t> vertices,
                      std::string *error = nullptr);
/// pruneWeights() on the listed vertices only; every other row is kept bit for bit. Refuses
/// (unchanged) what pruneWeights() refuses and a vertex past the table.
bool pruneWeights(SkinWeights &weights, double threshold, std::span<const std::uint32_t> vertices,
                  std::string *error = nullptr);

/// Maya's Component Editor cell: gives `vertex` the weight `weight` (in [0, 1]) for `joint` and
/// rescales its other influences in proportion so the row sums to 1 again; the row is re-sorted
/// heaviest first. A joint the vertex did not follow becomes an influence; when that would pass
/// maxInfluences the lightest of the others go first. Weight 1 leaves the joint alone, weight 0
/// removes it. Refuses (unchanged) a table that does not validate against `jointCount`, a vertex
/// or joint past it, a weight outside [0, 1] or NaN, and a weight below 1 on a vertex with no
/// other influence to take the rest ("vertex 3: joint 1 is its only influence ...").
bool setInfluenceWeight(SkinWeights &weights, std::size_t jointCount, std::size_t vertex,
                        JointIndex joint, double weight, std::string *error = nullptr);

/// Which side of the mirror plane gives its weights (Maya's Mirror Skin Weights direction).
enum class MirrorDirection {
    PositiveToNegative, ///< vertices with n·x < d take the weights of those with n·x ≥ d
    NegativeToPositive, ///< vertices with n·x > d take the weights of those with n·x ≤ d
};

/// Mirrors one side onto the other, as Maya does: each of `targets` that lies strictly on the
/// receiving side (a vertex within 1e-9 of the plane counts as on it, hence on the giving side)
/// takes the weights of the giving side's vertex nearest to its mirror image, each joint j
/// replaced by jointMirror[j]; every other row is kept bit for bit. `mirrored` (when given) is
/// the number of rows that took weights. Refuses, leaving `out` unchanged, what the whole-table
/// mirrorWeights() refuses, a target past the table, no target on the receiving side and no
/// vertex on the giving side ("mirror: no vertex on the negative side to mirror onto").
bool mirrorWeights(const SkinWeights &weights, std::span<const Vec4> positions, const Vec4 &normal,
                   double offset, std::span<const JointIndex> jointMirror,
                   MirrorDirection direction, std::span<const std::uint32_t> targets,
                   SkinWeights &out, std::size_t *mirrored = nullptr, std::string *error = nullptr);

/// Each joint's counterpart across the plane n·x = d: the joint whose position lies nearest to
/// its mirror image, when within `tolerance`, else the joint itself (one on the plane, or one
/// with no twin). A zero or non-finite normal maps every joint to itself.
std::vector<JointIndex> mirrorJointMap(std::span<const Vec4> jointPositions, const Vec4 &normal,
                                       double offset, double tolerance);

/// Mirrors the weights across the hyperplane n·x = d: vertex i takes the weights of the vertex
/// nearest to its mirror image x_i − 2 (n·x_i − d) n / |n|², each joint j replaced by
/// jointMirror[j] (a left joint by its right twin; a joint on the plane maps to itself). Vertices
/// with the same mirror image get the same weights, so on a symmetric mesh the result is exactly
/// symmetric. The nearest vertex is found with a kd-tree (O(n log n), not O(n²)). Refuses,
/// leaving `out` unchanged: an invalid table (validate() against positions and jointMirror's
/// size), a mirror map entry past the joints, a zero or non-finite normal.
bool mirrorWeights(const SkinWeights &weights, std::span<const Vec4> positions, const Vec4 &normal,
                   double offset, std::span<const JointIndex> jointMirror, SkinWeights &out,
                   std::string *error = nullptr);

} // namespace fourveo::rig
