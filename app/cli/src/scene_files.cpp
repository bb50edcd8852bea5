#include "scene_files.h"

#include "command.h"
#include "exit_codes.h"

#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/session/registry_shape_source.h>
#include <fourveo/viz/frame_set.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>

namespace fourveo::cli {

LoadedScene::LoadedScene() = default;
LoadedScene::~LoadedScene() = default;

bool isScenePath(const std::string &path) {
    static const std::string ext = ".fourveo";
    if (path.size() < ext.size())
        return false;
    return std::equal(
        ext.begin(), ext.end(), path.end() - static_cast<long>(ext.size()),
        [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

const doc::Node *findSceneNode(const doc::Scene &scene, const std::string &name,
                               std::string *error) {
    if (name.size() > 1 && name[0] == '#') {
        double id = 0;
        if (parseNumber(name.substr(1), id) && id >= 1 && id == static_cast<doc::NodeId>(id)) {
            if (const doc::Node *node = scene.node(static_cast<doc::NodeId>(id));
                node && node->id() != doc::kNoNode)
                return node;
        }
        *error = "no node with id " + name.substr(1);
        return nullptr;
    }
    std::vector<const doc::Node *> matches;
    for (const doc::Node *node : scene.nodes())
        if (node->name() == name)
            matches.push_back(node);
    if (matches.size() == 1)
        return matches.front();
    if (matches.empty()) {
        std::string names;
        for (const doc::Node *node : scene.nodes())
            names += " " + node->name();
        *error = "no node named '" + name + "' (nodes:" + names + ")";
    } else {
        std::string ids;
        for (const doc::Node *node : matches)
            ids += " #" + std::to_string(node->id());
        *error = "several nodes are named '" + name + "': pick one by id:" + ids;
    }
    return nullptr;
}

int loadSceneFile(Context &context, const std::string &command, const std::string &path,
                  LoadedScene &out) {
    out.source = std::make_unique<session::RegistryShapeSource>(context.registry());
    out.scene = std::make_unique<doc::Scene>();
    out.scene->setShapeSource(out.source.get());
    std::string error;
    std::vector<std::string> warnings;
    if (!doc::loadScene(*out.scene, path, &error, &warnings))
        return fail(ExitBadInput, command + ": " + error);
    for (const auto &w : warnings)
        std::cerr << "WARNING: " << w << "\n";
    std::cerr.flush();
    return ExitOk;
}

std::vector<OptionSpec> frameOptionSpecs() {
    return {{"frames", 'f', "SPEC",
             "frames: 7, 1-10, 1-10x3, 1-10y3, 10-1x-1, 1-10:3, 1..10, lists; sub-frames 1-2x0.25"},
            {"start", 's', "START", "first frame (with -e and -j instead of --frames)"},
            {"end", 'e', "END", "last frame"},
            {"step", 'j', "STEP", "every STEP-th frame from START (default 1)"}};
}

namespace {

bool wholeNumber(const Arguments &args, const std::string &name, int &out, std::string *error) {
    const auto text = args.value(name);
    double value = 0;
    if (!parseNumber(*text, value) || value != std::floor(value) || std::fabs(value) > 1e9) {
        *error = "--" + name + " takes a whole frame number, got '" + *text + "'";
        return false;
    }
    out = static_cast<int>(value);
    return true;
}

} // namespace

bool parseFrameOptions(const Arguments &args, std::vector<double> &frames, bool &needsScene,
                       std::string *error) {
    const bool range = args.has("start") || args.has("end") || args.has("step");
    if (args.has("frames")) {
        if (range) {
            *error = "give either --frames or -s/-e/-j, not both";
            return false;
        }
        needsScene = false;
        std::string message;
        if (!viz::parseFrameSamples(*args.value("frames"), frames, &message)) {
            *error = "--frames " + message;
            return false;
        }
        return true;
    }
    int start = 0, end = 0, step = 1;
    if ((args.has("start") && !wholeNumber(args, "start", start, error)) ||
        (args.has("end") && !wholeNumber(args, "end", end, error)) ||
        (args.has("step") && !wholeNumber(args, "step", step, error)))
        return false;
    if (step <= 0) {
        *error = "-j/--step must be at least 1, got " + std::to_string(step);
        return false;
    }
    needsScene = !args.has("start") || !args.has("end");
    if (!needsScene) {
        if (start > end) {
            *error = "-s " + std::to_string(start) + " is after -e " + std::to_string(end);
            return false;
        }
        if ((static_cast<long long>(end) - start) / step + 1 > viz::kMaxFrameSetSize) {
            *error = "more than " + std::to_string(viz::kMaxFrameSetSize) + " frames";
            return false;
        }
        const std::vector<int> range = viz::frameRange(start, end, step);
        frames.assign(range.begin(), range.end());
    }
    return true;
}

bool resolveFrames(const Arguments &args, const doc::Scene &scene, std::vector<double> &frames,
                   std::string *error) {
    bool needsScene = false;
    if (!parseFrameOptions(args, frames, needsScene, error))
        return false;
    if (!needsScene)
        return true;
    const doc::TimeSettings &time = scene.timeSettings();
    // The scene's range may lie anywhere a double does (an end of 1e20): clamped to the frames a
    // sequence can number before the conversion, which is undefined out of int's range.
    constexpr double kFrameLimit = 1e9;
    if (!args.has("start") && !args.has("end") &&
        (time.start > kFrameLimit || time.end < -kFrameLimit)) {
        *error = "the scene's range, " + formatNumber(time.start) + " to " +
                 formatNumber(time.end) +
                 ", lies beyond the frames a sequence numbers (-1e9 to "
                 "1e9); give the frames with --frames or -s/-e";
        return false;
    }
    int start = static_cast<int>(std::ceil(std::clamp(time.start, -kFrameLimit, kFrameLimit)));
    int end = static_cast<int>(std::floor(std::clamp(time.end, -kFrameLimit, kFrameLimit)));
    int step = 1;
    if (args.has("start") && !wholeNumber(args, "start", start, error))
        return false;
    if (args.has("end") && !wholeNumber(args, "end", end, error))
        return false;
    if (args.has("step") && !wholeNumber(args, "step", step, error))
        return false;
    if (start > end) {
        *error = "no frames from " + std::to_string(start) + " to " + std::to_string(end) +
                 " (the scene's range is " + formatNumber(time.start) + " to " +
                 formatNumber(time.end) + ")";
        return false;
    }
    if ((static_cast<long long>(end) - start) / step + 1 > viz::kMaxFrameSetSize) {
        *error = "more than " + std::to_string(viz::kMaxFrameSetSize) + " frames";
        return false;
    }
    const std::vector<int> range = viz::frameRange(start, end, step);
    frames.assign(range.begin(), range.end());
    return true;
}

} // namespace fourveo::cli
