#include "channel_box_rig.h"

#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/skin.h>
#include <fourveo/document/skin_commands.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace fourveo::ui {

namespace {

constexpr const char *kPlanes[6] = {"xy", "xz", "xw", "yz", "yw", "zw"};

} // namespace

RigAttributeEditor::RigAttributeEditor(doc::Scene &scene, QWidget *parent)
    : QGroupBox(parent)
    , m_scene(scene)
    , m_joint(new QWidget)
    , m_radius(new QDoubleSpinBox)
    , m_skin(new QWidget)
    , m_joints(new QLabel)
    , m_method(new QComboBox)
    , m_maxInfluences(new QSpinBox) {
    setObjectName(QStringLiteral("rigAttributes"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    auto *jointForm = new QFormLayout(m_joint);
    jointForm->setContentsMargins(0, 0, 0, 0);
    for (std::size_t p = 0; p < m_orient.size(); ++p) {
        auto *field = new QDoubleSpinBox;
        field->setObjectName(QStringLiteral("jointOrient_%1").arg(QLatin1String(kPlanes[p])));
        field->setRange(-1e6, 1e6);
        field->setDecimals(3);
        field->setSuffix(QStringLiteral("°"));
        field->setKeyboardTracking(false);
        m_orient[p] = field;
        jointForm->addRow(tr("Joint Orient %1").arg(QLatin1String(kPlanes[p])), field);
        connect(field, &QDoubleSpinBox::editingFinished, this, [this] { applyJoint(); });
    }
    m_radius->setObjectName(QStringLiteral("jointRadius"));
    m_radius->setRange(0.001, 1e6);
    m_radius->setDecimals(3);
    m_radius->setSingleStep(0.1);
    m_radius->setKeyboardTracking(false);
    m_radius->setToolTip(tr("The size the joint is drawn at (a joint radius of 0.5 is the size "
                            "of a projected marker)"));
    jointForm->addRow(tr("Radius"), m_radius);
    connect(m_radius, &QDoubleSpinBox::editingFinished, this, [this] { applyJoint(); });
    layout->addWidget(m_joint);

    auto *skinForm = new QFormLayout(m_skin);
    skinForm->setContentsMargins(0, 0, 0, 0);
    skinForm->addRow(tr("Influences"), m_joints);
    m_method->setObjectName(QStringLiteral("skinMethod"));
    // In the order of doc::SkinMethod.
    m_method->addItems({tr("Linear"), tr("Rotor blend")});
    skinForm->addRow(tr("Skinning method"), m_method);
    connect(m_method, &QComboBox::activated, this, [this](int index) { applyMethod(index); });
    m_maxInfluences->setObjectName(QStringLiteral("skinMaxInfluences"));
    m_maxInfluences->setRange(1, 64);
    m_maxInfluences->setKeyboardTracking(false);
    skinForm->addRow(tr("Max influences"), m_maxInfluences);
    connect(m_maxInfluences, &QSpinBox::editingFinished, this, [this] { applyMaxInfluences(); });
    layout->addWidget(m_skin);
    hide();
}

void RigAttributeEditor::setNode(doc::NodeId node) {
    m_node = node;
    refresh();
}

void RigAttributeEditor::refresh() {
    const doc::Node *node = m_node == doc::kNoNode ? nullptr : m_scene.node(m_node);
    const bool joint = node && node->type() == doc::NodeType::Joint4;
    const bool skinned = node && node->type() == doc::NodeType::Shape4 && node->skin();
    setVisible(joint || skinned);
    m_joint->setVisible(joint);
    m_skin->setVisible(skinned);
    m_showing = true;
    if (joint) {
        setTitle(tr("Joint"));
        const doc::JointAttributes &a = node->joint();
        for (std::size_t p = 0; p < m_orient.size(); ++p) {
            const QSignalBlocker block(m_orient[p]);
            m_orient[p]->setValue(a.orient[p]);
        }
        const QSignalBlocker block(m_radius);
        m_radius->setValue(a.radius);
    } else if (skinned) {
        setTitle(tr("Skin"));
        const doc::SkinData &data = node->skin()->data();
        const int count = int(data.joints.size());
        m_joints->setText(count == 1 ? tr("1 joint") : tr("%1 joints").arg(count));
        const QSignalBlocker blockMethod(m_method);
        m_method->setCurrentIndex(data.method == doc::SkinMethod::Rotor ? 1 : 0);
        const QSignalBlocker blockMax(m_maxInfluences);
        m_maxInfluences->setValue(data.weights.maxInfluences);
    }
    m_showing = false;
}

void RigAttributeEditor::applyJoint() {
    const doc::Node *node = m_node == doc::kNoNode ? nullptr : m_scene.node(m_node);
    if (m_showing || !node || node->type() != doc::NodeType::Joint4)
        return;
    doc::JointAttributes a = node->joint();
    for (std::size_t p = 0; p < m_orient.size(); ++p)
        a.orient[p] = m_orient[p]->value();
    a.radius = m_radius->value();
    if (a == node->joint())
        return;
    std::string error;
    if (!m_scene.push(new doc::SetJointAttributesCommand(m_scene, m_node, a), &error)) {
        emit editRefused(QString::fromStdString(error));
        refresh();
        return;
    }
    emit edited();
}

void RigAttributeEditor::applyMethod(int index) {
    const doc::Node *node = m_node == doc::kNoNode ? nullptr : m_scene.node(m_node);
    if (m_showing || !node || !node->skin())
        return;
    const doc::SkinMethod method = index == 1 ? doc::SkinMethod::Rotor : doc::SkinMethod::Linear;
    if (method == node->skin()->data().method)
        return;
    std::string error;
    if (!m_scene.push(new doc::SetSkinMethodCommand(m_scene, m_node, method), &error)) {
        emit editRefused(QString::fromStdString(error));
        refresh();
        return;
    }
    emit edited();
}

void RigAttributeEditor::applyMaxInfluences() {
    const doc::Node *node = m_node == doc::kNoNode ? nullptr : m_scene.node(m_node);
    if (m_showing || !node || !node->skin())
        return;
    const int value = m_maxInfluences->value();
    if (value == node->skin()->data().weights.maxInfluences)
        return;
    std::string error;
    if (!m_scene.push(new doc::SetSkinMaxInfluencesCommand(m_scene, m_node, value), &error)) {
        emit editRefused(QString::fromStdString(error));
        refresh();
        return;
    }
    emit edited();
}

} // namespace fourveo::ui
