// Scenes: making, opening and saving them, their time range and current frame, undo.
#include "handles.h"

#include <fourveo/document/scene_file.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/sdk/plugin_registry.h>

#include <QUndoStack>

#include <dlfcn.h>

#include <filesystem>
#include <mutex>

namespace fourveo::script {

// The plugins are beside this library in <libdir>/fourveo/plugins, in the build tree as once
// installed, whichever program or Python loaded it.
std::string libraryFolder() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void *>(&libraryFolder), &info) == 0 || !info.dli_fname)
        return {};
    return std::filesystem::path(info.dli_fname).parent_path().string();
}

const sdk::PluginRegistry &registry() {
    static sdk::PluginRegistry plugins;
    static std::once_flag once;
    std::call_once(once, [] {
        std::vector<std::string> folders;
        if (const char *env = std::getenv("FOURVEO_PLUGIN_PATH")) {
            std::string list = env;
            for (std::size_t start = 0; start <= list.size();) {
                const std::size_t end = std::min(list.find(':', start), list.size());
                if (end > start)
                    folders.push_back(list.substr(start, end - start));
                start = end + 1;
            }
        }
        if (const std::string folder = libraryFolder(); !folder.empty())
            folders.push_back(folder + "/fourveo/plugins");
        plugins.loadFrom(folders);
    });
    return plugins;
}

fv_scene *makeScene() {
    auto handle = std::make_unique<fv_scene>();
    handle->source = std::make_unique<session::RegistryShapeSource>(registry());
    handle->ownedScene = std::make_unique<doc::Scene>();
    handle->scene = handle->ownedScene.get();
    handle->scene->setShapeSource(handle->source.get());
    return handle.release();
}

bool pushCommand(fv_scene *scene, doc::SceneCommand *command) {
    std::string error;
    if (scene->scene->push(command, &error))
        return true;
    setLastError(error);
    return false;
}

const doc::Node *findNode(const fv_scene *scene, fv_node_id id) {
    const doc::Node *node = id == doc::kNoNode ? nullptr : scene->scene->node(id);
    if (!node)
        setLastError("no node with id " + std::to_string(id));
    return node;
}

} // namespace fourveo::script

using namespace fourveo;
using script::fail;

extern "C" {

fv_scene *fv_scene_new(void) {
    return script::makeScene();
}

fv_scene *fv_scene_open(const char *path) {
    if (!path)
        return fail("open: no path given", static_cast<fv_scene *>(nullptr));
    std::unique_ptr<fv_scene> handle(script::makeScene());
    std::string error;
    if (!doc::loadScene(*handle->scene, path, &error, &handle->warnings))
        return fail(error, static_cast<fv_scene *>(nullptr));
    handle->path = path;
    return handle.release();
}

void fv_scene_free(fv_scene *scene) {
    if (scene && !scene->borrowed)
        delete scene;
}

size_t fv_scene_warning_count(const fv_scene *scene) {
    return scene->warnings.size();
}

const char *fv_scene_warning(const fv_scene *scene, size_t index) {
    return index < scene->warnings.size() ? scene->warnings[index].c_str() : nullptr;
}

int fv_scene_save(fv_scene *scene, const char *path) {
    if (!path || !*path)
        return fail(std::string("save: no path given"), -1);
    std::string error;
    if (!doc::saveScene(*scene->scene, path, &error))
        return fail(error, -1);
    scene->path = path;
    return 0;
}

const char *fv_scene_path(const fv_scene *scene) {
    return scene->path.c_str();
}

int fv_scene_modified(const fv_scene *scene) {
    return scene->scene->isModified() ? 1 : 0;
}

void fv_scene_time_range(const fv_scene *scene, double *start, double *end, double *fps) {
    const doc::TimeSettings &time = scene->scene->timeSettings();
    if (start)
        *start = time.start;
    if (end)
        *end = time.end;
    if (fps)
        *fps = time.fps;
}

int fv_scene_set_time_range(fv_scene *scene, double start, double end, double fps) {
    return script::pushCommand(scene, new doc::SetTimeSettingsCommand(
                                          *scene->scene, doc::TimeSettings{start, end, fps}))
               ? 0
               : -1;
}

double fv_scene_current_frame(const fv_scene *scene) {
    return scene->scene->currentFrame();
}

void fv_scene_set_current_frame(fv_scene *scene, double frame) {
    scene->scene->setCurrentFrame(frame);
}

int fv_scene_undo(fv_scene *scene) {
    QUndoStack *stack = scene->scene->undoStack();
    if (!stack->canUndo())
        return fail(std::string("undo: nothing to undo"), -1);
    stack->undo();
    return 0;
}

int fv_scene_redo(fv_scene *scene) {
    QUndoStack *stack = scene->scene->undoStack();
    if (!stack->canRedo())
        return fail(std::string("redo: nothing to redo"), -1);
    stack->redo();
    return 0;
}

int fv_scene_undo_count(const fv_scene *scene) {
    return scene->scene->undoStack()->count();
}

int fv_scene_undo_index(const fv_scene *scene) {
    return scene->scene->undoStack()->index();
}

void fv_scene_begin_chunk(fv_scene *scene, const char *name) {
    // Nested chunks join the outermost one: a QUndoStack macro cannot undo a part of itself.
    if (scene->chunkDepth++ == 0) {
        scene->chunkFailed = false;
        scene->scene->undoStack()->beginMacro(QString::fromUtf8(name ? name : "Script"));
    }
}

int fv_scene_end_chunk(fv_scene *scene, int keep) {
    if (scene->chunkDepth == 0)
        return fail(std::string("end chunk: no chunk is open"), -1);
    scene->chunkFailed = scene->chunkFailed || !keep;
    if (--scene->chunkDepth > 0)
        return 0;
    QUndoStack *stack = scene->scene->undoStack();
    stack->endMacro();
    const QUndoCommand *chunk = stack->command(stack->index() - 1);
    if (scene->chunkFailed || (chunk && chunk->childCount() == 0)) {
        // An empty chunk goes too: a script that changed nothing leaves no step.
        // Undo the chunk, then drop it from the redo side: pushing an obsolete command clears
        // the steps after the index and is itself never added. A failed script leaves nothing.
        stack->undo();
        auto *dropRedo = new QUndoCommand;
        dropRedo->setObsolete(true);
        stack->push(dropRedo);
    }
    return 0;
}

} // extern "C"
