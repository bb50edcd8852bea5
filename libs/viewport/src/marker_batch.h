#pragma once
// Every projected marker in two entities: one mesh of lit spheres in the markers' colours and one
// of slightly larger dark spheres seen from inside (front faces culled), which make the outline.
// Each marker is a copy of one unit sphere, scaled and moved on the CPU (a few hundred vertices
// each): far cheaper under software GL than two entities per marker.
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

/// The outline sphere's radius for a marker of radius r: a fixed fraction of the radius plus a
/// little, so the smallest markers still show a rim.
inline double markerOutlineRadius(double r) {
    return r * 1.25 + 0.004;
}

class MarkerBatch {
public:
    MarkerBatch(const Effects &effects, Qt3DCore::QEntity *parent, Qt3DRender::QLayer *layer);
    /// Draws these markers (nothing when empty); unchanged markers upload nothing.
    void upload(const std::vector<viz::Marker> &markers);

private:
    VertexBuffer m_fillVertices, m_outlineVertices;
    Material m_fillMaterial, m_outlineMaterial;
    GpuMesh m_fill, m_outline;
    std::vector<float> m_unitPositions; ///< xyz per vertex of the unit sphere (= its normals)
    std::vector<std::uint32_t> m_unitIndices;
    std::vector<float> m_fillData, m_outlineData;
    std::vector<std::uint32_t> m_indices;
    std::vector<viz::Marker> m_shown;
    bool m_uploaded = false;
};

} // namespace fourveo::viewport
