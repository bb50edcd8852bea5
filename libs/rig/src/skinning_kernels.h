#pragma once
// The skinning loops' inner kernels for x86-64 CPUs with AVX2 and FMA (a Vec4 is one 256-bit
// register, a skinning matrix five of them), chosen at run time; skinning.cpp keeps the portable
// Eigen loops for other CPUs and for the stretch case. The kernels use intrinsics only, compiled
// with a per-function target attribute: no Eigen inline code is built for AVX (that could leak
// AVX instructions into code run on older CPUs through the linker's choice among inline copies).
#include <fourveo/rig/skin_weights.h>

#include <cstddef>
#include <cstdint>

namespace fourveo::rig::detail {

struct KernelData {
    const std::uint32_t *offsets;
    const Influence *entries;
    const double *affine;    ///< 20 doubles per joint: the 4×5 top rows of S_j, column-major
    const double *rotors;    ///< 8 doubles per joint: qL (x, y, z, w), qR (x, y, z, w)
    const double *centres;   ///< 4 per vertex, or null: the rest position is the centre
    const double *rest;      ///< 4 per vertex
    double *out;             ///< 4 per vertex
    const double *pairSigns; ///< jointCount² sign masks (SkinningPalette::pairSigns), or null
    std::size_t jointCount;
};

/// True when the CPU runs the AVX2 + FMA kernels.
bool haveAvx2Fma();
/// Linear blend of vertices [begin, end).
void linearBlendAvx2(const KernelData &d, std::size_t begin, std::size_t end);
/// Rotor blend of vertices [begin, end), for palettes without stretch.
void rotorBlendAvx2(const KernelData &d, std::size_t begin, std::size_t end);

} // namespace fourveo::rig::detail
