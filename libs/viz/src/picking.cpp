#include <fourveo/viz/picking.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace fourveo::viz {

namespace {

/// Slab test: does the ray meet the box before `limit`? (Cheap rejection of whole objects.)
bool rayMeetsBox(const Ray &ray, const Vec3 &lo, const Vec3 &hi, double limit) {
    double t0 = 0, t1 = limit;
    for (int a = 0; a < 3; ++a) {
        const double inv = 1.0 / ray.direction[a]; // ±inf for an axis-parallel ray is fine
        double tNear = (lo[a] - ray.origin[a]) * inv, tFar = (hi[a] - ray.origin[a]) * inv;
        if (tNear > tFar)
            std::swap(tNear, tFar);
        // NaN (origin on a slab face of a parallel ray) keeps the box: the triangles decide.
        if (tNear > t0)
            t0 = tNear;
        if (tFar < t1)
            t1 = tFar;
        if (t0 > t1)
            return false;
    }
    return true;
}

} // namespace

std::optional<double> intersectTriangle(const Ray &ray, const Vec3 &a, const Vec3 &b,
                                        const Vec3 &c) {
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 p = ray.direction.cross(e2);
    const double det = e1.dot(p);
    if (!(std::abs(det) > 1e-300))
        return std::nullopt; // parallel to the plane, degenerate, or NaN
    const double inv = 1.0 / det;
    const Vec3 s = ray.origin - a;
    const double u = s.dot(p) * inv;
    if (u < 0 || u > 1)
        return std::nullopt;
    const Vec3 q = s.cross(e1);
    const double v = ray.direction.dot(q) * inv;
    if (v < 0 || u + v > 1)
        return std::nullopt;
    const double t = e2.dot(q) * inv;
    if (!(t > 0))
        return std::nullopt;
    return t;
}

std::optional<double> intersectSphere(const Ray &ray, const Vec3 &centre, double radius) {
    if (!(radius > 0))
        return std::nullopt;
    const Vec3 oc = ray.origin - centre;
    const double b = oc.dot(ray.direction);
    const double c = oc.squaredNorm() - radius * radius;
    if (c <= 0)
        return 0.0; // the origin is inside
    const double disc = b * b - c;
    if (!(disc >= 0) || b > 0)
        return std::nullopt; // misses, or the sphere is behind the origin
    return -b - std::sqrt(disc);
}

namespace {

/// The nearest triangle of `mesh` the ray meets closer than bestT (lowered to its distance).
std::optional<std::size_t> nearestTriangle(const Ray &ray, const TriMesh3 &mesh, double &bestT) {
    if (mesh.triangles.empty())
        return std::nullopt;
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Vec3 &p : mesh.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    if (!rayMeetsBox(ray, lo, hi, bestT))
        return std::nullopt;
    std::optional<std::size_t> nearest;
    const std::size_t nv = mesh.positions.size();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto &t = mesh.triangles[i];
        if (t[0] >= nv || t[1] >= nv || t[2] >= nv)
            continue; // a malformed mesh is not picked, and never read out of bounds
        const auto hit = intersectTriangle(ray, mesh.positions[t[0]], mesh.positions[t[1]],
                                           mesh.positions[t[2]]);
        if (hit && *hit < bestT) {
            bestT = *hit;
            nearest = i;
        }
    }
    return nearest;
}

} // namespace

std::optional<PickHit> pick(const Ray &ray, const FrameGeometry &geometry,
                            const std::vector<PickSphere> &spheres) {
    if (!ray.origin.allFinite() || !ray.direction.allFinite())
        return std::nullopt;
    PickHit best;
    double bestT = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < geometry.objects.size(); ++k) {
        const ObjectGeometry &object = geometry.objects[k];
        for (const bool inSection : {false, true}) {
            const TriMesh3 &mesh = inSection ? object.section : object.mesh;
            if (const auto element = nearestTriangle(ray, mesh, bestT)) {
                best.id = object.id;
                best.kind = PickHit::Kind::Triangle;
                best.object = k;
                best.element = *element;
                best.inSection = inSection;
            }
        }
    }
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const auto hit = intersectSphere(ray, spheres[i].centre, spheres[i].radius);
        if (hit && *hit <= bestT) {
            bestT = *hit;
            best.id = spheres[i].id;
            best.kind = PickHit::Kind::Sphere;
            best.object = i;
            best.element = 0;
            best.inSection = false;
        }
    }
    if (!std::isfinite(bestT))
        return std::nullopt;
    best.distance = bestT;
    best.point = ray.at(bestT);
    return best;
}

} // namespace fourveo::viz
