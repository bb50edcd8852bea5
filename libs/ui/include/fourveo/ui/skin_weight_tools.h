#pragma once
// Skin > Normalize Weights, Prune Small Weights and Mirror Skin Weights on the studio's
// selection (the document's operations, skin_weight_edits.h), and their option boxes. Each acts
// on the selected vertices when some are selected, otherwise on the whole skin of the selected
// skinned 4D shape; each is one undo step; a refusal changes nothing and says why (`error`, for
// the status bar).
#include <fourveo/document/types.h>

#include <fourveo/rig/skin_weights.h>

#include <QDialog>
#include <QString>

#include <cstdint>
#include <vector>

class QComboBox;
class QDoubleSpinBox;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

namespace fourveo::ui {

/// What the weight tools act on: the shape whose vertices are selected and those vertices, or
/// (no vertices) the selected skinned 4D shape and no vertices, meaning all. Refused (kNoNode,
/// `error` set, naming `tool`) unless exactly one skinned 4D shape is selected.
struct WeightToolTarget {
    doc::NodeId shape = doc::kNoNode;
    std::vector<std::uint32_t> vertices;
};
WeightToolTarget weightToolTarget(const doc::Scene &scene, const doc::SelectionModel &selection,
                                  const QString &tool, QString *error);

/// Each returns false, nothing changed, with `error` set on a refusal; on success `done` (when
/// given) says what happened, for the status bar ("Normalized the weights of 3 vertices of box").
bool normalizeSelectedWeights(doc::Scene &scene, const doc::SelectionModel &selection,
                              QString *done, QString *error);
bool pruneSelectedWeights(doc::Scene &scene, const doc::SelectionModel &selection, double threshold,
                          QString *done, QString *error);

/// Mirror Skin Weights' choices: the hyperplane axis = 0 (0..3: x, y, z, w) and the direction.
struct MirrorWeightsOptions {
    int axis = 0;
    rig::MirrorDirection direction = rig::MirrorDirection::PositiveToNegative;
};
bool mirrorSelectedWeights(doc::Scene &scene, const doc::SelectionModel &selection,
                           const MirrorWeightsOptions &options, QString *done, QString *error);

/// Skin > Prune Small Weights' option box: the threshold (Maya's default 0.01).
class PruneWeightsDialog : public QDialog {
    Q_OBJECT
public:
    explicit PruneWeightsDialog(double threshold, QWidget *parent = nullptr);
    double threshold() const;
    QDoubleSpinBox *thresholdField() const { return m_threshold; }

private:
    QDoubleSpinBox *m_threshold;
};

/// Skin > Mirror Skin Weights' option box: the hyperplane (x, y, z or w = 0) and the direction.
class MirrorWeightsDialog : public QDialog {
    Q_OBJECT
public:
    explicit MirrorWeightsDialog(const MirrorWeightsOptions &options, QWidget *parent = nullptr);
    MirrorWeightsOptions options() const;
    QComboBox *planeChooser() const { return m_plane; }
    QComboBox *directionChooser() const { return m_direction; }

private:
    void updateDirections();
    QComboBox *m_plane;
    QComboBox *m_direction;
};

} // namespace fourveo::ui
