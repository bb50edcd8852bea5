#include "main_window.h"
#include "paint_weights_controller.h"
#include "svg_icon_engine.h"

#include <fourveo/document/actions.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/keying.h>
#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_views.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin_weight_edits.h>
#include <fourveo/parameters/parameters.h>
#include <fourveo/sdk/interfaces.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/document_session.h>
#include <fourveo/ui/channel_box.h>
#include <fourveo/ui/component_editor.h>
#include <fourveo/ui/export_dialog.h>
#include <fourveo/ui/graph_editor.h>
#include <fourveo/ui/ik_handle_tool.h>
#include <fourveo/ui/keymap_shortcuts.h>
#include <fourveo/ui/make_4d_dialog.h>
#include <fourveo/ui/mesh_files.h>
#include <fourveo/ui/node_edit_actions.h>
#include <fourveo/ui/outliner_model.h>
#include <fourveo/ui/outliner_panel.h>
#include <fourveo/ui/paint_skin_weights.h>
#include <fourveo/ui/plugin_manager_dialog.h>
#include <fourveo/ui/preferences_dialog.h>
#include <fourveo/ui/rigging.h>
#include <fourveo/ui/script_editor.h>
#include <fourveo/ui/shortcuts_dialog.h>
#include <fourveo/ui/skin_weight_tools.h>
#include <fourveo/ui/timeline_panel.h>
#include <fourveo/viewport/viewport.h>
#include <fourveo/viewport/viewport_pane.h>
#include <fourveo/viz/navigation.h>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDesktopServices>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QTreeView>
#include <QUndoStack>
#include <QUndoView>
#include <QUrl>

#include <algorithm>
#include <cmath>

// The icons are compiled into this static library: the program that links it registers them
// (Q_INIT_RESOURCE must be called outside any namespace).
static void initStudioResources() {
    Q_INIT_RESOURCE(studio);
}

namespace fourveo::studio {

namespace {

const char *const kGeometryKey = "studio/geometry";
const char *const kStateKey = "studio/windowState";
// The dock layout's version: a layout saved by a build with another default is not restored
// (1: the attribute editor runs down to the timeline, the undo history a tab behind it).
constexpr int kLayoutVersion = 1;
/// The move tool's axis orientation: "object" or "world".
const char *const kMoveAxisKey = "tools/moveAxisOrientation";

QString fromStd(const std::string &s) {
    return QString::fromStdString(s);
}

/// One of the studio's icons (resources/icons), or a null icon when there is none by that name.
QIcon studioIcon(const QString &name) {
    const QString path = QStringLiteral(":/icons/") + name + QStringLiteral(".svg");
    return QFile::exists(path) ? svgIcon(path) : QIcon();
}

} // namespace

MainWindow::MainWindow(doc::Scene &scene, doc::SelectionModel &selection,
                       session::DocumentSession &session, const sdk::PluginRegistry &plugins,
                       QSettings &settings, QWidget *parent)
    : QMainWindow(parent)
    , m_scene(scene)
    , m_selection(selection)
    , m_session(session)
    , m_plugins(plugins)
    , m_settings(settings) {
    initStudioResources();
    setWindowIcon(studioIcon(QStringLiteral("fourveo")));
    m_split = new QSplitter(Qt::Horizontal);
    m_split->addWidget(makeViewportPane(0));
    m_split->addWidget(makeViewportPane(1));
    setCentralWidget(m_split);

    m_outliner = new ui::OutlinerPanel(m_scene, m_selection);
    addPanel(tr("Outliner"), QStringLiteral("outliner"), m_outliner, Qt::LeftDockWidgetArea);
    // Each row shows the icon its Create menu entry has: a hypercube looks like one. A shape
    // whose generator no loaded plug-in provides has a warning sign instead (the attribute
    // editor says which generator is missing).
    m_outliner->model()->setIconProvider([this](const doc::Node &node) {
        switch (node.type()) {
        case doc::NodeType::Shape4:
            if (node.shape().isImported())
                return studioIcon(QStringLiteral("import"));
            if (!m_plugins.shapeGenerator(node.shape().generatorId))
                return style()->standardIcon(QStyle::SP_MessageBoxWarning);
            return studioIcon(fromStd(node.shape().generatorId));
        case doc::NodeType::Camera4:
            return studioIcon(QStringLiteral("camera4d"));
        case doc::NodeType::Group:
            return studioIcon(QStringLiteral("group-node"));
        case doc::NodeType::IkHandle4:
            return studioIcon(QStringLiteral("ik-handle"));
        case doc::NodeType::Joint4:
            return studioIcon(QStringLiteral("joint"));
        case doc::NodeType::Object3:
            return studioIcon(QStringLiteral("object3d"));
        }
        return QIcon();
    });
    // The visibility check box drawn as Maya's eye.
    m_outliner->view()->setStyleSheet(
        QStringLiteral("QTreeView::indicator { width: 18px; height: 18px; }"
                       "QTreeView::indicator:checked { image: url(:/icons/eye.svg); }"
                       "QTreeView::indicator:unchecked { image: url(:/icons/eye-closed.svg); }"));
    connect(m_outliner, &ui::OutlinerPanel::editRefused, this, &MainWindow::showRefusal);
    m_channels = new ui::ChannelBox(m_scene, m_selection);
    m_channels->setPluginRegistry(&m_plugins);
    QDockWidget *channelsDock = addPanel(tr("Attribute Editor"), QStringLiteral("attributeEditor"),
                                         m_channels, Qt::RightDockWidgetArea);
    connect(m_channels, &ui::ChannelBox::editRefused, this, &MainWindow::showRefusal);
    auto *history = new QUndoView(m_scene.undoStack());
    history->setEmptyLabel(tr("<opened>"));
    QDockWidget *historyDock = addPanel(tr("Undo History"), QStringLiteral("undoHistory"), history,
                                        Qt::RightDockWidgetArea);
    // A tab behind the attribute editor, as Maya's Attribute Editor and Tool Settings sit behind
    // its channel box: the channels get the whole column.
    tabifyDockWidget(channelsDock, historyDock);
    channelsDock->raise();
    auto *graph = new ui::GraphEditor(m_scene, m_selection);
    QDockWidget *graphDock = addPanel(tr("Graph Editor"), QStringLiteral("graphEditor"), graph,
                                      Qt::BottomDockWidgetArea);
    connect(graph, &ui::GraphEditor::editRefused, this, &MainWindow::showRefusal);
    m_timeline = new ui::TimelinePanel(m_scene, m_selection);
    QDockWidget *timelineDock =
        addPanel(tr("Timeline"), QStringLiteral("timeline"), m_timeline, Qt::BottomDockWidgetArea);
    // As in Maya, the channel box runs from the top down to the time slider, so every transform
    // channel of a 4D shape shows at 1440×900; the time slider, with the graph editor above it,
    // runs from the left edge to the channel box.
    setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    splitDockWidget(graphDock, timelineDock, Qt::Vertical);
    resizeDocks({graphDock, timelineDock}, {260, 90}, Qt::Vertical);
    connect(m_timeline, &ui::TimelinePanel::editRefused, this, &MainWindow::showRefusal);
    // Maya's Script Editor (Windows > General Editors > Script Editor): closed at first, a
    // floating window when opened, as Maya's is; Python loads on the first run.
    m_scriptEditor =
        new ui::ScriptEditor(m_scene, [this] { return m_session.filePath().toStdString(); });
    QDockWidget *scriptDock = addPanel(tr("Script Editor"), QStringLiteral("scriptEditor"),
                                       m_scriptEditor, Qt::BottomDockWidgetArea);
    scriptDock->setFloating(true);
    scriptDock->resize(720, 480);
    scriptDock->hide();
    connect(m_scriptEditor, &ui::ScriptEditor::runningChanged, this, [this](bool running) {
        statusBar()->showMessage(running ? tr("Running a script (Esc stops it)") : tr("Ready"));
    });

    // Maya's Component Editor (Windows > General Editors): a floating window, closed at first.
    auto *components = new ui::ComponentEditor(m_scene, m_selection);
    QDockWidget *componentsDock =
        addPanel(tr("Component Editor"), QStringLiteral("componentEditor"), components,
                 Qt::RightDockWidgetArea);
    componentsDock->setFloating(true);
    componentsDock->resize(520, 300);
    componentsDock->hide();
    connect(components, &ui::ComponentEditor::editRefused, this, &MainWindow::showRefusal);

    m_autoKey = new QAction(tr("&Auto Key"), this);
    m_autoKey->setCheckable(true);
    m_autoKey->setToolTip(tr("Edits key the animated channels they change at the current frame"));
    connect(m_autoKey, &QAction::toggled, this, [this](bool on) {
        for (auto *v : m_viewports)
            v->setAutoKey(on);
        m_channels->setAutoKey(on);
    });
    m_jointTool = new ui::JointTool(m_scene, m_selection, this);
    connect(m_jointTool, &ui::JointTool::statusChanged, this,
            [this](const QString &text) { statusBar()->showMessage(text); });
    connect(m_jointTool, &ui::JointTool::editRefused, this, &MainWindow::showRefusal);
    m_ikHandleTool = new ui::IkHandleTool(m_scene, m_selection, this);
    connect(m_ikHandleTool, &ui::IkHandleTool::statusChanged, this,
            [this](const QString &text) { statusBar()->showMessage(text); });
    connect(m_ikHandleTool, &ui::IkHandleTool::editRefused, this, &MainWindow::showRefusal);
    m_paintWeights = new PaintWeightsController(
        m_scene, m_selection, [this] { return m_viewports; }, this);
    connect(m_paintWeights, &PaintWeightsController::status, this,
            [this](const QString &text) { statusBar()->showMessage(text); });
    connect(m_paintWeights, &PaintWeightsController::refused, this, &MainWindow::showRefusal);
    // Maya's Tool Settings: a tab behind the Attribute Editor, brought forward by the tool.
    // In a scroll area, as Maya's: its controls must not widen the column it shares.
    auto *toolScroll = new QScrollArea;
    toolScroll->setWidgetResizable(true);
    toolScroll->setWidget(new ui::PaintSkinWeightsPanel(m_paintWeights->tool()));
    QDockWidget *toolDock = addPanel(tr("Tool Settings"), QStringLiteral("toolSettings"),
                                     toolScroll, Qt::RightDockWidgetArea);
    tabifyDockWidget(channelsDock, toolDock);
    toolDock->hide(); // until the tool is on: a third tab would widen the column
    channelsDock->raise();
    connect(m_paintWeights, &PaintWeightsController::activeChanged, this, [toolDock](bool on) {
        if (on) {
            toolDock->show();
            toolDock->raise();
        }
    });
    buildMenus();
    setMoveAxis(m_settings.value(QLatin1String(kMoveAxisKey)).toString() == QLatin1String("world")
                    ? viz::AxisOrientation::World
                    : viz::AxisOrientation::Object);
    statusBar()->showMessage(tr("Ready"));

    connect(&m_session, &session::DocumentSession::titleChanged, this, &MainWindow::updateTitle);
    connect(&m_session, &session::DocumentSession::recentFilesChanged, this,
            &MainWindow::updateRecentMenu);
    connect(&m_session, &session::DocumentSession::autosaveFailed, this,
            [this](const QString &error) {
                statusBar()->showMessage(tr("Autosave failed: %1").arg(error));
            });
    connect(m_scene.undoStack(), &QUndoStack::indexChanged, this, &MainWindow::dropStaleRefusal);
    // The views are the window's until a save writes them into the scene (as the current frame,
    // they are no edit: orbiting marks nothing modified), and an opened scene's are shown.
    connect(&m_session, &session::DocumentSession::aboutToWrite, this,
            [this] { m_scene.setViews(views()); });
    connect(&m_scene, &doc::Scene::changed, this, [this](const doc::ChangeEvent &event) {
        if (event.kind == doc::ChangeEvent::Kind::SceneReset)
            restoreViews();
    });
    updateTitle();
    updateRecentMenu();

    // The layout of a fresh install, kept for Windows > Reset Layout, then the saved one.
    m_defaultState = saveState(kLayoutVersion);
    restoreGeometry(m_settings.value(QLatin1String(kGeometryKey)).toByteArray());
    restoreState(m_settings.value(QLatin1String(kStateKey)).toByteArray(), kLayoutVersion);
}

MainWindow::~MainWindow() = default;

bool MainWindow::runStartupScript() {
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) +
                           QStringLiteral("/scripts");
    const QString startup = folder + QStringLiteral("/userSetup.py");
    if (!QFileInfo::exists(startup))
        return true;
    if (m_scriptEditor->runFile(startup))
        return true;
    if (QDockWidget *dock = findChild<QDockWidget *>(QStringLiteral("scriptEditor")))
        dock->show();
    return false;
}

QWidget *MainWindow::makeViewportPane(int index) {
    auto *pane =
        new viewport::ViewportPane(m_scene, m_selection, index + 1,
                                   index == 0 ? viz::GeometryMode::Slice : viz::GeometryMode::Both);
    m_panes.push_back(pane);
    m_viewports.push_back(pane->viewport());
    return pane;
}

QDockWidget *MainWindow::addPanel(const QString &title, const QString &objectName, QWidget *panel,
                                  Qt::DockWidgetArea area) {
    auto *dock = new QDockWidget(title, this);
    dock->setObjectName(objectName); // saveState() keys the layout by it
    dock->setWidget(panel);
    addDockWidget(area, dock);
    if (m_windowsMenu)
        m_windowsMenu->insertAction(m_windowsMenu->actions().value(0), dock->toggleViewAction());
    return dock;
}

void MainWindow::buildMenus() {
    buildFileMenu();
    buildEditMenu();
    buildCreateMenu();
    buildAnimateMenu();
    buildSkinMenu();
    buildViewMenu();
    buildWindowsMenu();
    buildHelpMenu();
    buildToolBar();
    applyShortcuts(ui::KeymapChoice::Maya);
}

void MainWindow::applyShortcuts(ui::KeymapChoice keymap) {
    for (int i = 0; i < ui::kStudioActionCount; ++i)
        if (QAction *a = m_keyed[std::size_t(i)])
            a->setShortcuts(ui::shortcutsFor(keymap, ui::StudioAction(i)));
}

void MainWindow::watchViewport(viewport::Viewport *source) {
    // The Joint Tool: a click places a joint, Enter, Esc or another tool end the chain.
    connect(source, &viewport::Viewport::pointPlaced, this,
            [this](const Vec4 &world) { m_jointTool->place(world); });
    connect(source, &viewport::Viewport::placingEnded, this, &MainWindow::endJointTool);
    m_paintWeights->watch(source);
    connect(source, &viewport::Viewport::announced, this,
            [this](const QString &message) { statusBar()->showMessage(message); });
    // The tool is global, as in Maya: Q W E R in one viewport set it in all of them; so is the
    // move tool's axis orientation (W held + click in one viewport).
    connect(source, &viewport::Viewport::headsUpChanged, this, [this, source] {
        const viz::Tool t = source->tool();
        for (auto *v : m_viewports)
            if (v->tool() != t)
                v->setTool(t);
        for (auto *v : m_viewports) // vertex selection too, as Maya's component mode
            if (v->vertexMode() != source->vertexMode())
                v->setVertexMode(source->vertexMode());
        for (const auto &[action, tool] : m_toolActions)
            if (tool == t)
                action->setChecked(true);
        if (m_moveAxis && source->moveAxis() != viz::AxisOrientation(m_moveAxis->currentIndex()))
            setMoveAxis(source->moveAxis());
    });
}

void MainWindow::newViewport() {
    const int number = int(m_panes.size()) + 1;
    auto *pane =
        new viewport::ViewportPane(m_scene, m_selection, number, viz::GeometryMode::Projection);
    viewport::Viewport *v = pane->viewport();
    // The new one starts like the others: same tool, markers, grid, auto-key and keymap.
    const viewport::Viewport *first = m_viewports.front();
    v->setTool(first->tool());
    v->setMoveAxis(first->moveAxis());
    v->setMarkersVisible(first->markersVisible());
    v->setGridVisible(first->gridVisible());
    v->setAutoKey(first->autoKey());
    v->setKeymap(first->keymap());
    v->setPlacing(m_jointTool->isActive());
    m_panes.push_back(pane);
    m_viewports.push_back(v);
    watchViewport(v);
    QDockWidget *dock =
        addPanel(tr("Viewport %1").arg(number), QStringLiteral("viewport%1").arg(number), pane,
                 Qt::RightDockWidgetArea);
    dock->setFloating(true); // which hides it (a new window): show it
    dock->resize(640, 480);
    dock->show();
    v->frameAll();
}

QDockWidget *MainWindow::dockOf(std::size_t index) const {
    if (index < 2 || index >= m_panes.size())
        return nullptr;
    for (QWidget *w = m_panes[index]->parentWidget(); w && w != this; w = w->parentWidget())
        if (auto *dock = qobject_cast<QDockWidget *>(w))
            return dock;
    return nullptr;
}

void MainWindow::removeLastViewport() {
    QDockWidget *dock = dockOf(m_panes.size() - 1);
    if (!dock)
        return; // the first two stay
    m_panes.pop_back();
    m_viewports.pop_back();
    // Deleted later, not now: this runs inside the scene's SceneReset signal, which may still
    // be on its way to this viewport.
    dock->hide();
    dock->deleteLater();
}

doc::SceneViews MainWindow::views() const {
    doc::SceneViews views;
    const QList<int> sizes = m_split->sizes();
    const double total = double(sizes.value(0) + sizes.value(1));
    views.split = total > 0 ? sizes.value(0) / total : 0.5;
    for (std::size_t i = 0; i < m_panes.size(); ++i) {
        doc::ViewportView view = m_panes[i]->view();
        if (QDockWidget *dock = dockOf(i))
            view.shown = !dock->isHidden();
        views.viewports.push_back(view);
    }
    return views;
}

void MainWindow::restoreViews() {
    if (!m_scene.views()) {
        // The default view of a scene that has none: everything in sight.
        for (auto *v : m_viewports)
            v->frameAll();
        return;
    }
    const doc::SceneViews views = *m_scene.views();
    const std::size_t count = std::max<std::size_t>(2, views.viewports.size());
    while (m_panes.size() < count)
        newViewport();
    while (m_panes.size() > count)
        removeLastViewport();
    for (std::size_t i = 0; i < count; ++i) {
        if (i >= views.viewports.size()) {
            m_viewports[i]->frameAll(); // a file with one viewport: the second as by default
            continue;
        }
        m_panes[i]->setView(views.viewports[i]);
        if (QDockWidget *dock = dockOf(i))
            dock->setVisible(views.viewports[i].shown);
    }
    QList<int> sizes = m_split->sizes();
    const int total = std::max(sizes.value(0) + sizes.value(1), 2);
    const int first = int(std::lround(views.split * total));
    m_split->setSizes({first, total - first});
}

void MainWindow::buildToolBar() {
    QToolBar *bar = addToolBar(tr("Tools"));
    bar->setObjectName(QStringLiteral("toolsToolBar"));
    auto *tools = new QActionGroup(this);
    struct Entry {
        QString label;
        QString icon;
        viz::Tool tool;
    };
    const Entry entries[] = {{tr("Select (Q)"), QStringLiteral("select"), viz::Tool::Select},
                             {tr("Move (W)"), QStringLiteral("move"), viz::Tool::Translate},
                             {tr("Rotate (E)"), QStringLiteral("rotate"), viz::Tool::Rotate},
                             {tr("Scale (R)"), QStringLiteral("scale"), viz::Tool::Scale}};
    for (const Entry &e : entries) {
        QAction *a = bar->addAction(studioIcon(e.icon), e.label);
        a->setCheckable(true);
        a->setChecked(e.tool == viz::Tool::Select);
        tools->addAction(a);
        m_toolActions.emplace_back(a, e.tool);
        connect(a, &QAction::triggered, this, [this, t = e.tool] {
            for (auto *v : m_viewports)
                v->setTool(t);
        });
    }
    // The move tool's setting, as Maya's Tool Settings has it: Axis Orientation.
    bar->addSeparator();
    auto *label = new QLabel(tr("Move Axis:"));
    label->setContentsMargins(4, 0, 4, 0);
    bar->addWidget(label);
    m_moveAxis = new QComboBox;
    m_moveAxis->setObjectName(QStringLiteral("moveAxisChooser"));
    // In the order of viz::AxisOrientation.
    m_moveAxis->addItems({tr("Object"), tr("World")});
    m_moveAxis->setToolTip(tr("The move tool's axes: the object's own, or the world's (W held + "
                              "click in a viewport)"));
    label->setBuddy(m_moveAxis);
    connect(m_moveAxis, &QComboBox::activated, this,
            [this](int index) { setMoveAxis(viz::AxisOrientation(index)); });
    bar->addWidget(m_moveAxis);
    for (auto *v : m_viewports)
        watchViewport(v);
    bar->addSeparator();
    bar->addAction(m_autoKey);
}

void MainWindow::setMoveAxis(viz::AxisOrientation orientation) {
    // The chooser first: the viewports' headsUpChanged then finds nothing left to follow.
    m_moveAxis->setCurrentIndex(int(orientation));
    for (auto *v : m_viewports)
        if (v->moveAxis() != orientation)
            v->setMoveAxis(orientation);
    m_settings.setValue(QLatin1String(kMoveAxisKey), orientation == viz::AxisOrientation::World
                                                         ? QStringLiteral("world")
                                                         : QStringLiteral("object"));
}

void MainWindow::buildFileMenu() {
    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *newScene = file->addAction(tr("&New"), this, [this] {
        if (maybeSave())
            m_session.newScene();
    });
    newScene->setShortcut(QKeySequence::New);
    newScene->setIcon(studioIcon(QStringLiteral("new")));
    QAction *open = file->addAction(tr("&Open..."), this, [this] {
        if (!maybeSave())
            return;
        const QString dir = QFileInfo(m_session.filePath()).absolutePath();
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open Scene"), m_session.filePath().isEmpty() ? QString() : dir,
            tr("Fourveo scenes (*.fourveo)"));
        if (!path.isEmpty())
            openFile(path);
    });
    open->setShortcut(QKeySequence::Open);
    open->setIcon(studioIcon(QStringLiteral("open")));
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    file->addSeparator();
    QAction *saveAction = file->addAction(tr("&Save"), this, [this] { save(); });
    saveAction->setShortcut(QKeySequence::Save);
    saveAction->setIcon(studioIcon(QStringLiteral("save")));
    QAction *saveAsAction = file->addAction(tr("Save &As..."), this, [this] { saveAs(); });
    saveAsAction->setShortcut(QKeySequence(QStringLiteral("Ctrl+Shift+S")));
    file->addSeparator();
    // One Import entry per importer plugin, named after its format.
    QMenu *importMenu = file->addMenu(studioIcon(QStringLiteral("import")), tr("&Import"));
    for (const sdk::MeshImporter *importer : m_plugins.importers()) {
        const sdk::FileFormat format = importer->format();
        QStringList patterns;
        for (const std::string &ext : format.extensions)
            patterns << QStringLiteral("*.") + fromStd(ext);
        const QString filter = fromStd(format.name) + QStringLiteral(" (") +
                               patterns.join(QLatin1Char(' ')) + QLatin1Char(')');
        importMenu->addAction(
            fromStd(format.name) + QStringLiteral("..."), this, [this, importer, filter] {
                const QString path =
                    QFileDialog::getOpenFileName(this, tr("Import"), QString(), filter);
                if (!path.isEmpty())
                    importFile(*importer, path);
            });
    }
    importMenu->setEnabled(!importMenu->isEmpty());
    // Maya's File > Export: the dialog picks the file type (OBJ sequence or one .usda).
    QAction *exportSequence = file->addAction(tr("&Export..."), this, [this] {
        ui::ExportDialog dialog(m_scene, m_session.filePath(), this);
        dialog.exec();
    });
    exportSequence->setShortcut(QKeySequence(QStringLiteral("Ctrl+E")));
    exportSequence->setIcon(studioIcon(QStringLiteral("export")));
    exportSequence->setShortcutContext(Qt::ApplicationShortcut);
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    // Viewports are windows of their own: the shortcuts must work while one has the focus.
    for (QAction *a : {newScene, open, saveAction, saveAsAction, quit})
        a->setShortcutContext(Qt::ApplicationShortcut);
}

void MainWindow::buildEditMenu() {
    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = m_scene.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setIcon(studioIcon(QStringLiteral("undo")));
    QAction *redo = m_scene.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts(
        {QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y"))});
    redo->setIcon(studioIcon(QStringLiteral("redo")));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    // The node edits are the outliner's context-menu actions too: one set (node_edit_actions.h).
    using Kind = ui::NodeEditActions::Kind;
    ui::NodeEditActions *nodeEdits = m_outliner->editActions();
    QAction *remove = nodeEdits->action(Kind::Delete);
    remove->setIcon(studioIcon(QStringLiteral("delete")));
    m_keyed[int(ui::StudioAction::Delete)] = remove;
    QAction *duplicate = nodeEdits->action(Kind::Duplicate);
    duplicate->setIcon(studioIcon(QStringLiteral("duplicate")));
    m_keyed[int(ui::StudioAction::Duplicate)] = duplicate;
    QAction *group = nodeEdits->action(Kind::Group);
    group->setIcon(studioIcon(QStringLiteral("group")));
    QAction *ungroup = nodeEdits->action(Kind::Ungroup);
    for (QAction *a : {remove, duplicate, group, ungroup})
        edit->addAction(a);
    edit->addSeparator();
    QAction *selectAll = edit->addAction(tr("Select &All"), this, [this] {
        std::vector<doc::NodeId> all;
        for (const doc::Node *node : m_scene.nodes())
            all.push_back(node->id());
        m_selection.setSelection(all);
    });
    m_keyed[int(ui::StudioAction::SelectAll)] = selectAll;
    QAction *hide = nodeEdits->action(Kind::ToggleVisibility);
    edit->addAction(hide);
    m_keyed[int(ui::StudioAction::Hide)] = hide;
    // Maya's Select > Vertices (F9) and the object/component toggle (F8), for every viewport.
    QAction *vertices = edit->addAction(tr("Select &Vertices"), this, [this] {
        for (auto *v : m_viewports)
            v->setVertexMode(true);
    });
    vertices->setObjectName(QStringLiteral("selectVerticesAction"));
    vertices->setShortcut(QKeySequence(Qt::Key_F9));
    vertices->setStatusTip(tr("Clicks and drags in the viewports select vertices of the 4D "
                              "shapes' cross-sections"));
    QAction *objects = edit->addAction(tr("Object / Vertex &Selection"), this, [this] {
        const bool on = !m_viewports.front()->vertexMode();
        for (auto *v : m_viewports)
            v->setVertexMode(on);
    });
    objects->setShortcut(QKeySequence(Qt::Key_F8));
    for (QAction *a : {vertices, objects})
        a->setShortcutContext(Qt::ApplicationShortcut); // from a viewport's window too
    for (QAction *a : {undo, redo, remove, duplicate, group, ungroup, selectAll, hide})
        a->setShortcutContext(Qt::ApplicationShortcut);
    edit->addSeparator();
    QAction *preferences =
        edit->addAction(tr("&Preferences..."), this, &MainWindow::editPreferences);
    preferences->setShortcut(QKeySequence::Preferences);
    preferences->setShortcutContext(Qt::ApplicationShortcut);
}

void MainWindow::buildCreateMenu() {
    QMenu *create = menuBar()->addMenu(tr("&Create"));
    auto add = [this](doc::NodeType type, const std::string &name, const doc::ShapeSpec &spec) {
        auto *command = new doc::AddNodeCommand(m_scene, type, name, doc::kNoNode, spec);
        std::string error;
        if (!m_scene.push(command, &error)) {
            showError(tr("Create"), fromStd(error));
            return;
        }
        m_selection.setSelection({command->nodeId()});
    };
    // One entry per shape generator a plugin offers, in the registry's order.
    for (const sdk::ShapeGenerator *generator : m_plugins.shapeGenerators()) {
        const std::string id = generator->id();
        QAction *a = create->addAction(studioIcon(fromStd(id)), fromStd(generator->label()), this,
                                       [add, id] {
                                           add(doc::NodeType::Shape4, id, doc::ShapeSpec{id, {}});
                                       });
        a->setStatusTip(fromStd(generator->description()));
    }
    if (!create->isEmpty())
        create->addSeparator();
    create->addAction(studioIcon(QStringLiteral("camera4d")), tr("4D &Camera"), this,
                      [add] { add(doc::NodeType::Camera4, "camera4d", {}); });
    create->addAction(studioIcon(QStringLiteral("group-node")),
                      tr("&Group", "Create menu: a new, empty group node"), this,
                      [add] { add(doc::NodeType::Group, "group", {}); });
    // Maya's Joint Tool: clicks in a viewport build a chain of joints on its hyperplane.
    create->addSeparator();
    m_jointToolAction = create->addAction(studioIcon(QStringLiteral("joint")), tr("&Joint Tool"));
    m_jointToolAction->setObjectName(QStringLiteral("jointToolAction"));
    m_jointToolAction->setCheckable(true);
    m_jointToolAction->setStatusTip(
        tr("Each click in a viewport places a joint on its hyperplane, under the one before; "
           "Enter or Esc ends the chain"));
    connect(m_jointToolAction, &QAction::triggered, this, [this](bool on) {
        if (on)
            startJointTool();
        else
            endJointTool();
    });
    // A 3D prop: a triangle mesh through the importers of 3D formats (it lives in the view's
    // hyperplane and takes only 3D channels).
    const auto importers = m_plugins.importers();
    if (std::any_of(importers.begin(), importers.end(), [](const sdk::MeshImporter *importer) {
            return importer->format().kind == sdk::MeshKind::Tri3;
        })) {
        create->addSeparator();
        QAction *prop = create->addAction(
            studioIcon(QStringLiteral("object3d")), tr("3D &Object from File..."), this, [this] {
                const QString path = QFileDialog::getOpenFileName(
                    this, tr("Import 3D Object"), QString(),
                    ui::meshFileFilter(m_plugins, sdk::MeshKind::Tri3));
                if (path.isEmpty())
                    return;
                if (const sdk::MeshImporter *importer =
                        ui::meshImporterFor(m_plugins, path, sdk::MeshKind::Tri3))
                    importFile(*importer, path);
                else
                    showError(tr("Import 3D Object"),
                              tr("%1: no importer reads this file type").arg(path));
            });
        prop->setStatusTip(tr("Adds a 3D prop (a triangle mesh) to the 3D world"));
    }
    // Prism, pyramid, spin and product with a circle of a 3D object or a 3D mesh file.
    QAction *make4d = create->addAction(tr("4D Shape from &3D..."), this, [this] {
        ui::Make4dDialog dialog(m_scene, m_selection, m_plugins, m_selection.current(), this);
        if (dialog.exec() == QDialog::Accepted)
            statusBar()->showMessage(
                tr("Created %1").arg(fromStd(m_scene.node(dialog.createdNode())->name())));
    });
    make4d->setObjectName(QStringLiteral("make4dAction"));
    make4d->setStatusTip(tr("Makes a 4D solid from a closed 3D mesh: prism, pyramid, spin or "
                            "product with a circle"));
}

void MainWindow::buildAnimateMenu() {
    QMenu *animate = menuBar()->addMenu(tr("&Animate"));
    QAction *setKey = animate->addAction(tr("&Set Key"), this, [this] {
        tryEdit([this](std::string *error) {
            return doc::setTransformKeys(m_scene, m_selection.selected(), m_scene.currentFrame(),
                                         error);
        });
    });
    m_keyed[int(ui::StudioAction::SetKey)] = setKey;
    setKey->setIcon(studioIcon(QStringLiteral("set-key")));
    setKey->setStatusTip(tr("Keys the selected nodes' transform at the current frame"));
    // Maya's "Key Selected": the channels selected in the attribute editor.
    QAction *keySelected = animate->addAction(tr("Set Key on Selected &Channels"), this, [this] {
        m_channels->setKeyOnSelectedChannelsAction()->trigger();
    });
    keySelected->setStatusTip(tr("Keys the channels selected in the attribute editor"));
    QAction *boxSetKey = m_channels->setKeyOnSelectedChannelsAction();
    keySelected->setEnabled(boxSetKey->isEnabled());
    connect(boxSetKey, &QAction::changed, keySelected,
            [keySelected, boxSetKey] { keySelected->setEnabled(boxSetKey->isEnabled()); });
    QAction *deleteKeys = animate->addAction(tr("&Delete Keys"), this, [this] {
        tryEdit([this](std::string *error) {
            return doc::deleteKeysAt(m_scene, m_selection.selected(), m_scene.currentFrame(),
                                     error);
        });
    });
    deleteKeys->setStatusTip(tr("Deletes the selected nodes' keys at the current frame"));
    deleteKeys->setShortcutContext(Qt::ApplicationShortcut);
    m_keyed[int(ui::StudioAction::DeleteKeys)] = deleteKeys;
    animate->addAction(m_autoKey);
    animate->addSeparator();
    animate->addAction(tr("&Euler Filter"), this, [this] {
        tryEdit([this](std::string *error) {
            return m_scene.push(new doc::EulerFilterCommand(m_scene, m_selection.selected()),
                                error);
        });
    });
    animate->addSeparator();
    // Playback, with the studio's keys (docs/architecture.md; they work while a viewport has the
    // focus too).
    QAction *play = m_timeline->playAction();
    m_keyed[int(ui::StudioAction::Play)] = play;
    m_keyed[int(ui::StudioAction::StepBack)] = m_timeline->stepBackAction();
    m_keyed[int(ui::StudioAction::StepForward)] = m_timeline->stepForwardAction();
    m_keyed[int(ui::StudioAction::PreviousKey)] = m_timeline->previousKeyAction();
    m_keyed[int(ui::StudioAction::NextKey)] = m_timeline->nextKeyAction();
    m_keyed[int(ui::StudioAction::GoToStart)] = m_timeline->goToStartAction();
    m_keyed[int(ui::StudioAction::GoToEnd)] = m_timeline->goToEndAction();
    for (QAction *a :
         {play, m_timeline->goToStartAction(), m_timeline->stepBackAction(),
          m_timeline->previousKeyAction(), m_timeline->nextKeyAction(),
          m_timeline->stepForwardAction(), m_timeline->goToEndAction(), m_timeline->loopAction()}) {
        a->setShortcutContext(Qt::ApplicationShortcut);
        animate->addAction(a);
    }
    setKey->setShortcutContext(Qt::ApplicationShortcut);
}

void MainWindow::startJointTool() {
    m_ikHandleTool->finish(); // the joints it places would be picked as a chain's joints
    m_paintWeights->finish(); // one tool at a time
    m_jointToolAction->setChecked(true);
    for (auto *v : m_viewports)
        v->setPlacing(true);
    m_jointTool->start(); // its status text goes to the status bar
    if (!m_viewports.empty())
        m_viewports.front()->setFocus();
}

void MainWindow::endJointTool() {
    if (!m_jointTool->isActive())
        return;
    m_jointTool->finish();
    for (auto *v : m_viewports)
        v->setPlacing(false); // each one's placingEnded comes back here and finds it done
    m_jointToolAction->setChecked(false);
    statusBar()->showMessage(tr("Joint Tool: the chain is done"));
}

void MainWindow::runBindSkin() {
    ui::BindSkinOptions options;
    options.method =
        m_settings.value(QStringLiteral("skin/bindMethod")).toString() == QLatin1String("rotor")
            ? doc::SkinMethod::Rotor
            : doc::SkinMethod::Linear;
    options.maxInfluences = m_settings.value(QStringLiteral("skin/maxInfluences"), 4).toInt();
    QString note, error;
    if (!ui::bindSkin(m_scene, m_selection, options, this, &note, &error)) {
        showRefusal(error);
        return;
    }
    const doc::Node *shape = m_scene.node(m_selection.current());
    statusBar()->showMessage(!note.isEmpty()
                                 ? note
                                 : tr("Bound %1 with bone heat weights")
                                       .arg(shape ? fromStd(shape->name()) : QString()));
}

void MainWindow::buildSkinWeightActions(QMenu *skin) {
    // Maya's Skin menu weight tools: on the selected vertices, or on the selected shape's skin.
    skin->addSeparator();
    auto report = [this](bool ok, const QString &done, const QString &error) {
        if (ok)
            statusBar()->showMessage(done);
        else
            showRefusal(error);
    };
    QAction *normalize = skin->addAction(tr("&Normalize Weights"), this, [this, report] {
        QString done, error;
        report(ui::normalizeSelectedWeights(m_scene, m_selection, &done, &error), done, error);
    });
    normalize->setObjectName(QStringLiteral("normalizeWeightsAction"));
    normalize->setStatusTip(tr("Rescales the weights of the selected vertices (or of the whole "
                               "skin) to sum 1"));
    QAction *prune = skin->addAction(tr("P&rune Small Weights..."), this, [this, report] {
        ui::PruneWeightsDialog dialog(
            m_settings.value(QStringLiteral("skin/pruneThreshold"), doc::kDefaultPruneThreshold)
                .toDouble(),
            this);
        if (dialog.exec() != QDialog::Accepted)
            return;
        m_settings.setValue(QStringLiteral("skin/pruneThreshold"), dialog.threshold());
        QString done, error;
        report(ui::pruneSelectedWeights(m_scene, m_selection, dialog.threshold(), &done, &error),
               done, error);
    });
    prune->setObjectName(QStringLiteral("pruneWeightsAction"));
    prune->setStatusTip(tr("Drops the weights below a threshold and renormalises"));
    QAction *mirror = skin->addAction(tr("&Mirror Skin Weights..."), this, [this, report] {
        ui::MirrorWeightsOptions options;
        options.axis = m_settings.value(QStringLiteral("skin/mirrorAxis"), 0).toInt();
        options.direction =
            m_settings.value(QStringLiteral("skin/mirrorNegativeToPositive"), false).toBool()
                ? rig::MirrorDirection::NegativeToPositive
                : rig::MirrorDirection::PositiveToNegative;
        ui::MirrorWeightsDialog dialog(options, this);
        if (dialog.exec() != QDialog::Accepted)
            return;
        options = dialog.options();
        m_settings.setValue(QStringLiteral("skin/mirrorAxis"), options.axis);
        m_settings.setValue(QStringLiteral("skin/mirrorNegativeToPositive"),
                            options.direction == rig::MirrorDirection::NegativeToPositive);
        QString done, error;
        report(ui::mirrorSelectedWeights(m_scene, m_selection, options, &done, &error), done,
               error);
    });
    mirror->setObjectName(QStringLiteral("mirrorWeightsAction"));
    mirror->setStatusTip(tr("Copies the weights of one side of a hyperplane onto the other, "
                            "each joint taking its twin"));
}

void MainWindow::buildSkinMenu() {
    // Maya's Skin menu (the Rigging menu set): Bind Skin with its option box, Unbind, Bind Pose.
    QMenu *skin = menuBar()->addMenu(tr("&Skin"));
    QAction *bind = skin->addAction(tr("&Bind Skin"), this, &MainWindow::runBindSkin);
    bind->setObjectName(QStringLiteral("bindSkinAction"));
    bind->setStatusTip(tr("Binds the selected 4D shape to the selected joints and the joints "
                          "below them, with automatic (bone heat) weights"));
    QAction *options = skin->addAction(tr("Bind Skin &Options..."), this, [this] {
        ui::BindSkinOptions current;
        current.method =
            m_settings.value(QStringLiteral("skin/bindMethod")).toString() == QLatin1String("rotor")
                ? doc::SkinMethod::Rotor
                : doc::SkinMethod::Linear;
        current.maxInfluences = m_settings.value(QStringLiteral("skin/maxInfluences"), 4).toInt();
        ui::BindSkinOptionsDialog dialog(current, this);
        if (dialog.exec() != QDialog::Accepted)
            return;
        const ui::BindSkinOptions chosen = dialog.options();
        m_settings.setValue(QStringLiteral("skin/bindMethod"),
                            chosen.method == doc::SkinMethod::Rotor ? QStringLiteral("rotor")
                                                                    : QStringLiteral("linear"));
        m_settings.setValue(QStringLiteral("skin/maxInfluences"), chosen.maxInfluences);
        runBindSkin();
    });
    options->setObjectName(QStringLiteral("bindSkinOptionsAction"));
    options->setStatusTip(tr("The skinning method and the most joints a vertex follows, then "
                             "Bind Skin"));
    QAction *unbind = skin->addAction(tr("&Unbind Skin"), this, [this] {
        QString error;
        if (!ui::unbindSkin(m_scene, m_selection, &error))
            showRefusal(error);
    });
    unbind->setStatusTip(tr("Removes the skin of the selected 4D shapes (or of the shapes the "
                            "selected joints move): they show their rest shape again"));
    skin->addSeparator();
    QAction *bindPose = skin->addAction(tr("Go to Bind &Pose"), this, [this] {
        QString error;
        if (!ui::goToBindPose(m_scene, m_selection, &error))
            showRefusal(error);
    });
    bindPose->setStatusTip(tr("Puts the joints of the selected skins back as they were at Bind "
                              "Skin"));
    skin->addSeparator();
    // Maya's Skeleton > Create IK Handle: two selected joints make it at once, else click them.
    m_ikHandleAction =
        skin->addAction(studioIcon(QStringLiteral("ik-handle")), tr("Create &IK Handle"));
    m_ikHandleAction->setObjectName(QStringLiteral("createIkHandleAction"));
    m_ikHandleAction->setCheckable(true);
    m_ikHandleAction->setStatusTip(tr("Click the start joint, then the end joint two bones below "
                                      "it (or select both first): the chain follows the handle"));
    connect(m_ikHandleTool, &ui::IkHandleTool::activeChanged, m_ikHandleAction,
            &QAction::setChecked);
    connect(m_ikHandleAction, &QAction::triggered, this, [this](bool on) {
        if (!on) {
            m_ikHandleTool->finish();
            statusBar()->showMessage(tr("Create IK Handle: no handle made"));
            return;
        }
        endJointTool();
        // Clicks pick joints: the select tool, so a click never lands on a move handle.
        for (auto *v : m_viewports)
            v->setTool(viz::Tool::Select);
        m_ikHandleTool->start();
        m_ikHandleAction->setChecked(m_ikHandleTool->isActive());
    });
    QAction *paint = skin->addAction(tr("Paint Skin &Weights Tool"), this, [this] {
        endJointTool(); // one tool at a time
        m_paintWeights->start();
    });
    paint->setObjectName(QStringLiteral("paintSkinWeightsAction"));
    paint->setStatusTip(tr("Paints the selected skinned shape's weights with a brush on its "
                           "cross-section (Tool Settings: the joint, operation, value, radius)"));
    buildSkinWeightActions(skin);
}

void MainWindow::buildViewMenu() {
    QMenu *view = menuBar()->addMenu(tr("&View"));
    // Each viewport's display mode, as its chooser has it (rebuilt when the menu opens: a
    // viewport may have been added).
    QMenu *modes = view->addMenu(tr("Display &Mode"));
    connect(modes, &QMenu::aboutToShow, this, [this, modes] {
        modes->clear();
        const std::pair<QString, std::optional<viz::GeometryMode>> entries[] = {
            {tr("Slice"), viz::GeometryMode::Slice},
            {tr("Projection"), viz::GeometryMode::Projection},
            {tr("Both"), viz::GeometryMode::Both},
            {tr("As set per shape"), std::nullopt}};
        for (std::size_t i = 0; i < m_panes.size(); ++i) {
            viewport::ViewportPane *pane = m_panes[i];
            QMenu *sub = modes->addMenu(tr("Viewport %1").arg(i + 1));
            auto *group = new QActionGroup(sub);
            for (const auto &[label, mode] : entries) {
                QAction *a = sub->addAction(label, pane, [pane, m = mode] { pane->setMode(m); });
                a->setCheckable(true);
                a->setChecked(pane->mode() == mode);
                group->addAction(a);
            }
        }
    });
    view->addAction(tr("&New Viewport"), this, &MainWindow::newViewport);
    view->addSeparator();
    QAction *markers = view->addAction(tr("Projected &Markers"));
    markers->setCheckable(true);
    markers->setChecked(true);
    connect(markers, &QAction::toggled, this, [this](bool on) {
        for (auto *v : m_viewports)
            v->setMarkersVisible(on);
    });
    QAction *grid = view->addAction(tr("&Grid"));
    grid->setCheckable(true);
    grid->setChecked(true);
    connect(grid, &QAction::toggled, this, [this](bool on) {
        for (auto *v : m_viewports)
            v->setGridVisible(on);
    });
    view->addSeparator();
    view->addAction(tr("Frame &Selected"), this, [this] {
        for (auto *v : m_viewports)
            v->frameSelected();
    });
    view->addAction(tr("Frame &All"), this, [this] {
        for (auto *v : m_viewports)
            v->frameAll();
    });
}

void MainWindow::buildWindowsMenu() {
    m_windowsMenu = menuBar()->addMenu(tr("&Windows"));
    m_windowsMenu->addSeparator();
    m_windowsMenu->addAction(tr("&Reset Layout"), this, &MainWindow::resetLayout);
    // Maya has it under Windows > Settings/Preferences; the studio's Windows menu is flat.
    m_windowsMenu->addAction(tr("&Plug-in Manager..."), this, [this] {
        ui::PluginManagerDialog dialog(m_plugins, m_settings, this);
        dialog.exec();
    });
    // Docks made before the menu existed.
    const auto docks = findChildren<QDockWidget *>();
    for (QDockWidget *dock : docks)
        m_windowsMenu->insertAction(m_windowsMenu->actions().value(0), dock->toggleViewAction());
}

void MainWindow::buildHelpMenu() {
    QMenu *help = menuBar()->addMenu(tr("&Help"));
    QAction *keys = help->addAction(tr("&Keyboard Shortcuts"), this, [this] {
        // One list, beside the window, to look a key up while working; F1 again brings it up.
        if (!m_shortcutsDialog) {
            m_shortcutsDialog = new ui::ShortcutsDialog(
                fromStd(viz::keymap(m_viewports[0]->keymap()).name), shortcutEntries(), this);
            m_shortcutsDialog->setAttribute(Qt::WA_DeleteOnClose);
        }
        m_shortcutsDialog->show();
        m_shortcutsDialog->raise();
        m_shortcutsDialog->activateWindow();
    });
    keys->setShortcut(QKeySequence::HelpContents);
    keys->setShortcutContext(Qt::ApplicationShortcut); // from a viewport's window too
    help->addAction(tr("&User Guide"), this, [this] {
        // Installed beside the program (share/doc/fourveo), else the source tree's copy.
        QString guide = QDir(QCoreApplication::applicationDirPath())
                            .filePath(QStringLiteral("../share/doc/fourveo/user-guide.md"));
        if (!QFileInfo::exists(guide))
            guide = QStringLiteral(FOURVEO_SOURCE_DOCS "/user-guide.md");
        if (!QDesktopServices::openUrl(QUrl::fromLocalFile(guide)))
            showError(tr("User Guide"), tr("No program could open %1").arg(guide));
    });
    help->addAction(tr("&About Fourveo"), this, [this] {
        QMessageBox::about(this, tr("About Fourveo"),
                           tr("<b>Fourveo %1</b><p>A studio for animating objects in four "
                              "spatial dimensions.</p>")
                               .arg(QApplication::applicationVersion()));
    });
}

std::vector<ui::ShortcutEntry> MainWindow::shortcutEntries() const {
    std::vector<ui::ShortcutEntry> entries;
    auto plain = [](QString text) {
        return text.remove(QLatin1Char('&')).remove(QStringLiteral("..."));
    };
    // Every menu entry with keys, under its menu's name (submenus under theirs).
    std::function<void(const QMenu *)> addMenu = [&](const QMenu *menu) {
        for (const QAction *action : menu->actions()) {
            if (action->menu()) {
                addMenu(action->menu());
                continue;
            }
            QStringList keys;
            for (const QKeySequence &k : action->shortcuts())
                keys << k.toString(QKeySequence::NativeText);
            if (!keys.isEmpty())
                entries.push_back(
                    {plain(menu->title()), plain(action->text()), keys.join(tr(", "))});
        }
    };
    for (const QAction *top : menuBar()->actions())
        if (top->menu())
            addMenu(top->menu());
    for (const viewport::Viewport::Binding &b : m_viewports.front()->bindings())
        entries.push_back({tr("Viewport: %1").arg(b.group), b.action, b.keys});
    return entries;
}

void MainWindow::resetLayout() {
    restoreState(m_defaultState, kLayoutVersion);
    const auto docks = findChildren<QDockWidget *>();
    for (QDockWidget *dock : docks)
        dock->show();
}

QImage MainWindow::screenshot() {
    QImage image = grab().toImage().convertToFormat(QImage::Format_RGB32);
    QPainter painter(&image);
    for (auto *v : m_viewports) {
        const QImage view = v->captureShowingChanges();
        const QPoint at = v->mapTo(this, QPoint(0, 0));
        painter.drawImage(at + QPoint(0, v->height() - view.height()), view);
    }
    return image;
}

void MainWindow::updateTitle() {
    setWindowTitle(m_session.windowTitle());
    setWindowModified(m_session.isModified());
}

void MainWindow::updateRecentMenu() {
    m_recentMenu->clear();
    const QStringList files = m_session.recentFiles();
    for (const QString &path : files) {
        QAction *a = m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave())
                openFile(path);
        });
        a->setStatusTip(path);
        a->setEnabled(QFileInfo::exists(path));
    }
    if (!files.isEmpty())
        m_recentMenu->addSeparator();
    QAction *clear = m_recentMenu->addAction(tr("&Clear Recent Files"), this,
                                             [this] { m_session.clearRecentFiles(); });
    clear->setEnabled(!files.isEmpty());
}

bool MainWindow::importFile(const sdk::MeshImporter &importer, const QString &path) {
    std::string error;
    sdk::MeshData data;
    if (!ui::readMeshFile(importer, path, data, &error)) {
        showError(tr("Import"), fromStd(error));
        return false;
    }
    const std::string name = QFileInfo(path).completeBaseName().toStdString();
    doc::ImportMeshCommand *command =
        std::holds_alternative<TetMesh4>(data)
            ? new doc::ImportMeshCommand(m_scene, std::get<TetMesh4>(std::move(data)), name)
            : new doc::ImportMeshCommand(m_scene, std::get<TriMesh3>(std::move(data)), name);
    if (!m_scene.push(command, &error)) {
        showError(tr("Import"), fromStd(error));
        return false;
    }
    m_selection.setSelection({command->nodeId()});
    statusBar()->showMessage(tr("Imported %1").arg(path));
    return true;
}

bool MainWindow::openFile(const QString &path) {
    QString error;
    QStringList warnings;
    if (!m_session.open(path, &error, &warnings)) {
        showError(tr("Open Scene"), error);
        return false;
    }
    statusBar()->showMessage(warnings.isEmpty() ? tr("Opened %1").arg(path)
                                                : warnings.join(QLatin1Char('\n')));
    return true;
}

bool MainWindow::save() {
    if (m_session.filePath().isEmpty())
        return saveAs();
    QString error;
    if (!m_session.save(&error)) {
        showError(tr("Save Scene"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(m_session.filePath()));
    return true;
}

bool MainWindow::saveAs() {
    QString path = QFileDialog::getSaveFileName(this, tr("Save Scene As"), m_session.filePath(),
                                                tr("Fourveo scenes (*.fourveo)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".fourveo");
    QString error;
    if (!m_session.saveAs(path, &error)) {
        showError(tr("Save Scene"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(path));
    return true;
}

void MainWindow::applyPreferences(const ui::Preferences &preferences) {
    m_session.setAutosaveMinutes(preferences.autosaveMinutes);
    const viz::KeymapPreset keymap = preferences.keymap == ui::KeymapChoice::Blender
                                         ? viz::KeymapPreset::Blender
                                         : viz::KeymapPreset::Maya;
    for (auto *v : m_viewports)
        v->setKeymap(keymap);
    applyShortcuts(preferences.keymap);
}

void MainWindow::editPreferences() {
    const ui::Preferences before = ui::loadPreferences(m_settings);
    ui::PreferencesDialog dialog(before, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const ui::Preferences after = dialog.preferences();
    ui::savePreferences(m_settings, after);
    applyPreferences(after);
    if (after.language != before.language)
        statusBar()->showMessage(tr("The language changes at the next start."));
}

bool MainWindow::offerRecovery(const QString &folder) {
    for (const session::Recovery &r : session::DocumentSession::findRecoveries(folder)) {
        const QString what = r.originalPath.isEmpty() ? tr("an untitled scene") : r.originalPath;
        const QDateTime saved = QDateTime::fromString(r.savedAt, Qt::ISODate);
        const QString when =
            saved.isValid() ? QLocale().toString(saved, QLocale::ShortFormat) : r.savedAt;
        const auto answer = QMessageBox::question(
            this, tr("Recover Unsaved Changes"),
            tr("Fourveo did not exit cleanly. Unsaved changes to %1 were autosaved at %2. "
               "Recover them?")
                .arg(what, when),
            QMessageBox::Yes | QMessageBox::Discard | QMessageBox::Ignore, QMessageBox::Yes);
        if (answer == QMessageBox::Discard) {
            session::DocumentSession::discardRecovery(r);
            continue;
        }
        if (answer != QMessageBox::Yes)
            continue; // kept for the next start
        QString error;
        if (m_session.recover(r, &error)) {
            statusBar()->showMessage(tr("Recovered the changes autosaved at %1").arg(when));
            return true;
        }
        showError(tr("Recovery Failed"), error);
    }
    return false;
}

bool MainWindow::maybeSave() {
    if (!m_session.isModified())
        return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved Changes"),
        tr("%1 has unsaved changes. Save them?").arg(m_session.displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent *event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    m_settings.setValue(QLatin1String(kGeometryKey), saveGeometry());
    m_settings.setValue(QLatin1String(kStateKey), saveState(kLayoutVersion));
    event->accept();
}

void MainWindow::showRefusal(const QString &message) {
    m_refusal = message;
    statusBar()->showMessage(message);
}

void MainWindow::dropStaleRefusal() {
    // An edit went through: the reason an earlier one was refused no longer applies.
    if (!m_refusal.isEmpty() && statusBar()->currentMessage() == m_refusal)
        statusBar()->clearMessage();
    m_refusal.clear();
}

bool MainWindow::tryEdit(const std::function<bool(std::string *error)> &edit) {
    std::string error;
    if (edit(&error))
        return true;
    showRefusal(fromStd(error));
    return false;
}

void MainWindow::showError(const QString &title, const QString &message) {
    statusBar()->showMessage(message);
    QMessageBox::warning(this, title, message);
}

} // namespace fourveo::studio
