#pragma once
// The studio's rigging edits on top of the document's (skin_commands.h): Maya's Joint Tool
// (each click a joint, parented under the one before), and Skin > Bind Skin, Unbind Skin and Go
// to Bind Pose on the selection. Each is one undo step; a refusal changes nothing and says why
// (editRefused, or the error out-parameter).
#include <fourveo/document/types.h>
#include <fourveo/math/types.h>

#include <QDialog>
#include <QObject>
#include <QString>

#include <vector>

class QComboBox;
class QSpinBox;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

namespace fourveo::ui {

/// Create > Joint Tool: while active, place() makes a joint at a world point, the first at the
/// top level, each next one a child of the joint placed before it, so clicks build a chain.
/// Every joint is one undo step ("Joint Tool: joint3"): undo takes the last one away (the chain
/// goes on from the joint before it). finish() ends the chain; the next start() begins another.
class JointTool : public QObject {
    Q_OBJECT
public:
    JointTool(doc::Scene &scene, doc::SelectionModel &selection, QObject *parent = nullptr);

    void start();
    void finish();
    bool isActive() const { return m_active; }
    /// The joint the next one goes under (kNoNode: the top level).
    doc::NodeId lastJoint() const;
    /// A joint at `world` under lastJoint() (its translate the point in the parent's space at
    /// the current frame), selected. False, nothing changed, when inactive or refused.
    bool place(const Vec4 &world, QString *error = nullptr);
    /// What the status bar says while the tool is active.
    QString statusText() const;

signals:
    void activeChanged(bool active);
    void statusChanged(const QString &text);
    void editRefused(const QString &message);

private:
    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    bool m_active = false;
    std::vector<doc::NodeId> m_chain; ///< the joints this chain placed, in order
};

/// What Bind Skin binds: the one 4D shape among `selected` and the selected joints with every
/// joint below them (depth first, each once). Refused unless there is exactly one 4D shape and
/// at least one joint.
bool bindSkinTargets(const doc::Scene &scene, const std::vector<doc::NodeId> &selected,
                     doc::NodeId &shape, std::vector<doc::NodeId> &joints, QString *error);

/// What Unbind Skin and Go to Bind Pose act on: the selected 4D shapes with a skin, and the
/// skinned shapes a selected joint moves, in id order, each once.
std::vector<doc::NodeId> skinnedShapesOf(const doc::Scene &scene,
                                         const std::vector<doc::NodeId> &selected);

/// Bind Skin's options (Maya's Smooth Bind option box).
struct BindSkinOptions {
    doc::SkinMethod method = doc::SkinMethod::Linear;
    int maxInfluences = 4;
};

/// Skin > Bind Skin on the selection: automatic weights (bone heat, or closest distance when
/// bone heat refuses the mesh: `note` then says why), with a progress dialog whose Cancel stops
/// it (when `parent` is given; none without), then one undo step. Selects the shape.
bool bindSkin(doc::Scene &scene, doc::SelectionModel &selection, const BindSkinOptions &options,
              QWidget *parent, QString *note, QString *error);
/// Skin > Unbind Skin on skinnedShapesOf(selection): one undo step for all of them.
bool unbindSkin(doc::Scene &scene, const doc::SelectionModel &selection, QString *error);
/// Skin > Go to Bind Pose on skinnedShapesOf(selection): one undo step for all of them.
bool goToBindPose(doc::Scene &scene, const doc::SelectionModel &selection, QString *error);

/// Skin > Bind Skin's option box: method and maximum influences.
class BindSkinOptionsDialog : public QDialog {
    Q_OBJECT
public:
    explicit BindSkinOptionsDialog(const BindSkinOptions &options, QWidget *parent = nullptr);
    BindSkinOptions options() const;
    QComboBox *methodChooser() const { return m_method; }
    QSpinBox *maxInfluencesField() const { return m_maxInfluences; }

private:
    QComboBox *m_method;
    QSpinBox *m_maxInfluences;
};

} // namespace fourveo::ui
