// The Script Editor panel as a user drives it (offscreen): Ctrl+Enter runs the input or its
// selection, the output and tracebacks land in the history, a run is one undo step of the open
// scene, a failing run leaves it as it was, and Esc interrupts a running loop while the window
// keeps processing events (and refuses to close under it).
#include <fourveo/document/scene.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/registry_shape_source.h>
#include <fourveo/ui/script_editor.h>

#include <QCloseEvent>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

using namespace fourveo;

class TestScriptEditor : public QObject {
    Q_OBJECT
    sdk::PluginRegistry m_plugins;
    std::unique_ptr<session::RegistryShapeSource> m_source;
    std::unique_ptr<doc::Scene> m_scene;
    std::unique_ptr<ui::ScriptEditor> m_editor;

    QString history() const { return m_editor->history()->toPlainText(); }
    void type(const QString &code) {
        m_editor->input()->setPlainText(code);
        m_editor->input()->setFocus();
    }
    void ctrlEnter() { QTest::keyClick(m_editor->input(), Qt::Key_Return, Qt::ControlModifier); }

private slots:
    void initTestCase() {
        m_plugins.loadFrom({FOURVEO_PLUGIN_DIR});
        m_source = std::make_unique<session::RegistryShapeSource>(m_plugins);
    }

    void init() {
        m_scene = std::make_unique<doc::Scene>();
        m_scene->setShapeSource(m_source.get());
        m_editor = std::make_unique<ui::ScriptEditor>(*m_scene, [] { return std::string(); });
        m_editor->resize(600, 400);
        m_editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_editor.get()));
    }

    void cleanup() {
        m_editor.reset();
        m_scene.reset();
    }

    void ctrlEnterRunsTheInputAsOneUndoStepAndEchoesItWithItsOutput() {
        type("import fourveo\nscene = fourveo.scene()\n"
             "box = scene.create_shape('hypercube', name='box')\nbox.set('tx', 1.5)\n"
             "print('made', box.name)");
        ctrlEnter();
        QVERIFY(history().contains("scene = fourveo.scene()")); // the code, echoed
        QVERIFY(history().contains("made box"));
        QCOMPARE(m_scene->nodeCount(), std::size_t(1));
        QCOMPARE(m_scene->undoStack()->count(), 1);
        QCOMPARE(m_scene->undoStack()->index(), 1);
        QCOMPARE(m_scene->undoStack()->text(0), QStringLiteral("Script"));
        m_scene->undoStack()->undo(); // Edit > Undo takes back the whole run
        QCOMPARE(m_scene->nodeCount(), std::size_t(0));
        QVERIFY(!m_editor->isRunning());
    }

    void withASelectionOnlyTheSelectedLinesRun() {
        type("print('first')\nprint('second')");
        QTextCursor cursor = m_editor->input()->textCursor();
        cursor.movePosition(QTextCursor::Start);
        cursor.movePosition(QTextCursor::Down, QTextCursor::MoveAnchor);
        cursor.movePosition(QTextCursor::EndOfLine, QTextCursor::KeepAnchor);
        m_editor->input()->setTextCursor(cursor);
        ctrlEnter();
        QVERIFY(history().contains("second"));
        QVERIFY(!history().contains("first"));
    }

    void aFailingScriptShowsItsTracebackAndLeavesTheSceneAsItWas() {
        type("import fourveo\ns = fourveo.scene()\ns.create_shape('hypersphere')\n"
             "s.create_shape('no-such-shape')");
        ctrlEnter();
        QVERIFY(history().contains("Traceback (most recent call last)"));
        QVERIFY(history().contains("FourveoError"));
        QVERIFY(history().contains("the scene is as it was"));
        QCOMPARE(m_scene->nodeCount(), std::size_t(0));
        QCOMPARE(m_scene->undoStack()->count(), 0);
    }

    void escInterruptsALoopWhileEventsGoOnAndTheWindowWillNotClose() {
        int ticks = 0;
        QTimer clock; // stands for the window's drawing: it must keep running
        connect(&clock, &QTimer::timeout, this, [&] { ++ticks; });
        clock.start(10);
        bool sawRunning = false, closeRefused = false;
        QTimer::singleShot(300, this, [&] {
            sawRunning = m_editor->isRunning() && m_editor->stopButton()->isEnabled();
            QCloseEvent close;
            QCoreApplication::sendEvent(m_editor.get(), &close);
            closeRefused = !close.isAccepted() && m_editor->isVisible();
            QTest::keyClick(m_editor->input(), Qt::Key_Escape);
        });
        type("import fourveo\nfourveo.scene().create_shape('hypercube')\nwhile True:\n    pass");
        ctrlEnter(); // returns once Esc has stopped the loop
        QVERIFY(sawRunning);
        QVERIFY(closeRefused);
        QVERIFY(ticks >= 10);
        QVERIFY(history().contains("KeyboardInterrupt"));
        QVERIFY(history().contains("Interrupted"));
        QCOMPARE(m_scene->nodeCount(), std::size_t(0)); // the shape it made is undone
        QVERIFY(!m_editor->isRunning());
        QVERIFY(!m_editor->stopButton()->isEnabled());
    }

    void definitionsLastFromOneRunToTheNext() {
        type("def double(x):\n    return 2 * x");
        ctrlEnter();
        type("print(double(21))");
        ctrlEnter();
        QVERIFY(history().contains("42"));
    }
};

QTEST_MAIN(TestScriptEditor)
#include "test_script_editor.moc"
