// Geometry: the evaluated scene at a frame as one flat triangle list, for numpy and Blender.
#include "handles.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/viz/frame_geometry.h>

#include <Eigen/Geometry>

#include <cmath>

using namespace fourveo;
using script::fail;

namespace fourveo::script {

// Appends one object's mesh: positions once, triangles renumbered, a normal per corner (the
// mesh's own where it has them, else the triangle's face normal).
void appendTriangles(const TriMesh3 &mesh, fv_node_id node, fv_geometry &out) {
    const auto base = static_cast<std::uint32_t>(out.positions.size() / 3);
    for (const Vec3 &p : mesh.positions) {
        out.positions.push_back(static_cast<float>(p.x()));
        out.positions.push_back(static_cast<float>(p.y()));
        out.positions.push_back(static_cast<float>(p.z()));
    }
    const bool cornerNormals = mesh.triangleNormals.size() == mesh.triangles.size();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto &tri = mesh.triangles[t];
        for (int c = 0; c < 3; ++c)
            out.triangles.push_back(base + tri[c]);
        out.triangleNodes.push_back(node);
        const Vec3 face = (mesh.positions[tri[1]] - mesh.positions[tri[0]])
                              .cross(mesh.positions[tri[2]] - mesh.positions[tri[0]])
                              .normalized();
        for (int c = 0; c < 3; ++c) {
            Vec3 n = face;
            if (cornerNormals && mesh.triangleNormals[t][c] < mesh.normals.size())
                n = mesh.normals[mesh.triangleNormals[t][c]];
            else if (mesh.normals.size() == mesh.positions.size())
                n = mesh.normals[tri[c]];
            for (int a = 0; a < 3; ++a)
                out.cornerNormals.push_back(std::isfinite(n[a]) ? static_cast<float>(n[a]) : 0.f);
        }
    }
}

} // namespace fourveo::script

extern "C" {

fv_geometry *fv_scene_geometry(const fv_scene *scene, double frame, const char *mode) {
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
    const doc::EvaluatedScene evaluated = doc::evaluate(*scene->scene, frame);
    const viz::FrameGeometry geometry = viz::computeFrameGeometry(evaluated, options);
    auto out = std::make_unique<fv_geometry>();
    for (const viz::ObjectGeometry &object : geometry.objects) {
        script::appendTriangles(object.mesh, object.id, *out);
        script::appendTriangles(object.section, object.id, *out);
    }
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

const float *fv_geometry_corner_normals(const fv_geometry *geometry) {
    return geometry->cornerNormals.data();
}

const fv_node_id *fv_geometry_triangle_nodes(const fv_geometry *geometry) {
    return geometry->triangleNodes.data();
}

} // extern "C"
