// The smooth toroidal solids: tiger, spheritorus and torisphere (curved.h). Each boundary is one
// closed parameter grid (three circles, or a UV sphere and a circle) with sparse cells and lines.
#include "arguments.h"
#include "parameter_grid.h"

#include <fourveo/shapes/curved.h>

#include <algorithm>

namespace fourveo::shapes {

using detail::GridAxis;
using detail::GridPiece;
using detail::GridPoint;

namespace {

void requireSegments(const char *function, const char *argument, int segments) {
    detail::requireRange(function, argument, segments, kMinCurvedSegments, kMaxCurvedSegments);
}

// Adds the single piece with its sparse cells and lines and returns the mesh.
TetMesh4 finishSmooth(detail::GridMeshBuilder &builder, GridPiece &piece) {
    piece.cell = detail::sparseBlockCell(piece.axes);
    builder.addPiece(piece);
    detail::addSparseLines(builder, piece);
    return builder.finish();
}

} // namespace

TetMesh4 makeTiger(double radius1, double radius2, double tubeRadius, int segments1, int segments2,
                   int tubeSegments) {
    const char *function = "makeTiger";
    detail::requirePositive(function, "radius1", radius1);
    detail::requirePositive(function, "radius2", radius2);
    detail::requirePositive(function, "tubeRadius", tubeRadius);
    detail::requireBelow(function, "tubeRadius", tubeRadius, "min(radius1, radius2)",
                         std::min(radius1, radius2));
    requireSegments(function, "segments1", segments1);
    requireSegments(function, "segments2", segments2);
    requireSegments(function, "tubeSegments", tubeSegments);
    const int n1 = segments1, n2 = segments2, n3 = tubeSegments;

    // The point at angles (θ_i, φ_j, ψ_k): |xy| = R1 + r·cos ψ, |zw| = R2 + r·sin ψ.
    auto at = [&](const GridPoint &p, bool normal) {
        const auto [ct, st] = detail::circlePoint(p[0], n1);
        const auto [cp, sp] = detail::circlePoint(p[1], n2);
        const auto [cq, sq] = detail::circlePoint(p[2], n3);
        const double rho1 = normal ? cq : radius1 + tubeRadius * cq;
        const double rho2 = normal ? sq : radius2 + tubeRadius * sq;
        return Vec4(rho1 * ct, rho1 * st, rho2 * cp, rho2 * sp);
    };
    detail::GridMeshBuilder builder;
    builder.reserveVertices(static_cast<std::size_t>(n1) * n2 * n3);
    for (int i = 0; i < n1; ++i)
        for (int j = 0; j < n2; ++j)
            for (int k = 0; k < n3; ++k)
                builder.addVertex(at({i, j, k}, false));

    GridPiece piece;
    piece.axes = {GridAxis{n1, true}, GridAxis{n2, true}, GridAxis{n3, true}};
    piece.vertex = [&](const GridPoint &p) {
        return static_cast<Index>((p[0] * n2 + p[1]) * n3 + p[2]);
    };
    piece.normal = [&](const GridPoint &p) { return at(p, true); };
    return finishSmooth(builder, piece);
}

TetMesh4 makeSpheritorus(double radius, double tubeRadius, int segments, int tubeSegments) {
    const char *function = "makeSpheritorus";
    detail::requirePositive(function, "radius", radius);
    detail::requirePositive(function, "tubeRadius", tubeRadius);
    detail::requireBelow(function, "tubeRadius", tubeRadius, "radius", radius);
    requireSegments(function, "segments", segments);
    requireSegments(function, "tubeSegments", tubeSegments);
    const int s = segments, b = detail::sphereBands(s), n = tubeSegments;
    const detail::SphereSlots slots{b, s};

    // The point at direction u(a, j) and tube angle ψ_k: xyz = (R + r·cos ψ)·u, w = r·sin ψ.
    auto at = [&](int a, int j, int k, bool normal) {
        const Vec3 u = detail::spherePoint(a, b, j, s);
        const auto [cq, sq] = detail::circlePoint(k, n);
        const double rho = normal ? cq : radius + tubeRadius * cq;
        return Vec4(rho * u.x(), rho * u.y(), rho * u.z(), normal ? sq : tubeRadius * sq);
    };
    detail::GridMeshBuilder builder;
    builder.reserveVertices(static_cast<std::size_t>(slots.count()) * n);
    for (int a : {0, b})
        for (int k = 0; k < n; ++k)
            builder.addVertex(at(a, 0, k, false));
    for (int a = 1; a < b; ++a)
        for (int j = 0; j < s; ++j)
            for (int k = 0; k < n; ++k)
                builder.addVertex(at(a, j, k, false));

    GridPiece piece;
    piece.axes = {GridAxis{b, false}, GridAxis{s, true}, GridAxis{n, true}};
    piece.vertex = [&](const GridPoint &p) {
        return static_cast<Index>(slots(p[0], p[1]) * n + p[2]);
    };
    piece.normal = [&](const GridPoint &p) { return at(p[0], p[1], p[2], true); };
    return finishSmooth(builder, piece);
}

TetMesh4 makeTorisphere(double radius, double tubeRadius, int segments, int tubeSegments) {
    const char *function = "makeTorisphere";
    detail::requirePositive(function, "radius", radius);
    detail::requirePositive(function, "tubeRadius", tubeRadius);
    detail::requireBelow(function, "tubeRadius", tubeRadius, "radius", radius);
    requireSegments(function, "segments", segments);
    requireSegments(function, "tubeSegments", tubeSegments);
    const int n = segments, s = tubeSegments, b = detail::sphereBands(s);
    const detail::SphereSlots slots{b, s};

    // The point at angle θ_i and small-sphere direction u(a, j): (|xy| − R, z, w) = r·u.
    auto at = [&](int i, int a, int j, bool normal) {
        const auto [ct, st] = detail::circlePoint(i, n);
        const Vec3 u = detail::spherePoint(a, b, j, s);
        const double rho = normal ? u.x() : radius + tubeRadius * u.x();
        const double scale = normal ? 1.0 : tubeRadius;
        return Vec4(rho * ct, rho * st, scale * u.y(), scale * u.z());
    };
    detail::GridMeshBuilder builder;
    builder.reserveVertices(static_cast<std::size_t>(slots.count()) * n);
    for (int i = 0; i < n; ++i) {
        for (int a : {0, b})
            builder.addVertex(at(i, a, 0, false));
        for (int a = 1; a < b; ++a)
            for (int j = 0; j < s; ++j)
                builder.addVertex(at(i, a, j, false));
    }

    GridPiece piece;
    piece.axes = {GridAxis{n, true}, GridAxis{b, false}, GridAxis{s, true}};
    piece.vertex = [&](const GridPoint &p) {
        return static_cast<Index>(p[0] * slots.count() + slots(p[1], p[2]));
    };
    piece.normal = [&](const GridPoint &p) { return at(p[0], p[1], p[2], true); };
    return finishSmooth(builder, piece);
}

} // namespace fourveo::shapes
