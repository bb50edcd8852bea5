// The product solids with ridges: duocylinder, spherinder and cubinder (curved.h). Each boundary
// piece is a product of a disk, ball, circle, sphere, square or segment, built on axes shared
// with the pieces it meets so that their common faces split alike.
#include "arguments.h"
#include "parameter_grid.h"

#include <fourveo/shapes/curved.h>

namespace fourveo::shapes {

using detail::GridAxis;
using detail::GridPiece;
using detail::GridPoint;

namespace {

std::vector<std::array<double, 2>> circle(int n) {
    std::vector<std::array<double, 2>> points(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        points[static_cast<std::size_t>(i)] = detail::circlePoint(i, n);
    return points;
}

void requireSegments(const char *function, const char *argument, int segments) {
    detail::requireRange(function, argument, segments, kMinCurvedSegments, kMaxCurvedSegments);
}

} // namespace

TetMesh4 makeDuocylinder(double radius1, double radius2, int segments1, int segments2) {
    const char *function = "makeDuocylinder";
    detail::requirePositive(function, "radius1", radius1);
    detail::requirePositive(function, "radius2", radius2);
    requireSegments(function, "segments1", segments1);
    requireSegments(function, "segments2", segments2);
    const int n1 = segments1, n2 = segments2;
    const int m1 = detail::radialLayers(n1), m2 = detail::radialLayers(n2);
    const auto c1 = circle(n1), c2 = circle(n2);

    // Vertices: the flat torus T(i, j), then each disk's centre and inner rings times the other
    // circle.
    detail::GridMeshBuilder builder;
    builder.reserveVertices(static_cast<std::size_t>(n1 + n2 + (m1 + m2 - 1) * n1 * n2));
    auto point = [](double r1, const std::array<double, 2> &a, double r2,
                    const std::array<double, 2> &b) {
        return Vec4(r1 * a[0], r1 * a[1], r2 * b[0], r2 * b[1]);
    };
    const Index torus = static_cast<Index>(0);
    for (int i = 0; i < n1; ++i)
        for (int j = 0; j < n2; ++j)
            builder.addVertex(point(radius1, c1[i], radius2, c2[j]));
    const Index centre1 = static_cast<Index>(n1 * n2);
    for (int j = 0; j < n2; ++j)
        builder.addVertex(point(0.0, c1[0], radius2, c2[j]));
    const Index rings1 = centre1 + static_cast<Index>(n2);
    for (int k = 1; k < m1; ++k)
        for (int i = 0; i < n1; ++i)
            for (int j = 0; j < n2; ++j)
                builder.addVertex(point(radius1 * k / m1, c1[i], radius2, c2[j]));
    const Index centre2 = rings1 + static_cast<Index>((m1 - 1) * n1 * n2);
    for (int i = 0; i < n1; ++i)
        builder.addVertex(point(radius1, c1[i], 0.0, c2[0]));
    const Index rings2 = centre2 + static_cast<Index>(n1);
    for (int k = 1; k < m2; ++k)
        for (int i = 0; i < n1; ++i)
            for (int j = 0; j < n2; ++j)
                builder.addVertex(point(radius1, c1[i], radius2 * k / m2, c2[j]));

    // disk(r1) × circle(r2) on the axes (radius in xy, θ, φ).
    GridPiece diskCircle;
    diskCircle.axes = {GridAxis{m1, false}, GridAxis{n1, true}, GridAxis{n2, true}};
    diskCircle.vertex = [&](const GridPoint &p) -> Index {
        if (p[0] == 0)
            return centre1 + p[2];
        if (p[0] == m1)
            return torus + p[1] * n2 + p[2];
        return rings1 + ((p[0] - 1) * n1 + p[1]) * n2 + p[2];
    };
    diskCircle.normal = [&](const GridPoint &p) { return Vec4(0, 0, c2[p[2]][0], c2[p[2]][1]); };
    diskCircle.cell = [](const GridPoint &) { return 0; };

    // circle(r1) × disk(r2) on the axes (θ, radius in zw, φ).
    GridPiece circleDisk;
    circleDisk.axes = {GridAxis{n1, true}, GridAxis{m2, false}, GridAxis{n2, true}};
    circleDisk.vertex = [&](const GridPoint &p) -> Index {
        if (p[1] == 0)
            return centre2 + p[0];
        if (p[1] == m2)
            return torus + p[0] * n2 + p[2];
        return rings2 + ((p[1] - 1) * n1 + p[0]) * n2 + p[2];
    };
    circleDisk.normal = [&](const GridPoint &p) { return Vec4(c1[p[0]][0], c1[p[0]][1], 0, 0); };
    circleDisk.cell = [](const GridPoint &) { return 1; };

    builder.addPiece(diskCircle);
    builder.addPiece(circleDisk);
    // The flat torus's grid: the xy circle through each zw vertex, the zw circle through each
    // xy vertex.
    for (int j = 0; j < n2; ++j)
        builder.addGridLine(diskCircle, 1, {m1, 0, j});
    for (int i = 0; i < n1; ++i)
        builder.addGridLine(diskCircle, 2, {m1, i, 0});
    return builder.finish();
}

TetMesh4 makeSpherinder(double radius, double height, int segments) {
    const char *function = "makeSpherinder";
    detail::requirePositive(function, "radius", radius);
    detail::requirePositive(function, "height", height);
    requireSegments(function, "segments", segments);
    const int s = segments, b = detail::sphereBands(s), m = detail::radialLayers(s);
    const detail::SphereSlots slots{b, s};
    const Index count = static_cast<Index>(slots.count());
    const std::array<double, 2> w{-0.5 * height, 0.5 * height};

    // Vertices: the two rim spheres, then for each cap its centre and inner spheres.
    detail::GridMeshBuilder builder;
    builder.reserveVertices(static_cast<std::size_t>(2 * (1 + m) * count + 2));
    auto addSphere = [&](double r, double atW) {
        builder.addVertex(Vec4(0, 0, r, atW));
        builder.addVertex(Vec4(0, 0, -r, atW));
        for (int a = 1; a < b; ++a) {
            for (int j = 0; j < s; ++j) {
                const Vec3 u = r * detail::spherePoint(a, b, j, s);
                builder.addVertex(Vec4(u.x(), u.y(), u.z(), atW));
            }
        }
    };
    for (int t = 0; t < 2; ++t)
        addSphere(radius, w[t]);
    std::array<Index, 2> centre{}, inner{};
    for (int t = 0; t < 2; ++t) {
        centre[t] = builder.addVertex(Vec4(0, 0, 0, w[t]));
        inner[t] = centre[t] + 1;
        for (int k = 1; k < m; ++k)
            addSphere(radius * k / m, w[t]);
    }
    auto rim = [&](int t, int a, int j) { return static_cast<Index>(t * count + slots(a, j)); };

    // sphere × segment on the axes (latitude, longitude, w).
    GridPiece side;
    side.axes = {GridAxis{b, false}, GridAxis{s, true}, GridAxis{1, false}};
    side.vertex = [&](const GridPoint &p) { return rim(p[2], p[0], p[1]); };
    side.normal = [&](const GridPoint &p) {
        const Vec3 u = detail::spherePoint(p[0], b, p[1], s);
        return Vec4(u.x(), u.y(), u.z(), 0);
    };
    side.cell = [](const GridPoint &) { return 0; };
    builder.addPiece(side);

    // Each ball cap on the axes (radius, latitude, longitude).
    for (int t = 0; t < 2; ++t) {
        GridPiece cap;
        cap.axes = {GridAxis{m, false}, GridAxis{b, false}, GridAxis{s, true}};
        cap.vertex = [&, t](const GridPoint &p) -> Index {
            if (p[0] == 0)
                return centre[t];
            if (p[0] == m)
                return rim(t, p[1], p[2]);
            return inner[t] + (p[0] - 1) * count + slots(p[1], p[2]);
        };
        cap.normal = [t](const GridPoint &) { return Vec4(0, 0, 0, t == 0 ? -1.0 : 1.0); };
        cap.cell = [t](const GridPoint &) { return 1 + t; };
        builder.addPiece(cap);
    }

    // The rim spheres' parallels and meridians.
    for (int t = 0; t < 2; ++t) {
        for (int a = 1; a < b; ++a)
            builder.addGridLine(side, 1, {a, 0, t});
        for (int j = 0; j < s; ++j)
            builder.addGridLine(side, 0, {0, j, t});
    }
    return builder.finish();
}

TetMesh4 makeCubinder(double radius, double side, int segments) {
    const char *function = "makeCubinder";
    detail::requirePositive(function, "radius", radius);
    detail::requirePositive(function, "side", side);
    requireSegments(function, "segments", segments);
    const int n = segments, m = detail::radialLayers(n);
    const auto c = circle(n);
    const std::array<double, 2> edge{-0.5 * side, 0.5 * side};

    // Vertices: the circle over each square corner R(i, a, c) (z = edge[a], w = edge[c]), then
    // the disks' centres and inner rings over each corner, D(k, i, a, c).
    detail::GridMeshBuilder builder;
    builder.reserveVertices(static_cast<std::size_t>(4 * m * n + 4));
    for (int i = 0; i < n; ++i)
        for (int a = 0; a < 2; ++a)
            for (int e = 0; e < 2; ++e)
                builder.addVertex(Vec4(radius * c[i][0], radius * c[i][1], edge[a], edge[e]));
    const Index axis = static_cast<Index>(4 * n);
    for (int a = 0; a < 2; ++a)
        for (int e = 0; e < 2; ++e)
            builder.addVertex(Vec4(0, 0, edge[a], edge[e]));
    const Index rings = axis + 4;
    for (int k = 1; k < m; ++k)
        for (int i = 0; i < n; ++i)
            for (int a = 0; a < 2; ++a)
                for (int e = 0; e < 2; ++e)
                    builder.addVertex(
                        Vec4(radius * k / m * c[i][0], radius * k / m * c[i][1], edge[a], edge[e]));
    auto rim = [](int i, int a, int e) { return static_cast<Index>((i * 2 + a) * 2 + e); };
    auto disk = [&](int k, int i, int a, int e) -> Index {
        if (k == 0)
            return axis + a * 2 + e;
        if (k == m)
            return rim(i, a, e);
        return rings + (((k - 1) * n + i) * 2 + a) * 2 + e;
    };

    // circle × square on the axes (θ, z, w).
    GridPiece curved;
    curved.axes = {GridAxis{n, true}, GridAxis{1, false}, GridAxis{1, false}};
    curved.vertex = [&](const GridPoint &p) { return rim(p[0], p[1], p[2]); };
    curved.normal = [&](const GridPoint &p) { return Vec4(c[p[0]][0], c[p[0]][1], 0, 0); };
    curved.cell = [](const GridPoint &) { return 0; };
    builder.addPiece(curved);

    // disk × square edge: at z = edge[a] on the axes (radius, θ, w), at w = edge[e] on the axes
    // (radius, θ, z).
    for (int a = 0; a < 2; ++a) {
        GridPiece flat;
        flat.axes = {GridAxis{m, false}, GridAxis{n, true}, GridAxis{1, false}};
        flat.vertex = [&, a](const GridPoint &p) { return disk(p[0], p[1], a, p[2]); };
        flat.normal = [a](const GridPoint &) { return Vec4(0, 0, a == 0 ? -1.0 : 1.0, 0); };
        flat.cell = [a](const GridPoint &) { return 1 + a; };
        builder.addPiece(flat);
    }
    for (int e = 0; e < 2; ++e) {
        GridPiece flat;
        flat.axes = {GridAxis{m, false}, GridAxis{n, true}, GridAxis{1, false}};
        flat.vertex = [&, e](const GridPoint &p) { return disk(p[0], p[1], p[2], e); };
        flat.normal = [e](const GridPoint &) { return Vec4(0, 0, 0, e == 0 ? -1.0 : 1.0); };
        flat.cell = [e](const GridPoint &) { return 3 + e; };
        builder.addPiece(flat);
    }

    // The circles over the square's corners and the square over each vertex of the circle.
    for (int a = 0; a < 2; ++a)
        for (int e = 0; e < 2; ++e)
            builder.addGridLine(curved, 0, {0, a, e});
    for (int i = 0; i < n; ++i)
        builder.addPolyline({rim(i, 0, 0), rim(i, 1, 0), rim(i, 1, 1), rim(i, 0, 1), rim(i, 0, 0)});
    return builder.finish();
}

} // namespace fourveo::shapes
