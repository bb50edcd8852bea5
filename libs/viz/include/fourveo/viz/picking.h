#pragma once
// Picking: the closest thing a ray hits in a frame's geometry (every object's triangles: slices,
// projection cell faces, 3D objects; both sides count, projections are translucent) and in
// optional spheres (projected markers). A plain loop over triangles with a per-object box test
// first: a 1M-tetrahedron slice has a few hundred thousand triangles, a few milliseconds.
#include <fourveo/viz/camera3.h>
#include <fourveo/viz/frame_geometry.h>

#include <optional>
#include <vector>

namespace fourveo::viz {

/// A pickable sphere, e.g. a projected marker (viz::Marker's position and radius).
struct PickSphere {
    doc::NodeId id = doc::kNoNode;
    Vec3 centre = Vec3::Zero();
    double radius = 0.0;
};

struct PickHit {
    doc::NodeId id = doc::kNoNode;
    double distance = 0.0; ///< along the ray (the ray's direction is unit length)
    Vec3 point = Vec3::Zero();
    enum class Kind { Triangle, Sphere } kind = Kind::Triangle;
    /// Kind::Triangle: index into FrameGeometry::objects and into the triangles of that object's
    /// mesh, or of its section when `inSection`. Kind::Sphere: index into the spheres.
    std::size_t object = 0;
    std::size_t element = 0;
    bool inSection = false;
};

/// The nearest hit in front of the ray origin (distance > 0; 0 inside a sphere), or nullopt on
/// empty space.
/// On equal distances a sphere wins over a triangle (a marker sits inside its object's slice).
std::optional<PickHit> pick(const Ray &ray, const FrameGeometry &geometry,
                            const std::vector<PickSphere> &spheres = {});

/// Ray–triangle intersection (Möller–Trumbore), both sides; the ray parameter or nullopt.
std::optional<double> intersectTriangle(const Ray &ray, const Vec3 &a, const Vec3 &b,
                                        const Vec3 &c);
/// Ray–sphere intersection: the first parameter ≥ 0 (0 when the origin is inside), or nullopt.
std::optional<double> intersectSphere(const Ray &ray, const Vec3 &centre, double radius);

} // namespace fourveo::viz
