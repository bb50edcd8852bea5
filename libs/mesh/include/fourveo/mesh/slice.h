#pragma once
// Cross-sections (paper section 3): the 3D slice of a 4D boundary mesh by the hyperplane
// view w = W, as a welded, watertight, outward-oriented triangle mesh.
//
// Tie rule (docs/conventions.md): a vertex with view w ≥ W counts as above. Each tetrahedron falls
// into one of 16 sign cases; a face shared by two tetrahedra is cut the same way from both sides,
// so the slice stays watertight even when vertices lie exactly on the hyperplane. A cut exactly at
// a vertex is that vertex (one output vertex however many edges reach it), so the slice is welded
// there too. Consequence: slicing the tesseract [−1, 1]⁴ at w = 1 gives its top cell, the cube (8
// vertices, 12 triangles); at w = −1 every vertex counts as above and the slice is empty.
//
// Output order: vertices and triangles come in the prepared mesh's order (chunk by chunk, by first
// appearance), so the same input gives the same output whatever the thread count.
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/tetmesh4.h>

namespace fourveo {

struct SliceOptions {
    double w = 0.0;        ///< the hyperplane, in view coordinates
    bool normals = true;   ///< per-corner normals: smooth (interpolated vertex normals) or flat
    bool texcoords = true; ///< interpolated 3D texture coordinates (when the mesh has them)
    /// Where the tetrahedron normals around a cut edge differ by more than this, its corners take
    /// the flat triangle normal (as they do everywhere when the mesh has no vertex normals).
    double creaseAngleDegrees = 30.0;
    int threads = 0; ///< 0: as many as the machine has; the output never depends on it
};

/// Slices a prepared mesh after transforming it by objectToView (an affine matrix; a mirroring
/// one, det < 0, is fine). Output triangles are counter-clockwise seen from outside
/// (face normal · xyz(outward 4D normal in view space) > 0); quads become two triangles; points,
/// segments and zero-area triangles are dropped. Normals are unit length, indexed per corner;
/// texcoords, when present, are per position. `out` is overwritten and its buffers reused.
void slice(const PreparedMesh &mesh, const Mat5 &objectToView, const SliceOptions &options,
           TriMesh3 &out);
TriMesh3 slice(const PreparedMesh &mesh, const Mat5 &objectToView,
               const SliceOptions &options = {});
/// Convenience for one-off slices: prepares the mesh first.
TriMesh3 slice(const TetMesh4 &mesh, const Mat5 &objectToView, const SliceOptions &options = {});

} // namespace fourveo
