#pragma once
// One drawable: an entity with a geometry on a vertex buffer (its own or shared) and an optional
// index buffer. Buffers are Qt3D QBuffers whose data is replaced in place, so an update reuses
// the entity, the attributes and the GPU buffer objects.
#include <cstdint>
#include <vector>

namespace Qt3DCore {
class QAttribute;
class QBuffer;
class QEntity;
class QGeometry;
class QNode;
class QTransform;
} // namespace Qt3DCore
namespace Qt3DRender {
class QGeometryRenderer;
class QLayer;
class QMaterial;
} // namespace Qt3DRender

namespace fourveo::viewport {

/// Interleaved float vertices: position xyz, then (withNormals) normal xyz, then colour rgba.
struct VertexLayout {
    int stride = 7; ///< floats per vertex
    bool withNormals = false;
};

enum class Primitive { Triangles, Lines };

/// A vertex buffer several GpuMeshes may share (a projection's lines and faces).
class VertexBuffer {
public:
    VertexBuffer(Qt3DCore::QNode *owner, VertexLayout layout);
    void set(const std::vector<float> &vertices);
    Qt3DCore::QBuffer *buffer() const { return m_buffer; }
    VertexLayout layout() const { return m_layout; }
    std::uint32_t count() const { return m_count; }

private:
    Qt3DCore::QBuffer *m_buffer;
    VertexLayout m_layout;
    std::uint32_t m_count = 0;
};

class GpuMesh {
public:
    GpuMesh(Qt3DCore::QEntity *parent, const VertexBuffer &vertices, Primitive primitive,
            Qt3DRender::QMaterial *material, Qt3DRender::QLayer *layer, bool indexed);
    /// Indexed meshes: the indices (into the shared vertex buffer).
    void setIndices(const std::vector<std::uint32_t> &indices);
    /// After the vertex buffer changed: how many vertices there are now; an unindexed mesh draws
    /// them all (an indexed one draws its indices and ignores this).
    void setVertexCount(std::uint32_t count);
    void setEnabled(bool enabled);
    Qt3DCore::QEntity *entity() const { return m_entity; }
    Qt3DCore::QTransform *transform() const { return m_transform; }

private:
    void updateEnabled();

    Qt3DCore::QEntity *m_entity;
    Qt3DCore::QTransform *m_transform;
    Qt3DCore::QGeometry *m_geometry;
    Qt3DRender::QGeometryRenderer *m_renderer;
    Qt3DCore::QAttribute *m_indexAttribute = nullptr;
    Qt3DCore::QBuffer *m_indexBuffer = nullptr;
    std::uint32_t m_drawCount = 0;
    bool m_wanted = true;
};

} // namespace fourveo::viewport
