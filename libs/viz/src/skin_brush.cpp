#include <fourveo/viz/skin_brush.h>

#include <fourveo/math/transform.h>
#include <fourveo/viz/picking.h>

#include <cmath>

namespace fourveo::viz {

std::vector<std::uint32_t> brushVertices(const TetMesh4 &mesh, const Mat5 &objectToView,
                                         const Vec4 &centre, double radius) {
    std::vector<std::uint32_t> out;
    if (!std::isfinite(radius) || radius < 0.0)
        return out;
    const std::size_t n = mesh.vertexCount();
    // View w of every vertex: the fourth row of the affine map.
    const Eigen::Matrix<double, 1, 4> wRow = objectToView.block<1, 4>(3, 0);
    const double wOffset = objectToView(3, 4);
    std::vector<char> above(n);
    for (std::size_t v = 0; v < n; ++v)
        above[v] = wRow.dot(mesh.positions[v]) + wOffset >= 0.0;
    const double r2 = radius * radius;
    std::vector<char> taken(n, 0);
    for (const Tet &t : mesh.tets) {
        if (t[0] >= n || t[1] >= n || t[2] >= n || t[3] >= n)
            continue;
        const int count = above[t[0]] + above[t[1]] + above[t[2]] + above[t[3]];
        if (count == 0 || count == 4)
            continue; // entirely on one side: not part of the cross-section
        for (const Index v : t)
            if (!taken[v] && (mesh.positions[v] - centre).squaredNorm() <= r2)
                taken[v] = 1;
    }
    for (std::size_t v = 0; v < n; ++v)
        if (taken[v])
            out.push_back(std::uint32_t(v));
    return out;
}

std::optional<BrushHit> brushHit(const Ray &ray, const FrameGeometry &geometry, const Mat5 &view) {
    std::optional<BrushHit> best;
    double nearest = 0.0;
    for (const ObjectGeometry &object : geometry.objects) {
        if (object.is3D || object.mode == GeometryMode::Projection)
            continue;
        const TriMesh3 &section = object.mode == GeometryMode::Slice ? object.mesh : object.section;
        for (const auto &t : section.triangles) {
            const auto hit = intersectTriangle(ray, section.positions[t[0]],
                                               section.positions[t[1]], section.positions[t[2]]);
            if (!hit || *hit <= 0.0 || (best && *hit >= nearest))
                continue;
            nearest = *hit;
            best = BrushHit{object.id, ray.at(*hit), Vec4::Zero()};
        }
    }
    if (!best)
        return best;
    const Vec3 &p = best->point;
    best->world = transformPoint(inverseAffine(view), Vec4(p.x(), p.y(), p.z(), 0.0));
    if (!best->world.allFinite())
        return std::nullopt;
    return best;
}

} // namespace fourveo::viz
