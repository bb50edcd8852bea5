// CPython embedded for the Script Editor: one interpreter per process, one __main__ namespace
// for every run, output captured through a built-in module, and a trace function that keeps the
// program responsive and lets it interrupt a running script.
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <frameobject.h>

#include <fourveo/script/script_runner.h>

#include <dlfcn.h>

#include <atomic>
#include <chrono>
#include <filesystem>

namespace {

using fourveo::script::ScriptOutput;
using fourveo::script::ScriptStatus;
using Clock = std::chrono::steady_clock;

// How often a running script lets the program breathe: often enough that the window redraws
// and Esc is noticed at once, seldom enough that the check costs nothing.
constexpr auto kKeepAliveEvery = std::chrono::milliseconds(30);

const ScriptOutput *g_output = nullptr; // the run in progress (the GUI thread's)
std::atomic<bool> g_interrupt{false};
Clock::time_point g_lastKeepAlive;

PyObject *hostWrite(PyObject *, PyObject *args) {
    const char *text = nullptr;
    Py_ssize_t size = 0;
    int error = 0;
    if (!PyArg_ParseTuple(args, "s#p", &text, &size, &error))
        return nullptr;
    if (g_output && g_output->write)
        g_output->write(std::string_view(text, static_cast<std::size_t>(size)), error != 0);
    Py_RETURN_NONE;
}

PyMethodDef kHostMethods[] = {
    {"write", hostWrite, METH_VARARGS, "write(text, error): to the Script Editor's history"},
    {nullptr, nullptr, 0, nullptr}};

PyModuleDef kHostModule = {PyModuleDef_HEAD_INIT,
                           "_fourveo_host",
                           "The Script Editor's side of sys.stdout and sys.stderr.",
                           -1,
                           kHostMethods,
                           nullptr,
                           nullptr,
                           nullptr,
                           nullptr};

PyObject *initHostModule() {
    return PyModule_Create(&kHostModule);
}

// Raises KeyboardInterrupt at the next line once interrupt() was asked for.
bool raiseIfInterrupted() {
    if (!g_interrupt.exchange(false))
        return false;
    PyErr_SetString(PyExc_KeyboardInterrupt, "interrupted from the Script Editor");
    return true;
}

int traceLines(PyObject *, PyFrameObject *, int, PyObject *) {
    if (raiseIfInterrupted())
        return -1;
    const Clock::time_point now = Clock::now();
    if (now - g_lastKeepAlive >= kKeepAliveEvery) {
        g_lastKeepAlive = now;
        if (g_output && g_output->keepAlive)
            g_output->keepAlive();
        if (raiseIfInterrupted())
            return -1;
    }
    return 0;
}

// Python's stdout and stderr write into the history; the package folder of a build tree
// (<lib>/../python) goes on sys.path, as PYTHONPATH would put it.
constexpr const char *kBootstrap = R"PY(
import sys, _fourveo_host

class _ScriptEditorStream:
    def __init__(self, error):
        self.error = error
    def write(self, text):
        _fourveo_host.write(str(text), self.error)
        return len(text)
    def flush(self):
        pass
    def isatty(self):
        return False

sys.stdout = _ScriptEditorStream(False)
sys.stderr = _ScriptEditorStream(True)
)PY";

std::string hostFolder() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void *>(&hostFolder), &info) == 0 || !info.dli_fname)
        return {};
    return std::filesystem::path(info.dli_fname).parent_path().string();
}

class PythonRunner final : public fourveo::script::ScriptRunner {
public:
    bool start(std::string *error) {
        PyImport_AppendInittab("_fourveo_host", &initHostModule);
        PyConfig config;
        PyConfig_InitPythonConfig(&config);
        config.install_signal_handlers = 0; // Ctrl+C in a terminal stays the studio's
        config.parse_argv = 0;
        const PyStatus status = Py_InitializeFromConfig(&config);
        PyConfig_Clear(&config);
        if (PyStatus_Exception(status)) {
            if (error)
                *error = std::string("Python did not start: ") +
                         (status.err_msg ? status.err_msg : "unknown error");
            return false;
        }
        if (PyRun_SimpleString(kBootstrap) != 0) {
            if (error)
                *error = "Python started, but its output could not be captured";
            return false;
        }
        std::error_code ec;
        const std::filesystem::path package = std::filesystem::weakly_canonical(
            std::filesystem::path(hostFolder()).parent_path() / "python" / "fourveo", ec);
        if (!ec && std::filesystem::is_directory(package, ec))
            addPathLocked(package.parent_path().string());
        m_main = PyImport_AddModule("__main__"); // borrowed
        m_thread = PyEval_SaveThread();          // no GIL held between runs
        return true;
    }

    ScriptStatus run(const std::string &code, const std::string &name,
                     const ScriptOutput &output) override {
        PyEval_RestoreThread(m_thread);
        g_output = &output;
        g_interrupt = false;
        g_lastKeepAlive = Clock::now();
        ScriptStatus result = ScriptStatus::Ok;
        PyObject *compiled = Py_CompileString(code.c_str(), name.c_str(), Py_file_input);
        if (!compiled) {
            PyErr_Print();
            result = ScriptStatus::Failed;
        } else {
            PyObject *globals = PyModule_GetDict(m_main);
            PyEval_SetTrace(traceLines, nullptr);
            PyObject *value = PyEval_EvalCode(compiled, globals, globals);
            PyEval_SetTrace(nullptr, nullptr);
            Py_DECREF(compiled);
            if (value) {
                Py_DECREF(value);
            } else if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) {
                PyErr_Print(); // the traceback says where it stopped
                result = ScriptStatus::Interrupted;
            } else if (PyErr_ExceptionMatches(PyExc_SystemExit)) {
                // sys.exit() ends the script, never the studio.
                PyErr_Clear();
                result = ScriptStatus::Ok;
            } else {
                PyErr_Print();
                result = ScriptStatus::Failed;
            }
        }
        PyObject *flushed = PyRun_String("import sys\nsys.stdout.flush()\n", Py_file_input,
                                         PyModule_GetDict(m_main), PyModule_GetDict(m_main));
        Py_XDECREF(flushed);
        PyErr_Clear();
        g_output = nullptr;
        g_interrupt = false;
        m_thread = PyEval_SaveThread();
        return result;
    }

    void interrupt() override { g_interrupt = true; }

    void addSearchPath(const std::string &folder) override {
        PyEval_RestoreThread(m_thread);
        addPathLocked(folder);
        m_thread = PyEval_SaveThread();
    }

private:
    void addPathLocked(const std::string &folder) {
        PyObject *path = PySys_GetObject("path"); // borrowed
        PyObject *entry = PyUnicode_FromString(folder.c_str());
        if (path && entry && PySequence_Contains(path, entry) == 0)
            PyList_Insert(path, 0, entry);
        Py_XDECREF(entry);
        PyErr_Clear();
    }

    PyObject *m_main = nullptr;
    PyThreadState *m_thread = nullptr;
};

} // namespace

extern "C" __attribute__((visibility("default"))) fourveo::script::ScriptRunner *
fourveo_script_host_runner(std::string *error) {
    static PythonRunner runner;
    static bool started = false;
    static bool failed = false;
    if (!started && !failed) {
        started = runner.start(error);
        failed = !started;
    }
    return started ? &runner : nullptr;
}
