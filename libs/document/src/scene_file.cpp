#include <fourveo/document/scene_file.h>

#include <fourveo/document/scene.h>

#include "scene_editor.h"

#include <fourveo/mesh/file_io.h>

namespace fourveo::doc {

bool saveScene(Scene &scene, const std::string &path, std::string *error) {
    std::string refusal;
    const std::string text = serializeScene(scene, &refusal);
    if (!refusal.empty()) {
        if (error)
            *error = path + ": " + refusal;
        return false;
    }
    if (!writeFileAtomically(path, text, error))
        return false;
    scene.setClean();
    return true;
}

bool loadScene(Scene &scene, const std::string &path, std::string *error,
               std::vector<std::string> *warnings) {
    std::string text;
    // JSON holds no NUL byte: a binary or huge file of zeros is refused at its first piece.
    if (!readTextFile(path, text, error))
        return false;
    // Read into a scene of its own: the open document changes only when everything is fine.
    Scene loaded;
    loaded.setShapeSource(scene.shapeSource());
    std::vector<std::string> found;
    if (!parseScene(text, path, loaded, error, &found))
        return false;
    SceneEditor::replaceContents(scene, loaded);
    if (warnings)
        *warnings = std::move(found);
    return true;
}

void resetScene(Scene &scene) {
    Scene empty;
    empty.setShapeSource(scene.shapeSource());
    SceneEditor::replaceContents(scene, empty);
}

} // namespace fourveo::doc
