#include "studio_test_util.h"

#include "main_window.h"

#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/document_session.h>
#include <fourveo/session/registry_shape_source.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

namespace fourveo::studio::test {

StudioUnderTest::StudioUnderTest() = default;

StudioUnderTest::~StudioUnderTest() {
    closeStudio();
}

bool StudioUnderTest::openStudio(const QString &language) {
    m_dir = std::make_unique<QTemporaryDir>();
    m_settings = std::make_unique<QSettings>(m_dir->filePath("settings.ini"), QSettings::IniFormat);
    m_registry = std::make_unique<sdk::PluginRegistry>();
    if (!language.isEmpty())
        m_registry->setLanguage(language.toStdString());
    m_registry->loadDefault();
    if (!m_registry->shapeGenerator("hypercube")) {
        qWarning("the shapes plugin is not built");
        return false;
    }
    m_source = std::make_unique<session::RegistryShapeSource>(*m_registry);
    m_scene = std::make_unique<doc::Scene>();
    m_scene->setShapeSource(m_source.get());
    m_selection = std::make_unique<doc::SelectionModel>(*m_scene);
    m_session = std::make_unique<session::DocumentSession>(*m_scene, m_settings.get(),
                                                           m_dir->filePath("recovery"));
    m_window = std::make_unique<studio::MainWindow>(*m_scene, *m_selection, *m_session, *m_registry,
                                                    *m_settings);
    m_window->resize(1200, 800);
    m_window->show();
    return QTest::qWaitForWindowExposed(m_window.get());
}

void StudioUnderTest::closeStudio() {
    m_window.reset();
    m_session.reset();
    m_selection.reset();
    m_scene.reset();
    m_source.reset();
    m_registry.reset();
    m_settings.reset();
    m_dir.reset();
}

QString plain(QString text) {
    return text.remove(QLatin1Char('&')).remove(QStringLiteral("..."));
}

/// The menu bar's action `menu` > `item` (texts without '&' and "..."); an item whose text
/// only starts with `item` ("Undo Add hypercube") when none is equal.
QAction *menuAction(QMainWindow &window, const QString &menu, const QString &item) {
    QAction *prefixed = nullptr;
    for (QAction *top : window.menuBar()->actions())
        if (plain(top->text()) == menu && top->menu())
            for (QAction *a : top->menu()->actions()) {
                if (plain(a->text()) == item)
                    return a;
                if (!prefixed && plain(a->text()).startsWith(item))
                    prefixed = a;
            }
    if (!prefixed)
        qWarning("no menu item %s > %s", qPrintable(menu), qPrintable(item));
    return prefixed;
}

/// Answers the next modal dialog with `answer` once it is up (the way a user clicks it), for as
/// long as the returned timer lives. It never lets a test hang: when no dialog comes up within
/// `deadlineMs`, or the answered one is still open then (a check in `answer` failed before it
/// closed the dialog), the test fails and the dialog is closed.
std::unique_ptr<QTimer> whenModal(std::function<void(QWidget *)> answer, int deadlineMs) {
    auto timer = std::make_unique<QTimer>();
    timer->setInterval(20);
    QTimer *poll = timer.get();
    auto answered = std::make_shared<bool>(false);
    QElapsedTimer clock;
    clock.start();
    QObject::connect(poll, &QTimer::timeout, [poll, answer, answered, clock, deadlineMs] {
        QWidget *modal = QApplication::activeModalWidget();
        if (!*answered && modal) {
            *answered = true;
            answer(modal);
            return;
        }
        if (*answered && !modal) {
            poll->stop(); // answered and closed
            return;
        }
        if (clock.elapsed() > deadlineMs) {
            poll->stop();
            if (modal)
                modal->close();
            QTest::qFail(*answered ? "the answered modal dialog was still open at the deadline"
                                   : "no modal dialog came up before the deadline",
                         __FILE__, __LINE__);
        }
    });
    poll->start();
    return timer;
}

} // namespace fourveo::studio::test
