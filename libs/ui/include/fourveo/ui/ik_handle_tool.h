#pragma once
// Skin > Create IK Handle (Maya's Skeleton > Create IK Handle with the rotate-plane solver): the
// artist picks the start joint, then the end joint two bones below it, and an ikHandle4 node is
// made for root → middle → end (doc::CreateIkHandleCommand: its goal where the end joint is, the
// pole along the chain's current bend, so nothing moves). One undo step; a refusal changes
// nothing and says why (editRefused).
//
// The tool picks through the selection, as Maya's does: while it is active, a joint that becomes
// the selection (a click on it in a viewport or in the outliner) is the next pick, so the
// viewport needs no mode of its own and every way of selecting a joint works.
#include <fourveo/document/types.h>

#include <QObject>
#include <QString>

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

namespace fourveo::ui {

/// The root and end of the two-bone chain that joints `a` and `b` make, in either order (one the
/// grandparent of the other, through a joint). False when they make none.
bool ikChainOf(const doc::Scene &scene, doc::NodeId a, doc::NodeId b, doc::NodeId &root,
               doc::NodeId &end);

/// Makes the IK handle of root → end as one undo step ("Create IK Handle") and selects it.
/// Refused (nothing changed, `error` says why, in the document's located words) when root → end
/// is not a root → middle → end chain of joints. The new handle's id in `handle` when given.
bool createIkHandle(doc::Scene &scene, doc::SelectionModel &selection, doc::NodeId root,
                    doc::NodeId end, QString *error, doc::NodeId *handle = nullptr);

class IkHandleTool : public QObject {
    Q_OBJECT
public:
    IkHandleTool(doc::Scene &scene, doc::SelectionModel &selection, QObject *parent = nullptr);

    /// With exactly two joints selected that make a two-bone chain (either order), makes the
    /// handle at once and stays inactive (true); two selected joints that make no chain are
    /// refused (editRefused, inactive, false). Otherwise becomes active and waits for the start
    /// joint (false): one selected joint is taken as the start at once.
    bool start();
    /// Ends the tool without making a handle.
    void finish();
    bool isActive() const { return m_active; }
    /// The start joint picked so far (kNoNode: none yet).
    doc::NodeId startJoint() const { return m_start; }
    /// A joint picked while active (what selecting one does): the first is the start joint, the
    /// second the end; then the handle is made and the tool ends. A pick that makes no chain
    /// with the start is refused (editRefused, nothing changed) and the tool waits for a new
    /// start joint. Returns whether a handle was made.
    bool pick(doc::NodeId joint);
    /// What the status bar says while the tool is active.
    QString statusText() const;

signals:
    void activeChanged(bool active);
    void statusChanged(const QString &text);
    void editRefused(const QString &message);
    /// A handle was made (it is selected).
    void created(fourveo::doc::NodeId handle);

private:
    void onCurrentChanged(doc::NodeId current);
    bool make(doc::NodeId root, doc::NodeId end);
    void setActive(bool on);

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    bool m_active = false;
    bool m_selecting = false; ///< the tool's own selection change, not a pick
    doc::NodeId m_start = doc::kNoNode;
};

} // namespace fourveo::ui
