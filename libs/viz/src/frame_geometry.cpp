#include <fourveo/viz/frame_geometry.h>

#include <fourveo/math/view.h>
#include <fourveo/mesh/parallel_for.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/slice.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <thread>

namespace fourveo::viz {

const char *geometryModeName(GeometryMode mode) {
    switch (mode) {
    case GeometryMode::Slice:
        return "slice";
    case GeometryMode::Projection:
        return "projection";
    case GeometryMode::Both:
        return "both";
    }
    return "slice";
}

std::optional<GeometryMode> geometryModeFromName(const std::string &name) {
    for (const GeometryMode m : {GeometryMode::Slice, GeometryMode::Projection, GeometryMode::Both})
        if (name == geometryModeName(m))
            return m;
    return std::nullopt;
}

namespace {

GeometryMode modeOf(doc::DisplayMode mode) {
    switch (mode) {
    case doc::DisplayMode::Projection:
        return GeometryMode::Projection;
    case doc::DisplayMode::Both:
        return GeometryMode::Both;
    case doc::DisplayMode::Slice:
    case doc::DisplayMode::Hidden: // evaluate() leaves hidden shapes out
        break;
    }
    return GeometryMode::Slice;
}

/// A copy of `mesh` carrying `values` in its texture coordinates' u: the per-vertex attribute the
/// slicer interpolates along cut edges and the projector carries, so the heat needs no path of
/// its own through them.
PreparedMesh heatCarrier(const TetMesh4 &mesh, const std::vector<double> &values) {
    TetMesh4 copy = mesh;
    copy.texcoords.resize(copy.positions.size());
    for (std::size_t v = 0; v < values.size(); ++v)
        copy.texcoords[v] = Vec3(values[v], 0.0, 0.0);
    return PreparedMesh(std::move(copy));
}

/// The heat colour of every position of `mesh` from its carried u, which is then dropped.
void takeHeat(TriMesh3 &mesh, std::vector<doc::Color4> &colors) {
    colors.resize(mesh.texcoords.size());
    for (std::size_t i = 0; i < colors.size(); ++i)
        colors[i] = heatColor(mesh.texcoords[i].x());
    mesh.texcoords.clear();
}

void shapeGeometry(const doc::EvaluatedScene &scene, const doc::EvaluatedShape &shape,
                   const FrameGeometryOptions &options, ObjectGeometry &out) {
    out.id = shape.id;
    out.is3D = false;
    out.color = shape.color;
    out.mode = options.mode ? *options.mode : modeOf(shape.displayMode);
    out.colors.clear();
    out.sectionColors.clear();
    const bool heated = options.heat && options.heat->shape == shape.id &&
                        options.heat->values.size() == shape.mesh->mesh().vertexCount();
    std::optional<PreparedMesh> carrier;
    if (heated)
        carrier.emplace(heatCarrier(shape.mesh->mesh(), options.heat->values));
    const PreparedMesh &prepared = heated ? *carrier : shape.mesh->preparedMesh();
    const Mat5 objectToView = scene.view * shape.world;

    SliceOptions slicing;
    slicing.w = 0.0;
    slicing.normals = options.normals;
    slicing.texcoords = options.texcoords || heated;
    slicing.threads = options.threads;
    if (out.mode == GeometryMode::Slice) {
        slice(prepared, objectToView, slicing, out.mesh);
        out.section.clear();
        if (heated)
            takeHeat(out.mesh, out.colors);
        return;
    }
    ProjectionOptions projection;
    projection.kind = options.projection;
    projection.eyeDistance = scene.perspectiveDistance;
    projection.edges = options.edges;
    projection.cellFaces = true;
    projection.faceNormals = options.normals && options.projectionFaceNormals;
    projection.dropDegenerateFaces = options.dropDegenerateFaces;
    projection.slice = slicing;
    project(prepared, objectToView, projection, out.mesh);
    // The section lies at view w = 0, where a perspective projection scales by d/(d − 0) = 1;
    // an eye that is not above the 3D world sees nothing, the section included.
    const bool eyeSees = options.projection == ProjectionKind::Parallel ||
                         (scene.perspectiveDistance > kPerspectiveNearEpsilon &&
                          std::isfinite(scene.perspectiveDistance));
    if (out.mode == GeometryMode::Both && eyeSees)
        slice(prepared, objectToView, slicing, out.section);
    else
        out.section.clear();
    if (heated) {
        takeHeat(out.mesh, out.colors);
        takeHeat(out.section, out.sectionColors);
    }
}

} // namespace

void transformMesh3(const TriMesh3 &mesh, const Eigen::Matrix4d &transform, TriMesh3 &out) {
    const Eigen::Matrix3d linear = transform.topLeftCorner<3, 3>();
    const Vec3 offset = transform.topRightCorner<3, 1>();
    const double det = linear.determinant();

    out.positions.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        out.positions[i] = linear * mesh.positions[i] + offset;

    const bool mirrored = det < 0;
    out.triangles = mesh.triangles;
    if (mirrored)
        for (auto &t : out.triangles)
            std::swap(t[1], t[2]);

    // Normals follow the inverse transpose; a singular transform flattens the mesh and leaves no
    // meaningful normal, so they are dropped rather than written as NaN.
    out.normals.clear();
    out.triangleNormals.clear();
    if (!mesh.normals.empty() && det != 0.0 && std::isfinite(det)) {
        const Eigen::Matrix3d normalMatrix = linear.inverse().transpose();
        out.normals.resize(mesh.normals.size());
        for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
            const Vec3 n = normalMatrix * mesh.normals[i];
            const double length = n.norm();
            out.normals[i] = length > 0 ? Vec3(n / length) : Vec3(mesh.normals[i]);
        }
        out.triangleNormals = mesh.triangleNormals;
        if (mirrored)
            for (auto &t : out.triangleNormals)
                std::swap(t[1], t[2]);
    }
    out.texcoords = mesh.texcoords;
    out.segments = mesh.segments;
    out.triangleGroup = mesh.triangleGroup;
    out.topologyKey = 0; // a 3D object's lists are copied every time: they are small
}

namespace {

/// Whether the shapes should be computed side by side, one thread each, rather than one after
/// another with every thread on each: so when there are several and none holds most of the
/// tetrahedra (a grid of shapes: many short slices, each too small to split well).
bool shapesSideBySide(const doc::EvaluatedScene &scene, int threads) {
    if (threads < 2 || scene.shapes.size() < 2)
        return false;
    std::size_t total = 0, largest = 0;
    for (const doc::EvaluatedShape &shape : scene.shapes) {
        const std::size_t tets = shape.mesh->mesh().tets.size();
        total += tets;
        largest = std::max(largest, tets);
    }
    return 2 * largest <= total;
}

} // namespace

void computeFrameGeometry(const doc::EvaluatedScene &scene, const FrameGeometryOptions &options,
                          FrameGeometry &out) {
    // resize keeps the leading entries, and with them their meshes' buffers.
    out.objects.resize(scene.shapes.size() + scene.objects.size());
    const std::size_t shapes = scene.shapes.size();
    const int threads = options.threads > 0 ? options.threads
                                            : std::max(1, int(std::thread::hardware_concurrency()));
    if (shapesSideBySide(scene, threads)) {
        FrameGeometryOptions one = options;
        one.threads = 1;
        parallelFor(threads, shapes, 1, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
                shapeGeometry(scene, scene.shapes[i], one, out.objects[i]);
        });
    } else {
        for (std::size_t i = 0; i < shapes; ++i)
            shapeGeometry(scene, scene.shapes[i], options, out.objects[i]);
    }
    std::size_t k = shapes;
    for (const doc::EvaluatedObject3 &object : scene.objects) {
        ObjectGeometry &g = out.objects[k++];
        g.id = object.id;
        g.is3D = true;
        g.mode = GeometryMode::Slice;
        g.color = object.color;
        transformMesh3(*object.mesh, object.transform, g.mesh);
        g.section.clear();
        g.colors.clear();
        g.sectionColors.clear();
    }
}

FrameGeometry computeFrameGeometry(const doc::EvaluatedScene &scene,
                                   const FrameGeometryOptions &options) {
    FrameGeometry out;
    computeFrameGeometry(scene, options, out);
    return out;
}

} // namespace fourveo::viz
