#pragma once
// PreparedMesh: a TetMesh4 with everything the slicer and projector need, built once per mesh.
//
// Tetrahedra and vertices are reordered along a 4D space-filling curve and grouped in chunks with a
// 4D bounding box each, so a slice only visits chunks that can meet the hyperplane. Unique edges are
// numbered once, so welding a slice is an array lookup per cut edge instead of a hash.
#include <fourveo/mesh/tetmesh4.h>

#include <memory>

namespace fourveo {

struct PreparedMeshData; // private layout, see src/prepared_mesh_data.h

class PreparedMesh {
public:
    PreparedMesh();
    /// Takes the mesh, reorders it along the space-filling curve and builds the acceleration data.
    explicit PreparedMesh(TetMesh4 mesh);
    ~PreparedMesh();
    PreparedMesh(PreparedMesh &&) noexcept;
    PreparedMesh &operator=(PreparedMesh &&) noexcept;

    /// The reordered mesh (same geometry and attributes as the input, other index order).
    const TetMesh4 &mesh() const;
    std::size_t chunkCount() const;
    std::size_t edgeCount() const;

    const PreparedMeshData &data() const { return *m_data; }

private:
    std::unique_ptr<PreparedMeshData> m_data;
};

} // namespace fourveo
