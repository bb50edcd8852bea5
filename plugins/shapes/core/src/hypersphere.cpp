// The tessellated 3-sphere: a subdivided tesseract boundary pushed radially onto the sphere.
#include "arguments.h"
#include "tesseract_lattice.h"

#include <fourveo/shapes/shapes.h>

#include <cmath>

namespace fourveo::shapes {

TetMesh4 makeHypersphere(double radius, int segments) {
    detail::requirePositive("makeHypersphere", "radius", radius);
    detail::requireRange("makeHypersphere", "segments", segments, 1, kMaxHypersphereSegments);

    // Equi-angular spacing (u = tan(π/4·t), t uniform in [−1, 1]) keeps the projected sub-cubes
    // close to the same size; the plain uniform grid crowds them near the cell corners. The grid
    // is mirrored exactly so the mesh is symmetric under x → −x.
    std::vector<double> grid(static_cast<std::size_t>(segments) + 1);
    for (int i = 0; 2 * i <= segments; ++i) {
        const double t = -1.0 + 2.0 * i / segments;
        const double u = i == 0 ? -1.0 : (2 * i == segments ? 0.0 : std::tan(0.25 * kPi * t));
        grid[i] = u;
        grid[segments - i] = -u;
    }

    TetMesh4 mesh = detail::subdividedTesseractBoundary(grid);
    // Scaling a vertex by a positive factor scales det[v0, v1, v2, v3] = det[v1−v0, v2−v0,
    // v3−v0, v0] by a positive factor, so no tetrahedron flips or degenerates here.
    mesh.normals.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        mesh.normals[v] = mesh.positions[v].normalized();
        mesh.positions[v] = radius * mesh.normals[v];
    }
    return mesh;
}

} // namespace fourveo::shapes
