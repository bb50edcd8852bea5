#pragma once
// Cross-sections (paper section 3): the 3D slice of a 4D boundary mesh by the hyperplane
// view w = W, as a welded, watertight, outward-oriented triangle mesh.
//
// Tie rule (DESIGN.md): a vertex with view w ≥ W counts as above. Each tetrahedron falls into one
// of 16 sign cases; a face shared by two tetrahedra is cut the same way from both sides, so the
// slice stays watertight even when vertices lie exactly on the hyperplane.
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/tetmesh4.h>

namespace fourveo {

struct SliceOptions {
    double w = 0.0;             ///< the hyperplane, in view coordinates
    bool normals = true;        ///< per-corner vertex normals (smooth, or flat across creases)
    bool texcoords = true;      ///< interpolated 3D texture coordinates (when the mesh has them)
    double creaseAngleDegrees = 30.0; ///< tetrahedron normals further apart than this make a crease
    int threads = 0;            ///< 0: as many as the machine has; the output never depends on it
};

/// Slices a prepared mesh after transforming it by objectToView. Output triangles are
/// counter-clockwise seen from outside (face normal · xyz(outward 4D normal) > 0); quads become two
/// triangles; points, segments and zero-area triangles are dropped. `out` is cleared first and its
/// buffers reused.
void slice(const PreparedMesh &mesh, const Mat5 &objectToView, const SliceOptions &options,
           TriMesh3 &out);
TriMesh3 slice(const PreparedMesh &mesh, const Mat5 &objectToView, const SliceOptions &options = {});
/// Convenience for one-off slices: prepares the mesh first.
TriMesh3 slice(const TetMesh4 &mesh, const Mat5 &objectToView, const SliceOptions &options = {});

} // namespace fourveo
