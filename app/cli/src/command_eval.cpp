// fourveo-cli eval SCENE --node NAME --channel CH [--frames SPEC]: a channel's value per frame.
#include "command.h"
#include "exit_codes.h"
#include "scene_files.h"

#include <fourveo/viz/frame_set.h>

#include <fourveo/document/channels.h>
#include <fourveo/document/scene.h>

#include <iostream>

namespace fourveo::cli {

namespace {

int usage(const std::string &message) {
    return fail(ExitUsage, "eval: " + message + " (see 'fourveo-cli eval --help')");
}

std::string channelsOf(doc::NodeType type) {
    std::string list;
    for (int i = 0; i < doc::kChannelCount; ++i) {
        const doc::Channel c = doc::channelAt(i);
        if (doc::nodeHasChannel(type, c))
            list += (list.empty() ? "" : " ") + std::string(doc::channelInfo(c).name);
    }
    return list;
}

int run(Context &context, const Arguments &args) {
    const auto nodeName = args.value("node");
    const auto channelName = args.value("channel");
    if (!nodeName || !channelName)
        return usage("give --node NAME and --channel CH");
    const auto channel = doc::channelFromName(*channelName);
    if (!channel)
        return usage("unknown channel '" + *channelName + "'");
    std::vector<double> frames;
    bool needsScene = false;
    std::string error;
    if (!parseFrameOptions(args, frames, needsScene, &error))
        return usage(error);
    LoadedScene loaded;
    if (const int code = loadSceneFile(context, "eval", args.positionals[0], loaded);
        code != ExitOk)
        return code;
    const doc::Scene &scene = *loaded.scene;
    if (!resolveFrames(args, scene, frames, &error))
        return usage(error);
    const doc::Node *node = findSceneNode(scene, *nodeName, &error);
    if (!node)
        return usage(error);
    if (!node->hasChannel(*channel))
        return usage("a " + std::string(doc::nodeTypeName(node->type())) + " has no channel '" +
                     *channelName + "' (its channels: " + channelsOf(node->type()) + ")");
    std::string out;
    for (const double frame : frames)
        out += viz::frameText(frame) + " " + formatNumber(node->valueAt(*channel, frame)) + "\n";
    std::cout << out << std::flush;
    return ExitOk;
}

} // namespace

Command evalCommand() {
    auto options = frameOptionSpecs();
    options.insert(options.begin(),
                   {{"node", 'n', "NAME", "the node, by name (or #ID)"},
                    {"channel", 'c', "CH", "the channel: tx, rxw, sx, colorR, ..."}});
    return {"eval",
            "print a channel's value at every frame of a scene",
            "eval SCENE.fourveo --node NAME --channel CH [--frames SPEC | -s START -e END -j STEP]",
            "Prints one line 'FRAME VALUE' per frame (default: the scene's range; sub-frames\n"
            "with --frames 1-2x0.25, as motion-blur samples take them), as the scene\n"
            "evaluates it: the curve's value (clamped to the channel's range) or the static\n"
            "value. Channels by their file names (docs/scene-format.md): tx ty tz tw, rxy rxz rxw\n"
            "ryz ryw rzw (degrees), sx sy sz sw, hxy ... hzw, visibility, colorR colorG colorB\n"
            "colorA, displayMode (0 slice, 1 projection, 2 both, 3 hidden), marker, eyeDistance,\n"
            "poleVectorX poleVectorY poleVectorZ poleVectorW, ikBlend (IK handles).",
            options,
            &run,
            1,
            1};
}

} // namespace fourveo::cli
