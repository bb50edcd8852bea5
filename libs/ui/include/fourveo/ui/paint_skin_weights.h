#pragma once
// Skin > Paint Skin Weights Tool (Maya's): paints one skinned shape's weights with a brush on its
// cross-section, and its Tool Settings panel. While the tool is on, the chosen joint's weights are
// the heat the viewports show on the shape (heatValues()). A stroke — press to release — is one
// undo step: its dabs change a copy of the weights (rig::paintWeights on the vertices
// viz::brushVertices reaches) and the release pushes one SetSkinWeightsCommand, so a refused or
// abandoned stroke leaves the document as it was.
#include <fourveo/document/types.h>
#include <fourveo/math/types.h>
#include <fourveo/rig/weight_paint.h>

#include <QObject>
#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;

namespace fourveo::doc {
class Scene;
class SelectionModel;
struct ChangeEvent;
} // namespace fourveo::doc

namespace fourveo::ui {

class PaintSkinWeightsTool : public QObject {
    Q_OBJECT
public:
    PaintSkinWeightsTool(doc::Scene &scene, doc::SelectionModel &selection,
                         QObject *parent = nullptr);

    /// Starts on the selection's skinned 4D shape (the current node, or the only selected
    /// skinned shape). Refused, with a message and nothing changed, without one.
    bool start(QString *error = nullptr);
    /// Ends the tool (a stroke under way is dropped, nothing pushed).
    void finish();
    bool isActive() const { return m_shape != doc::kNoNode; }
    const doc::Scene &scene() const { return m_scene; }
    doc::NodeId shape() const { return m_shape; }
    /// The skin's influences, in the skin's order (what the weights refer to by index).
    const std::vector<doc::NodeId> &joints() const { return m_joints; }

    /// The painted influence, an index into joints().
    int jointIndex() const { return int(m_dab.joint); }
    void setJointIndex(int index);
    /// Chooses `joint` when it is one of the influences (a joint selected in the outliner);
    /// false otherwise.
    bool chooseJoint(doc::NodeId joint);
    rig::PaintOperation operation() const { return m_dab.operation; }
    void setOperation(rig::PaintOperation operation);
    double value() const { return m_dab.value; }
    void setValue(double value);
    double opacity() const { return m_dab.opacity; }
    void setOpacity(double opacity);
    /// The brush's radius in 4D world units (> 0).
    double radius() const { return m_radius; }
    void setRadius(double radius);

    /// One dab at a 4D world point on the shape's cross-section (the viewport's brushDab),
    /// starting a stroke when none is under way. Dabs that reach no vertex change nothing. A
    /// refusal drops the stroke (nothing was pushed) and says why.
    bool dab(const Vec4 &world, QString *error = nullptr);
    /// Ends the stroke: one undo step "Paint Skin Weights" with what it painted (none when it
    /// changed nothing). False, nothing changed, when the document refuses it.
    bool endStroke(QString *error = nullptr);
    bool stroking() const { return m_stroke.has_value(); }

    /// The chosen joint's weight at every vertex of the shape's mesh, as the stroke has it so
    /// far: the heat the viewports show. Empty when the tool is off.
    const std::vector<double> &heatValues() const { return m_heat; }
    /// What the status bar says while the tool is on.
    QString statusText() const;

signals:
    void activeChanged(bool active);
    /// The shape, its influences or the settings changed (the panel shows them again).
    void settingsChanged();
    /// heatValues() changed.
    void heatChanged();
    void editRefused(const QString &message);

private:
    void sceneChanged(const doc::ChangeEvent &event);
    /// The skin's weights as the document has them, or the stroke's.
    const rig::SkinWeights *currentWeights() const;
    void updateHeat();
    bool refuse(const QString &message, QString *error);

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    doc::NodeId m_shape = doc::kNoNode;
    std::vector<doc::NodeId> m_joints;
    rig::VertexNeighbours m_neighbours;
    rig::PaintDab m_dab;
    double m_radius = 0.5;
    /// The stroke under way: its weights so far, and the posed mesh and view it paints on (as
    /// at its first dab: the weights it changes do not move the shape until it is pushed).
    struct Stroke {
        rig::SkinWeights weights;
        TetMesh4 mesh;
        Mat5 view = Mat5::Identity();
    };
    std::optional<Stroke> m_stroke;
    std::vector<double> m_heat;
};

/// The tool's settings (Maya's Tool Settings): the influences to choose the painted joint from,
/// the operation, the value, the radius and the opacity. Every control edits the tool.
class PaintSkinWeightsPanel : public QWidget {
    Q_OBJECT
public:
    explicit PaintSkinWeightsPanel(PaintSkinWeightsTool &tool, QWidget *parent = nullptr);

    QListWidget *jointList() const { return m_joints; }
    QComboBox *operationChooser() const { return m_operation; }
    QDoubleSpinBox *valueField() const { return m_value; }
    QDoubleSpinBox *radiusField() const { return m_radius; }
    QDoubleSpinBox *opacityField() const { return m_opacity; }

private:
    void showTool();

    PaintSkinWeightsTool &m_tool;
    QLabel *m_shape;
    QListWidget *m_joints;
    QComboBox *m_operation;
    QDoubleSpinBox *m_value;
    QDoubleSpinBox *m_radius;
    QDoubleSpinBox *m_opacity;
    bool m_showing = false;
};

} // namespace fourveo::ui
