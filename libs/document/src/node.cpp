#include <fourveo/document/node.h>

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/math/rotor4.h>
#include <fourveo/math/transform.h>
#include <fourveo/rig/joint.h>

#include <algorithm>

namespace fourveo::doc {

Animation Animation::defaults() {
    Animation a;
    for (int i = 0; i < kChannelCount; ++i)
        a.values[i] = channelInfo(channelAt(i)).defaultValue;
    return a;
}

namespace {

bool sameTangent(const anim::Tangent &a, const anim::Tangent &b) {
    return a.type == b.type && a.x == b.x && a.y == b.y;
}

} // namespace

bool sameCurve(const anim::Curve *a, const anim::Curve *b) {
    if (a == b)
        return true;
    if (!a || !b)
        return false;
    if (a->isWeighted() != b->isWeighted() || a->preInfinity() != b->preInfinity() ||
        a->postInfinity() != b->postInfinity() || a->size() != b->size())
        return false;
    for (std::size_t i = 0; i < a->size(); ++i) {
        const anim::Key &ka = a->key(i);
        const anim::Key &kb = b->key(i);
        if (ka.frame != kb.frame || ka.value != kb.value || ka.broken != kb.broken ||
            !sameTangent(ka.in, kb.in) || !sameTangent(ka.out, kb.out))
            return false;
    }
    return true;
}

bool sameRotorTrack(const anim::RotorTrack *a, const anim::RotorTrack *b) {
    if (a == b)
        return true;
    if (!a || !b || a->size() != b->size())
        return false;
    for (std::size_t i = 0; i < a->size(); ++i) {
        const anim::RotorKey &ka = a->keys()[i];
        const anim::RotorKey &kb = b->keys()[i];
        if (ka.frame != kb.frame || ka.rotor.left().coeffs() != kb.rotor.left().coeffs() ||
            ka.rotor.right().coeffs() != kb.rotor.right().coeffs())
            return false;
    }
    return true;
}

bool sameUnkeyed(const UnkeyedValues &a, const UnkeyedValues &b) {
    if (a.empty() && b.empty())
        return true;
    if (a.frame != b.frame || a.channels != b.channels)
        return false;
    for (int i = 0; i < kChannelCount; ++i)
        if (a.channels[i] && a.values[i] != b.values[i])
            return false;
    if (!a.orientation || !b.orientation)
        return a.orientation == b.orientation;
    return a.orientation->left().coeffs() == b.orientation->left().coeffs() &&
           a.orientation->right().coeffs() == b.orientation->right().coeffs();
}

bool sameAnimation(const Animation &a, const Animation &b) {
    if (a.values != b.values || a.locked != b.locked || a.rotationMode != b.rotationMode ||
        !sameRotorTrack(a.rotorTrack.get(), b.rotorTrack.get()) ||
        !sameUnkeyed(a.unkeyed, b.unkeyed))
        return false;
    for (int i = 0; i < kChannelCount; ++i)
        if (!sameCurve(a.curves[i].get(), b.curves[i].get()))
            return false;
    return true;
}

Rotor4 JointAttributes::orientRotor() const {
    PlaneAngles angles;
    for (int k = 0; k < kPlaneCount; ++k)
        angles[k] = degToRad(orient[std::size_t(k)]);
    return Rotor4::fromPlaneAngles(angles);
}

Node::Node(NodeId id, NodeType type, std::string name)
    : m_id(id)
    , m_type(type)
    , m_name(std::move(name))
    , m_animation(Animation::defaults()) {}

Node::~Node() = default;

NodeId Node::parentId() const {
    return m_parent ? m_parent->m_id : kNoNode;
}

int Node::indexInParent() const {
    if (!m_parent)
        return -1;
    const auto &siblings = m_parent->m_children;
    for (std::size_t i = 0; i < siblings.size(); ++i)
        if (siblings[i].get() == this)
            return int(i);
    return -1;
}

bool Node::isAncestorOf(const Node &other) const {
    for (const Node *n = &other; n; n = n->m_parent)
        if (n == this)
            return true;
    return false;
}

const anim::Curve *Node::curve(Channel channel) const {
    return m_animation.curves[channelIndex(channel)].get();
}

double Node::valueAt(Channel channel, double frame) const {
    if (const double *unkeyed = m_animation.unkeyed.at(channel, frame))
        return *unkeyed;
    const int i = channelIndex(channel);
    const anim::Curve *c = m_animation.curves[i].get();
    if (!c)
        return m_animation.values[i];
    return sanitizeCurveValue(channel, anim::evaluateCurve(*c, frame));
}

Rotor4 Node::orientationAt(double frame) const {
    if (m_animation.rotationMode == RotationMode::Rotor && m_animation.rotorTrack) {
        const UnkeyedValues &unkeyed = m_animation.unkeyed;
        if (unkeyed.orientation && unkeyed.frame == frame)
            return *unkeyed.orientation;
        return m_animation.rotorTrack->evaluate(frame);
    }
    PlaneAngles angles;
    for (int k = 0; k < kPlaneCount; ++k)
        angles[k] = degToRad(valueAt(channelAt(channelIndex(Channel::Rxy) + k), frame));
    return Rotor4::fromPlaneAngles(angles);
}

Mat5 Node::localMatrix(double frame) const {
    // Channels a node type lacks stay at their defaults (the commands refuse them), so one
    // formula serves every type: a 3D object's w row stays the identity, a camera's T·R.
    auto at = [&](Channel c) { return valueAt(c, frame); };
    const Vec4 t(at(Channel::Tx), at(Channel::Ty), at(Channel::Tz), at(Channel::Tw));
    const Vec4 s(at(Channel::Sx), at(Channel::Sy), at(Channel::Sz), at(Channel::Sw));
    if (m_type == NodeType::Joint4)
        return rig::jointLocalMatrix({t, m_joint.orientRotor(), orientationAt(frame), s});
    ShearCoefficients h;
    for (int k = 0; k < kPlaneCount; ++k)
        h[k] = at(channelAt(channelIndex(Channel::Hxy) + k));
    Mat4 rotation;
    if (m_animation.rotationMode == RotationMode::Rotor && m_animation.rotorTrack) {
        rotation = orientationAt(frame).toMatrix();
    } else {
        PlaneAngles angles;
        for (int k = 0; k < kPlaneCount; ++k)
            angles[k] = degToRad(at(channelAt(channelIndex(Channel::Rxy) + k)));
        rotation = rotationMatrix(angles);
    }
    // L = R·H·S column by column: column j of H·S is s_j·(column j of H).
    const Mat4 shear = shearMatrix(h);
    Mat5 m = Mat5::Identity();
    m.topLeftCorner<4, 4>() = rotation * shear * s.asDiagonal();
    m.topRightCorner<4, 1>() = t;
    return m;
}

} // namespace fourveo::doc
