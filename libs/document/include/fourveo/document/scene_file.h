#pragma once
// .fourveo scene files: UTF-8 JSON, {"format": "fourveo-scene", "version": 2, ...}, described in
// docs/scene-format.md and docs/scene-format.schema.json.
#include <string>
#include <string_view>
#include <vector>

namespace fourveo::doc {

class Scene;

/// The version this program writes. It reads every version from 1 up to this one.
constexpr int kSceneFormatVersion = 2;

/// The file text: keys in a fixed order, numbers in shortest round-trip form, so writing a
/// scene that was just read gives the same bytes. A number that is inf or NaN (JSON has none) is
/// never written: the result is then empty, with `error` (when given) naming the node and the
/// channel, e.g. "node 'Cube', channel tx: inf is not a finite number, …".
std::string serializeScene(const Scene &scene, std::string *error = nullptr);

/// Reads scene text into `scene`, which must be new (empty, with its ShapeSource set). On
/// failure returns false with "<sourceName>:<line>: ..." for JSON syntax errors or
/// "<sourceName>: /json/pointer: ..." for content errors; `scene` is then unspecified.
/// Generators the ShapeSource does not know (or that fail) are no error: the node keeps its
/// spec without a mesh and `warnings` says so.
bool parseScene(std::string_view text, const std::string &sourceName, Scene &scene,
                std::string *error, std::vector<std::string> *warnings = nullptr);

/// Writes the scene atomically (temporary file, then rename) and marks it clean; refuses like
/// serializeScene ("<path>: node 'Cube', channel tx: inf …"), leaving the file as it was.
bool saveScene(Scene &scene, const std::string &path, std::string *error);

/// Reads `path` into a new scene and, only when that succeeds, replaces `scene`'s contents
/// with it: the undo stack is emptied and clean, the selection models of the scene are cleared
/// (ChangeEvent::SceneReset). On failure `scene` is untouched.
bool loadScene(Scene &scene, const std::string &path, std::string *error,
               std::vector<std::string> *warnings = nullptr);

/// Replaces `scene`'s contents with an empty scene (File > New): no nodes, default time
/// settings, frame 1, an empty and clean undo stack (ChangeEvent::SceneReset).
void resetScene(Scene &scene);

} // namespace fourveo::doc
