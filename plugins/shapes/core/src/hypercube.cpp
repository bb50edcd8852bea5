// The tesseract and grids of tesseracts.
#include "arguments.h"
#include "tesseract_lattice.h"

#include <fourveo/shapes/shapes.h>

#include <stdexcept>

namespace fourveo::shapes {

TetMesh4 makeHypercube(double size) {
    detail::requirePositive("makeHypercube", "size", size);
    TetMesh4 mesh = detail::subdividedTesseractBoundary({-1.0, 1.0});
    for (Vec4 &p : mesh.positions)
        p *= 0.5 * size;
    return mesh;
}

TetMesh4 makeHypercubeGrid(int nx, int ny, int nz, int nw, double size, double spacing) {
    const char *function = "makeHypercubeGrid";
    detail::requireRange(function, "nx", nx, 1, kMaxHypercubeGridCount);
    detail::requireRange(function, "ny", ny, 1, kMaxHypercubeGridCount);
    detail::requireRange(function, "nz", nz, 1, kMaxHypercubeGridCount);
    detail::requireRange(function, "nw", nw, 1, kMaxHypercubeGridCount);
    detail::requireRange(function, "nx·ny·nz·nw", static_cast<long long>(nx) * ny * nz * nw, 1,
                         kMaxHypercubeGridCount);
    detail::requirePositive(function, "size", size);
    detail::requirePositive(function, "spacing", spacing);
    if (spacing < size)
        throw std::invalid_argument("makeHypercubeGrid: spacing must be >= size");

    const TetMesh4 unit = makeHypercube(size);
    const std::size_t count = static_cast<std::size_t>(nx) * ny * nz * nw;
    TetMesh4 mesh;
    mesh.positions.reserve(count * unit.positions.size());
    mesh.tets.reserve(count * unit.tets.size());
    mesh.cellTets.reserve(count * unit.cellTets.size());
    mesh.cellOffsets.reserve(count * unit.cellCount() + 1);
    mesh.polylineVertices.reserve(count * unit.polylineVertices.size());
    mesh.polylineOffsets.reserve(count * unit.polylineCount() + 1);
    mesh.cellOffsets.push_back(0);
    mesh.polylineOffsets.push_back(0);

    const Vec4 first = -0.5 * spacing * Vec4(nx - 1, ny - 1, nz - 1, nw - 1);
    for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
            for (int k = 0; k < nz; ++k) {
                for (int l = 0; l < nw; ++l) {
                    const Vec4 centre = first + spacing * Vec4(i, j, k, l);
                    const auto vertexBase = static_cast<Index>(mesh.positions.size());
                    const auto tetBase = static_cast<Index>(mesh.tets.size());
                    for (const Vec4 &p : unit.positions)
                        mesh.positions.push_back(p + centre);
                    for (Tet t : unit.tets) {
                        for (Index &v : t)
                            v += vertexBase;
                        mesh.tets.push_back(t);
                    }
                    const auto cellTetBase = static_cast<Index>(mesh.cellTets.size());
                    for (Index t : unit.cellTets)
                        mesh.cellTets.push_back(t + tetBase);
                    for (std::size_t c = 1; c < unit.cellOffsets.size(); ++c)
                        mesh.cellOffsets.push_back(unit.cellOffsets[c] + cellTetBase);
                    const auto polylineBase = static_cast<Index>(mesh.polylineVertices.size());
                    for (Index v : unit.polylineVertices)
                        mesh.polylineVertices.push_back(v + vertexBase);
                    for (std::size_t p = 1; p < unit.polylineOffsets.size(); ++p)
                        mesh.polylineOffsets.push_back(unit.polylineOffsets[p] + polylineBase);
                }
            }
        }
    }
    return mesh;
}

} // namespace fourveo::shapes
