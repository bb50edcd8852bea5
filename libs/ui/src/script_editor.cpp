#include <fourveo/ui/script_editor.h>

#include <fourveo/document/scene.h>
#include <fourveo/script/fourveo.h>
#include <fourveo/script/script_runner.h>

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QShortcut>
#include <QSplitter>
#include <QTextCursor>
#include <QVBoxLayout>

namespace fourveo::ui {

namespace {

QString fromUtf8(std::string_view text) {
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

// Events that come from the user: while a script runs, only the Stop button and Esc get them,
// so nothing edits the document under the script and the window cannot close beneath it.
bool isUserInput(QEvent::Type type) {
    switch (type) {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonRelease:
    case QEvent::MouseButtonDblClick:
    case QEvent::Wheel:
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
    case QEvent::ShortcutOverride:
    case QEvent::Shortcut:
    case QEvent::Drop:
    case QEvent::Close:
        return true;
    default:
        return false;
    }
}

} // namespace

ScriptEditor::ScriptEditor(doc::Scene &scene, std::function<std::string()> filePath,
                           QWidget *parent)
    : QWidget(parent) {
    script::setStudioScene(&scene, std::move(filePath));
    const QFont fixed = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    m_history = new QPlainTextEdit;
    m_history->setObjectName(QStringLiteral("scriptHistory"));
    m_history->setReadOnly(true);
    m_history->setFont(fixed);
    m_history->setMaximumBlockCount(20000); // a chatty loop must not eat the memory
    m_input = new QPlainTextEdit;
    m_input->setObjectName(QStringLiteral("scriptInput"));
    m_input->setFont(fixed);
    m_input->setTabStopDistance(4 * QFontMetricsF(fixed).horizontalAdvance(QLatin1Char(' ')));
    m_input->setPlaceholderText(
        tr("Python: import fourveo; scene = fourveo.scene() … Ctrl+Enter runs the selection "
           "or everything"));

    m_run = new QPushButton(tr("Run"));
    m_run->setToolTip(tr("Run the selection, or all of the input (Ctrl+Enter)"));
    m_stop = new QPushButton(tr("Stop"));
    m_stop->setToolTip(tr("Interrupt the running script (Esc)"));
    m_stop->setEnabled(false);
    auto *clear = new QPushButton(tr("Clear History"));
    connect(m_run, &QPushButton::clicked, this, &ScriptEditor::runInput);
    connect(m_stop, &QPushButton::clicked, this, &ScriptEditor::interrupt);
    connect(clear, &QPushButton::clicked, this, &ScriptEditor::clearHistory);
    for (const QKeySequence &keys :
         {QKeySequence(Qt::CTRL | Qt::Key_Return), QKeySequence(Qt::CTRL | Qt::Key_Enter)}) {
        auto *shortcut = new QShortcut(keys, m_input);
        shortcut->setContext(Qt::WidgetShortcut);
        connect(shortcut, &QShortcut::activated, this, &ScriptEditor::runInput);
    }

    auto *split = new QSplitter(Qt::Vertical);
    split->addWidget(m_history);
    split->addWidget(m_input);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_run);
    buttons->addWidget(m_stop);
    buttons->addStretch(1);
    buttons->addWidget(clear);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(split, 1);
    layout->addLayout(buttons);
}

ScriptEditor::~ScriptEditor() {
    script::setStudioScene(nullptr, {});
}

script::ScriptRunner *ScriptEditor::runner() {
    if (m_loadFailed)
        return nullptr;
    std::string error;
    script::ScriptRunner *runner = script::loadScriptRunner(&error);
    if (!runner) {
        m_loadFailed = true;
        append(fromUtf8(error) + QLatin1Char('\n'), true);
    }
    return runner;
}

void ScriptEditor::append(const QString &text, bool error, bool echo) {
    QTextCharFormat format;
    if (error)
        format.setForeground(QColor(0xd0, 0x3c, 0x3c));
    else if (echo)
        format.setForeground(palette().color(QPalette::PlaceholderText));
    QTextCursor cursor(m_history->document());
    cursor.movePosition(QTextCursor::End);
    cursor.insertText(text, format);
    m_history->setTextCursor(cursor);
    m_history->ensureCursorVisible();
}

void ScriptEditor::runInput() {
    const QTextCursor cursor = m_input->textCursor();
    // The selection's paragraph separators are U+2029; Python wants line breaks.
    const QString code = cursor.hasSelection()
                             ? cursor.selectedText().replace(QChar::ParagraphSeparator, u'\n')
                             : m_input->toPlainText();
    if (!code.trimmed().isEmpty())
        runCode(code);
}

bool ScriptEditor::runCode(const QString &code, const QString &name) {
    if (m_running)
        return false;
    QString echoed = code;
    if (!echoed.endsWith(QLatin1Char('\n')))
        echoed += QLatin1Char('\n');
    append(echoed, false, true);
    script::ScriptRunner *python = runner();
    if (!python)
        return false;
    m_running = true;
    m_run->setEnabled(false);
    m_stop->setEnabled(true);
    qApp->installEventFilter(this);
    emit runningChanged(true);

    fv_scene *studio = fv_studio_scene();
    if (studio)
        fv_scene_begin_chunk(studio, "Script");
    script::ScriptOutput output;
    output.write = [this](std::string_view text, bool error) { append(fromUtf8(text), error); };
    // The window keeps drawing (and Stop and Esc keep working) while the script runs.
    output.keepAlive = [] { QCoreApplication::processEvents(QEventLoop::AllEvents, 10); };
    const script::ScriptStatus status = python->run(code.toStdString(), name.toStdString(), output);
    if (studio)
        fv_scene_end_chunk(studio, status == script::ScriptStatus::Ok ? 1 : 0);
    if (status == script::ScriptStatus::Interrupted)
        append(tr("Interrupted: the scene is as it was before the script.\n"), true);
    else if (status == script::ScriptStatus::Failed)
        append(tr("The script failed: the scene is as it was before it.\n"), true);

    qApp->removeEventFilter(this);
    m_running = false;
    m_run->setEnabled(true);
    m_stop->setEnabled(false);
    emit runningChanged(false);
    return status == script::ScriptStatus::Ok;
}

bool ScriptEditor::runFile(const QString &path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        append(tr("%1: %2\n").arg(path, file.errorString()), true);
        return false;
    }
    const QString code = QString::fromUtf8(file.readAll());
    if (script::ScriptRunner *python = runner())
        python->addSearchPath(QFileInfo(path).absolutePath().toStdString());
    return runCode(code, path);
}

void ScriptEditor::interrupt() {
    if (!m_running)
        return;
    if (script::ScriptRunner *python = script::loadScriptRunner(nullptr))
        python->interrupt();
}

void ScriptEditor::clearHistory() {
    m_history->clear();
}

bool ScriptEditor::eventFilter(QObject *watched, QEvent *event) {
    if (!m_running || !isUserInput(event->type()))
        return QWidget::eventFilter(watched, event);
    if (event->type() == QEvent::KeyPress &&
        static_cast<QKeyEvent *>(event)->key() == Qt::Key_Escape) {
        interrupt();
        return true;
    }
    if (watched == m_stop && event->type() != QEvent::Close)
        return QWidget::eventFilter(watched, event);
    if (event->type() == QEvent::Close)
        event->ignore(); // the window stays until the script has stopped
    return true;
}

} // namespace fourveo::ui
