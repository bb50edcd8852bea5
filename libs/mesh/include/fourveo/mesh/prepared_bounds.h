#pragma once
// The 4D bounding box of a prepared mesh: a cheap bound of everything a transform makes of it
// (a slice or a projection stays within the transformed box), for the range checks of the
// exporters (fourveo/viz/frame_range.h). Apart from prepared_mesh.h, which much includes.
#include <fourveo/mesh/prepared_mesh.h>

namespace fourveo {

/// The smallest and largest coordinates of the vertices the tetrahedra use (both zero when
/// there are none).
void preparedBounds(const PreparedMesh &mesh, Vec4 &lo, Vec4 &hi);

} // namespace fourveo
