#pragma once
// Curved 4D solids: products of disks, balls and squares (duocylinder, spherinder, cubinder) and
// the toroidal solids (tiger, spheritorus, torisphere).
//
// Every generator returns a closed, outward TetMesh4 (docs/conventions.md winding) centred on the
// origin. Each boundary piece is a 3D parameter grid (angles around circles, latitude and longitude
// on 2-spheres, radius across disks and balls, position along straight sides) mapped onto the
// solid's surface, so every vertex lies on the true surface (the mesh is inscribed and its 4-volume
// approaches the solid's from below). Grid cubes become six tetrahedra along their main diagonal
// (Kuhn / Freudenthal), always starting from the lowest grid index on every axis, including across
// the periodic seam of a circle (whose last edge runs from index n − 1 back to 0): a grid face
// shared by two cubes, or by two pieces, is split the same way on both sides. Grid points that
// coincide on the solid (a disk's or ball's centre, a sphere's poles) are one vertex, and the
// tetrahedra that collapse there are left out, so none is degenerate. Vertex normals are the unit
// outward normals of the smooth surface; on a ridge where two pieces meet, the normalised sum of
// both pieces' normals (the slicer creases there by angle).
//
// Resolution: circles have `segments` edges. A 2-sphere has `segments` edges around its equator
// and max(2, segments / 2) bands from pole to pole (a UV sphere). A flat disk or ball is filled
// with max(1, ⌈segments / 8⌉) radial layers, so the rim layer is about as deep as it is wide.
// Straight sides are not subdivided. Every count is in [kMinCurvedSegments, kMaxCurvedSegments].
//
// Feature polylines and cells: shapes with ridges get the ridges' grid lines as polylines and one
// cell per product piece (a projection then draws the ridges). The tiger, spheritorus and
// torisphere have no ridges: their parameter grid is cut by four walls around each circle
// (grid lines round(k·n/4)) and three between the poles of each sphere (round(k·bands/4),
// k = 1..3), the blocks between walls are the cells, and the grid lines where two families of
// walls cross are the polylines (a sparse set of parallels and meridians for the wireframe).
//
// Invalid arguments (non-finite or non-positive sizes, counts out of range, a tube radius that
// is not below the radius it sweeps around) throw std::invalid_argument naming the function and
// the argument.
#include <fourveo/mesh/tetmesh4.h>

namespace fourveo::shapes {

/// Fewest edges a circle (or a sphere's equator) may have.
constexpr int kMinCurvedSegments = 3;
/// Most edges per circle: bounds the largest mesh, the tiger at 128³ (6·128³ ≈ 12.6M
/// tetrahedra, like the largest hypersphere).
constexpr int kMaxCurvedSegments = 128;

/// The duocylinder disk(radius1) in xy × disk(radius2) in zw: |xy| ≤ r1 and |zw| ≤ r2. Its
/// boundary is two solid tori, disk(r1) × circle(r2) and circle(r1) × disk(r2) (the two cells),
/// meeting in the flat torus |xy| = r1, |zw| = r2, whose grid lines (the xy circle at each zw
/// vertex and the zw circle at each xy vertex) are the polylines. 4-volume π²r1²r2² in the
/// limit; exactly area(n1-gon) · area(n2-gon) for the inscribed polygons.
TetMesh4 makeDuocylinder(double radius1 = 1.0, double radius2 = 1.0, int segments1 = 32,
                         int segments2 = 32);

/// The spherinder ball(radius) in xyz × [−height/2, height/2] in w. Cells: the side
/// sphere × segment and the two ball caps at w = ±height/2; polylines: the parallels and
/// meridians of the two rim spheres. The sphere has `segments` edges around its equator.
/// 4-volume (4/3)·π·r³·h in the limit.
TetMesh4 makeSpherinder(double radius = 1.0, double height = 2.0, int segments = 32);

/// The cubinder disk(radius) in xy × square [−side/2, side/2]² in zw. Cells: the curved
/// circle × square and the four flat disk × square-edge pieces; polylines: the four circles over
/// the square's corners and the square over each vertex of the circle. 4-volume π·r²·side² in
/// the limit.
TetMesh4 makeCubinder(double radius = 1.0, double side = 2.0, int segments = 48);

/// The tiger { (|xy| − R1)² + (|zw| − R2)² ≤ r² } with r = tubeRadius < min(R1, R2): a
/// 3-torus boundary, parametrised by the angle θ in xy (segments1), φ in zw (segments2) and the
/// tube angle ψ (tubeSegments), |xy| = R1 + r·cos ψ, |zw| = R2 + r·sin ψ. 4-volume 4π³r²R1R2 in
/// the limit.
TetMesh4 makeTiger(double radius1 = 1.0, double radius2 = 1.0, double tubeRadius = 0.4,
                   int segments1 = 24, int segments2 = 24, int tubeSegments = 12);

/// The spheritorus { (|xyz| − R)² + w² ≤ r² } with r = tubeRadius < R = radius: boundary
/// S² × S¹, a 2-sphere of directions in xyz (`segments` around its equator) times the tube
/// circle (tubeSegments), |xyz| = R + r·cos ψ, w = r·sin ψ. 4-volume 4π²R²r² + π²r⁴ in the
/// limit.
TetMesh4 makeSpheritorus(double radius = 1.0, double tubeRadius = 0.4, int segments = 24,
                         int tubeSegments = 16);

/// The torisphere { (|xy| − R)² + z² + w² ≤ r² } with r = tubeRadius < R = radius: boundary
/// S¹ × S², the circle in xy (segments) times a 2-sphere of radius r (tubeSegments around its
/// equator, its poles at w = ±r): |xy| − R, z, w = r·u for unit u. 4-volume (8/3)π²R·r³ in the
/// limit.
TetMesh4 makeTorisphere(double radius = 1.0, double tubeRadius = 0.4, int segments = 32,
                        int tubeSegments = 16);

} // namespace fourveo::shapes
