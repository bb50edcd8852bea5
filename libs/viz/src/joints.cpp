#include <fourveo/viz/joints.h>

#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/viz/markers.h>
#include <fourveo/viz/render_buffers.h>

#include <fourveo/math/transform.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

namespace fourveo::viz {

void computeJoints(const doc::Scene &scene, const doc::EvaluatedScene &frame,
                   const std::function<bool(doc::NodeId)> &selected, JointDrawing &out) {
    out.joints.clear();
    out.bones.clear();
    // frame.nodes is ordered by id, so the joints are too: a parent is found by binary search.
    for (const doc::EvaluatedNode &n : frame.nodes) {
        if (n.type != doc::NodeType::Joint4 || !n.visible)
            continue;
        const doc::Node *node = scene.node(n.id);
        if (!node)
            continue;
        const Vec4 view = transformPoint(frame.view, Vec4(n.world.topRightCorner<4, 1>()));
        if (!view.allFinite())
            continue;
        JointMarker j;
        j.id = n.id;
        j.position = view.head<3>();
        j.viewW = view.w();
        const double radius = node->joint().radius;
        j.radius = kJointMarkerScale * (std::isfinite(radius) && radius > 0 ? radius : 0.5);
        j.selected = selected && selected(n.id);
        j.color = j.selected ? kJointSelectedColor : markerColor(j.viewW);
        out.joints.push_back(j);
    }
    auto find = [&](doc::NodeId id) -> const JointMarker * {
        const auto it =
            std::lower_bound(out.joints.begin(), out.joints.end(), id,
                             [](const JointMarker &j, doc::NodeId value) { return j.id < value; });
        return it != out.joints.end() && it->id == id ? &*it : nullptr;
    };
    for (const doc::EvaluatedNode &n : frame.nodes) {
        if (n.type != doc::NodeType::Joint4 || n.parent == doc::kNoNode)
            continue;
        const JointMarker *child = find(n.id);
        const JointMarker *parent = child ? find(n.parent) : nullptr;
        if (!parent)
            continue; // hidden, gone, or not a joint: no bone
        Bone b;
        b.parent = parent->id;
        b.child = child->id;
        b.start = parent->position;
        b.end = child->position;
        const double length = (b.end - b.start).norm();
        b.width = std::min(kBoneWidthFraction * length, parent->radius);
        b.color = parent->selected ? kJointSelectedColor : kBoneColor;
        out.bones.push_back(b);
    }
}

JointDrawing computeJoints(const doc::Scene &scene, const doc::EvaluatedScene &frame,
                           const std::function<bool(doc::NodeId)> &selected) {
    JointDrawing out;
    computeJoints(scene, frame, selected, out);
    return out;
}

namespace {

void pushTriangle(std::vector<float> &out, const Vec3 &a, const Vec3 &b, const Vec3 &c,
                  const doc::Color4 &color) {
    Vec3 normal = (b - a).cross(c - a);
    const double length = normal.norm();
    normal = length > 0 ? Vec3(normal / length) : Vec3(0, 1, 0);
    for (const Vec3 *p : {&a, &b, &c})
        out.insert(out.end(), {float(p->x()), float(p->y()), float(p->z()), float(normal.x()),
                               float(normal.y()), float(normal.z()), float(color[0]),
                               float(color[1]), float(color[2]), float(color[3])});
}

/// Two unit vectors perpendicular to `axis` (unit) and to each other.
void perpendiculars(const Vec3 &axis, Vec3 &u, Vec3 &v) {
    const Vec3 helper = std::abs(axis.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    u = axis.cross(helper).normalized();
    v = axis.cross(u);
}

/// A double pyramid from `tip0` to `tip1` around the ring `ring` (4 points, in order): 8 faces,
/// wound outwards.
void pushDoublePyramid(std::vector<float> &out, const Vec3 &tip0, const Vec3 &tip1,
                       const std::array<Vec3, 4> &ring, const doc::Color4 &color) {
    for (std::size_t k = 0; k < 4; ++k) {
        const Vec3 &a = ring[k], &b = ring[(k + 1) % 4];
        pushTriangle(out, tip0, b, a, color);
        pushTriangle(out, tip1, a, b, color);
    }
}

} // namespace

void buildJointTriangles(const JointDrawing &drawing, std::vector<float> &out) {
    out.clear();
    out.reserve((drawing.joints.size() + drawing.bones.size()) * 8 * 3 * kSolidStride);
    for (const JointMarker &j : drawing.joints) {
        const Vec3 &c = j.position;
        const double r = j.radius;
        const std::array<Vec3, 4> ring{Vec3(c + Vec3(r, 0, 0)), Vec3(c + Vec3(0, 0, -r)),
                                       Vec3(c + Vec3(-r, 0, 0)), Vec3(c + Vec3(0, 0, r))};
        pushDoublePyramid(out, Vec3(c - Vec3(0, r, 0)), Vec3(c + Vec3(0, r, 0)), ring, j.color);
    }
    for (const Bone &b : drawing.bones) {
        const Vec3 d = b.end - b.start;
        const double length = d.norm();
        if (!(length > 1e-12) || !(b.width > 0))
            continue; // a child on its parent: the joint's octahedron shows it
        const Vec3 axis = d / length;
        Vec3 u, v;
        perpendiculars(axis, u, v);
        const Vec3 m = b.start + kBoneWidestAt * d;
        const double w = b.width;
        const std::array<Vec3, 4> ring{Vec3(m + w * u), Vec3(m + w * v), Vec3(m - w * u),
                                       Vec3(m - w * v)};
        pushDoublePyramid(out, b.start, b.end, ring, b.color);
    }
}

void appendJointPickSpheres(const JointDrawing &drawing, std::vector<PickSphere> &out) {
    for (const JointMarker &j : drawing.joints)
        out.push_back({j.id, j.position, j.radius});
}

std::optional<Vec4> hyperplanePoint(const Camera3 &camera, const Mat5 &view, double px, double py,
                                    double width, double height) {
    const Ray ray = camera.rayThrough(px, py, width, height);
    const Vec3 normal = camera.forward();
    const double along = ray.direction.dot(normal);
    if (!(along > 1e-12))
        return std::nullopt;
    const double t = (camera.target - ray.origin).dot(normal) / along;
    if (!(t > 0))
        return std::nullopt;
    const Vec3 p = ray.at(t);
    const Vec4 world = transformPoint(inverseAffine(view), Vec4(p.x(), p.y(), p.z(), 0.0));
    if (!world.allFinite())
        return std::nullopt;
    return world;
}

} // namespace fourveo::viz
