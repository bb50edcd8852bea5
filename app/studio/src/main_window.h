#pragma once
// The studio's main window: the 4D viewports in the centre, the panels in docks around them,
// and the menus. It owns no document state of its own: the scene, the selection and the
// session (file, autosave) are given to it.
#include <QMainWindow>
#include <QPointer>

#include <fourveo/ui/keymap_shortcuts.h>
#include <fourveo/viz/handles.h>

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

class QAction;
class QComboBox;
class QDockWidget;
class QImage;
class QMenu;
class QSettings;
class QSplitter;

namespace fourveo::doc {
class Scene;
class SelectionModel;
struct SceneViews;
} // namespace fourveo::doc
namespace fourveo::sdk {
class MeshImporter;
class PluginRegistry;
} // namespace fourveo::sdk
namespace fourveo::session {
class DocumentSession;
} // namespace fourveo::session
namespace fourveo::viewport {
class Viewport;
class ViewportPane;
} // namespace fourveo::viewport

namespace fourveo::ui {
class ChannelBox;
class IkHandleTool;
class JointTool;
struct ShortcutEntry;
class ShortcutsDialog;
class OutlinerPanel;
class TimelinePanel;
struct Preferences;
} // namespace fourveo::ui

namespace fourveo::ui {
class ScriptEditor;
}

namespace fourveo::studio {

class PaintWeightsController;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(doc::Scene &scene, doc::SelectionModel &selection, session::DocumentSession &session,
               const sdk::PluginRegistry &plugins, QSettings &settings, QWidget *parent = nullptr);
    ~MainWindow() override;

    viewport::Viewport *viewport(int index) const { return m_viewports[std::size_t(index)]; }
    int viewportCount() const { return int(m_viewports.size()); }
    /// View > New Viewport: one more viewport (projection mode) in a floating dock.
    void newViewport();
    /// What the scene file keeps of the views (docs/scene-format.md, "views"): every viewport's
    /// mode, projection and 3D camera, whether its window is shown, and how the first two share
    /// the width. Save and autosave write it (DocumentSession::aboutToWrite).
    doc::SceneViews views() const;
    /// Shows the scene's saved views exactly: as many viewports as it has (two at least), their
    /// modes, projections and cameras, and the split. A scene without them keeps the viewports
    /// and their modes and frames everything in each. Opening, recovering and New do this.
    void restoreViews();
    /// Opens `path` (the error is shown when it cannot be read; the document stays as it was).
    bool openFile(const QString &path);
    /// Reads a mesh through an importer plugin and adds it (one undo step); errors are shown and
    /// change nothing.
    bool importFile(const sdk::MeshImporter &importer, const QString &path);
    /// Windows > Script Editor's panel (hidden until shown; Python loads on its first run).
    ui::ScriptEditor *scriptEditor() const { return m_scriptEditor; }
    /// Runs the user's start-up script, <config>/scripts/userSetup.py (Maya's userSetup.py),
    /// when there is one: Python is loaded then, after the window is up. Its folder is on
    /// sys.path for every script. Returns false when the script failed (the Script Editor then
    /// opens, showing why).
    bool runStartupScript();
    /// Autosave interval and keymap from the preferences (the language applies at start-up).
    void applyPreferences(const ui::Preferences &preferences);
    /// Offers the autosaves a crash left in `folder`, newest first: recover, discard or keep for
    /// the next start. True when one was opened.
    bool offerRecovery(const QString &folder);
    /// Asks about unsaved changes: true when the caller may go on (saved or thrown away).
    bool maybeSave();
    /// The dock layout of a fresh install.
    void resetLayout();
    /// The whole window as it looks, the viewports read back from GL (docs and tests).
    QImage screenshot();

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void buildMenus();
    void buildFileMenu();
    void buildEditMenu();
    void buildCreateMenu();
    void buildAnimateMenu();
    /// Skin: Bind Skin (and its option box), Unbind Skin, Go to Bind Pose.
    void buildSkinMenu();
    void buildSkinWeightActions(QMenu *skin);
    /// Create > Joint Tool on: every viewport places joints on its hyperplane.
    void startJointTool();
    /// Ends the chain: the viewports select again.
    void endJointTool();
    void runBindSkin();
    void buildViewMenu();
    void buildWindowsMenu();
    void buildHelpMenu();
    void buildToolBar();
    QDockWidget *addPanel(const QString &title, const QString &objectName, QWidget *panel,
                          Qt::DockWidgetArea area);
    QWidget *makeViewportPane(int index);
    /// The dock of a viewport that has a window of its own (the third and later), else null.
    QDockWidget *dockOf(std::size_t index) const;
    /// Closes the last viewport, a window of its own, for good.
    void removeLastViewport();
    void updateTitle();
    void updateRecentMenu();
    bool save();
    bool saveAs();
    void editPreferences();
    void showError(const QString &title, const QString &message);
    /// What Help > Keyboard Shortcuts lists: every menu entry with keys, the viewports' bindings.
    std::vector<ui::ShortcutEntry> shortcutEntries() const;
    /// Why the document refused an edit, in the status bar (the panels' editRefused comes here).
    void showRefusal(const QString &message);
    /// Clears the status bar's refusal once an edit succeeds (or is undone or redone).
    void dropStaleRefusal();
    /// Runs an edit that says why it was refused in `error` (returning false), and shows why.
    bool tryEdit(const std::function<bool(std::string *error)> &edit);

    doc::Scene &m_scene;
    QString m_refusal; ///< the refusal the status bar shows, until an edit goes through
    QPointer<ui::ShortcutsDialog> m_shortcutsDialog; ///< Help > Keyboard Shortcuts, while open
    doc::SelectionModel &m_selection;
    session::DocumentSession &m_session;
    ui::ScriptEditor *m_scriptEditor = nullptr;
    const sdk::PluginRegistry &m_plugins;
    QSettings &m_settings;
    /// Keeps the viewport's tool in step with the others, and shows its announcements.
    void watchViewport(viewport::Viewport *viewport);
    /// The preset's keys on the actions that have preset-dependent keys (shown in the menus).
    void applyShortcuts(ui::KeymapChoice keymap);
    /// The move tool's axis orientation in every viewport and the tools bar, kept in the
    /// settings for the next start (as Maya keeps its tool settings).
    void setMoveAxis(viz::AxisOrientation orientation);

    QSplitter *m_split = nullptr; ///< viewports 1 and 2, side by side
    std::vector<viewport::ViewportPane *> m_panes;
    std::vector<viewport::Viewport *> m_viewports;
    std::vector<std::pair<QAction *, viz::Tool>> m_toolActions;
    std::array<QAction *, ui::kStudioActionCount> m_keyed{};
    QByteArray m_defaultState;
    QMenu *m_windowsMenu = nullptr;
    QMenu *m_recentMenu = nullptr;
    ui::OutlinerPanel *m_outliner = nullptr;
    ui::ChannelBox *m_channels = nullptr;
    ui::TimelinePanel *m_timeline = nullptr;
    QAction *m_autoKey = nullptr;
    ui::JointTool *m_jointTool = nullptr;
    QAction *m_jointToolAction = nullptr;
    ui::IkHandleTool *m_ikHandleTool = nullptr;
    QAction *m_ikHandleAction = nullptr;
    PaintWeightsController *m_paintWeights = nullptr; ///< Skin > Paint Skin Weights Tool
    QComboBox *m_moveAxis = nullptr;                  ///< the tools bar's "Move Axis" chooser
};

} // namespace fourveo::studio
