#pragma once
// Scene: the document. A tree of nodes under an invisible root, the time settings, the active
// camera, and the undo stack every edit goes through.
//
// Threading: read-only use (evaluate(), the accessors) is safe from several threads at once;
// an edit (a push, undo, redo, load) must not run while anything else reads the scene.
#include <fourveo/document/change_event.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene_views.h>

#include <fourveo/math/types.h>

#include <QObject>

#include <memory>
#include <optional>
#include <span>
#include <string>

class QUndoStack;
class QUndoCommand;

namespace fourveo::doc {

class SceneCommand;
struct SceneData;

/// Playback range and rate, as Maya's range slider holds them. Frames are in frames.
struct TimeSettings {
    double start = 1.0;
    double end = 120.0;
    double fps = 24.0;
    friend bool operator==(const TimeSettings &, const TimeSettings &) = default;
};

class Scene : public QObject {
    Q_OBJECT
public:
    explicit Scene(QObject *parent = nullptr);
    ~Scene() override;

    /// The invisible root (id kNoNode): its children are the top-level nodes. It is never
    /// evaluated, saved or selected.
    const Node &root() const;
    /// Null when there is no such node (kNoNode gives the root).
    const Node *node(NodeId id) const;
    /// All nodes but the root, ordered by id.
    std::span<const Node *const> nodes() const;
    std::size_t nodeCount() const { return nodes().size(); }

    /// The camera whose world transform defines view space, or kNoNode.
    NodeId activeCamera() const;
    const TimeSettings &timeSettings() const;

    /// The frame the studio shows: playback state like the selection, so setting it is no undo
    /// step and does not mark the scene modified (it is saved with the scene all the same).
    /// Commands that depend on time (keep-world reparent, look-at, deleting the last key) use it.
    double currentFrame() const;
    void setCurrentFrame(double frame);

    /// How the studio showed the scene when it was last saved or opened (scene_views.h): view
    /// state like the current frame, so setting it is no undo step, does not mark the scene
    /// modified and emits nothing; it is written with the scene. Empty for a scene that has none
    /// (made by the CLI or an older program, or never saved from the studio): the studio then
    /// shows its default view.
    const std::optional<SceneViews> &views() const;
    void setViews(std::optional<SceneViews> views);

    /// Set by the application; not owned. Commands that make or change a generated shape, and
    /// loading, fail without one.
    void setShapeSource(const ShapeSource *source);
    const ShapeSource *shapeSource() const;

    /// The world matrix of one node at `frame` (identity for the root): parent world · local.
    Mat5 worldMatrix(NodeId id, double frame) const;

    QUndoStack *undoStack() const;
    /// Pushes a command. An invalid command is deleted without touching anything: returns false
    /// and sets `error`. A valid no-op leaves no step and returns true.
    bool push(SceneCommand *command, std::string *error = nullptr);
    /// True when the undo stack is away from its clean index (the last save or load).
    bool isModified() const;
    /// Marks the current state as saved.
    void setClean();

signals:
    void changed(const fourveo::doc::ChangeEvent &event);
    void modifiedChanged(bool modified);
    void currentFrameChanged(double frame);

private:
    friend class SceneEditor;
    std::unique_ptr<SceneData> d;
};

} // namespace fourveo::doc
