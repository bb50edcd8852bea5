#pragma once
// Automatic skin weights from the bones, as Blender's "Automatic Weights" and Maya's "Bind Skin"
// offer them.
//
// Bone heat (Baran and Popović, "Automatic Rigging and Animation of 3D Characters", SIGGRAPH
// 2007) on the 3D boundary of the 4D solid: each joint's weights w_j are the steady state of heat
// diffusing over the boundary, with every vertex heated by its nearest visible bone:
//
//   (−L + M H) w_j = M H p_j
//
// L is the cotangent Laplacian of the boundary tetrahedra: for an edge ij, L_ij = (1/6) Σ over
// the tetrahedra holding it of l_kl · cot θ_kl, with kl the opposite edge, l_kl its length and
// θ_kl the dihedral angle there, all computed intrinsically (from dot products of the 4D
// vertex positions, in the tetrahedron's own 3-space); L_ii = −Σ_j L_ij. H_i = c / d_i² with d_i
// the distance from vertex i to its nearest visible bone segment (c = 1 as in the paper) and p_ij
// = 1 when that bone belongs to joint j (bones equally near, within 1e-9 relative, share it). M is
// the lumped mass (a quarter of the 3-volume of the tetrahedra at the vertex): the paper's
// equation −Δw + Hw = Hp with Δ = M⁻¹L, multiplied by M so the matrix stays symmetric. Without M
// the balance of diffusion and heat would change with the mesh's resolution. The matrix is the
// same for every joint: it is factorised once (Eigen's SimplicialLDLT), then solved per joint.
// The unknowns are first renumbered by a nested dissection of the vertex positions (recursive
// median bisection, the upper half's vertices next to the lower half as separators, numbered
// last), which on a 100k-tetrahedron limb halves the factorisation's time against Eigen's AMD.
//
// Visible: the segment from the vertex to its closest point on the bone does not cross the
// boundary. It is tested against every tetrahedron not touching the vertex (a hit strictly
// inside the segment, between 1e-9 and 1 − 1e-9 of its length, counts), through a bounding
// volume hierarchy of the tetrahedra (axis-aligned 4D boxes, median splits).
//
// Weights are then clamped to [0, 1], those below `pruneBelow` dropped (the heaviest stays), the
// heaviest maxInfluences kept and normalised.
//
// Bone heat refuses (returns false with a message, `out` unchanged) when the boundary is not a
// closed manifold (a triangle not shared by exactly two tetrahedra), when a vertex sees no bone,
// or when the factorisation fails. Closest distance always gives weights for a non-empty
// skeleton: the caller shows bone heat's message and falls back to it.
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/rig/skin_weights.h>

#include <Eigen/SparseCore>

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace fourveo::rig {

/// A bone as a segment in world space (bind pose): the joint it moves with and its ends.
struct BoneSegment {
    JointIndex joint = 0;
    Vec4 start = Vec4::Zero();
    Vec4 end = Vec4::Zero();
};

/// Called with the fraction done (0 to 1) from the calling thread; returning false cancels.
using WeightsProgress = std::function<bool(double fraction)>;

struct BoneHeatOptions {
    int maxInfluences = kDefaultMaxInfluences;
    double pruneBelow = 1e-3; ///< weights below this are dropped (the heaviest always stays)
    int threads = 0;          ///< for the visibility tests; 0: every core
};

/// The cotangent Laplacian L of the boundary tetrahedra as defined above (L_ij = (1/6) Σ l_kl
/// cot θ_kl, L_ii = −Σ_j L_ij; symmetric, rows summing to 0, and L f = 0 at a vertex inside a
/// flat part of the boundary for f linear), and optionally the lumped mass of every vertex.
/// Refuses (unchanged) a tetrahedron with an index past the mesh or a repeated vertex, or a
/// non-finite position.
bool cotangentLaplacian(const TetMesh4 &mesh, Eigen::SparseMatrix<double> &laplacian,
                        std::vector<double> *lumpedMass = nullptr, std::string *error = nullptr);

/// Bone heat weights for every vertex of `mesh`. `progress` may be empty. On cancel returns false
/// with error "cancelled" and leaves `out` unchanged.
bool boneHeatWeights(const TetMesh4 &mesh, std::span<const BoneSegment> bones, SkinWeights &out,
                     const BoneHeatOptions &options = {}, const WeightsProgress &progress = {},
                     std::string *error = nullptr);

/// Maya's closest distance: each vertex takes the maxInfluences nearest joints (a joint's
/// distance is that of its nearest bone segment), weighted by (1 / d)^dropoff and normalised; a
/// vertex on a bone (d below 1e-9 of the mesh's size) goes wholly to it. It needs no
/// tetrahedra (any boundary, open or not). Refuses only: no bones, non-finite bone ends or
/// positions, maxInfluences < 1, a dropoff ≤ 0.
bool closestDistanceWeights(const TetMesh4 &mesh, std::span<const BoneSegment> bones,
                            SkinWeights &out, int maxInfluences = kDefaultMaxInfluences,
                            double dropoff = 4.0, std::string *error = nullptr);

} // namespace fourveo::rig
