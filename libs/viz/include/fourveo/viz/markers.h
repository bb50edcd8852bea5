#pragma once
// Projected markers (paper section 4.2, docs/architecture.md): a small sphere at a 4D shape's
// centroid, projected parallel to the 3D world (the hyperplane view w = 0), so the artist sees
// where a shape is even when it does not cross the hyperplane.
#include <fourveo/document/evaluate.h>

#include <fourveo/math/types.h>

#include <vector>

namespace fourveo {
struct TetMesh4;
}

namespace fourveo::viz {

/// The largest marker radius (paper: 0.15 units), reached on the hyperplane.
constexpr double kMarkerMaxRadius = 0.15;
/// The smallest radius, approached far from the hyperplane, so a distant shape stays findable.
constexpr double kMarkerMinRadius = 0.03;
/// |view w| at or below this counts as on the hyperplane (white).
constexpr double kMarkerOnHyperplaneTolerance = 1e-9;

constexpr doc::Color4 kMarkerAboveColor{1.0, 0.1, 0.1, 1.0};   ///< red: centroid's view w > 0
constexpr doc::Color4 kMarkerBelowColor{0.15, 0.35, 1.0, 1.0}; ///< blue: view w < 0
constexpr doc::Color4 kMarkerOnColor{1.0, 1.0, 1.0, 1.0};      ///< white: view w = 0
/// The dark outline drawn around every marker, so it shows on any object colour.
constexpr doc::Color4 kMarkerOutlineColor{0.05, 0.05, 0.05, 1.0};

struct Marker {
    doc::NodeId id = doc::kNoNode;
    Vec3 position = Vec3::Zero(); ///< view x, y, z of the centroid (parallel projection)
    double radius = kMarkerMaxRadius;
    doc::Color4 color = kMarkerOnColor;
    double viewW = 0.0; ///< the centroid's view w: its signed distance from the hyperplane
};

/// radius(w) = kMarkerMinRadius + (kMarkerMaxRadius − kMarkerMinRadius) / (1 + |w|):
/// 0.15 on the hyperplane, 0.09 at |w| = 1, shrinking towards 0.03 far away.
double markerRadius(double viewW);
/// Red above, blue below, white within kMarkerOnHyperplaneTolerance of the hyperplane.
doc::Color4 markerColor(double viewW);

/// The centroid of the 4D solid a closed boundary encloses (hypervolume-weighted, from the
/// boundary tetrahedra by the divergence theorem), in object space. Falls back to the mean of
/// the vertices when the boundary encloses no volume (open or degenerate meshes); zero for an
/// empty mesh. O(n): use shapeCentroid() per frame.
Vec4 meshCentroid(const TetMesh4 &mesh);
/// meshCentroid() of a shared mesh, computed once per mesh and cached (thread safe); the cache
/// forgets meshes nobody holds any more.
Vec4 shapeCentroid(const doc::Mesh4Ptr &mesh);

/// One marker per shape with its marker flag on, in the order of scene.shapes: the object-space
/// centroid → world → view. Constant time per shape after a mesh's first use.
std::vector<Marker> computeMarkers(const doc::EvaluatedScene &scene);
void computeMarkers(const doc::EvaluatedScene &scene, std::vector<Marker> &out);

} // namespace fourveo::viz
