#include <fourveo/document/shared_mesh.h>

#include <fourveo/mesh/prepared_mesh.h>

namespace fourveo::doc {

SharedMesh4::SharedMesh4(TetMesh4 mesh)
    : m_mesh(std::move(mesh)) {}

SharedMesh4::SharedMesh4(TetMesh4 mesh, std::shared_ptr<const SharedMesh4> topology)
    : m_mesh(std::move(mesh))
    , m_topology(std::move(topology)) {}

SharedMesh4::~SharedMesh4() = default;

std::shared_ptr<const PreparedMesh> SharedMesh4::prepared() const {
    preparedMesh();
    return m_prepared;
}

const PreparedMesh &SharedMesh4::preparedMesh() const {
    // call_once publishes m_prepared to every thread that passes it.
    std::call_once(m_preparedOnce, [this] {
        // A pose shares the prepared topology of its rest mesh, itself built once. (Comparing
        // the tetrahedra would cost a pass over them every frame; the counts catch a misuse.)
        if (m_topology && m_topology->mesh().tetCount() == m_mesh.tetCount() &&
            m_topology->mesh().vertexCount() == m_mesh.vertexCount())
            m_prepared = std::make_shared<const PreparedMesh>(
                m_topology->preparedMesh().withPositions(m_mesh.positions));
        else
            m_prepared = std::make_shared<const PreparedMesh>(m_mesh);
    });
    return *m_prepared;
}

} // namespace fourveo::doc
