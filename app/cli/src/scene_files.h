#pragma once
// Scenes for fourveo-cli's export, eval and info: loading a .fourveo file with the plugins'
// shape generators, and the frame options (--frames SPEC, -s START -e END -j STEP).
#include "arguments.h"

#include <memory>
#include <string>
#include <vector>

namespace fourveo::doc {
class Node;
class Scene;
} // namespace fourveo::doc
namespace fourveo::session {
class RegistryShapeSource;
}

namespace fourveo::cli {

class Context;

/// A loaded scene with the shape source it was loaded through (the scene keeps a pointer to it).
struct LoadedScene {
    LoadedScene();
    ~LoadedScene();
    std::unique_ptr<session::RegistryShapeSource> source;
    std::unique_ptr<doc::Scene> scene;
};

/// True for a path ending in ".fourveo" (any case).
bool isScenePath(const std::string &path);

/// Loads `path`. Warnings (a generator whose plugin is missing: that shape has no mesh) go to
/// stderr as "WARNING: ...". Returns ExitOk, or ExitBadInput with the located message printed.
int loadSceneFile(Context &context, const std::string &command, const std::string &path,
                  LoadedScene &out);

/// The node called `name`, or "#ID" for the node with that id. Null with a message when there
/// is none or the name is not unique (eval, pose).
const doc::Node *findSceneNode(const doc::Scene &scene, const std::string &name,
                               std::string *error);

/// --frames, --start/-s, --end/-e, --step/-j.
std::vector<OptionSpec> frameOptionSpecs();

/// The frames the options ask for, sub-frames included (--frames 1-2x0.25, motion-blur
/// samples; -s/-e/-j take whole frames), before the scene is read: false with a message for a bad
/// spec, a non-integer start/end/step, or --frames together with -s/-e/-j. `needsScene` is set
/// when the frames depend on the scene's range (no --frames, or -s/-e missing).
bool parseFrameOptions(const Arguments &args, std::vector<double> &frames, bool &needsScene,
                       std::string *error);
/// Completes parseFrameOptions with the scene's frame range (its whole frames).
bool resolveFrames(const Arguments &args, const doc::Scene &scene, std::vector<double> &frames,
                   std::string *error);

} // namespace fourveo::cli

namespace fourveo::cli {

/// `info SCENE.fourveo [--json]`: the time range, the camera, the node tree with each node's
/// keyed channels, and the keys' frame range.
int reportScene(Context &context, const std::string &path, bool json);

} // namespace fourveo::cli
