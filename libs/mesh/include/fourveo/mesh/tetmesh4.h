#pragma once
// TetMesh4: the boundary of a 4D solid as tetrahedra, in flat arrays (paper section 2.2).
//
// Winding (docs/conventions.md): a tetrahedron lists v0 (apex) then v1, v2, v3; its outward normal
// is cross4(v1 − v0, v2 − v0, v3 − v0). A closed, outward boundary has 4-volume (1/24)·Σ det[v1 −
// v0, v2 − v0, v3 − v0, v0] > 0.
#include <fourveo/math/types.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fourveo {

using Index = std::uint32_t;
using Tet = std::array<Index, 4>;

/// An 8-bit RGBA colour as 4DO stores it.
struct Rgba8 {
    std::uint8_t r = 255, g = 255, b = 255, a = 255;
    friend bool operator==(const Rgba8 &, const Rgba8 &) = default;
};

struct TetMesh4 {
    // Per vertex. The optional arrays are empty or have positions.size() entries.
    std::vector<Vec4> positions;
    std::vector<Vec4> normals;   ///< 4D vertex normals (unit length when present)
    std::vector<Vec3> texcoords; ///< 3D texture coordinates u, v, w
    std::vector<Rgba8> colors;

    // Per tetrahedron. The optional arrays are empty or have tets.size() entries.
    std::vector<Tet> tets;
    std::vector<Rgba8> tetColors;
    std::vector<std::int32_t> tetMaterial; ///< index into materials, −1 for none
    std::vector<std::string> materials;    ///< names from usemtl
    std::vector<std::string> materialLibraries;

    /// Cells: groups of tetrahedra forming one polyhedral cell (4DO `c`), as offsets into
    /// cellTets (cellOffsets.size() == cellCount + 1 when there are cells, else empty).
    std::vector<Index> cellOffsets;
    std::vector<Index> cellTets;

    /// Polylines (feature edges, 4DO `p`), as offsets into polylineVertices.
    std::vector<Index> polylineOffsets;
    std::vector<Index> polylineVertices;

    std::size_t vertexCount() const { return positions.size(); }
    std::size_t tetCount() const { return tets.size(); }
    std::size_t cellCount() const { return cellOffsets.empty() ? 0 : cellOffsets.size() - 1; }
    std::size_t polylineCount() const {
        return polylineOffsets.empty() ? 0 : polylineOffsets.size() - 1;
    }

    void addCell(const std::vector<Index> &tetIndices);
    void addPolyline(const std::vector<Index> &vertexIndices);
    /// Adds the segment a–b as a two-vertex polyline.
    void addEdge(Index a, Index b) { addPolyline({a, b}); }

    /// The cell of every tetrahedron (−1 where none), computed from the cell lists.
    std::vector<std::int32_t> cellOfTet() const;

    /// Unnormalised outward normal of tetrahedron t: cross4(v1 − v0, v2 − v0, v3 − v0).
    Vec4 tetNormal(std::size_t t) const;
    /// det[v1 − v0, v2 − v0, v3 − v0, v0] / 24: tetrahedron t's share of the 4-volume.
    double signedVolumeTerm(std::size_t t) const;
};

/// A 3D triangle mesh: a slice or a projection, ready for OBJ.
/// Positions are welded; normals and texture coordinates are indexed per corner like OBJ so that
/// smooth and flat (creased) shading can share one position.
struct TriMesh3 {
    std::vector<Vec3> positions;
    std::vector<std::array<Index, 3>> triangles; ///< counter-clockwise seen from outside

    std::vector<Vec3> normals;                         ///< unit normals, optional
    std::vector<std::array<Index, 3>> triangleNormals; ///< per-corner indices into normals
    std::vector<Vec3> texcoords;                       ///< per position when present

    /// Line segments (projected feature edges), as pairs of position indices.
    std::vector<std::array<Index, 2>> segments;

    /// Optional per-triangle group id (for example the cut cell, or the source object).
    std::vector<std::int32_t> triangleGroup;

    /// Optional view w per position, before projecting (project() fills it, for a depth cue
    /// along w; slice() leaves it empty: every slice vertex lies at the hyperplane's w).
    std::vector<double> w;

    /// Names `triangles` and `segments` when they are exactly a prepared mesh's whole projection
    /// topology (project() with nothing clipped, no face dropped and no cross-section inside):
    /// meshes with the same nonzero key hold identical lists, and only positions and w change
    /// from frame to frame. A consumer that kept the lists of a key (GPU index buffers) can skip
    /// copying them again. 0 names nothing. Code that changes the triangles or segments of a mesh
    /// that has a key must set it to 0; clear(), slice() and project() do.
    std::uint64_t topologyKey = 0;

    bool empty() const { return triangles.empty() && segments.empty(); }
    void clear();
};

} // namespace fourveo
