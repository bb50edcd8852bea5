#pragma once
// Boundary meshes from 3D parameter grids, shared by the curved shapes (curved.h).
//
// A boundary piece is a grid of cubes over three axes, each a path (0..n) or a circle (0..n−1,
// the last edge running from n − 1 back to 0). Every cube becomes six tetrahedra along its main
// diagonal (Kuhn / Freudenthal), starting from the lower grid index on each axis. That is the
// staircase triangulation of a product of ordered 1-simplices: the split of a shared face
// depends only on the order of its own grid indices, so two cubes, or two pieces built on the
// same axes, split it the same way, across a circle's seam too. A piece maps grid points to mesh
// vertices and may map several to one (a disk's centre, a sphere's pole); tetrahedra with a
// repeated vertex are dropped, which leaves the cone (or prism) the collapsed cubes become.
#include <fourveo/mesh/tetmesh4.h>

#include <array>
#include <functional>
#include <vector>

namespace fourveo::shapes::detail {

struct GridAxis {
    int segments = 1;
    bool periodic = false;
    int vertexCount() const { return periodic ? segments : segments + 1; }
};

using GridPoint = std::array<int, 3>;

struct GridPiece {
    std::array<GridAxis, 3> axes;
    /// The mesh vertex at a grid point.
    std::function<Index(const GridPoint &)> vertex;
    /// This piece's unit outward normal at a grid point (also decides the piece's winding).
    std::function<Vec4(const GridPoint &)> normal;
    /// The cell of the grid cube whose lowest corner (in cube indices) is the point.
    std::function<int(const GridPoint &)> cell;
};

class GridMeshBuilder {
public:
    /// Room for `count` vertices in all (saves the regrowth of big meshes).
    void reserveVertices(std::size_t count);
    Index addVertex(const Vec4 &position);
    /// Adds the piece's tetrahedra, wound outward: within the piece the winding follows the grid's
    /// orientation, and the piece is flipped as a whole when that disagrees with its normals.
    /// Adds each piece's normal once to each of its vertices.
    void addPiece(const GridPiece &piece);
    /// The grid line of `piece` along `axis` through `point` (its other two coordinates), closed
    /// when the axis is a circle.
    void addGridLine(const GridPiece &piece, int axis, GridPoint point);
    void addPolyline(const std::vector<Index> &vertices);
    /// Normalises the summed normals and writes the non-empty cells in cell-id order.
    TetMesh4 finish();

private:
    TetMesh4 m_mesh;
    std::vector<Vec4> m_normalSum;
    std::vector<int> m_lastPiece;
    int m_pieces = 0;
    std::vector<std::vector<Index>> m_cells;
};

/// (cos, sin) of 2π·i/n, exact at quarter turns so that points on the axes are exactly there.
std::array<double, 2> circlePoint(int i, int n);

/// Latitude bands of a UV sphere with `segments` edges around its equator.
int sphereBands(int segments);
/// Radial layers filling a disk or ball whose rim circle has `segments` edges.
int radialLayers(int segments);

/// The unit UV-sphere point at latitude index a (0 = north pole, z = 1; bands = south pole) and
/// longitude index j: (sin ϑ cos λ, sin ϑ sin λ, cos ϑ) with ϑ = π·a/bands, λ = 2π·j/segments.
Vec3 spherePoint(int a, int bands, int j, int segments);

/// Where the vertices of a UV sphere grid (latitude a ∈ [0, bands], longitude j ∈ [0, segments))
/// sit among the sphere's `count()` vertices: the poles first (one vertex each, whatever j),
/// then the rows a = 1..bands − 1.
struct SphereSlots {
    int bands = 2;
    int segments = 3;
    int count() const { return (bands - 1) * segments + 2; }
    int operator()(int a, int j) const {
        return a == 0 ? 0 : (a == bands ? 1 : 2 + (a - 1) * segments + j);
    }
};

/// The sparse grid lines of an axis (the walls of curved.h): round(k·n/4) for k = 0..3 on a
/// circle, for k = 1..3 strictly inside a path; distinct and increasing.
std::vector<int> sparseLines(const GridAxis &axis);
/// The block between sparse lines that cube index c of the axis lies in (0-based).
int blockOf(const std::vector<int> &lines, const GridAxis &axis, int c);
/// Number of blocks the sparse lines cut the axis into.
int blockCount(const std::vector<int> &lines, const GridAxis &axis);

/// The cell of a single-piece shape: the block between sparse lines of the grid cube.
std::function<int(const GridPoint &)> sparseBlockCell(const std::array<GridAxis, 3> &axes);
/// Adds the grid lines of `piece` along each axis through every crossing of the other two axes'
/// sparse lines.
void addSparseLines(GridMeshBuilder &builder, const GridPiece &piece);

/// Throws std::invalid_argument unless value < limit ("function: argument must be < what = …").
void requireBelow(const char *function, const char *argument, double value, const char *what,
                  double limit);

} // namespace fourveo::shapes::detail
