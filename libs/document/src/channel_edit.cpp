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

bool rotationFollowsRotor(const Node &node, bool autoKey) {
    return node.rotationMode() == RotationMode::Rotor && (node.rotorTrack() || autoKey);
}

bool isEditableChannel(const Node &node, Channel channel, bool autoKey) {
    return node.hasChannel(channel) && !node.isLocked(channel) &&
           !(isRotationChannel(channel) && rotationFollowsRotor(node, autoKey));
}

bool setShownValues(Scene &scene, const ShownValues &values, bool autoKey, std::string *error) {
    if (values.empty())
        return true;
    return scene.push(new SetShownValuesCommand(scene, values, autoKey), error);
}

} // namespace fourveo::doc
