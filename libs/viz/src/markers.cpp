#include <fourveo/viz/markers.h>

#include <fourveo/mesh/tetmesh4.h>

#include <Eigen/LU>

#include <cmath>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace fourveo::viz {

double markerRadius(double viewW) {
    const double d = std::abs(viewW);
    if (!std::isfinite(d))
        return kMarkerMinRadius;
    return kMarkerMinRadius + (kMarkerMaxRadius - kMarkerMinRadius) / (1.0 + d);
}

doc::Color4 markerColor(double viewW) {
    if (std::abs(viewW) <= kMarkerOnHyperplaneTolerance)
        return kMarkerOnColor;
    return viewW > 0 ? kMarkerAboveColor : kMarkerBelowColor;
}

Vec4 meshCentroid(const TetMesh4 &mesh) {
    const auto &p = mesh.positions;
    if (p.empty())
        return Vec4::Zero();
    // Everything relative to the bounding-box centre: the volume formula is exact for closed
    // boundaries wherever the reference lies, and a nearby reference keeps the determinants
    // free of cancellation for meshes far from the origin.
    Vec4 lo = p.front(), hi = p.front();
    for (const Vec4 &v : p) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const Vec4 ref = 0.5 * (lo + hi);
    // Each boundary tetrahedron and the reference span a 4-simplex of signed volume
    // det[v1−v0, v2−v0, v3−v0, v0−ref]/24 and centroid (ref + v0 + v1 + v2 + v3)/5; the signed
    // sum over a closed boundary is the solid's volume and volume-weighted centroid.
    double volume = 0.0;
    Vec4 moment = Vec4::Zero();
    const std::size_t n = p.size();
    for (const Tet &t : mesh.tets) {
        if (t[0] >= n || t[1] >= n || t[2] >= n || t[3] >= n)
            continue;
        const Vec4 a = p[t[0]] - ref, b = p[t[1]] - ref, c = p[t[2]] - ref, d = p[t[3]] - ref;
        Mat4 m;
        m << b - a, c - a, d - a, a;
        const double v = m.determinant();
        if (!std::isfinite(v))
            continue;
        volume += v;
        moment += v * (a + b + c + d);
    }
    const double extent = (hi - lo).maxCoeff();
    // 24·volume against the extent⁴ scale of one determinant: below this the boundary is open
    // or flat and the ratio means nothing.
    if (extent > 0 && std::abs(volume) > 1e-9 * std::pow(extent, 4) && moment.allFinite())
        return ref + moment / (5.0 * volume);
    Vec4 sum = Vec4::Zero();
    for (const Vec4 &v : p)
        sum += v - ref;
    return ref + sum / double(n);
}

namespace {

// Meshes are immutable and shared, so a mesh's centroid never changes: keep it next to a weak
// reference to the mesh. The weak pointer tells a live mesh from a new one at a reused address.
struct CentroidEntry {
    std::weak_ptr<const doc::SharedMesh4> mesh;
    Vec4 centroid;
};

struct CentroidCache {
    std::mutex mutex;
    std::unordered_map<const doc::SharedMesh4 *, CentroidEntry> entries;
    std::size_t sweepAt = 64;
};

CentroidCache &centroidCache() {
    static CentroidCache cache;
    return cache;
}

} // namespace

Vec4 shapeCentroid(const doc::Mesh4Ptr &mesh) {
    if (!mesh)
        return Vec4::Zero();
    CentroidCache &cache = centroidCache();
    {
        std::lock_guard lock(cache.mutex);
        const auto it = cache.entries.find(mesh.get());
        if (it != cache.entries.end() && it->second.mesh.lock() == mesh)
            return it->second.centroid;
    }
    // Computed outside the lock: two threads may both compute a new mesh once, with the same
    // result, instead of every other lookup waiting for an O(n) pass.
    const Vec4 centroid = meshCentroid(mesh->mesh());
    std::lock_guard lock(cache.mutex);
    cache.entries[mesh.get()] = CentroidEntry{mesh, centroid};
    if (cache.entries.size() >= cache.sweepAt) {
        std::erase_if(cache.entries, [](const auto &e) { return e.second.mesh.expired(); });
        cache.sweepAt = std::max<std::size_t>(64, 2 * cache.entries.size());
    }
    return centroid;
}

void computeMarkers(const doc::EvaluatedScene &scene, std::vector<Marker> &out) {
    out.clear();
    for (const doc::EvaluatedShape &shape : scene.shapes) {
        if (!shape.marker || !shape.mesh)
            continue;
        const Vec4 view =
            transformPoint(scene.view, transformPoint(shape.world, shapeCentroid(shape.mesh)));
        if (!view.allFinite())
            continue;
        Marker m;
        m.id = shape.id;
        m.position = view.head<3>(); // parallel to the hyperplane: drop view w
        m.viewW = view.w();
        m.radius = markerRadius(m.viewW);
        m.color = markerColor(m.viewW);
        out.push_back(m);
    }
}

std::vector<Marker> computeMarkers(const doc::EvaluatedScene &scene) {
    std::vector<Marker> out;
    computeMarkers(scene, out);
    return out;
}

} // namespace fourveo::viz
