#include <fourveo/document/channels.h>

#include <array>
#include <cmath>
#include <limits>

namespace fourveo::doc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using K = ValueKind;
// In Channel order. Rotations in degrees; the eye must stay in front of the hyperplane.
const std::array<ChannelInfo, kChannelCount> kChannels{{
    {"tx", "Translate X", K::Distance, 0.0, -kInf, kInf, true},
    {"ty", "Translate Y", K::Distance, 0.0, -kInf, kInf, true},
    {"tz", "Translate Z", K::Distance, 0.0, -kInf, kInf, true},
    {"tw", "Translate W", K::Distance, 0.0, -kInf, kInf, true},
    {"rxy", "Rotate XY", K::Angle, 0.0, -kInf, kInf, true},
    {"rxz", "Rotate XZ", K::Angle, 0.0, -kInf, kInf, true},
    {"rxw", "Rotate XW", K::Angle, 0.0, -kInf, kInf, true},
    {"ryz", "Rotate YZ", K::Angle, 0.0, -kInf, kInf, true},
    {"ryw", "Rotate YW", K::Angle, 0.0, -kInf, kInf, true},
    {"rzw", "Rotate ZW", K::Angle, 0.0, -kInf, kInf, true},
    {"sx", "Scale X", K::Factor, 1.0, -kInf, kInf, true},
    {"sy", "Scale Y", K::Factor, 1.0, -kInf, kInf, true},
    {"sz", "Scale Z", K::Factor, 1.0, -kInf, kInf, true},
    {"sw", "Scale W", K::Factor, 1.0, -kInf, kInf, true},
    {"hxy", "Shear XY", K::Factor, 0.0, -kInf, kInf, true},
    {"hxz", "Shear XZ", K::Factor, 0.0, -kInf, kInf, true},
    {"hxw", "Shear XW", K::Factor, 0.0, -kInf, kInf, true},
    {"hyz", "Shear YZ", K::Factor, 0.0, -kInf, kInf, true},
    {"hyw", "Shear YW", K::Factor, 0.0, -kInf, kInf, true},
    {"hzw", "Shear ZW", K::Factor, 0.0, -kInf, kInf, true},
    {"visibility", "Visibility", K::Bool, 1.0, 0.0, 1.0, true},
    {"colorR", "Color R", K::Color, 0.8, 0.0, 1.0, true},
    {"colorG", "Color G", K::Color, 0.8, 0.0, 1.0, true},
    {"colorB", "Color B", K::Color, 0.8, 0.0, 1.0, true},
    {"colorA", "Color A", K::Color, 1.0, 0.0, 1.0, true},
    {"displayMode", "Display Mode", K::Enum, 0.0, 0.0, double(kDisplayModeCount - 1), false},
    {"marker", "Projected Marker", K::Bool, 1.0, 0.0, 1.0, false},
    {"eyeDistance", "Eye Distance", K::Distance, 2.0, 1e-3, kInf, true},
    {"poleVectorX", "Pole Vector X", K::Distance, 0.0, -kInf, kInf, true},
    {"poleVectorY", "Pole Vector Y", K::Distance, 1.0, -kInf, kInf, true},
    {"poleVectorZ", "Pole Vector Z", K::Distance, 0.0, -kInf, kInf, true},
    {"poleVectorW", "Pole Vector W", K::Distance, 0.0, -kInf, kInf, true},
    {"ikBlend", "IK Blend", K::Factor, 1.0, 0.0, 1.0, true},
}};

constexpr bool isTranslate(int i) {
    return i <= channelIndex(Channel::Tw);
}
constexpr bool isRotate(int i) {
    return i >= channelIndex(Channel::Rxy) && i <= channelIndex(Channel::Rzw);
}
constexpr bool isScale(int i) {
    return i >= channelIndex(Channel::Sx) && i <= channelIndex(Channel::Sw);
}
constexpr bool isShear(int i) {
    return i >= channelIndex(Channel::Hxy) && i <= channelIndex(Channel::Hzw);
}
constexpr bool isColor(int i) {
    return i >= channelIndex(Channel::ColorR) && i <= channelIndex(Channel::ColorA);
}
constexpr bool isIk(int i) {
    return i >= channelIndex(Channel::PoleVectorX) && i <= channelIndex(Channel::IkBlend);
}

} // namespace

const ChannelInfo &channelInfo(Channel channel) {
    return kChannels[static_cast<std::size_t>(channel)];
}

std::optional<Channel> channelFromName(std::string_view name) {
    for (int i = 0; i < kChannelCount; ++i)
        if (kChannels[i].name == name)
            return channelAt(i);
    return std::nullopt;
}

bool isValidValue(Channel channel, double value) {
    const ChannelInfo &info = channelInfo(channel);
    if (!std::isfinite(value) || value < info.minimum || value > info.maximum)
        return false;
    if (info.kind == ValueKind::Bool || info.kind == ValueKind::Enum)
        return value == std::floor(value);
    return true;
}

double sanitizeCurveValue(Channel channel, double value) {
    const ChannelInfo &info = channelInfo(channel);
    if (std::isnan(value))
        return info.defaultValue;
    if (info.kind == ValueKind::Bool || info.kind == ValueKind::Enum)
        value = std::round(value);
    if (value < info.minimum)
        return info.minimum;
    if (value > info.maximum)
        return info.maximum;
    return value;
}

bool nodeHasChannel(NodeType type, Channel channel) {
    const int i = channelIndex(channel);
    switch (type) {
    case NodeType::Group:
        return isTranslate(i) || isRotate(i) || isScale(i) || isShear(i) ||
               channel == Channel::Visibility;
    case NodeType::Shape4:
        return channel != Channel::EyeDistance && !isIk(i);
    case NodeType::Object3:
        switch (channel) {
        case Channel::Tx:
        case Channel::Ty:
        case Channel::Tz:
        case Channel::Rxy:
        case Channel::Rxz:
        case Channel::Ryz:
        case Channel::Sx:
        case Channel::Sy:
        case Channel::Sz:
        case Channel::Visibility:
            return true;
        default:
            return isColor(i);
        }
    case NodeType::Camera4:
        return isTranslate(i) || isRotate(i) || channel == Channel::EyeDistance;
    case NodeType::Joint4:
        return isTranslate(i) || isRotate(i) || isScale(i) || channel == Channel::Visibility;
    case NodeType::IkHandle4:
        return isTranslate(i) || isRotate(i) || isScale(i) || channel == Channel::Visibility ||
               isIk(i);
    }
    return false;
}

} // namespace fourveo::doc
