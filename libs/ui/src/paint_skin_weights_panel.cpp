// The Paint Skin Weights Tool's settings panel (Maya's Tool Settings window for the tool).
#include <fourveo/ui/paint_skin_weights.h>

#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace fourveo::ui {

PaintSkinWeightsPanel::PaintSkinWeightsPanel(PaintSkinWeightsTool &tool, QWidget *parent)
    : QWidget(parent)
    , m_tool(tool)
    , m_shape(new QLabel(this))
    , m_joints(new QListWidget(this))
    , m_operation(new QComboBox(this))
    , m_value(new QDoubleSpinBox(this))
    , m_radius(new QDoubleSpinBox(this))
    , m_opacity(new QDoubleSpinBox(this)) {
    setObjectName(QStringLiteral("paintSkinWeightsPanel"));
    m_joints->setObjectName(QStringLiteral("influences"));
    m_operation->setObjectName(QStringLiteral("paintOperation"));
    m_value->setObjectName(QStringLiteral("paintValue"));
    m_radius->setObjectName(QStringLiteral("paintRadius"));
    m_opacity->setObjectName(QStringLiteral("paintOpacity"));

    // Wrapped: a long line would widen the dock column it shares with the Attribute Editor.
    m_shape->setWordWrap(true);
    m_operation->addItem(tr("Replace"), int(rig::PaintOperation::Replace));
    m_operation->addItem(tr("Add"), int(rig::PaintOperation::Add));
    m_operation->addItem(tr("Smooth"), int(rig::PaintOperation::Smooth));
    for (QDoubleSpinBox *box : {m_value, m_opacity}) {
        box->setRange(0.0, 1.0);
        box->setDecimals(3);
        box->setSingleStep(0.05);
    }
    m_radius->setRange(0.001, 1000.0);
    m_radius->setDecimals(3);
    m_radius->setSingleStep(0.05);
    m_value->setToolTip(tr("Replace: the weight painted. Add: the weight added by each dab."));
    m_radius->setToolTip(tr("The brush's radius in 4D: the vertices of the cross-section's "
                            "tetrahedra this close to the point under the cursor are painted."));
    m_opacity->setToolTip(tr("How far each dab goes toward the value (1: all the way)."));

    auto *form = new QFormLayout;
    form->addRow(tr("Paint operation:"), m_operation);
    form->addRow(tr("Value:"), m_value);
    form->addRow(tr("Radius:"), m_radius);
    form->addRow(tr("Opacity:"), m_opacity);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_shape);
    layout->addWidget(new QLabel(tr("Influences:"), this));
    layout->addWidget(m_joints, 1);
    layout->addLayout(form);

    connect(m_joints, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!m_showing)
            m_tool.setJointIndex(row);
    });
    connect(m_operation, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_showing)
            m_tool.setOperation(rig::PaintOperation(m_operation->currentData().toInt()));
    });
    connect(m_value, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_showing)
            m_tool.setValue(v);
    });
    connect(m_radius, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_showing)
            m_tool.setRadius(v);
    });
    connect(m_opacity, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (!m_showing)
            m_tool.setOpacity(v);
    });
    connect(&m_tool, &PaintSkinWeightsTool::settingsChanged, this,
            &PaintSkinWeightsPanel::showTool);
    showTool();
}

void PaintSkinWeightsPanel::showTool() {
    m_showing = true;
    const doc::Scene &scene = m_tool.scene();
    const doc::Node *shape = m_tool.isActive() ? scene.node(m_tool.shape()) : nullptr;
    m_shape->setText(shape ? tr("Painting %1").arg(QString::fromStdString(shape->name()))
                           : tr("Select a skinned shape and choose Skin > Paint Skin Weights "
                                "Tool."));
    QStringList names;
    for (const doc::NodeId id : m_tool.joints()) {
        const doc::Node *joint = scene.node(id);
        names << (joint ? QString::fromStdString(joint->name()) : QString::number(id));
    }
    QStringList shown;
    for (int i = 0; i < m_joints->count(); ++i)
        shown << m_joints->item(i)->text();
    if (shown != names) {
        m_joints->clear();
        m_joints->addItems(names);
    }
    m_joints->setCurrentRow(m_tool.isActive() ? m_tool.jointIndex() : -1);
    m_operation->setCurrentIndex(m_operation->findData(int(m_tool.operation())));
    m_value->setValue(m_tool.value());
    m_radius->setValue(m_tool.radius());
    m_opacity->setValue(m_tool.opacity());
    // Smooth averages whatever the joint: the value means nothing to it.
    m_value->setEnabled(m_tool.operation() != rig::PaintOperation::Smooth);
    setEnabled(m_tool.isActive());
    m_showing = false;
}

} // namespace fourveo::ui
