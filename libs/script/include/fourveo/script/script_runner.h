#pragma once
// Running Python scripts inside a program that holds a document (the studio's Script Editor).
// The interpreter lives in libfourveo_script_host (libs/script_host), which links libpython and
// is loaded only when the first script runs, so that a program that never runs one never loads
// Python. This header holds no Python: the studio compiles against it and finds the runner at
// run time (loadScriptRunner).
#include <fourveo/script/fourveo.h> // FV_API

#include <functional>
#include <string>
#include <string_view>

namespace fourveo::doc {
class Scene;
}

namespace fourveo::script {

/// Where a running script's output goes, and how the program stays responsive meanwhile.
struct ScriptOutput {
    /// Text the script prints (error: from sys.stderr, tracebacks included).
    std::function<void(std::string_view text, bool error)> write;
    /// Called every few tens of milliseconds while a script runs, on the thread that runs it:
    /// the studio processes its events there (the window keeps drawing, Esc can interrupt).
    std::function<void()> keepAlive;
};

enum class ScriptStatus { Ok, Failed, Interrupted };

class ScriptRunner {
public:
    virtual ~ScriptRunner() = default;
    /// Runs `code` in the one __main__ namespace all runs share, as Maya's Script Editor does:
    /// what one run defines, the next sees. `name` is the file name tracebacks show.
    virtual ScriptStatus run(const std::string &code, const std::string &name,
                             const ScriptOutput &output) = 0;
    /// Makes the running script raise KeyboardInterrupt at its next line (from keepAlive).
    virtual void interrupt() = 0;
    /// Adds a folder to sys.path (the user's scripts folder).
    virtual void addSearchPath(const std::string &folder) = 0;
};

/// Loads libfourveo_script_host from this library's folder, starts Python and returns the
/// process's runner (the same one on every call), or null with `error` set.
FV_API ScriptRunner *loadScriptRunner(std::string *error);

/// Hands the program's open document to scripts: fourveo.scene() (fv_studio_scene) edits it
/// through its undo stack. `path` gives its file ("" for an unsaved scene). Null clears it.
FV_API void setStudioScene(doc::Scene *scene, std::function<std::string()> path);

} // namespace fourveo::script
