#include "channel_box_shape.h"
#include "parameter_field.h"

#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/sdk/plugin_registry.h>

#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace fourveo::ui {

namespace {

const doc::Node *generatedShape(const doc::Scene &scene, doc::NodeId id) {
    const doc::Node *node = id == doc::kNoNode ? nullptr : scene.node(id);
    if (!node || node->type() != doc::NodeType::Shape4 || node->shape().isImported())
        return nullptr;
    return node;
}

bool sameIds(const std::vector<sdk::ParameterSpec> &a, const std::vector<sdk::ParameterSpec> &b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const auto &x, const auto &y) { return x.id == y.id; });
}

} // namespace

ShapeParameterEditor::ShapeParameterEditor(doc::Scene &scene, QWidget *parent)
    : QGroupBox(parent)
    , m_scene(scene) {
    setObjectName(QStringLiteral("shapeParameters"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    hide();
}

ShapeParameterEditor::~ShapeParameterEditor() {
    // The fields lose focus as they go: that must not push an edit.
    for (QWidget *widget : m_widgets)
        disconnect(widget, nullptr, this, nullptr);
}

void ShapeParameterEditor::setPluginRegistry(const sdk::PluginRegistry *registry) {
    m_registry = registry;
    rebuild();
}

void ShapeParameterEditor::setNode(doc::NodeId node) {
    m_node = node;
    rebuild();
}

void ShapeParameterEditor::shapeChanged() {
    const doc::Node *node = generatedShape(m_scene, m_node);
    if (!node || node->shape().generatorId != m_generator || !sameIds(parameters(), m_specs))
        rebuild();
    else
        showValues();
}

std::vector<sdk::ParameterSpec> ShapeParameterEditor::parameters() const {
    std::vector<sdk::ParameterSpec> specs;
    const doc::Node *node = generatedShape(m_scene, m_node);
    if (!node)
        return specs;
    const doc::ShapeSpec &shape = node->shape();
    if (const sdk::ShapeGenerator *generator =
            m_registry ? m_registry->shapeGenerator(shape.generatorId) : nullptr) {
        for (sdk::ParameterSpec &spec : generator->parameters())
            if (spec.type != sdk::ParameterType::String) // a scene stores numbers only
                specs.push_back(std::move(spec));
        return specs;
    }
    for (const auto &[id, value] : shape.parameters) {
        sdk::ParameterSpec spec;
        spec.id = id;
        spec.label = id;
        // A generator no loaded plug-in provides gives no specs, and its fields are only shown:
        // a whole number is shown as one (segments 24, not 24.0000). Without a registry the
        // fields edit the values, and a number may then take any value.
        const bool wholeAndMissing = m_registry && std::floor(value) == value;
        spec.type = wholeAndMissing ? sdk::ParameterType::Int : sdk::ParameterType::Double;
        spec.defaultValue = value;
        specs.push_back(std::move(spec));
    }
    return specs;
}

void ShapeParameterEditor::rebuild() {
    // A field losing focus as it goes must not edit the node shown next (m_node already is).
    for (QWidget *widget : m_widgets)
        disconnect(widget, nullptr, this, nullptr);
    // The old fields may be the sender of the signal that led here: out of the tree now,
    // deleted later.
    if (m_fields) {
        m_fields->hide();
        m_fields->setParent(nullptr);
        m_fields->deleteLater();
        m_fields = nullptr;
    }
    m_widgets.clear();
    m_specs.clear();
    const doc::Node *node = generatedShape(m_scene, m_node);
    if (!node) {
        m_generator.clear();
        hide();
        return;
    }
    m_generator = node->shape().generatorId;
    m_specs = parameters();
    const sdk::ShapeGenerator *generator =
        m_registry ? m_registry->shapeGenerator(m_generator) : nullptr;
    setTitle(
        tr("Shape: %1").arg(QString::fromStdString(generator ? generator->label() : m_generator)));
    // A scene from a studio with a plug-in this one lacks: the node keeps its parameters and is
    // saved as it was read, but nothing here can make its mesh, so nothing may edit them.
    const bool missing = m_registry && !generator;

    m_fields = new QWidget(this);
    auto *form = new QFormLayout(m_fields);
    form->setContentsMargins(0, 0, 0, 0);
    if (missing) {
        auto *note = new QLabel(
            tr("No loaded plug-in provides the generator \"%1\": the shape is not drawn, and "
               "its parameters are kept and saved as they are.")
                .arg(QString::fromStdString(m_generator)),
            m_fields);
        note->setObjectName(QStringLiteral("missingGenerator"));
        note->setWordWrap(true);
        form->addRow(note);
    }
    for (const sdk::ParameterSpec &spec : m_specs) {
        QWidget *widget = createParameterField(spec, m_fields, this,
                                               [this, spec](double value) { apply(spec, value); });
        widget->setEnabled(!missing);
        form->addRow(QString::fromStdString(spec.label), widget);
        m_widgets.push_back(widget);
    }
    layout()->addWidget(m_fields);
    showValues();
    setVisible(missing || !m_specs.empty());
}

void ShapeParameterEditor::showValues() {
    const doc::Node *node = generatedShape(m_scene, m_node);
    if (!node)
        return;
    const doc::ShapeParameters &values = node->shape().parameters;
    for (std::size_t i = 0; i < m_specs.size(); ++i) {
        const auto it = values.find(m_specs[i].id);
        const double value = it == values.end() ? m_specs[i].defaultValue : it->second;
        showParameterValue(m_widgets[i], value);
    }
}

void ShapeParameterEditor::apply(const sdk::ParameterSpec &spec, double value) {
    const doc::Node *node = generatedShape(m_scene, m_node);
    if (!node)
        return;
    doc::ShapeSpec shape = node->shape();
    shape.parameters[spec.id] = value;
    std::string error;
    if (!m_scene.push(new doc::ChangeShapeCommand(m_scene, m_node, shape), &error)) {
        showValues();
        emit editRefused(
            tr("%1: %2").arg(QString::fromStdString(spec.label), QString::fromStdString(error)));
        return;
    }
    emit edited();
}

} // namespace fourveo::ui
