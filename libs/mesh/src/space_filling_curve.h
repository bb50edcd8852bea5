#pragma once
// Private: the 4D Hilbert curve, used to order tetrahedra and vertices so that tetrahedra that are
// close in the index order are close in space (chunks get tight bounding boxes, and the slicer
// reads memory mostly in order).
#include <array>
#include <cstdint>
#include <vector>

namespace fourveo::detail {

/// Bits per axis of the curve's grid: 1024⁴ cells, far finer than the tetrahedra of any mesh
/// the slicer meets (a 3-manifold of 10M tetrahedra is a few hundred across), and 10 rounds per
/// key instead of 16.
inline constexpr int kHilbertBits = 10;

/// The position of the grid cell (x, y, z, w) (kHilbertBits each) along the 4D Hilbert curve.
/// Neighbouring keys are neighbouring cells.
std::uint64_t hilbertKey4(const std::array<std::uint32_t, 4> &cell);

/// Indices 0..keys.size()−1 sorted by key; equal keys keep their order (stable radix sort).
std::vector<std::uint32_t> sortByKey(const std::vector<std::uint64_t> &keys);

} // namespace fourveo::detail
