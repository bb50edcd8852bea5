#pragma once
// Checking and repairing a tetrahedral boundary mesh.
#include <fourveo/mesh/tetmesh4.h>

#include <string>

namespace fourveo {

struct MeshReport {
    std::size_t vertexCount = 0;
    std::size_t tetCount = 0;
    /// Every triangle face is shared by exactly two tetrahedra.
    bool closed = false;
    std::size_t boundaryFaces = 0;    ///< faces used by one tetrahedron only
    std::size_t nonManifoldFaces = 0; ///< faces used by three or more
    /// Every shared face appears with opposite orientations in its two tetrahedra.
    bool oriented = false;
    std::size_t misorientedFaces = 0;
    /// Closed, oriented and with a positive 4-volume.
    bool outward = false;
    double volume = 0.0;            ///< (1/24)·Σ det[v1 − v0, v2 − v0, v3 − v0, v0]
    std::size_t degenerateTets = 0; ///< zero 3-volume or repeated vertices
    std::size_t invalidIndices = 0; ///< tetrahedra referring past the vertex array
    Vec4 boundsMin = Vec4::Zero();
    Vec4 boundsMax = Vec4::Zero();
    /// Closed, oriented, outward, no degenerate tetrahedra, no invalid indices.
    bool valid() const;
};

/// A tetrahedron is degenerate when its 3-volume is below tolerance·(longest edge)³.
MeshReport validateMesh(const TetMesh4 &mesh, double degenerateTolerance = 1e-10);

struct RepairOptions {
    /// Merges vertices closer than weldTolerance (Euclidean, absolute; 0 merges exact copies
    /// only) into the lowest-numbered one, which keeps its normal, texture coordinate and colour.
    bool weldVertices = true;
    double weldTolerance = 1e-9;
    /// Drops degenerate tetrahedra (as validateMesh defines them, with degenerateTolerance)
    /// and tetrahedra with invalid indices.
    bool dropDegenerate = true;
    double degenerateTolerance = 1e-10;
    /// Makes the orientation consistent per connected component (across faces shared by exactly
    /// two tetrahedra), then flips each component whose 4-volume is negative. A component that
    /// cannot be oriented consistently is left as it was.
    bool orient = true;
};

struct RepairReport {
    std::size_t weldedVertices = 0;
    std::size_t droppedTets = 0;
    std::size_t flippedTets = 0;
    /// Components that could not be oriented consistently (non-orientable or non-manifold).
    std::size_t unorientableComponents = 0;
};

/// Repairs in place. Cells, polylines and per-tetrahedron data follow the tetrahedra they belong
/// to.
RepairReport repairMesh(TetMesh4 &mesh, const RepairOptions &options = {});

/// Reverses the winding of tetrahedron t (swaps v2 and v3).
void flipTet(TetMesh4 &mesh, std::size_t t);

} // namespace fourveo
