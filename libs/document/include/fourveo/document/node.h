#pragma once
// A node of the scene tree. Read-only to everyone but the commands: the setters live in the
// library's internal SceneEditor, so every edit goes through the undo stack.
#include <fourveo/document/channels.h>
#include <fourveo/document/shape_source.h>
#include <fourveo/document/shared_mesh.h>
#include <fourveo/document/skin.h>
#include <fourveo/document/types.h>

#include <fourveo/math/types.h>

#include <array>
#include <bitset>
#include <memory>
#include <string>
#include <vector>

namespace fourveo::anim {
class Curve;
class RotorTrack;
} // namespace fourveo::anim

namespace fourveo {
class Rotor4;
}

namespace fourveo::doc {

/// Values set on animated channels with auto key off (Blender's orange "changed, not keyed"
/// fields; Maya likewise shows them until the time changes). Each replaces its channel's curve,
/// and `orientation` the rotor track, at `frame` only. Setting a key on a channel or changing
/// its curve drops its value; Scene::setCurrentFrame drops them all. Undo snapshots carry them;
/// files never do.
struct UnkeyedValues {
    double frame = 0.0;
    std::bitset<kChannelCount> channels;
    std::array<double, kChannelCount> values{};
    std::shared_ptr<const Rotor4> orientation; ///< null: the rotor track shows
    bool empty() const { return channels.none() && !orientation; }
    /// The unkeyed value `channel` shows at `frame`, or null.
    const double *at(Channel channel, double frame) const {
        const int i = channelIndex(channel);
        return frame == this->frame && channels[i] ? &values[i] : nullptr;
    }
};

/// Everything about a node that animates: static values, curves and the rotation source.
/// Curves and the rotor track are shared immutable values, so copying an Animation (undo
/// snapshots) copies pointers, and an edit replaces a curve instead of changing it.
struct Animation {
    std::array<double, kChannelCount> values{}; ///< static values, used where there is no curve
    std::array<std::shared_ptr<const anim::Curve>, kChannelCount> curves; ///< null: not animated
    RotationMode rotationMode = RotationMode::Euler;
    std::shared_ptr<const anim::RotorTrack> rotorTrack; ///< null or with at least one key
    /// Maya's locked channels: no command changes their value, curve or (for a rotation
    /// channel) the node's rotor track until they are unlocked. Saved with the scene.
    std::bitset<kChannelCount> locked;
    /// Changed, not keyed (channel_edit.h): what animated channels show instead of their curves
    /// at one frame while auto key is off, until they are keyed or the frame changes.
    UnkeyedValues unkeyed;

    /// Every channel at its default value, no curves, Euler rotation.
    static Animation defaults();
};

/// Same content: values bit for bit, curves and rotor keys equal key by key.
bool sameAnimation(const Animation &a, const Animation &b);
bool sameUnkeyed(const UnkeyedValues &a, const UnkeyedValues &b);
bool sameCurve(const anim::Curve *a, const anim::Curve *b);
bool sameRotorTrack(const anim::RotorTrack *a, const anim::RotorTrack *b);

/// Where a 4D shape's mesh comes from: a generator with parameters, or (empty generatorId) an
/// imported mesh stored with the scene.
struct ShapeSpec {
    std::string generatorId;
    ShapeParameters parameters;
    bool isImported() const { return generatorId.empty(); }
    friend bool operator==(const ShapeSpec &, const ShapeSpec &) = default;
};

/// A joint's fixed attributes, not channels and never keyed (Maya's jointOrient and radius):
/// the rest rotation between translate and rotate, as six plane angles in degrees in the fixed
/// rotate order, and the size its bone is drawn at.
struct JointAttributes {
    std::array<double, 6> orient{}; ///< degrees, Plane order (xy xz xw yz yw zw)
    double radius = 0.5;            ///< > 0
    friend bool operator==(const JointAttributes &, const JointAttributes &) = default;
    /// The orient as a rotor (Rotor4::fromPlaneAngles).
    Rotor4 orientRotor() const;
};

/// An IK handle's chain (Maya's ikHandle with the rotate-plane solver): the root joint and the
/// end joint by node id; the middle joint is the end's parent, whose parent is the root. Set
/// when the handle is made (CreateIkHandleCommand) and never changed; the commands keep the
/// chain whole (deleting one of its joints deletes the handle, reparenting the middle or the
/// end away is refused), so a handle in the scene always names a root → middle → end chain.
/// The goal is the handle's world position, the pole vector and the blend are its channels.
struct IkHandleAttributes {
    NodeId root = kNoNode;
    NodeId end = kNoNode;
    friend bool operator==(const IkHandleAttributes &, const IkHandleAttributes &) = default;
};

class Node {
public:
    ~Node();
    Node(const Node &) = delete;
    Node &operator=(const Node &) = delete;

    NodeId id() const { return m_id; }
    NodeType type() const { return m_type; }
    const std::string &name() const { return m_name; }

    /// The parent; the scene's invisible root for top-level nodes, null for the root itself.
    const Node *parent() const { return m_parent; }
    /// kNoNode for top-level nodes.
    NodeId parentId() const;
    std::size_t childCount() const { return m_children.size(); }
    const Node *child(std::size_t index) const { return m_children[index].get(); }
    /// Position among the parent's children, −1 for the root.
    int indexInParent() const;
    /// True when `other` is this node or below it.
    bool isAncestorOf(const Node &other) const;

    bool hasChannel(Channel channel) const { return nodeHasChannel(m_type, channel); }
    const Animation &animation() const { return m_animation; }
    /// The static value (degrees for angles).
    double value(Channel channel) const { return m_animation.values[channelIndex(channel)]; }
    /// The curve of a channel, or null.
    const anim::Curve *curve(Channel channel) const;
    /// The unkeyed value at `frame` (UnkeyedValues), else the curve's (sanitised) value there,
    /// else the static value.
    double valueAt(Channel channel, double frame) const;
    bool isLocked(Channel channel) const { return m_animation.locked[channelIndex(channel)]; }
    RotationMode rotationMode() const { return m_animation.rotationMode; }
    /// Null when the node has no rotor keys.
    const anim::RotorTrack *rotorTrack() const { return m_animation.rotorTrack.get(); }

    /// The local matrix T·R·H·S at `frame` (for a 3D object, its 3D transform embedded in 5x5
    /// with w untouched; for a camera T·R; for a joint T·orient·R·S, rig::jointLocalMatrix).
    Mat5 localMatrix(double frame) const;
    /// The rotation at `frame` as a rotor: the rotor track's (or its unkeyed orientation) in
    /// rotor mode while it has keys, else the six angle channels'.
    Rotor4 orientationAt(double frame) const;

    /// 4D shapes only.
    const ShapeSpec &shape() const { return m_shape; }
    /// 4D shapes: the generated or imported mesh (null when a generator was unavailable).
    const Mesh4Ptr &mesh4() const { return m_mesh4; }
    /// 3D objects: the imported mesh.
    const Mesh3Ptr &mesh3() const { return m_mesh3; }
    /// Joints: orient and radius (defaults on other nodes).
    const JointAttributes &joint() const { return m_joint; }
    /// 4D shapes: the skin, or null when the shape is not bound.
    const SkinPtr &skin() const { return m_skin; }
    /// IK handles: the chain's root and end joints (kNoNode on other nodes).
    const IkHandleAttributes &ikHandle() const { return m_ikHandle; }

    /// The node's index in Scene::nodes() (and EvaluatedScene::nodes).
    std::uint32_t slot() const { return m_slot; }

private:
    friend class SceneEditor;
    Node(NodeId id, NodeType type, std::string name);

    NodeId m_id;
    NodeType m_type;
    std::string m_name;
    Node *m_parent = nullptr;
    std::vector<std::unique_ptr<Node>> m_children;
    Animation m_animation;
    ShapeSpec m_shape;
    Mesh4Ptr m_mesh4;
    Mesh3Ptr m_mesh3;
    JointAttributes m_joint;
    SkinPtr m_skin;
    IkHandleAttributes m_ikHandle;
    std::uint32_t m_slot = 0; ///< index in the scene's id-ordered node list
};

} // namespace fourveo::doc
