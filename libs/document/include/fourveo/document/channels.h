#pragma once
// The typed attributes (channels) of a node. Every value is stored as a double in UI and file
// units: degrees for rotations, 0/1 for flags, the index for enums, 0..1 for colour components.
#include <fourveo/document/types.h>

#include <optional>
#include <string_view>

namespace fourveo::doc {

enum class Channel : std::uint8_t {
    Tx,
    Ty,
    Tz,
    Tw, ///< translate
    Rxy,
    Rxz,
    Rxw,
    Ryz,
    Ryw,
    Rzw, ///< plane rotations, degrees, rotate order as in docs/conventions.md
    Sx,
    Sy,
    Sz,
    Sw, ///< scale
    Hxy,
    Hxz,
    Hxw,
    Hyz,
    Hyw,
    Hzw,        ///< shear
    Visibility, ///< 0 or 1; hidden parents hide their children
    ColorR,
    ColorG,
    ColorB,
    ColorA,      ///< display colour, 0..1
    DisplayMode, ///< index of fourveo::doc::DisplayMode
    Marker,      ///< projected marker shown, 0 or 1
    EyeDistance, ///< camera: perspective eye at view w = d
    PoleVectorX,
    PoleVectorY,
    PoleVectorZ,
    PoleVectorW, ///< IK handle: the pole vector, world space, relative to the root joint
    IkBlend,     ///< IK handle: 0 the FK pose, 1 the IK solve, slerped between
};
constexpr int kChannelCount = 33;
/// The six plane-rotation channels in plane order (xy xz xw yz yw zw), the order of the rotate
/// order of docs/conventions.md and of math's planes: the one list of them.
inline constexpr Channel kRotationChannels[6] = {Channel::Rxy, Channel::Rxz, Channel::Rxw,
                                                 Channel::Ryz, Channel::Ryw, Channel::Rzw};

constexpr int channelIndex(Channel c) {
    return static_cast<int>(c);
}
constexpr bool isRotationChannel(Channel c) {
    for (const Channel r : kRotationChannels)
        if (r == c)
            return true;
    return false;
}
constexpr Channel channelAt(int index) {
    return static_cast<Channel>(index);
}

enum class ValueKind : std::uint8_t {
    Distance, ///< translate, eye distance
    Angle,    ///< degrees
    Factor,   ///< scale and shear, unitless
    Bool,     ///< 0 or 1
    Color,    ///< 0..1
    Enum,     ///< an index 0..maximum
};

struct ChannelInfo {
    std::string_view name;  ///< "tx": files and the command line
    std::string_view label; ///< "Translate X": the UI
    ValueKind kind;
    double defaultValue;
    double minimum; ///< inclusive valid range
    double maximum;
    bool keyable; ///< may carry an animation curve
};

const ChannelInfo &channelInfo(Channel channel);
std::optional<Channel> channelFromName(std::string_view name);
/// Finite, inside the channel's range, and a whole number for Bool and Enum channels.
bool isValidValue(Channel channel, double value);
/// A curve's value made valid for the channel: Bool and Enum round to the nearest allowed value,
/// everything is clamped to the range (curves may overshoot, the evaluated value may not).
double sanitizeCurveValue(Channel channel, double value);

/// Which channels a node type has: groups the 4D transform and visibility; 4D shapes everything
/// but the eye distance; 3D objects tx ty tz, rxy rxz ryz, sx sy sz, visibility and colour;
/// cameras translate, rotate and the eye distance; joints translate, rotate, scale and visibility
/// (their orient and radius are JointAttributes, node.h, not channels); IK handles translate,
/// rotate, scale, visibility, the pole vector and the IK blend (their joints are
/// IkHandleAttributes, node.h). Only IK handles have the pole vector and the blend.
bool nodeHasChannel(NodeType type, Channel channel);

} // namespace fourveo::doc

namespace fourveo::doc {

/// One channel of one node: the target of attribute and curve edits.
struct ChannelRef {
    NodeId node = kNoNode;
    Channel channel = Channel::Tx;
    friend bool operator==(const ChannelRef &, const ChannelRef &) = default;
};

/// One key: the channel and the key's frame.
struct KeyRef {
    NodeId node = kNoNode;
    Channel channel = Channel::Tx;
    double frame = 0.0;
    friend bool operator==(const KeyRef &, const KeyRef &) = default;
};

} // namespace fourveo::doc
