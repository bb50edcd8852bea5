#pragma once
// Centres of rotation for rotor blend skinning, computed at bind time as Le and Hodgins
// ("Real-time Skeletal Skinning with Optimized Centers of Rotation", SIGGRAPH 2016, eq. 4) do, on
// the boundary tetrahedra of the 4D solid instead of triangles:
//
//   c_i = Σ_t s(w_i, w_t) vol_t x_t / Σ_t s(w_i, w_t) vol_t
//
// with x_t the tetrahedron's centroid, vol_t its 3-volume, w_t the mean of its four vertices'
// weights, and the similarity s(w_p, w_q) = Σ_{j<k} w_pj w_pk w_qj w_qk e^{−(w_pj w_qk −
// w_pk w_qj)² / σ²}. A term needs both joints j and k in both w_p and w_q, so only the
// tetrahedra sharing at least two influences with the vertex count: the tetrahedra are grouped by
// each pair of joints they hold, and a vertex sums over the groups of its own pairs.
//
// Within a group a tetrahedron's term depends on it only through (w_tj, w_tk), vol_t and x_t, and
// the Gaussian is smooth in (w_tj, w_tk) (width ≥ σ): the tetrahedra whose (w_tj, w_tk) fall in
// one square of side 1/256 are merged, their vol-weighted sums kept exactly, the Gaussian taken
// at their mean (w_tj, w_tk) with a first-order correction of the numerator. This is an
// approximation: on the test limb the centres are within 2e-5 (of a limb 4 long) of the
// brute-force sum (rig_skinning::centresOfRotation_matchTheBruteForceSumOfThePaper), and it
// turns a 100k-tetrahedron, 4-joint limb from 77 s of exact sums into well under a second
// (bench_rig.cpp). A group's cost is then its number of occupied squares, not of tetrahedra.
//
// A vertex with no similar tetrahedron (one influence, or a pair no tetrahedron holds) gets its
// own rest position as its centre: the paper's fallback, linear blend's translation (and for one
// influence the vertex moves rigidly whatever its centre).
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/rig/skin_weights.h>

#include <string>
#include <vector>

namespace fourveo::rig {

inline constexpr double kCentreSigma = 0.1;

/// One centre per vertex of `mesh` (its positions are the bind pose). `threads`: 0 for every
/// core. Refuses, leaving `centres` unchanged, weights that do not validate against the mesh (any
/// joint index is accepted), a tetrahedron with a vertex index past the mesh, or σ ≤ 0.
bool computeCentresOfRotation(const TetMesh4 &mesh, const SkinWeights &weights,
                              std::vector<Vec4> &centres, int threads = 0,
                              double sigma = kCentreSigma, std::string *error = nullptr);

} // namespace fourveo::rig
