// The embedded Python of the Script Editor (libs/script_host) without a window: output and
// tracebacks captured, one namespace for every run, interrupting a running script, sys.exit,
// and fourveo.scene() editing the program's document through its undo stack.
#include <fourveo/document/scene.h>
#include <fourveo/script/fourveo.h>
#include <fourveo/script/script_runner.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/registry_shape_source.h>

#include <QUndoStack>
#include <QtTest>

using namespace fourveo;

namespace {

struct Captured {
    std::string out, err;
    int keepAlives = 0;
    script::ScriptOutput output() {
        return {[this](std::string_view text, bool error) { (error ? err : out) += text; },
                [this] { ++keepAlives; }};
    }
};

} // namespace

class TestScriptRunner : public QObject {
    Q_OBJECT
    script::ScriptRunner *m_runner = nullptr;
    sdk::PluginRegistry m_plugins;

private slots:
    void initTestCase() {
        std::string error;
        m_runner = script::loadScriptRunner(&error);
        QVERIFY2(m_runner, error.c_str());
        QCOMPARE(script::loadScriptRunner(&error), m_runner); // one per process
        m_plugins.loadFrom({FOURVEO_PLUGIN_DIR});
    }

    void printedTextGoesToTheOutputAndRunsShareOneNamespace() {
        Captured c;
        QCOMPARE(m_runner->run("answer = 6 * 7\nprint('hello')", "<test>", c.output()),
                 script::ScriptStatus::Ok);
        QCOMPARE(m_runner->run("print(answer)", "<test>", c.output()), script::ScriptStatus::Ok);
        QCOMPARE(c.out, std::string("hello\n42\n"));
        QCOMPARE(c.err, std::string());
    }

    void anExceptionFailsTheRunWithItsTracebackAndTheNextRunWorks() {
        Captured c;
        QCOMPARE(m_runner->run("def f():\n    raise ValueError('no such shot')\nf()", "<editor>",
                               c.output()),
                 script::ScriptStatus::Failed);
        QVERIFY(c.err.find("Traceback (most recent call last)") != std::string::npos);
        QVERIFY(c.err.find("File \"<editor>\", line 2, in f") != std::string::npos);
        QVERIFY(c.err.find("ValueError: no such shot") != std::string::npos);
        Captured syntax;
        QCOMPARE(m_runner->run("print('unclosed'", "<editor>", syntax.output()),
                 script::ScriptStatus::Failed);
        QVERIFY(syntax.err.find("SyntaxError") != std::string::npos);
        Captured after;
        QCOMPARE(m_runner->run("print('still here')", "<editor>", after.output()),
                 script::ScriptStatus::Ok);
        QCOMPARE(after.out, std::string("still here\n"));
    }

    void anEndlessLoopIsInterruptedFromKeepAliveWhichRunsMeanwhile() {
        Captured c;
        script::ScriptOutput output = c.output();
        output.keepAlive = [&] {
            if (++c.keepAlives == 3)
                m_runner->interrupt();
        };
        QCOMPARE(m_runner->run("while True:\n    pass", "<editor>", output),
                 script::ScriptStatus::Interrupted);
        QCOMPARE(c.keepAlives, 3);
        QVERIFY(c.err.find("KeyboardInterrupt") != std::string::npos);
        Captured after;
        QCOMPARE(m_runner->run("print(1)", "<editor>", after.output()), script::ScriptStatus::Ok);
    }

    void sysExitEndsTheScriptNotTheProgram() {
        Captured c;
        QCOMPARE(m_runner->run("import sys\nprint('before')\nsys.exit(3)\nprint('after')",
                               "<editor>", c.output()),
                 script::ScriptStatus::Ok);
        QCOMPARE(c.out, std::string("before\n"));
    }

    void fourveoSceneEditsTheProgramsDocumentAsOneUndoStepOrNotAtAll() {
        session::RegistryShapeSource source(m_plugins);
        doc::Scene scene;
        scene.setShapeSource(&source);
        script::setStudioScene(&scene, [] { return std::string("/shots/a.fourveo"); });
        fv_scene *studio = fv_studio_scene();
        QVERIFY(studio);

        Captured c;
        fv_scene_begin_chunk(studio, "Script");
        QCOMPARE(m_runner->run("import fourveo\ns = fourveo.scene()\n"
                               "box = s.create_shape('hypercube', name='box')\n"
                               "box.set('tx', 2.0)\nprint(s.path, len(s.nodes()))",
                               "<editor>", c.output()),
                 script::ScriptStatus::Ok);
        QCOMPARE(fv_scene_end_chunk(studio, 1), 0);
        QCOMPARE(c.out, std::string("/shots/a.fourveo 1\n"));
        QCOMPARE(scene.nodeCount(), std::size_t(1));
        QCOMPARE(scene.undoStack()->count(), 1); // the whole run is one step
        QCOMPARE(scene.undoStack()->index(), 1);

        Captured failing;
        fv_scene_begin_chunk(studio, "Script");
        QCOMPARE(m_runner->run("s = fourveo.scene()\ns.node('box').set('ty', 5.0)\n"
                               "s.create_shape('hypersphere')\nraise RuntimeError('half-way')",
                               "<editor>", failing.output()),
                 script::ScriptStatus::Failed);
        QCOMPARE(fv_scene_end_chunk(studio, 0), 0);
        QCOMPARE(scene.nodeCount(), std::size_t(1)); // as it was
        QCOMPARE(scene.nodes()[0]->value(doc::Channel::Ty), 0.0);
        QCOMPARE(scene.undoStack()->count(), 1);
        QCOMPARE(scene.undoStack()->index(), 1);

        scene.undoStack()->undo();
        QCOMPARE(scene.nodeCount(), std::size_t(0));
        script::setStudioScene(nullptr, {});
        QVERIFY(!fv_studio_scene());
        Captured outside;
        QCOMPARE(m_runner->run("fourveo.scene()", "<editor>", outside.output()),
                 script::ScriptStatus::Failed);
        QVERIFY(outside.err.find("FourveoError: no studio scene") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestScriptRunner)
#include "test_script_runner.moc"
