#pragma once
// A scene's frames as one USD ASCII layer (.usda): the root Xform "World" holds one Mesh per
// visible object that has geometry at some frame, with points, faceVertexCounts and
// faceVertexIndices sampled at every frame, since a slice's topology changes from frame to frame
// (an object with nothing at a frame gets empty arrays there), and extent at the frames with
// points. Geometry is in view space, Y up, as the OBJ export writes it. Projected feature edges
// (segments) are not written: a USD Mesh holds faces only.
#include <fourveo/viz/frame_geometry.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace fourveo::doc {
class Scene;
}

namespace fourveo::viz {

struct UsdExportSettings {
    /// The frames to sample, in any order; written ascending, each once. Must not be empty.
    std::vector<double> frames; ///< sub-frames too: USD time codes are real numbers
    FrameGeometryOptions geometry;
    std::string program; ///< for the layer's doc string, e.g. "Fourveo 0.1.0 (fourveo-cli export)"
    std::string source;  ///< the scene file's name, for the doc string
};

/// Progress and cancel for a long export (the studio's export dialog runs it on a thread).
struct UsdExportCallbacks {
    /// After each frame is sampled, on the calling thread: frames done, frames in all.
    std::function<void(std::size_t done, std::size_t total)> frameDone;
    /// Polled before each frame: true stops the export and nothing is written.
    std::function<bool()> stopRequested;
};

/// The names meshes get: the node's name with every character that may not appear in a USD
/// identifier turned into '_' (and a leading '_' before a digit or for an empty name), made
/// unique over the scene like ObjNames: a later node with a name already taken gets "_<id>".
std::string usdIdentifier(const std::string &name);

/// The whole .usda text. Empty `frames`, or a stop requested through `callbacks`, gives an
/// empty string; so does a frame whose geometry holds a number no float holds (a transform that
/// overflows), with `error` (when given) naming the frame, the object and the value.
std::string formatUsda(const doc::Scene &scene, const UsdExportSettings &settings,
                       const UsdExportCallbacks *callbacks = nullptr, std::string *error = nullptr);

/// Writes formatUsda() to `path` atomically (path.tmp, then renamed). False with a message in
/// `error` when there are no frames, the export was stopped through `callbacks` (no file then,
/// not even the .tmp), a frame holds a number no float holds (no file either) or the file
/// cannot be written.
bool writeUsda(const doc::Scene &scene, const UsdExportSettings &settings, const std::string &path,
               std::string *error, const UsdExportCallbacks *callbacks = nullptr);

} // namespace fourveo::viz
