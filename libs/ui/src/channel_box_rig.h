#pragma once
// The channel box's rigging part, below the channels: a joint's Joint Orient (the six plane
// angles, degrees) and Radius (its drawn size), Maya's jointOrient and radius; and a skinned 4D
// shape's Skin: its method (linear or rotor blend) and the most joints a vertex follows. Not
// channels, never keyed (as in Maya). Each edit is one command (SetJointAttributesCommand,
// SetSkinMethodCommand, SetSkinMaxInfluencesCommand); a refused value is reported and the field
// shows the node's value again. Hidden for every other node.
#include <fourveo/document/types.h>

#include <QGroupBox>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;
class QWidget;

namespace fourveo::doc {
class Scene;
}

namespace fourveo::ui {

class RigAttributeEditor : public QGroupBox {
    Q_OBJECT
public:
    explicit RigAttributeEditor(doc::Scene &scene, QWidget *parent = nullptr);

    void setNode(doc::NodeId node);
    /// The node's joint attributes or skin changed (an edit, an undo): shows the new values.
    void refresh();

signals:
    void editRefused(const QString &message);
    void edited();

private:
    void applyJoint();
    void applyMethod(int index);
    void applyMaxInfluences();

    doc::Scene &m_scene;
    doc::NodeId m_node = doc::kNoNode;
    QWidget *m_joint;
    std::array<QDoubleSpinBox *, 6> m_orient{};
    QDoubleSpinBox *m_radius;
    QWidget *m_skin;
    QLabel *m_joints;
    QComboBox *m_method;
    QSpinBox *m_maxInfluences;
    bool m_showing = false; ///< filling the fields: their signals are no edits
};

} // namespace fourveo::ui
