#include <fourveo/ui/skin_weight_tools.h>

#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin_weight_edits.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QPushButton>

namespace fourveo::ui {

namespace {

QString nameOf(const doc::Scene &scene, doc::NodeId id) {
    const doc::Node *node = scene.node(id);
    return node ? QString::fromStdString(node->name()) : QString::number(id);
}

bool refuse(QString *error, const QString &text) {
    if (error)
        *error = text;
    return false;
}

/// "3 vertices of box" or "box" (the whole skin).
QString whatText(const doc::Scene &scene, const WeightToolTarget &target) {
    if (target.vertices.empty())
        return nameOf(scene, target.shape);
    return QCoreApplication::translate("fourveo::ui::SkinWeightTools", "%n vertices of %1", nullptr,
                                       int(target.vertices.size()))
        .arg(nameOf(scene, target.shape));
}

} // namespace

WeightToolTarget weightToolTarget(const doc::Scene &scene, const doc::SelectionModel &selection,
                                  const QString &tool, QString *error) {
    WeightToolTarget target;
    if (selection.vertexShape() != doc::kNoNode) {
        const doc::Node *node = scene.node(selection.vertexShape());
        if (node && node->skin()) {
            target.shape = node->id();
            target.vertices = selection.selectedVertices();
            return target;
        }
    }
    std::vector<doc::NodeId> skinned;
    for (doc::NodeId id : selection.selected()) {
        const doc::Node *node = id == doc::kNoNode ? nullptr : scene.node(id);
        if (node && node->type() == doc::NodeType::Shape4 && node->skin())
            skinned.push_back(id);
    }
    if (skinned.size() != 1) {
        refuse(error, skinned.empty()
                          ? QCoreApplication::translate(
                                "fourveo::ui::SkinWeightTools",
                                "%1: select a skinned 4D shape or some of its vertices")
                                .arg(tool)
                          : QCoreApplication::translate("fourveo::ui::SkinWeightTools",
                                                        "%1: select one skinned 4D shape, not %2")
                                .arg(tool)
                                .arg(skinned.size()));
        return {};
    }
    target.shape = skinned.front();
    return target;
}

bool normalizeSelectedWeights(doc::Scene &scene, const doc::SelectionModel &selection,
                              QString *done, QString *error) {
    const WeightToolTarget target = weightToolTarget(
        scene, selection,
        QCoreApplication::translate("fourveo::ui::SkinWeightTools", "Normalize Weights"), error);
    if (target.shape == doc::kNoNode)
        return false;
    std::string why;
    if (!doc::normalizeSkinWeights(scene, target.shape, target.vertices, &why))
        return refuse(error, QString::fromStdString(why));
    if (done)
        *done = QCoreApplication::translate("fourveo::ui::SkinWeightTools",
                                            "Normalized the weights of %1")
                    .arg(whatText(scene, target));
    return true;
}

bool pruneSelectedWeights(doc::Scene &scene, const doc::SelectionModel &selection, double threshold,
                          QString *done, QString *error) {
    const WeightToolTarget target = weightToolTarget(
        scene, selection,
        QCoreApplication::translate("fourveo::ui::SkinWeightTools", "Prune Small Weights"), error);
    if (target.shape == doc::kNoNode)
        return false;
    std::string why;
    if (!doc::pruneSkinWeights(scene, target.shape, threshold, target.vertices, &why))
        return refuse(error, QString::fromStdString(why));
    if (done)
        *done = QCoreApplication::translate("fourveo::ui::SkinWeightTools",
                                            "Pruned the weights below %1 of %2")
                    .arg(threshold)
                    .arg(whatText(scene, target));
    return true;
}

bool mirrorSelectedWeights(doc::Scene &scene, const doc::SelectionModel &selection,
                           const MirrorWeightsOptions &options, QString *done, QString *error) {
    const WeightToolTarget target = weightToolTarget(
        scene, selection,
        QCoreApplication::translate("fourveo::ui::SkinWeightTools", "Mirror Skin Weights"), error);
    if (target.shape == doc::kNoNode)
        return false;
    std::string why;
    std::size_t mirrored = 0;
    if (!doc::mirrorSkinWeights(scene, target.shape, options.axis, options.direction,
                                target.vertices, &mirrored, &why))
        return refuse(error, QString::fromStdString(why));
    if (done)
        *done = QCoreApplication::translate("fourveo::ui::SkinWeightTools",
                                            "Mirrored the weights of %n vertices of %1", nullptr,
                                            int(mirrored))
                    .arg(nameOf(scene, target.shape));
    return true;
}

// ---- option boxes -------------------------------------------------------------------------

PruneWeightsDialog::PruneWeightsDialog(double threshold, QWidget *parent)
    : QDialog(parent)
    , m_threshold(new QDoubleSpinBox) {
    setWindowTitle(tr("Prune Small Weights Options"));
    m_threshold->setRange(0.0, 1.0);
    m_threshold->setDecimals(4);
    m_threshold->setSingleStep(0.005);
    m_threshold->setValue(threshold);
    m_threshold->setToolTip(tr("Weights below this go; each vertex keeps at least its heaviest "
                               "joint, and its weights are rescaled to sum 1"));
    auto *form = new QFormLayout(this);
    form->addRow(tr("Prune &below:"), m_threshold);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Prune"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

double PruneWeightsDialog::threshold() const {
    return m_threshold->value();
}

MirrorWeightsDialog::MirrorWeightsDialog(const MirrorWeightsOptions &options, QWidget *parent)
    : QDialog(parent)
    , m_plane(new QComboBox)
    , m_direction(new QComboBox) {
    setWindowTitle(tr("Mirror Skin Weights Options"));
    // In axis order, so the index is the axis.
    m_plane->addItems({tr("x = 0 (the yzw hyperplane)"), tr("y = 0 (the xzw hyperplane)"),
                       tr("z = 0 (the xyw hyperplane)"), tr("w = 0 (the xyz hyperplane)")});
    m_plane->setCurrentIndex(std::clamp(options.axis, 0, 3));
    m_plane->setToolTip(tr("The world hyperplane of the bind pose the weights are mirrored "
                           "across; each joint takes its twin across it"));
    updateDirections();
    m_direction->setCurrentIndex(options.direction == rig::MirrorDirection::NegativeToPositive ? 1
                                                                                               : 0);
    connect(m_plane, &QComboBox::currentIndexChanged, this, &MirrorWeightsDialog::updateDirections);
    auto *form = new QFormLayout(this);
    form->addRow(tr("Mirror &across:"), m_plane);
    form->addRow(tr("&Direction:"), m_direction);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Mirror"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

void MirrorWeightsDialog::updateDirections() {
    static const char *const axes[] = {"x", "y", "z", "w"};
    const QString axis = QString::fromLatin1(axes[std::clamp(m_plane->currentIndex(), 0, 3)]);
    const int kept = std::max(m_direction->currentIndex(), 0);
    m_direction->clear();
    m_direction->addItems({tr("Positive to negative (+%1 to -%1)").arg(axis),
                           tr("Negative to positive (-%1 to +%1)").arg(axis)});
    m_direction->setCurrentIndex(kept);
}

MirrorWeightsOptions MirrorWeightsDialog::options() const {
    MirrorWeightsOptions out;
    out.axis = m_plane->currentIndex();
    out.direction = m_direction->currentIndex() == 1 ? rig::MirrorDirection::NegativeToPositive
                                                     : rig::MirrorDirection::PositiveToNegative;
    return out;
}

} // namespace fourveo::ui
