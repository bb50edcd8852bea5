#pragma once
// Projections of a 4D mesh to the 3D world (paper section 2.3.2): parallel (drop view w) or
// perspective from the eye at view w = d (p' = xyz·d/(d − w), clipped at w ≥ d − ε).
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/slice.h>

namespace fourveo {

enum class ProjectionKind { Parallel, Perspective };

struct ProjectionOptions {
    ProjectionKind kind = ProjectionKind::Parallel;
    double eyeDistance = 3.0; ///< d, for perspective
    bool edges = true;        ///< feature edges (polylines) as segments
    bool cellFaces = true;    ///< faces between different cells as triangles
    /// Flat unit normals of the faces. A viewport drawing them unlit turns this off; with
    /// withSlice and slice.normals the faces' corners then all refer to one zero normal (index 0)
    /// and the cross-section keeps its own normals.
    bool faceNormals = true;
    /// Drop faces that project to zero area. A viewport may keep them (the GPU draws nothing for
    /// them): then, with nothing clipped, the faces are the prepared list as it is, copied whole.
    bool dropDegenerateFaces = true;
    /// Also cut the mesh at view w = slice.w and put the cross-section inside the projection
    /// (the paper's figure 12). Slice triangles get triangleGroup 1, projection faces 0.
    bool withSlice = false;
    SliceOptions slice;
};

/// Projects a prepared mesh after transforming it by objectToView. Faces between two tetrahedra of
/// the same cell are interior and skipped; cells come from the mesh, or from coplanar neighbouring
/// tetrahedra when it has none. Elements crossing the perspective near clip are dropped.
void project(const PreparedMesh &mesh, const Mat5 &objectToView, const ProjectionOptions &options,
             TriMesh3 &out);
TriMesh3 project(const PreparedMesh &mesh, const Mat5 &objectToView,
                 const ProjectionOptions &options = {});

} // namespace fourveo
