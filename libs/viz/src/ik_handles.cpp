#include <fourveo/viz/ik_handles.h>

#include <fourveo/document/channels.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/viz/joints.h>
#include <fourveo/viz/render_buffers.h>

#include <fourveo/math/transform.h>

namespace fourveo::viz {

void computeIkHandles(const doc::Scene &scene, const doc::EvaluatedScene &frame,
                      const std::function<bool(doc::NodeId)> &selected,
                      std::vector<IkHandleMarker> &out) {
    out.clear();
    for (const doc::EvaluatedNode &n : frame.nodes) {
        if (n.type != doc::NodeType::IkHandle4 || !n.visible)
            continue;
        const doc::Node *node = scene.node(n.id);
        const doc::EvaluatedNode *root = node ? frame.find(node->ikHandle().root) : nullptr;
        if (!root)
            continue;
        // The pole vector is world space, relative to the root joint (channels.h).
        Vec4 pole;
        for (int k = 0; k < 4; ++k)
            pole[k] = node->valueAt(doc::Channel(int(doc::Channel::PoleVectorX) + k), frame.frame);
        const Vec4 rootWorld = root->world.topRightCorner<4, 1>();
        const Vec4 goal = transformPoint(frame.view, Vec4(n.world.topRightCorner<4, 1>()));
        const Vec4 rootView = transformPoint(frame.view, rootWorld);
        const Vec4 poleView = transformPoint(frame.view, Vec4(rootWorld + pole));
        if (!goal.allFinite() || !rootView.allFinite() || !poleView.allFinite())
            continue;
        IkHandleMarker h;
        h.id = n.id;
        h.root = root->id;
        h.goal = goal.head<3>();
        h.goalViewW = goal.w();
        h.rootPosition = rootView.head<3>();
        h.poleEnd = poleView.head<3>();
        h.selected = selected && selected(n.id);
        h.color = h.selected ? kJointSelectedColor : kIkHandleColor;
        out.push_back(h);
    }
}

std::vector<IkHandleMarker> computeIkHandles(const doc::Scene &scene,
                                             const doc::EvaluatedScene &frame,
                                             const std::function<bool(doc::NodeId)> &selected) {
    std::vector<IkHandleMarker> out;
    computeIkHandles(scene, frame, selected, out);
    return out;
}

namespace {

void pushLine(std::vector<float> &out, const Vec3 &a, const Vec3 &b, const doc::Color4 &c) {
    for (const Vec3 *p : {&a, &b})
        out.insert(out.end(), {float(p->x()), float(p->y()), float(p->z()), float(c[0]),
                               float(c[1]), float(c[2]), float(c[3])});
}

} // namespace

void buildIkHandleLines(const std::vector<IkHandleMarker> &handles, std::vector<float> &out) {
    out.clear();
    out.reserve(handles.size() * 5 * 2 * kLineStride);
    for (const IkHandleMarker &h : handles) {
        for (int a = 0; a < 3; ++a) {
            const Vec3 arm = kIkGoalRadius * Vec3::Unit(a);
            pushLine(out, h.goal - arm, h.goal + arm, h.color);
        }
        pushLine(out, h.rootPosition, h.goal, h.color);
        // The pole keeps its own colour: it is a direction, not part of the selection.
        pushLine(out, h.rootPosition, h.poleEnd, kIkPoleColor);
    }
}

void appendIkHandlePickSpheres(const std::vector<IkHandleMarker> &handles,
                               std::vector<PickSphere> &out) {
    for (const IkHandleMarker &h : handles)
        out.push_back({h.id, h.goal, kIkGoalRadius});
}

} // namespace fourveo::viz
