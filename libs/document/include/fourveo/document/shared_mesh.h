#pragma once
// Meshes as the document shares them: immutable, reference counted, so undo commands, the scene
// and any number of evaluated scenes hand out the same mesh without copying it.
#include <fourveo/mesh/tetmesh4.h>

#include <memory>
#include <mutex>

namespace fourveo {
class PreparedMesh;
}

namespace fourveo::doc {

/// An immutable 4D mesh with its slicing acceleration (PreparedMesh) built on first use.
class SharedMesh4 {
public:
    explicit SharedMesh4(TetMesh4 mesh);
    /// A pose of `topology`: `mesh` has its tetrahedra and attributes and other positions (a
    /// skinned frame; see evaluate.h). Its PreparedMesh is then topology's with these positions
    /// (PreparedMesh::withPositions): the prepared topology is kept, built once for the rest
    /// mesh, and only the boxes are computed per pose.
    SharedMesh4(TetMesh4 mesh, std::shared_ptr<const SharedMesh4> topology);
    ~SharedMesh4();
    SharedMesh4(const SharedMesh4 &) = delete;
    SharedMesh4 &operator=(const SharedMesh4 &) = delete;

    const TetMesh4 &mesh() const { return m_mesh; }
    /// Built once, on the first call, from a copy of mesh(); safe to call from several threads
    /// at once (later callers wait for the first and get the same pointer).
    std::shared_ptr<const PreparedMesh> prepared() const;
    /// The same by reference, valid as long as this mesh: per-frame code on several threads
    /// uses it to skip the shared count, whose atomic updates from every thread would contend.
    const PreparedMesh &preparedMesh() const;

private:
    TetMesh4 m_mesh;
    std::shared_ptr<const SharedMesh4> m_topology; ///< the mesh this one is a pose of, if any
    mutable std::once_flag m_preparedOnce;
    mutable std::shared_ptr<const PreparedMesh> m_prepared;
};

using Mesh4Ptr = std::shared_ptr<const SharedMesh4>;
using Mesh3Ptr = std::shared_ptr<const TriMesh3>;

inline Mesh4Ptr makeMesh4(TetMesh4 mesh) {
    return std::make_shared<const SharedMesh4>(std::move(mesh));
}
/// The mesh as a std::shared_ptr<const TetMesh4> that shares ownership with `mesh` (aliasing),
/// for code that takes plain meshes.
inline std::shared_ptr<const TetMesh4> sharedTetMesh(const Mesh4Ptr &mesh) {
    return mesh ? std::shared_ptr<const TetMesh4>(mesh, &mesh->mesh()) : nullptr;
}
inline Mesh3Ptr makeMesh3(TriMesh3 mesh) {
    return std::make_shared<const TriMesh3>(std::move(mesh));
}

} // namespace fourveo::doc
