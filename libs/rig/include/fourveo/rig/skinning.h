#pragma once
// Skinning: moving a mesh's vertices with its joints.
//
// A joint j bound at world matrix B_j (its bind pose) and now at W_j moves the space it carries
// by the skinning matrix S_j = W_j · B_j⁻¹ (5×5, homogeneous). Two ways to blend the S_j of a
// vertex's influences:
//
// - Linear blend: v' = Σ_j w_j S_j v. Cheap, exact for rigid parts, but a weighted sum of
//   rotation matrices is not a rotation: twisting a limb 180° collapses it (the candy wrapper).
// - Rotor blend, the 4D form of Le and Hodgins, "Real-time Skeletal Skinning with Optimized
//   Centers of Rotation" (SIGGRAPH 2016). Each S_j's rotation is a Rotor4 (qL, qR); per vertex
//   the pairs are aligned in sign AS A WHOLE against the vertex's heaviest influence ((qL, qR)
//   and (−qL, −qR) are the same rotation, while negating one quaternion alone gives −M, so both
//   are flipped together when qL·qL0 + qR·qR0 < 0), then Σ w qL and Σ w qR are each normalised:
//   that pair is the blended rotation R. The translation goes through the vertex's centre of
//   rotation c (computed at bind time, centres_of_rotation.h): v' = R (v − c) + Σ_j w_j S_j c.
//   A vertex bound to one joint moves rigidly with it, whatever its centre.
//
// Scale: the 4×4 part A_j of S_j is split by polar decomposition A_j = Q_j P_j (Q_j a rotation,
// P_j symmetric; for a mirroring A_j, Q_j stays a rotation and P_j takes the reflection along its
// weakest direction). Rotor blend blends Q_j as above and the stretches linearly:
// v' = R · (Σ w_j P_j) (v − c) + Σ w_j S_j c, which is S_j v for a vertex of one influence and
// the formula above when no joint scales (the stretch is skipped then, P_j = I).
//
// Per frame: updateSkinningPalette() computes the per-joint data once (S_j, its rotor and
// stretch, and for up to 128 joints the sign alignment of every pair of rotors), then
// skinLinearBlend() or skinRotorBlend() run over chunks of vertices on the mesh library's thread
// pool (parallel_for.h), writing into the caller's output array. Once the palette has its size,
// a frame allocates nothing.
#include <fourveo/math/types.h>
#include <fourveo/rig/skin_weights.h>

#include <span>
#include <string>
#include <vector>

namespace fourveo::rig {

/// A mesh bound to a skeleton: validated weights, the inverse bind matrices and the centres of
/// rotation. Built only by bindSkin(), so every skinning call can trust it and check sizes only.
class SkinBinding {
public:
    const SkinWeights &weights() const { return m_weights; }
    const std::vector<Mat5> &inverseBindMatrices() const { return m_inverseBind; }
    /// One per vertex, or empty: rotor blend then uses each vertex's rest position as its
    /// centre, which is linear blend's translation (the paper's fallback).
    const std::vector<Vec4> &centres() const { return m_centres; }
    std::size_t vertexCount() const { return m_vertexCount; }
    std::size_t jointCount() const { return m_inverseBind.size(); }

private:
    friend bool bindSkin(const SkinWeights &, std::span<const Mat5>, std::size_t,
                         std::span<const Vec4>, SkinBinding &, std::string *);
    SkinWeights m_weights;
    std::vector<Mat5> m_inverseBind;
    std::vector<Vec4> m_centres;
    std::size_t m_vertexCount = 0;
};

/// Binds `vertexCount` vertices with `weights` to joints whose world matrices at bind time are
/// `bindWorld`. Refuses, leaving `out` unchanged: weights that do not validate against the mesh
/// and the joints, a bind matrix that is not affine, not finite or singular ("joint 2: bind
/// matrix is singular"), centres that are neither empty nor one per vertex, or not finite.
bool bindSkin(const SkinWeights &weights, std::span<const Mat5> bindWorld, std::size_t vertexCount,
              std::span<const Vec4> centres, SkinBinding &out, std::string *error = nullptr);

/// The per-joint data of one frame. Public so that tests and tools can look (and a test can flip
/// one joint's rotor sign); skinning reads the arrays as updateSkinningPalette() left them.
struct SkinningPalette {
    using Affine = Eigen::Matrix<double, 4, 5>;      ///< the top four rows of a Mat5
    using RotorCoeffs = Eigen::Matrix<double, 8, 1>; ///< qL (x, y, z, w) then qR (x, y, z, w)
    std::vector<Mat5> skinning;                      ///< S_j = W_j · B_j⁻¹
    std::vector<Affine> affine;                      ///< S_j's top rows, the layout the loops read
    std::vector<RotorCoeffs> rotors; ///< the rotation Q_j of S_j's polar decomposition
    std::vector<Mat4> stretch;       ///< P_j (identity when S_j has no scale)
    bool anyStretch = false;         ///< some P_j differs from I by more than 1e-12
    /// The sign alignment of every joint pair, for palettes of at most kMaxPairSignJoints
    /// joints (else empty): pairSigns[a · J + b] is −0.0 when rotor b is flipped against rotor
    /// a (rotors[b] · rotors[a] < 0), +0.0 otherwise, so that the AVX2 kernel's per-influence
    /// sign is one XOR instead of a dot product. alignRotorSigns() recomputes it; call it
    /// after editing `rotors`.
    std::vector<double> pairSigns;
};

inline constexpr std::size_t kMaxPairSignJoints = 128;

/// Recomputes palette.pairSigns from palette.rotors (updateSkinningPalette() calls it).
void alignRotorSigns(SkinningPalette &palette);

/// Fills `palette` for the joints' current world matrices. Refuses (palette unchanged) a count
/// other than binding.jointCount() or a matrix that is not finite and affine.
bool updateSkinningPalette(const SkinBinding &binding, std::span<const Mat5> world,
                           SkinningPalette &palette, std::string *error = nullptr);

/// v' = Σ w_j S_j v for every vertex of `rest` (the bind-pose positions) into `out`. `threads`:
/// 0 for every core. Refuses, leaving `out` unchanged, sizes that do not match the binding or a
/// palette of another joint count.
bool skinLinearBlend(const SkinBinding &binding, const SkinningPalette &palette,
                     std::span<const Vec4> rest, std::span<Vec4> out, int threads = 0,
                     std::string *error = nullptr);

/// Rotor blend with centres of rotation (see above), same arguments and refusals.
bool skinRotorBlend(const SkinBinding &binding, const SkinningPalette &palette,
                    std::span<const Vec4> rest, std::span<Vec4> out, int threads = 0,
                    std::string *error = nullptr);

/// The loops run AVX2 + FMA kernels on CPUs that have them (checked at run time; rotor blend with
/// stretch always takes the portable Eigen loop). false forces the portable loops everywhere, for
/// tests and benchmarks that compare the two; the results agree to rounding (FMA rounds once).
void setSkinningSimd(bool enabled);
/// True when the next call would run the AVX2 + FMA kernels.
bool skinningUsesSimd();

} // namespace fourveo::rig
