#pragma once
// The one typed change notification of a Scene.
#include <fourveo/document/channels.h>
#include <fourveo/document/types.h>

#include <QMetaType>

#include <optional>

namespace fourveo::doc {

struct ChangeEvent {
    enum class Kind : std::uint8_t {
        NodeAdded,           ///< node (and then each of its descendants) entered the tree
        NodeRemoved,         ///< node (and then each of its descendants) left the tree
        NodeRenamed,         ///< node
        NodeReparented,      ///< node moved to another parent or position among its siblings
        AttributeChanged,    ///< node, channel: a static value
        CurveChanged,        ///< node, channel: a curve was added, edited or removed
        RotationChanged,     ///< node: rotation mode or rotor track
        ShapeChanged,        ///< node: generator, parameters or mesh
        ActiveCameraChanged, ///< node: the new active camera (kNoNode for none)
        TimeSettingsChanged, ///< frame range or fps
        JointChanged,        ///< node: a joint's orient or radius (JointAttributes)
        SkinChanged,         ///< node: a 4D shape's skin was bound, unbound or edited
        SceneReset,          ///< everything changed (a file was loaded)
    };
    Kind kind;
    NodeId node = kNoNode;
    std::optional<Channel> channel;

    friend bool operator==(const ChangeEvent &, const ChangeEvent &) = default;
};

} // namespace fourveo::doc

Q_DECLARE_METATYPE(fourveo::doc::ChangeEvent)
