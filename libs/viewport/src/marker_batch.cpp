#include "marker_batch.h"

#include <fourveo/viz/render_buffers.h>

#include <Qt3DCore/QEntity>

#include <cmath>
#include <numbers>

namespace fourveo::viewport {

namespace {

// Software GL pays per vertex and triangle: 27 markers of QSphereMesh's 16 x 24 (768 triangles,
// twice with the outline) cost more than the rest of a frame of 27 hypercubes. A marker is at
// most 0.15 in radius; 10 x 16 stays round at the sizes it is seen at and has 288 triangles.
constexpr int kRings = 10;  ///< latitude bands
constexpr int kSlices = 16; ///< longitude bands

constexpr VertexLayout kFillLayout{viz::kSolidStride, true};
constexpr VertexLayout kOutlineLayout{viz::kLineStride, false};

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
    : m_fillVertices(parent, kFillLayout)
    , m_outlineVertices(parent, kOutlineLayout)
    , m_fillMaterial(makeMaterial(effects, EffectKind::Solid, parent))
    , m_outlineMaterial(makeMaterial(effects, EffectKind::Outline, parent))
    , m_fill(parent, m_fillVertices, Primitive::Triangles, m_fillMaterial.material, layer, true)
    , m_outline(parent, m_outlineVertices, Primitive::Triangles, m_outlineMaterial.material, layer,
                true) {
    // Latitude phi from the south pole up, longitude theta around y. With p = (cos phi cos
    // theta, sin phi, cos phi sin theta), (a, a + up, a + around) is counter-clockwise seen from
    // outside, which the outline's front-face culling relies on.
    const double pi = std::numbers::pi;
    for (int i = 0; i <= kRings; ++i) {
        const double phi = -pi / 2 + pi * i / kRings;
        for (int j = 0; j <= kSlices; ++j) {
            const double theta = 2 * pi * j / kSlices;
            m_unitPositions.insert(m_unitPositions.end(),
                                   {float(std::cos(phi) * std::cos(theta)), float(std::sin(phi)),
                                    float(std::cos(phi) * std::sin(theta))});
        }
    }
    for (int i = 0; i < kRings; ++i) {
        for (int j = 0; j < kSlices; ++j) {
            const auto a = std::uint32_t(i * (kSlices + 1) + j);
            const auto up = a + std::uint32_t(kSlices + 1);
            // At the poles one triangle of each band has two corners on the pole: left out.
            if (i > 0)
                m_unitIndices.insert(m_unitIndices.end(), {a, up, a + 1});
            if (i < kRings - 1)
                m_unitIndices.insert(m_unitIndices.end(), {a + 1, up, up + 1});
        }
    }
}

void MarkerBatch::upload(const std::vector<viz::Marker> &markers) {
    if (m_uploaded && sameMarkers(markers, m_shown))
        return;
    m_uploaded = true;
    m_shown = markers;
    const std::size_t n = m_unitPositions.size() / 3;
    m_fillData.clear();
    m_outlineData.clear();
    m_indices.clear();
    const doc::Color4 &o = viz::kMarkerOutlineColor;
    for (std::size_t k = 0; k < markers.size(); ++k) {
        const viz::Marker &m = markers[k];
        const float r = float(m.radius), ro = float(markerOutlineRadius(m.radius));
        const float cx = float(m.position.x()), cy = float(m.position.y()),
                    cz = float(m.position.z());
        const float c[4] = {float(m.color[0]), float(m.color[1]), float(m.color[2]),
                            float(m.color[3])};
        for (std::size_t v = 0; v < n; ++v) {
            const float *u = &m_unitPositions[3 * v];
            m_fillData.insert(m_fillData.end(), {cx + r * u[0], cy + r * u[1], cz + r * u[2], u[0],
                                                 u[1], u[2], c[0], c[1], c[2], c[3]});
            m_outlineData.insert(m_outlineData.end(),
                                 {cx + ro * u[0], cy + ro * u[1], cz + ro * u[2], float(o[0]),
                                  float(o[1]), float(o[2]), float(o[3])});
        }
        const auto base = std::uint32_t(k * n);
        for (std::uint32_t i : m_unitIndices)
            m_indices.push_back(base + i);
    }
    m_fillVertices.set(m_fillData);
    m_fill.setVertexCount(m_fillVertices.count());
    m_fill.setIndices(m_indices);
    m_outlineVertices.set(m_outlineData);
    m_outline.setVertexCount(m_outlineVertices.count());
    m_outline.setIndices(m_indices);
}

} // namespace fourveo::viewport
