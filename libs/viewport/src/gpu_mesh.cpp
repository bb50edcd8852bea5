#include "gpu_mesh.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QLayer>
#include <Qt3DRender/QMaterial>

namespace fourveo::viewport {

namespace {

QByteArray bytesOf(const void *data, std::size_t size) {
    return QByteArray(static_cast<const char *>(data), static_cast<qsizetype>(size));
}

} // namespace

VertexBuffer::VertexBuffer(Qt3DCore::QNode *owner, VertexLayout layout)
    : m_buffer(new Qt3DCore::QBuffer(owner))
    , m_layout(layout) {
    m_buffer->setUsage(Qt3DCore::QBuffer::DynamicDraw);
}

void VertexBuffer::set(const std::vector<float> &vertices) {
    m_count = static_cast<std::uint32_t>(vertices.size() / std::size_t(m_layout.stride));
    m_buffer->setData(bytesOf(vertices.data(), vertices.size() * sizeof(float)));
}

GpuMesh::GpuMesh(Qt3DCore::QEntity *parent, const VertexBuffer &vertices, Primitive primitive,
                 Qt3DRender::QMaterial *material, Qt3DRender::QLayer *layer, bool indexed)
    : m_entity(new Qt3DCore::QEntity(parent))
    , m_transform(new Qt3DCore::QTransform)
    , m_geometry(new Qt3DCore::QGeometry(m_entity))
    , m_renderer(new Qt3DRender::QGeometryRenderer) {
    using Qt3DCore::QAttribute;
    const VertexLayout layout = vertices.layout();
    const uint stride = uint(layout.stride * sizeof(float));
    auto add = [&](const QString &name, uint size, uint offsetFloats) {
        auto *a = new QAttribute(vertices.buffer(), name, QAttribute::Float, size, 0,
                                 offsetFloats * sizeof(float), stride);
        a->setAttributeType(QAttribute::VertexAttribute);
        m_geometry->addAttribute(a);
        if (offsetFloats == 0)
            m_geometry->setBoundingVolumePositionAttribute(a);
    };
    add(QAttribute::defaultPositionAttributeName(), 3, 0);
    if (layout.withNormals)
        add(QAttribute::defaultNormalAttributeName(), 3, 3);
    add(QAttribute::defaultColorAttributeName(), 4, layout.withNormals ? 6 : 3);
    if (indexed) {
        m_indexBuffer = new Qt3DCore::QBuffer(m_geometry);
        m_indexBuffer->setUsage(Qt3DCore::QBuffer::DynamicDraw);
        m_indexAttribute = new QAttribute(m_indexBuffer, QAttribute::UnsignedInt, 1, 0);
        m_indexAttribute->setAttributeType(QAttribute::IndexAttribute);
        m_geometry->addAttribute(m_indexAttribute);
    }
    m_renderer->setGeometry(m_geometry);
    m_renderer->setPrimitiveType(primitive == Primitive::Triangles
                                     ? Qt3DRender::QGeometryRenderer::Triangles
                                     : Qt3DRender::QGeometryRenderer::Lines);
    m_entity->addComponent(m_renderer);
    m_entity->addComponent(m_transform);
    m_entity->addComponent(material);
    m_entity->addComponent(layer);
    updateEnabled();
}

// The draw count lives on the geometry renderer only; the attributes keep count 0 ("take it
// from the renderer"). Qt3D marks everything dirty whenever an attribute changes, and a changed
// count every frame of playback made each viewport render every frame twice.
void GpuMesh::setIndices(const std::vector<std::uint32_t> &indices) {
    m_indexBuffer->setData(bytesOf(indices.data(), indices.size() * sizeof(std::uint32_t)));
    m_drawCount = std::uint32_t(indices.size());
    m_renderer->setVertexCount(int(m_drawCount));
    updateEnabled();
}

void GpuMesh::setVertexCount(std::uint32_t count) {
    if (!m_indexAttribute) {
        m_drawCount = count;
        m_renderer->setVertexCount(int(count));
    }
    updateEnabled();
}

void GpuMesh::setEnabled(bool enabled) {
    m_wanted = enabled;
    updateEnabled();
}

void GpuMesh::updateEnabled() {
    m_entity->setEnabled(m_wanted && m_drawCount > 0);
}

} // namespace fourveo::viewport
