#include "object_batch.h"

#include <Qt3DCore/QEntity>

#include <algorithm>

namespace fourveo::viewport {

namespace {

void appendOffset(std::vector<std::uint32_t> &out, const std::vector<std::uint32_t> &in,
                  std::uint32_t offset) {
    const std::size_t start = out.size();
    out.resize(start + in.size());
    std::transform(in.begin(), in.end(), out.begin() + std::ptrdiff_t(start),
                   [offset](std::uint32_t i) { return i + offset; });
}

} // namespace

void concatenateBuffers(const std::vector<const viz::ObjectBuffers *> &objects,
                        viz::ObjectBuffers &out, bool projectionIndices) {
    out.solidVertices.clear();
    out.solidIndices.clear();
    out.projectionVertices.clear();
    if (projectionIndices) {
        out.lineIndices.clear();
        out.faceIndices.clear();
    }
    for (const viz::ObjectBuffers *b : objects) {
        const auto solidBase = std::uint32_t(out.solidVertexCount());
        const auto projectionBase = std::uint32_t(out.projectionVertexCount());
        out.solidVertices.insert(out.solidVertices.end(), b->solidVertices.begin(),
                                 b->solidVertices.end());
        out.projectionVertices.insert(out.projectionVertices.end(), b->projectionVertices.begin(),
                                      b->projectionVertices.end());
        appendOffset(out.solidIndices, b->solidIndices, solidBase);
        if (projectionIndices) {
            appendOffset(out.lineIndices, b->lineIndices, projectionBase);
            appendOffset(out.faceIndices, b->faceIndices, projectionBase);
        }
    }
}

bool sameProjectionIndices(const std::vector<const viz::ObjectBuffers *> &objects,
                           std::vector<std::uint64_t> &keys,
                           const std::vector<std::uint64_t> &uploaded) {
    keys.clear();
    bool named = true;
    for (const viz::ObjectBuffers *b : objects) {
        // An object without projection lists (a slice) needs no key: it adds no index.
        named = named && (b->indexKey != 0 || (b->lineIndices.empty() && b->faceIndices.empty()));
        keys.push_back(b->indexKey);
    }
    if (!named)
        keys.clear(); // unnamed lists: compare equal to nothing next time either
    return named && !uploaded.empty() && keys == uploaded;
}

namespace {
constexpr VertexLayout kSolidLayout{viz::kSolidStride, true};
constexpr VertexLayout kLineLayout{viz::kLineStride, false};
} // namespace

ObjectBatch::ObjectBatch(const Effects &effects, Qt3DCore::QEntity *parent,
                         Qt3DRender::QLayer *opaque, Qt3DRender::QLayer *translucent,
                         float highlight)
    : m_solidVertices(parent, kSolidLayout)
    , m_projectionVertices(parent, kLineLayout)
    , m_solidMaterial(makeMaterial(effects, EffectKind::Solid, parent))
    , m_lineMaterial(makeMaterial(effects, EffectKind::Lines, parent))
    , m_faceMaterial(makeMaterial(effects, EffectKind::Translucent, parent))
    , m_solid(parent, m_solidVertices, Primitive::Triangles, m_solidMaterial.material, opaque, true)
    , m_lines(parent, m_projectionVertices, Primitive::Lines, m_lineMaterial.material, opaque, true)
    , m_faces(parent, m_projectionVertices, Primitive::Triangles, m_faceMaterial.material,
              translucent, true) {
    m_solidMaterial.setHighlight(highlight);
    m_lineMaterial.setHighlight(highlight);
    // Faces stack up over a projection's centre: half the highlight keeps them faint.
    m_faceMaterial.setHighlight(highlight * 0.5f);
}

void ObjectBatch::upload(const std::vector<const viz::ObjectBuffers *> &objects) {
    // While every projection keeps its topology (a shape turning or moving), only its vertices
    // change: the merged index lists, and the GPU's copy of them, stay as they are.
    const bool keepIndices = sameProjectionIndices(objects, m_keys, m_uploadedKeys);
    concatenateBuffers(objects, m_merged, !keepIndices);
    m_solidVertices.set(m_merged.solidVertices);
    m_solid.setVertexCount(m_solidVertices.count());
    m_solid.setIndices(m_merged.solidIndices);
    m_projectionVertices.set(m_merged.projectionVertices);
    m_lines.setVertexCount(m_projectionVertices.count());
    m_faces.setVertexCount(m_projectionVertices.count());
    if (!keepIndices) {
        m_lines.setIndices(m_merged.lineIndices);
        m_faces.setIndices(m_merged.faceIndices);
    }
    std::swap(m_uploadedKeys, m_keys);
}

} // namespace fourveo::viewport
