#include "edit_rules.h"
#include "message.h"

#include <fourveo/document/scene.h>

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/math/transform.h>

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fourveo::doc {

bool canParent(const Node &parent, NodeType childType) {
    if (parent.id() == kNoNode) // the root
        return true;
    // A skeleton hangs from the root, a group or another joint (not from a shape or camera).
    if (childType == NodeType::Joint4)
        return parent.type() == NodeType::Group || parent.type() == NodeType::Joint4;
    const bool parentIs3d = parent.type() == NodeType::Object3;
    const bool childIs3d = childType == NodeType::Object3;
    return parentIs3d == childIs3d;
}

bool topMostNodes(const Scene &scene, const std::vector<NodeId> &ids, std::vector<NodeId> &out,
                  std::string &error) {
    out.clear();
    if (ids.empty()) {
        error = message(QT_TRANSLATE_NOOP("fourveo::doc", "no nodes given"));
        return false;
    }
    for (NodeId id : ids) {
        if (id == kNoNode || !scene.node(id)) {
            error = message(QT_TRANSLATE_NOOP("fourveo::doc", "no node %1"), {std::to_string(id)});
            return false;
        }
    }
    for (NodeId id : ids) {
        if (std::find(out.begin(), out.end(), id) != out.end())
            continue;
        const Node *node = scene.node(id);
        bool nested = false;
        for (NodeId other : ids)
            if (other != id && scene.node(other)->isAncestorOf(*node))
                nested = true;
        if (!nested)
            out.push_back(id);
    }
    return true;
}

void writeChannel(Animation &animation, Channel channel, double frame, double value) {
    const int i = channelIndex(channel);
    if (animation.curves[i]) {
        auto curve = std::make_shared<anim::Curve>(*animation.curves[i]);
        curve->setKey(frame, value);
        animation.curves[i] = std::move(curve);
    } else {
        animation.values[i] = value;
    }
}

namespace {

bool near(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

// The angle plus the whole turns that bring it closest to `current` (degrees): each plane
// rotation repeats every 360°, so this is the same matrix.
double nearestTurn(double degrees, double current) {
    if (!std::isfinite(current))
        return degrees;
    return degrees + 360.0 * std::round((current - degrees) / 360.0);
}

bool isFixedPoint(const Rotor4 &r) {
    const Rotor4 again(r.left(), r.right());
    return again.left().coeffs() == r.left().coeffs() &&
           again.right().coeffs() == r.right().coeffs();
}

Eigen::Quaterniond stableUnit(const Eigen::Quaterniond &unit) {
    // Repeated normalisation nearly always settles within a step or two.
    Eigen::Quaterniond q = unit;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Quaterniond n = q.normalized();
        if (n.coeffs() == q.coeffs())
            return q;
        q = n;
    }
    // A two-cycle: nudge the largest coefficient by a few ulps until it settles.
    int big = 0;
    q.coeffs().cwiseAbs().maxCoeff(&big);
    for (int k = 1; k <= 64; ++k) {
        for (double direction : {1.0, -1.0}) {
            Eigen::Quaterniond c = q;
            for (int step = 0; step < k; ++step)
                c.coeffs()[big] = std::nextafter(c.coeffs()[big], direction * 2.0);
            if (c.normalized().coeffs() == c.coeffs())
                return c;
        }
    }
    return q;
}

} // namespace

Rotor4 stableRotor(const Rotor4 &rotor) {
    if (isFixedPoint(rotor))
        return rotor;
    // Rotor4 normalises each quaternion with the same operation as Eigen's normalized().
    Rotor4 stable(stableUnit(rotor.left()), stableUnit(rotor.right()));
    return isFixedPoint(stable) ? stable : rotor;
}

bool writeLocalTransform(const Node &node, const Mat5 &localMatrix, double frame,
                         Animation &animation, std::string &error) {
    // A joint's local matrix is T·orient·R·S: the channels hold T·R·S with the orient taken out.
    Mat5 local = localMatrix;
    if (node.type() == NodeType::Joint4)
        local.topLeftCorner<4, 4>() =
            node.joint().orientRotor().toMatrix().transpose() * localMatrix.topLeftCorner<4, 4>();
    TransformComponents c;
    if (!decomposeTransform(local, c)) {
        error = message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: the transform is singular"),
                        {node.name()});
        return false;
    }
    struct Wanted {
        Channel channel;
        double value;
        bool angle;
    };
    std::vector<Wanted> wanted;
    for (int k = 0; k < 4; ++k) {
        wanted.push_back({channelAt(channelIndex(Channel::Tx) + k), c.translate[k], false});
        wanted.push_back({channelAt(channelIndex(Channel::Sx) + k), c.scale[k], false});
    }
    const bool rotor =
        animation.rotationMode == RotationMode::Rotor && animation.rotorTrack != nullptr;
    for (int k = 0; k < kPlaneCount; ++k) {
        wanted.push_back({channelAt(channelIndex(Channel::Hxy) + k), c.shear[k], false});
        if (!rotor)
            wanted.push_back(
                {channelAt(channelIndex(Channel::Rxy) + k), radToDeg(c.rotate[k]), true});
    }
    // Check everything first, so a refusal changes nothing.
    for (const Wanted &w : wanted) {
        if (!node.hasChannel(w.channel) && !near(w.value, channelInfo(w.channel).defaultValue) &&
            !(w.angle && near(w.value, 0))) {
            error =
                message(QT_TRANSLATE_NOOP("fourveo::doc",
                                          "%1: the transform needs %2, which a %3 does not have"),
                        {node.name(), std::string(channelInfo(w.channel).name),
                         std::string(nodeTypeName(node.type()))});
            return false;
        }
    }
    if (rotor && !node.hasChannel(Channel::Rxw)) {
        error = message(QT_TRANSLATE_NOOP("fourveo::doc", "%1: no 4D rotation"), {node.name()});
        return false;
    }
    for (const Wanted &w : wanted) {
        if (!node.hasChannel(w.channel))
            continue;
        double value = w.value;
        if (w.angle)
            value = nearestTurn(value, node.valueAt(w.channel, frame));
        writeChannel(animation, w.channel, frame, value);
    }
    if (rotor) {
        auto track = std::make_shared<anim::RotorTrack>(*animation.rotorTrack);
        track->setKey(frame, stableRotor(Rotor4::fromPlaneAngles(c.rotate)));
        animation.rotorTrack = std::move(track);
    }
    return true;
}

} // namespace fourveo::doc

namespace fourveo::doc {

std::optional<Channel> changedLockedChannel(const Animation &before, const Animation &after) {
    const bool rotationChanged =
        before.rotationMode != after.rotationMode ||
        !sameRotorTrack(before.rotorTrack.get(), after.rotorTrack.get()) ||
        (after.unkeyed.orientation && after.unkeyed.orientation != before.unkeyed.orientation);
    for (int i = 0; i < kChannelCount; ++i) {
        if (!before.locked[i])
            continue;
        const Channel channel = channelAt(i);
        // Bit for bit: a locked value is not "changed" to itself, but −0 or a NaN are changes.
        const bool valueChanged =
            std::memcmp(&before.values[i], &after.values[i], sizeof(double)) != 0;
        // A new unkeyed value would show instead of the locked curve.
        const bool unkeyedChanged =
            after.unkeyed.channels[i] &&
            (!before.unkeyed.channels[i] || before.unkeyed.values[i] != after.unkeyed.values[i]);
        if (valueChanged || unkeyedChanged ||
            !sameCurve(before.curves[i].get(), after.curves[i].get()) ||
            (rotationChanged && channelInfo(channel).kind == ValueKind::Angle))
            return channel;
    }
    return std::nullopt;
}

std::string lockedMessage(const Node &node, Channel channel) {
    return message(QT_TRANSLATE_NOOP("fourveo::doc", "%1 is locked"),
                   {node.name() + "." + std::string(channelInfo(channel).name)});
}

} // namespace fourveo::doc
