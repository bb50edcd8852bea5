// The document of the program that runs scripts (fv_studio_scene), and loading the Python host.
#include "handles.h"

#include <fourveo/script/script_runner.h>

#include <dlfcn.h>

namespace fourveo::script {

namespace {

// One per process: the studio has one document (its session reopens files into it).
fv_scene &studioHandle() {
    static fv_scene handle = [] {
        fv_scene h;
        h.borrowed = true;
        return h;
    }();
    return handle;
}

std::function<std::string()> &studioPath() {
    static std::function<std::string()> path;
    return path;
}

} // namespace

void setStudioScene(doc::Scene *scene, std::function<std::string()> path) {
    studioHandle().scene = scene;
    studioPath() = std::move(path);
}

ScriptRunner *loadScriptRunner(std::string *error) {
    static ScriptRunner *runner = nullptr;
    if (runner)
        return runner;
    // By its SONAME beside this library: the build tree and the install have the same layout.
    const std::string path = libraryFolder() + "/libfourveo_script_host.so.0";
    void *library = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!library) {
        if (error)
            *error = std::string("cannot load Python for scripts: ") + dlerror();
        return nullptr;
    }
    using Entry = ScriptRunner *(*)(std::string *);
    auto entry = reinterpret_cast<Entry>(dlsym(library, "fourveo_script_host_runner"));
    if (!entry) {
        if (error)
            *error = path + ": no fourveo_script_host_runner";
        return nullptr;
    }
    runner = entry(error);
    return runner;
}

} // namespace fourveo::script

extern "C" {

fv_scene *fv_studio_scene(void) {
    fv_scene &handle = fourveo::script::studioHandle();
    if (!handle.scene)
        return fourveo::script::fail(
            std::string("no studio scene: fourveo.scene() is the document open in the studio's "
                        "Script Editor; elsewhere use fourveo.open() or fourveo.new_scene()"),
            static_cast<fv_scene *>(nullptr));
    if (const auto &path = fourveo::script::studioPath())
        handle.path = path();
    return &handle;
}

} // extern "C"
