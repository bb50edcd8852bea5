#pragma once
// Private: what a projection draws, derived once per prepared mesh (on the first projection).
#include "prepared_mesh_data.h"

#include <array>
#include <cstdint>
#include <vector>

namespace fourveo::detail {

struct ProjectionData {
    std::vector<Index> vertices; ///< mesh vertices used by faces or edges, in first-use order
    /// Triangles between different cells (or on an open boundary), as indices into vertices,
    /// wound as in the first tetrahedron (in mesh order) that has them.
    std::vector<std::array<Index, 3>> faces;
    std::vector<std::array<Index, 2>> edges; ///< feature edges, indices into vertices
    std::vector<std::int32_t> tetCell;       ///< cell of every tetrahedron (mesh or derived)
    std::size_t cellCount = 0;
    std::size_t derivedCellCount = 0; ///< cells grouped from coplanar tetrahedra
    bool derivedEdges = false;        ///< the mesh had no polylines: edges come from the faces
    /// Unique in the process (never reused, even after the mesh is gone): the base of the
    /// TriMesh3::topologyKey of its whole projections.
    std::uint64_t id = 0;
};

/// Builds (once) and returns the projection data of a prepared mesh.
const ProjectionData &projectionData(const PreparedMeshData &d);

} // namespace fourveo::detail
