#include <fourveo/mesh/validate.h>

#include <utility>

namespace fourveo {

void flipTet(TetMesh4 &mesh, std::size_t t) {
    std::swap(mesh.tets[t][2], mesh.tets[t][3]);
}

} // namespace fourveo
