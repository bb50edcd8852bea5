#include <fourveo/document/channel_edit.h>

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>

namespace fourveo::doc {

ShownValues shownValues(NodeId node, const std::vector<Channel> &channels,
                        const std::vector<double> &values) {
    ShownValues shown;
    shown.channels.reserve(channels.size());
    for (std::size_t i = 0; i < channels.size() && i < values.size(); ++i)
        shown.channels.push_back({{node, channels[i]}, values[i]});
    return shown;
}

bool rotationFollowsRotor(const Node &node, Keying keying) {
    return node.rotationMode() == RotationMode::Rotor &&
           (node.rotorTrack() || keying == Keying::Every);
}

bool isEditableChannel(const Node &node, Channel channel, Keying keying) {
    return node.hasChannel(channel) && !node.isLocked(channel) &&
           !(isRotationChannel(channel) && rotationFollowsRotor(node, keying));
}

bool setShownValues(Scene &scene, const ShownValues &values, Keying keying, std::string *error) {
    if (values.empty())
        return true;
    return scene.push(new SetShownValuesCommand(scene, values, keying), error);
}

bool isUnkeyed(const Scene &scene, const Node &node, Channel channel) {
    const UnkeyedValues &unkeyed = node.animation().unkeyed;
    if (isRotationChannel(channel) && unkeyed.orientation &&
        unkeyed.frame == scene.currentFrame() && rotationFollowsRotor(node, Keying::Off))
        return true;
    return unkeyed.at(channel, scene.currentFrame()) != nullptr;
}

} // namespace fourveo::doc
