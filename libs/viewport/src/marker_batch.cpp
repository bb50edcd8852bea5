#include "marker_batch.h"

#include <fourveo/viz/render_buffers.h>

#include <Qt3DCore/QEntity>

#include <QColor>

namespace fourveo::viewport {

namespace {

/// Per vertex: the centre, then (corner x, corner y, radius) where a lit mesh has its normal,
/// then the colour.
constexpr VertexLayout kLayout{viz::kSolidStride, true};

bool sameMarkers(const std::vector<viz::Marker> &a, const std::vector<viz::Marker> &b) {
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].position != b[i].position || a[i].radius != b[i].radius ||
            a[i].color != b[i].color)
            return false;
    }
    return true;
}

} // namespace

MarkerBatch::MarkerBatch(const Effects &effects, Qt3DCore::QEntity *parent,
                         Qt3DRender::QLayer *layer)
    : m_vertices(parent, kLayout)
    , m_material(makeMaterial(effects, EffectKind::Marker, parent))
    , m_squares(parent, m_vertices, Primitive::Triangles, m_material.material, layer, true) {
    const doc::Color4 &o = viz::kMarkerOutlineColor;
    m_material.setTint(QColor::fromRgbF(float(o[0]), float(o[1]), float(o[2]), float(o[3])));
}

void MarkerBatch::upload(const std::vector<viz::Marker> &markers) {
    if (m_uploaded && sameMarkers(markers, m_shown))
        return;
    m_uploaded = true;
    m_shown = markers;
    m_data.clear();
    m_indices.clear();
    static constexpr float kCorners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (std::size_t k = 0; k < markers.size(); ++k) {
        const viz::Marker &m = markers[k];
        for (const auto &corner : kCorners)
            m_data.insert(m_data.end(),
                          {float(m.position.x()), float(m.position.y()), float(m.position.z()),
                           corner[0], corner[1], float(m.radius), float(m.color[0]),
                           float(m.color[1]), float(m.color[2]), float(m.color[3])});
        const auto base = std::uint32_t(4 * k);
        m_indices.insert(m_indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    m_vertices.set(m_data);
    m_squares.setVertexCount(m_vertices.count());
    m_squares.setIndices(m_indices);
}

} // namespace fourveo::viewport
