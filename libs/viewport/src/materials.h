#pragma once
// The few shader effects every viewport draws with, and per-entity materials on them. Shaders are
// GLSL 3.30 core (Qt3D's OpenGL renderer, docs/architecture.md: QT3D_RENDERER=opengl).
//
// Vertex colours come from the viz render buffers (the object colour, depth-cued for projections);
// a material's `tint` (alpha > 0) replaces them (markers, handle tips), and `highlight` in [0, 1]
// marks the selection.
#include <QColor>

namespace Qt3DCore {
class QNode;
}
namespace Qt3DRender {
class QEffect;
class QMaterial;
class QParameter;
} // namespace Qt3DRender

namespace fourveo::viewport {

/// Alpha of translucent projection faces (times the vertex alpha, the object's).
constexpr float kFaceAlpha = 0.1f;

enum class EffectKind {
    Solid, ///< lit, opaque, both sides (slices are closed but may be cut open by the near plane)
    Lines, ///< unlit lines in vertex colour
    Translucent, ///< unlit, alpha-blended, no depth writes (projection cell faces)
    WideLines,   ///< like Lines, 2 px wide (handles and the axis indicator)
    /// Projected markers as camera-facing squares shaded as lit spheres with a dark rim (the
    /// tint): two triangles a marker. The vertex normal carries the square's corner (±1, ±1)
    /// and the marker's radius; the position is the marker's centre.
    Marker,
};

/// One effect per kind, shared by all materials of one viewport (owned by `owner`).
class Effects {
public:
    explicit Effects(Qt3DCore::QNode *owner);
    Qt3DRender::QEffect *effect(EffectKind kind) const { return m_effects[int(kind)]; }

private:
    Qt3DRender::QEffect *m_effects[6];
};

/// A material with its two parameters at hand.
struct Material {
    Qt3DRender::QMaterial *material = nullptr;
    Qt3DRender::QParameter *tint = nullptr;
    Qt3DRender::QParameter *highlight = nullptr;
    void setTint(const QColor &color) const;
    void setHighlight(float amount) const;
};

Material makeMaterial(const Effects &effects, EffectKind kind, Qt3DCore::QNode *parent);

} // namespace fourveo::viewport
