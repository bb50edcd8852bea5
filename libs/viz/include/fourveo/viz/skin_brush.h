#pragma once
// Paint Skin Weights' brush: which vertices one dab reaches. The brush is a 4D ball around the
// point hit on the shape's cross-section; it paints the vertices of the tetrahedra that the
// slicing hyperplane cuts (those the cross-section is made of, so what is painted is what the
// user sees) that lie inside the ball. Vertices far from the hyperplane are never painted, even
// when they are near in 4D only through the shape folding back.
#include <fourveo/math/types.h>
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/viz/camera3.h>
#include <fourveo/viz/frame_geometry.h>

#include <cstdint>
#include <optional>
#include <vector>

namespace fourveo::viz {

/// The vertices of `mesh` (positions in its own space) within `radius` of `centre` (a point in
/// that space, 4D distance) that belong to a tetrahedron cut by the hyperplane view w = 0, where
/// objectToView maps the mesh's space to view space. "Cut" follows the slicer's tie rule
/// (slice.h): a vertex with view w ≥ 0 counts as above, and a tetrahedron is cut when it has
/// vertices on both sides. Sorted by index, each once; empty for a radius that is negative or not
/// finite. Tetrahedra that refer past the vertices are skipped.
std::vector<std::uint32_t> brushVertices(const TetMesh4 &mesh, const Mat5 &objectToView,
                                         const Vec4 &centre, double radius);

/// Where a brush ray meets a 4D shape's cross-section.
struct BrushHit {
    doc::NodeId shape = doc::kNoNode;
    Vec3 point = Vec3::Zero(); ///< in the 3D world (view space at w = 0)
    Vec4 world = Vec4::Zero(); ///< the same point in 4D world space
};

/// The nearest cross-section triangle the ray hits (a Slice object's mesh, a Both object's
/// section; projections and 3D objects are looked through, as the brush paints only what is on
/// the hyperplane), as a 4D world point through the inverse of `view` (world → view). Nullopt when
/// the ray meets no cross-section.
std::optional<BrushHit> brushHit(const Ray &ray, const FrameGeometry &geometry, const Mat5 &view);

} // namespace fourveo::viz
