#pragma once
// The operations of Maya's Paint Skin Weights Tool on a weights table: one dab changes the
// vertices under the brush and leaves every other row as it was. Replace and Add set the painted
// joint's weight and rescale the vertex's other joints so that the row sums to 1 again; Smooth
// moves each vertex's weights toward the mean of its mesh neighbours'. Every result keeps the
// table's invariants (skin_weights.h): heaviest first, sums of 1, at most maxInfluences per
// vertex — when a new joint would be one too many, the lightest of the others goes, never the
// painted joint (what Maya does with "maintain max influences").
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/rig/skin_weights.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace fourveo::rig {

enum class PaintOperation {
    Replace, ///< the painted joint's weight becomes value
    Add,     ///< value is added to the painted joint's weight (at most 1)
    Smooth,  ///< every weight moves toward the mean of the neighbours' (joint and value unused)
};

/// One dab's settings. Opacity is how far a dab goes: the new weight is old + opacity · (target −
/// old) for Replace and Smooth, old + opacity · value for Add.
struct PaintDab {
    PaintOperation operation = PaintOperation::Replace;
    JointIndex joint = 0;
    double value = 1.0;   ///< in [0, 1]
    double opacity = 1.0; ///< in [0, 1]
};

/// Which vertices share an edge of a tetrahedron with each vertex (CSR, each list sorted, no
/// repeats, no vertex itself): the neighbours Smooth averages over.
struct VertexNeighbours {
    std::vector<std::uint32_t> offsets; ///< vertexCount() + 1 entries
    std::vector<std::uint32_t> indices;

    std::size_t vertexCount() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    std::span<const std::uint32_t> of(std::size_t vertex) const {
        return {indices.data() + offsets[vertex], indices.data() + offsets[vertex + 1]};
    }
};

/// The edge neighbours of a tetrahedral mesh of `vertexCount` vertices; tetrahedra that refer past
/// the vertices are skipped.
VertexNeighbours vertexNeighbours(std::span<const Tet> tets, std::size_t vertexCount);

/// Applies one dab to `vertices` (repeats count once) and writes the whole table to `out` (which
/// may be `in`). A vertex whose only joint is the painted one keeps it at 1 (there is no other
/// joint to give the rest to), as does one whose limit of 1 influence leaves no room for another.
/// Smooth reads the weights before the dab (every vertex sees the same neighbours' weights, so
/// the order of `vertices` does not matter) and leaves a vertex without neighbours as it is.
/// Refuses, `out` unchanged: a table that does not validate against `jointCount` joints, a vertex
/// past the table, a joint past the joints (Replace, Add), a value or opacity outside [0, 1] or
/// not finite, Smooth with neighbours of another vertex count.
bool paintWeights(const SkinWeights &in, std::span<const std::uint32_t> vertices,
                  const PaintDab &dab, const VertexNeighbours &neighbours, std::size_t jointCount,
                  SkinWeights &out, std::string *error = nullptr);

/// The weight of `joint` at every vertex (0 where it has no influence): what the heat colours of
/// the painted joint show.
std::vector<double> jointWeights(const SkinWeights &weights, JointIndex joint);

} // namespace fourveo::rig
