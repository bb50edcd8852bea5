#pragma once
// What the studio's window tests share: finding menu entries as a user reads them, and answering
// the modal dialogs a step brings up.
#include <QString>

#include <functional>
#include <memory>

class QAction;
class QMainWindow;
class QSettings;
class QTemporaryDir;
class QTimer;
class QWidget;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc
namespace fourveo::sdk {
class PluginRegistry;
}
namespace fourveo::session {
class DocumentSession;
class RegistryShapeSource;
} // namespace fourveo::session
namespace fourveo::studio {
class MainWindow;
}

namespace fourveo::studio::test {

/// A fresh studio for each test function, as a user starts it: settings and recovery files in a
/// temporary folder, the built-in plugins, a shown main window. A test class derives from it
/// (after QObject) and calls openStudio() in init() and closeStudio() in cleanup().
struct StudioUnderTest {
    StudioUnderTest();
    ~StudioUnderTest();
    /// The plugins speak `language` when one is given. False when the window did not show or
    /// the shapes plugin is not built.
    [[nodiscard]] bool openStudio(const QString &language = {});
    /// Everything goes, the window first.
    void closeStudio();

    std::unique_ptr<QTemporaryDir> m_dir;
    std::unique_ptr<QSettings> m_settings;
    std::unique_ptr<sdk::PluginRegistry> m_registry;
    std::unique_ptr<session::RegistryShapeSource> m_source;
    std::unique_ptr<doc::Scene> m_scene;
    std::unique_ptr<doc::SelectionModel> m_selection;
    std::unique_ptr<session::DocumentSession> m_session;
    std::unique_ptr<studio::MainWindow> m_window;
};

/// `text` without '&' and "...".
QString plain(QString text);

/// The menu bar's action `menu` > `item` (texts without '&' and "..."); an item whose text
/// only starts with `item` ("Undo Add hypercube") when none is equal.
QAction *menuAction(QMainWindow &window, const QString &menu, const QString &item);

/// Answers the next modal dialog with `answer` once it is up (the way a user clicks it), for as
/// long as the returned timer lives. It never lets a test hang: when no dialog comes up within
/// `deadlineMs`, or the answered one is still open then (a check in `answer` failed before it
/// closed the dialog), the test fails and the dialog is closed.
[[nodiscard]] std::unique_ptr<QTimer> whenModal(std::function<void(QWidget *)> answer,
                                                int deadlineMs = 30000);

} // namespace fourveo::studio::test
