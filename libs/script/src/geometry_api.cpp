// Geometry: the evaluated scene at a frame as one flat triangle list, for numpy and Blender.
#include "handles.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/viz/frame_geometry.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

using namespace fourveo;
using script::fail;

namespace fourveo::script {

// Appends one object's mesh: positions once, triangles renumbered, a normal per corner (the
// mesh's own where it has them, else the triangle's face normal).
void appendTriangles(const TriMesh3 &mesh, fv_node_id node, fv_geometry &out) {
    if (mesh.triangles.empty())
        return;
    const std::size_t base = out.positions.size() / 3;
    if (out.objects.empty() || out.objects.back().node != node || node == 0)
        out.objects.push_back({node, base, 0, out.triangleNodes.size(), 0});
    fv_geometry::Object &object = out.objects.back();
    const auto objectBase = static_cast<std::uint32_t>(base - object.firstVertex);
    // Blender's axes: (x, y, z) → (x, −z, y), a rotation, for positions and normals alike.
    auto put = [&](std::vector<float> &to, const Vec3 &v) {
        const double y = out.zUp ? -v.z() : v.y(), z = out.zUp ? v.y() : v.z();
        for (const double c : {v.x(), y, z})
            to.push_back(std::isfinite(c) ? static_cast<float>(c) : 0.f);
    };
    // Sized once: these arrays are as long as the mesh is.
    out.positions.reserve(out.positions.size() + 3 * mesh.positions.size());
    out.triangles.reserve(out.triangles.size() + 3 * mesh.triangles.size());
    out.localTriangles.reserve(out.localTriangles.size() + 3 * mesh.triangles.size());
    out.cornerNormals.reserve(out.cornerNormals.size() + 9 * mesh.triangles.size());
    out.triangleNodes.reserve(out.triangleNodes.size() + mesh.triangles.size());
    for (const Vec3 &p : mesh.positions)
        put(out.positions, p);
    const bool cornerNormals = mesh.triangleNormals.size() == mesh.triangles.size();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto &tri = mesh.triangles[t];
        for (int c = 0; c < 3; ++c) {
            out.triangles.push_back(static_cast<std::uint32_t>(base) + tri[c]);
            out.localTriangles.push_back(objectBase + tri[c]);
        }
        out.triangleNodes.push_back(node);
        // The face's own normal only for a corner the mesh gives none (the slicer gives them).
        std::optional<Vec3> face;
        for (int c = 0; c < 3; ++c) {
            if (cornerNormals && mesh.triangleNormals[t][c] < mesh.normals.size()) {
                put(out.cornerNormals, mesh.normals[mesh.triangleNormals[t][c]]);
            } else if (mesh.normals.size() == mesh.positions.size()) {
                put(out.cornerNormals, mesh.normals[tri[c]]);
            } else {
                if (!face)
                    face = (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                               .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]])
                               .normalized();
                put(out.cornerNormals, *face);
            }
        }
    }
    object.vertexCount += mesh.positions.size();
    object.triangleCount += mesh.triangles.size();
}

namespace {

// The scene's geometry at `frame`, as fv_scene_geometry makes it (without velocities).
std::unique_ptr<fv_geometry> frameGeometry(const doc::Scene &scene, double frame,
                                           const viz::FrameGeometryOptions &options, bool zUp) {
    const doc::EvaluatedScene evaluated = doc::evaluate(scene, frame);
    const viz::FrameGeometry geometry = viz::computeFrameGeometry(evaluated, options);
    auto out = std::make_unique<fv_geometry>();
    out->zUp = zUp;
    for (const viz::ObjectGeometry &object : geometry.objects) {
        appendTriangles(object.mesh, object.id, *out);
        appendTriangles(object.section, object.id, *out);
    }
    return out;
}

// Whether object `index` has the same node and triangles in both.
bool sameTopology(const fv_geometry &a, const fv_geometry &b, std::size_t index) {
    if (index >= b.objects.size())
        return false;
    const fv_geometry::Object &x = a.objects[index], &y = b.objects[index];
    if (x.node != y.node || x.vertexCount != y.vertexCount || x.triangleCount != y.triangleCount)
        return false;
    return std::equal(a.localTriangles.begin() + std::ptrdiff_t(3 * x.firstTriangle),
                      a.localTriangles.begin() +
                          std::ptrdiff_t(3 * (x.firstTriangle + x.triangleCount)),
                      b.localTriangles.begin() + std::ptrdiff_t(3 * y.firstTriangle));
}

} // namespace

// Velocities by finite difference: the same geometry a hundredth of a frame later, or earlier
// when an object's triangles differ there; zero for an object that differs both ways.
void addVelocities(const doc::Scene &scene, double frame, const viz::FrameGeometryOptions &options,
                   fv_geometry &out) {
    constexpr double kStep = 0.01; // frames
    const double fps = scene.timeSettings().fps > 0 ? scene.timeSettings().fps : 24.0;
    out.velocities.assign(out.positions.size(), 0.f);
    const std::unique_ptr<fv_geometry> later =
        frameGeometry(scene, frame + kStep, options, out.zUp);
    std::unique_ptr<fv_geometry> earlier;
    for (std::size_t i = 0; i < out.objects.size(); ++i) {
        const fv_geometry *other = later.get();
        double seconds = kStep / fps;
        if (!sameTopology(out, *later, i)) {
            if (!earlier)
                earlier = frameGeometry(scene, frame - kStep, options, out.zUp);
            if (!sameTopology(out, *earlier, i))
                continue;
            other = earlier.get();
            seconds = -seconds;
        }
        const fv_geometry::Object &mine = out.objects[i], &theirs = other->objects[i];
        for (std::size_t k = 0; k < 3 * mine.vertexCount; ++k) {
            const double d = double(other->positions[3 * theirs.firstVertex + k]) -
                             double(out.positions[3 * mine.firstVertex + k]);
            out.velocities[3 * mine.firstVertex + k] = static_cast<float>(d / seconds);
        }
    }
}

} // namespace fourveo::script

extern "C" {

fv_geometry *fv_scene_geometry(const fv_scene *scene, double frame, const char *mode, int flags) {
    if (!std::isfinite(frame))
        return fail("geometry: frame " + std::to_string(frame) + " is not a number",
                    static_cast<fv_geometry *>(nullptr));
    viz::FrameGeometryOptions options;
    if (mode && *mode) {
        options.mode = viz::geometryModeFromName(mode);
        if (!options.mode)
            return fail("geometry: no mode '" + std::string(mode) + "' (slice, projection or both)",
                        static_cast<fv_geometry *>(nullptr));
    }
    options.edges = false;
    std::unique_ptr<fv_geometry> out =
        script::frameGeometry(*scene->scene, frame, options, (flags & FV_GEOMETRY_Z_UP) != 0);
    if (flags & FV_GEOMETRY_VELOCITIES)
        script::addVelocities(*scene->scene, frame, options, *out);
    return out.release();
}

void fv_geometry_free(fv_geometry *geometry) {
    delete geometry;
}

size_t fv_geometry_vertex_count(const fv_geometry *geometry) {
    return geometry->positions.size() / 3;
}

size_t fv_geometry_triangle_count(const fv_geometry *geometry) {
    return geometry->triangleNodes.size();
}

const float *fv_geometry_positions(const fv_geometry *geometry) {
    return geometry->positions.data();
}

const uint32_t *fv_geometry_triangles(const fv_geometry *geometry) {
    return geometry->triangles.data();
}

const float *fv_geometry_velocities(const fv_geometry *geometry) {
    return geometry->velocities.empty() ? nullptr : geometry->velocities.data();
}

const float *fv_geometry_corner_normals(const fv_geometry *geometry) {
    return geometry->cornerNormals.data();
}

const fv_node_id *fv_geometry_triangle_nodes(const fv_geometry *geometry) {
    return geometry->triangleNodes.data();
}

const uint32_t *fv_geometry_local_triangles(const fv_geometry *geometry) {
    return geometry->localTriangles.data();
}

size_t fv_geometry_object_count(const fv_geometry *geometry) {
    return geometry->objects.size();
}

int fv_geometry_object(const fv_geometry *geometry, size_t index, fv_node_id *node,
                       size_t *firstVertex, size_t *vertexCount, size_t *firstTriangle,
                       size_t *triangleCount) {
    if (index >= geometry->objects.size())
        return fail("geometry: no object " + std::to_string(index) + " (there are " +
                        std::to_string(geometry->objects.size()) + ")",
                    -1);
    const fv_geometry::Object &object = geometry->objects[index];
    *node = object.node;
    *firstVertex = object.firstVertex;
    *vertexCount = object.vertexCount;
    *firstTriangle = object.firstTriangle;
    *triangleCount = object.triangleCount;
    return 0;
}

} // extern "C"
