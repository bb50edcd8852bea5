#pragma once
// Every projected marker in one entity: per marker a square that faces the camera, which the
// marker effect (materials.h) shades as a lit sphere in the marker's colour inside a dark rim.
// Two triangles a marker: under software GL a marker of real sphere geometry (a few hundred
// triangles, twice with an outline sphere) cost as much as drawing the objects themselves.
#include "gpu_mesh.h"
#include "materials.h"

#include <fourveo/viz/markers.h>

#include <vector>

namespace Qt3DCore {
class QEntity;
}
namespace Qt3DRender {
class QLayer;
}

namespace fourveo::viewport {

class MarkerBatch {
public:
    MarkerBatch(const Effects &effects, Qt3DCore::QEntity *parent, Qt3DRender::QLayer *layer);
    /// Draws these markers (nothing when empty); unchanged markers upload nothing.
    void upload(const std::vector<viz::Marker> &markers);

private:
    VertexBuffer m_vertices;
    Material m_material;
    GpuMesh m_squares;
    std::vector<float> m_data;
    std::vector<std::uint32_t> m_indices;
    std::vector<viz::Marker> m_shown;
    bool m_uploaded = false;
};

} // namespace fourveo::viewport
