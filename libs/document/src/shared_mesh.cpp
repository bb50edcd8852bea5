#include <fourveo/document/shared_mesh.h>

#include <fourveo/mesh/prepared_mesh.h>

namespace fourveo::doc {

SharedMesh4::SharedMesh4(TetMesh4 mesh)
    : m_mesh(std::move(mesh)) {}

SharedMesh4::~SharedMesh4() = default;

std::shared_ptr<const PreparedMesh> SharedMesh4::prepared() const {
    preparedMesh();
    return m_prepared;
}

const PreparedMesh &SharedMesh4::preparedMesh() const {
    // call_once publishes m_prepared to every thread that passes it.
    std::call_once(m_preparedOnce,
                   [this] { m_prepared = std::make_shared<const PreparedMesh>(m_mesh); });
    return *m_prepared;
}

} // namespace fourveo::doc
