#pragma once
// All objects of one kind drawn together: one solid, one line and one translucent-face entity
// for many objects, whose buffers are concatenated (indices offset by the vertices before them).
// Fewer entities keep Qt3D's per-entity work and the draw calls constant however many objects
// a scene has (27 hypercubes were 81 entities per viewport). Under software GL the frame rate is
// bound by rasterising, so batching alone did not raise it there.
#include "gpu_mesh.h"
#include "materials.h"

#include <fourveo/viz/render_buffers.h>

#include <vector>

namespace Qt3DCore {
class QEntity;
}
namespace Qt3DRender {
class QLayer;
}

namespace fourveo::viewport {

/// Appends `objects`' buffers one after the other into `out` (cleared first; its storage is
/// reused): vertices copied, each object's indices offset by the vertices before it. Without
/// `projectionIndices` out's line and face indices are left as they are.
void concatenateBuffers(const std::vector<const viz::ObjectBuffers *> &objects,
                        viz::ObjectBuffers &out, bool projectionIndices = true);

/// Whether the merged line and face indices of `objects` are those of the upload whose keys
/// are `uploaded`: every object's lists are named by a topology key (ObjectBuffers::indexKey)
/// and the keys are the same, in the same order. `keys` receives this upload's keys (empty
/// when some lists are unnamed).
bool sameProjectionIndices(const std::vector<const viz::ObjectBuffers *> &objects,
                           std::vector<std::uint64_t> &keys,
                           const std::vector<std::uint64_t> &uploaded);

class ObjectBatch {
public:
    /// `highlight` marks the selection (materials.h): 0 for the others.
    ObjectBatch(const Effects &effects, Qt3DCore::QEntity *parent, Qt3DRender::QLayer *opaque,
                Qt3DRender::QLayer *translucent, float highlight);
    /// Draws exactly these objects from now on (reuses the entities and the GPU buffers).
    void upload(const std::vector<const viz::ObjectBuffers *> &objects);

private:
    VertexBuffer m_solidVertices, m_projectionVertices;
    Material m_solidMaterial, m_lineMaterial, m_faceMaterial;
    GpuMesh m_solid, m_lines, m_faces;
    viz::ObjectBuffers m_merged;
    std::vector<std::uint64_t> m_keys, m_uploadedKeys; ///< sameProjectionIndices()
};

} // namespace fourveo::viewport
