#pragma once
// Vertex (component) selection on a 4D shape: which of its 4D vertices a click on its
// cross-section, or a drag rectangle, takes; and where the selected ones are drawn. Plain
// functions over the mesh and its object → view matrix, the hyperplane being view w = 0 with the
// slicer's tie rule (view w ≥ 0 counts as above, docs/conventions.md): a tetrahedron is cut when
// it has a vertex above and one below, and its cross-section is the polygon of its cut edges.
#include <fourveo/viz/camera3.h>
#include <fourveo/viz/markers.h>

#include <fourveo/math/types.h>
#include <fourveo/mesh/tetmesh4.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace fourveo::viz {

/// The vertex a click takes: among the cut tetrahedra, the one whose cross-section lies nearest
/// to `hit` (a view-space point on the hyperplane, where the click's ray met the slice; the
/// lowest index on a tie), then that tetrahedron's vertex nearest in 4D (view space) to
/// (hit, 0), the lowest index on a tie. nullopt when the hyperplane cuts no tetrahedron.
std::optional<std::uint32_t> pickSectionVertex(const TetMesh4 &mesh, const Mat5 &objectToView,
                                               const Vec3 &hit);

/// Maps a view-space point to window pixels; nullopt when it is not on screen (behind the
/// camera). Camera3::toScreen with the window's size.
using ScreenProjector = std::function<std::optional<Vec2>(const Vec3 &)>;

/// The vertices of every cut tetrahedron whose cross-section lies wholly inside the window
/// rectangle with corners `a` and `b` (any two opposite corners; edges included), sorted, each
/// once. A cross-section with a corner behind the camera is not inside.
std::vector<std::uint32_t> sectionVerticesInRectangle(const TetMesh4 &mesh,
                                                      const Mat5 &objectToView,
                                                      const ScreenProjector &toScreen,
                                                      const Vec2 &a, const Vec2 &b);

/// The colour of a selected vertex's marker (Maya draws selected vertices in a light colour
/// over the shape): orange, apart from the axis colours and the markers' red, blue and white.
constexpr doc::Color4 kVertexMarkerColor{1.0, 0.55, 0.0, 1.0};
/// The radius of a selected vertex's marker: a fifth of a projected marker's.
constexpr double kVertexMarkerRadius = kMarkerMaxRadius / 5.0;

/// One marker per listed vertex (those past the mesh skipped), at the vertex's view x, y, z:
/// projected parallel to the hyperplane, as the projected markers are. `id` is `shape`.
std::vector<Marker> vertexMarkers(const TetMesh4 &mesh, const Mat5 &objectToView,
                                  std::span<const std::uint32_t> vertices, doc::NodeId shape);

} // namespace fourveo::viz
