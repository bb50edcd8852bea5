#pragma once
// What one frame shows, as plain 3D geometry in view space (the 3D world is the hyperplane
// view w = 0): per visible 4D shape its cross-section, its projection, or both; per visible 3D
// object its mesh placed by its 3D transform. Viewports draw it and exporters write it.
#include <fourveo/document/evaluate.h>

#include <fourveo/mesh/projection.h>
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/viz/weight_heat.h>

#include <memory>
#include <optional>
#include <vector>

namespace fourveo::viz {

enum class GeometryMode {
    Slice,      ///< the cross-section at view w = 0
    Projection, ///< the projection: feature edges and the faces between cells
    Both,       ///< the projection with the cross-section inside (ObjectGeometry::section)
};

/// "slice", "projection", "both".
const char *geometryModeName(GeometryMode mode);
std::optional<GeometryMode> geometryModeFromName(const std::string &name);

struct FrameGeometryOptions {
    /// Unset: each shape as its display mode says. Set: every 4D shape this way.
    std::optional<GeometryMode> mode;
    /// Perspective uses the active camera's eye distance (EvaluatedScene::perspectiveDistance).
    ProjectionKind projection = ProjectionKind::Perspective;
    bool normals = true;   ///< vertex normals on slices (3D objects keep theirs)
    bool texcoords = true; ///< 3D texture coordinates when the mesh has them
    bool edges = true;     ///< feature edges of projections, as segments
    /// Projection faces: their flat normals (with `normals`), and dropping those that project to
    /// zero area. An OBJ export wants both; a viewport that draws the faces unlit wants neither,
    /// and then gets the face list copied whole (see ProjectionOptions).
    bool projectionFaceNormals = true;
    bool dropDegenerateFaces = true;
    /// Threads for one mesh's slice; 1 when frames are computed side by side. The geometry never
    /// depends on it.
    int threads = 1;
    /// Paint Skin Weights: this shape (when its mesh has as many vertices as there are values)
    /// gets per-vertex heat colours (ObjectGeometry::colors, sectionColors) from the values,
    /// interpolated along cut edges as the slicer interpolates texture coordinates.
    std::shared_ptr<const VertexHeat> heat;
};

struct ObjectGeometry {
    doc::NodeId id = doc::kNoNode;
    bool is3D = false;
    GeometryMode mode = GeometryMode::Slice; ///< how a 4D shape was drawn (Slice for 3D objects)
    doc::Color4 color{1, 1, 1, 1};
    /// View space; may be empty (a shape away from the hyperplane). The cross-section (Slice),
    /// the projection (Projection and Both) or the placed mesh (a 3D object).
    TriMesh3 mesh;
    /// Both: the cross-section inside the projection, kept apart from it so that each is built
    /// and drawn without sorting the other out (and the projection's lists stay the mesh's whole
    /// topology, TriMesh3::topologyKey). Empty in the other modes.
    TriMesh3 section;
    /// Per position of `mesh` and of `section`: colours drawn instead of `color` (the heat of
    /// FrameGeometryOptions::heat); empty for the object's colour.
    std::vector<doc::Color4> colors;
    std::vector<doc::Color4> sectionColors;

    bool empty() const { return mesh.empty() && section.empty(); }
};

struct FrameGeometry {
    /// The visible 4D shapes in tree order, then the visible 3D objects in tree order, one entry
    /// each (also when its geometry is empty).
    std::vector<ObjectGeometry> objects;
};

/// Computes the geometry of an evaluated frame into `out`, reusing its buffers (a playback loop
/// or an export worker allocates almost nothing after the first frame). Safe to call from
/// several threads at once on different `out`s: meshes are shared read-only and their
/// PreparedMesh is built once (SharedMesh4::prepared()).
void computeFrameGeometry(const doc::EvaluatedScene &scene, const FrameGeometryOptions &options,
                          FrameGeometry &out);
FrameGeometry computeFrameGeometry(const doc::EvaluatedScene &scene,
                                   const FrameGeometryOptions &options = {});

/// `mesh` placed by a homogeneous 3D transform: positions moved, normals by the inverse
/// transpose (renormalised; dropped for a singular transform), and the winding reversed when
/// the transform mirrors, so faces stay counter-clockwise seen from outside.
void transformMesh3(const TriMesh3 &mesh, const Eigen::Matrix4d &transform, TriMesh3 &out);

} // namespace fourveo::viz
