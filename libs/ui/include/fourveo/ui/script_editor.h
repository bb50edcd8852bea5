#pragma once
// The Script Editor (Maya's): the history of what ran and what it printed above, the input below.
// Ctrl+Enter runs the selection, or the whole input when nothing is selected; Esc or Stop
// interrupts a running script. A script reaches the open document as fourveo.scene(), and each
// run is one undo step (none when it raises: the document is left as it was). Python is loaded
// on the first run (script_runner.h), so the studio starts without it.
#include <QWidget>

#include <functional>
#include <string>

class QPlainTextEdit;
class QPushButton;

namespace fourveo::doc {
class Scene;
}
namespace fourveo::script {
class ScriptRunner;
}

namespace fourveo::ui {

class ScriptEditor : public QWidget {
    Q_OBJECT
public:
    /// Hands `scene` to scripts as fourveo.scene() for as long as the editor lives; `filePath`
    /// gives its file (scene.path in a script).
    ScriptEditor(doc::Scene &scene, std::function<std::string()> filePath,
                 QWidget *parent = nullptr);
    ~ScriptEditor() override;

    QPlainTextEdit *input() const { return m_input; }
    QPlainTextEdit *history() const { return m_history; }
    QPushButton *stopButton() const { return m_stop; }
    bool isRunning() const { return m_running; }

    /// Runs `code` as if it were typed and run: echoed into the history with its output.
    /// Returns false when it failed, was interrupted or Python could not be loaded.
    bool runCode(const QString &code, const QString &name = QStringLiteral("<Script Editor>"));
    /// Runs a file (the start-up script): its output goes into the history too.
    bool runFile(const QString &path);
    /// Asks the running script to stop (KeyboardInterrupt at its next line).
    void interrupt();

public slots:
    /// The selection, or the whole input when nothing is selected (Ctrl+Enter, Run).
    void runInput();
    void clearHistory();

signals:
    /// A run began or ended (the main window shows it in the status bar).
    void runningChanged(bool running);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void append(const QString &text, bool error, bool echo = false);
    script::ScriptRunner *runner();

    QPlainTextEdit *m_history = nullptr;
    QPlainTextEdit *m_input = nullptr;
    QPushButton *m_run = nullptr;
    QPushButton *m_stop = nullptr;
    bool m_running = false;
    bool m_loadFailed = false;
};

} // namespace fourveo::ui
