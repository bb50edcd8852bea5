#pragma once
// PreparedMesh: a TetMesh4 with everything the slicer and projector need, built once per mesh.
//
// Tetrahedra are reordered along the 4D Hilbert curve of their centroids, and vertices and edges
// numbered by first appearance in that order; runs of tetrahedra form chunks and blocks with a 4D
// bounding box each, so a slice only visits the parts that can meet the hyperplane. Unique edges
// are numbered once, so welding a slice is an array lookup per cut edge instead of a hash.
//
// Preparation never fails: tetrahedra that refer past the vertex array or to a vertex with a
// non-finite coordinate are left out (validateMesh reports them), and optional arrays of the wrong
// length are dropped. A prepared mesh may be sliced and projected from several threads at once.
#include <fourveo/mesh/tetmesh4.h>

#include <memory>
#include <span>

namespace fourveo {

struct PreparedMeshData; // private layout, see src/prepared_mesh_data.h

class PreparedMesh {
public:
    PreparedMesh();
    /// Takes the mesh, reorders it and builds the acceleration data.
    explicit PreparedMesh(TetMesh4 mesh);
    ~PreparedMesh();
    /// A moved-from PreparedMesh may only be assigned to or destroyed.
    PreparedMesh(PreparedMesh &&) noexcept;
    PreparedMesh &operator=(PreparedMesh &&) noexcept;

    /// The same mesh in another pose: `positions` are new positions for the vertices of the mesh
    /// this one was prepared from, in that mesh's order (a skinned frame of it). The topology
    /// (tetrahedron and vertex order, edges, chunks and their local tables) is shared with this
    /// one, not rebuilt; only what depends on the positions is computed: the boxes of chunks and
    /// blocks, the sliver flags and the bounds. Slices and projections of the result are those of
    /// the posed mesh prepared from scratch, up to the order of their vertices and triangles
    /// (which follows this mesh's order). The normals are dropped (they were the old pose's);
    /// every other attribute is kept. A position that is not finite makes the pose prepared from
    /// scratch (its tetrahedra are dropped); a count other than the vertex count gives an empty
    /// mesh. Cheap, and safe to call from several threads at once.
    PreparedMesh withPositions(std::span<const Vec4> positions) const;

    /// The reordered mesh (same geometry and attributes as the input, other index order; cells,
    /// polylines and per-tetrahedron data follow).
    const TetMesh4 &mesh() const;
    std::size_t chunkCount() const;
    std::size_t edgeCount() const;
    /// Tetrahedra left out of mesh() because they were unusable (see above).
    std::size_t droppedTetCount() const;

    const PreparedMeshData &data() const { return *m_data; }

private:
    std::unique_ptr<PreparedMeshData> m_data;
};

} // namespace fourveo
