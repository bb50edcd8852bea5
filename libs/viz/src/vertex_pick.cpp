#include <fourveo/viz/vertex_pick.h>

#include <algorithm>
#include <array>
#include <limits>

namespace fourveo::viz {

namespace {

/// The cross-section of one tetrahedron with view w = 0: 3 or 4 points (count 0 when uncut).
struct Section {
    std::array<Vec3, 4> points;
    int count = 0;
};

constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

Section cutOf(const std::array<Vec4, 4> &v) {
    Section s;
    for (const auto &edge : kEdges) {
        const Vec4 &a = v[std::size_t(edge[0])];
        const Vec4 &b = v[std::size_t(edge[1])];
        const bool aAbove = a.w() >= 0.0, bAbove = b.w() >= 0.0;
        if (aAbove == bAbove)
            continue;
        // From the vertex above to the one below; a vertex on the hyperplane is its own cut.
        const Vec4 &up = aAbove ? a : b;
        const Vec4 &down = aAbove ? b : a;
        const double t = up.w() / (up.w() - down.w());
        const Vec4 p = up + t * (down - up);
        if (s.count < 4)
            s.points[std::size_t(s.count++)] = p.head<3>();
    }
    return s;
}

double pointTriangleDistance2(const Vec3 &p, const Vec3 &a, const Vec3 &b, const Vec3 &c) {
    // Ericson, Real-Time Collision Detection, 5.1.5: the closest point by Voronoi regions.
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return ap.squaredNorm();
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return bp.squaredNorm();
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return (p - (a + v * ab)).squaredNorm();
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return cp.squaredNorm();
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return (p - (a + w * ac)).squaredNorm();
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return (p - (b + w * (c - b))).squaredNorm();
    }
    const double denom = va + vb + vc;
    if (!(std::abs(denom) > 0)) // a degenerate triangle: its nearest corner
        return std::min({ap.squaredNorm(), bp.squaredNorm(), cp.squaredNorm()});
    const double v = vb / denom, w = vc / denom;
    return (p - (a + ab * v + ac * w)).squaredNorm();
}

/// Squared distance from p to the convex polygon of the section: the union of the triangles of
/// every three of its points is its convex hull, whatever their order around it.
double sectionDistance2(const Section &s, const Vec3 &p) {
    if (s.count == 3)
        return pointTriangleDistance2(p, s.points[0], s.points[1], s.points[2]);
    double best = std::numeric_limits<double>::infinity();
    for (int skip = 0; skip < 4; ++skip) {
        std::array<Vec3, 3> t;
        int n = 0;
        for (int k = 0; k < 4; ++k)
            if (k != skip)
                t[std::size_t(n++)] = s.points[std::size_t(k)];
        best = std::min(best, pointTriangleDistance2(p, t[0], t[1], t[2]));
    }
    return best;
}

std::array<Vec4, 4> viewCorners(const TetMesh4 &mesh, const Tet &tet, const Mat5 &objectToView) {
    std::array<Vec4, 4> v;
    for (std::size_t k = 0; k < 4; ++k)
        v[k] = transformPoint(objectToView, mesh.positions[tet[k]]);
    return v;
}

} // namespace

std::optional<std::uint32_t> pickSectionVertex(const TetMesh4 &mesh, const Mat5 &objectToView,
                                               const Vec3 &hit) {
    double bestDistance = std::numeric_limits<double>::infinity();
    std::optional<std::uint32_t> best;
    const Vec4 hit4(hit.x(), hit.y(), hit.z(), 0.0);
    for (const Tet &tet : mesh.tets) {
        const std::array<Vec4, 4> v = viewCorners(mesh, tet, objectToView);
        const Section s = cutOf(v);
        if (s.count < 3)
            continue;
        const double d = sectionDistance2(s, hit);
        if (!(d < bestDistance))
            continue;
        bestDistance = d;
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < 4; ++k) {
            const double dk = (v[k] - hit4).squaredNorm();
            if (dk < nearest || (dk == nearest && tet[k] < *best)) {
                nearest = dk;
                best = static_cast<std::uint32_t>(tet[k]);
            }
        }
    }
    return best;
}

std::vector<std::uint32_t> sectionVerticesInRectangle(const TetMesh4 &mesh,
                                                      const Mat5 &objectToView,
                                                      const ScreenProjector &toScreen,
                                                      const Vec2 &a, const Vec2 &b) {
    const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    std::vector<std::uint32_t> out;
    for (const Tet &tet : mesh.tets) {
        const Section s = cutOf(viewCorners(mesh, tet, objectToView));
        if (s.count < 3)
            continue;
        bool inside = true;
        for (int k = 0; k < s.count && inside; ++k) {
            const std::optional<Vec2> p = toScreen(s.points[std::size_t(k)]);
            inside =
                p && p->x() >= lo.x() && p->x() <= hi.x() && p->y() >= lo.y() && p->y() <= hi.y();
        }
        if (inside)
            for (Index v : tet)
                out.push_back(static_cast<std::uint32_t>(v));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<Marker> vertexMarkers(const TetMesh4 &mesh, const Mat5 &objectToView,
                                  std::span<const std::uint32_t> vertices, doc::NodeId shape) {
    std::vector<Marker> out;
    out.reserve(vertices.size());
    for (std::uint32_t v : vertices) {
        if (v >= mesh.vertexCount())
            continue;
        const Vec4 view = transformPoint(objectToView, mesh.positions[v]);
        Marker m;
        m.id = shape;
        m.position = view.head<3>();
        m.radius = kVertexMarkerRadius;
        m.color = kVertexMarkerColor;
        m.viewW = view.w();
        out.push_back(m);
    }
    return out;
}

} // namespace fourveo::viz
