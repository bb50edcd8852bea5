#include <fourveo/ui/make_4d_dialog.h>
#include <fourveo/ui/mesh_files.h>

#include "parameter_field.h"

#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/math/types.h>
#include <fourveo/modelling/operators.h>
#include <fourveo/sdk/plugin_registry.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include <variant>

namespace fourveo::ui {

namespace {

QString fromStd(const std::string &text) {
    return QString::fromStdString(text);
}

/// The 3D object's mesh as it sits in the world at `frame`: the operators work in world space,
/// so the 4D shape appears where the object was.
TriMesh3 worldMesh(const doc::Scene &scene, const doc::Node &node, double frame) {
    TriMesh3 mesh;
    if (!node.mesh3())
        return mesh;
    const TriMesh3 &local = *node.mesh3();
    const Mat5 world = scene.worldMatrix(node.id(), frame);
    mesh.positions.reserve(local.positions.size());
    for (const Vec3 &p : local.positions)
        mesh.positions.push_back(transformPoint(world, Vec4(p.x(), p.y(), p.z(), 0.0)).head<3>());
    mesh.triangles = local.triangles;
    return mesh;
}

/// The operators' labels and descriptions, marked in libs/modelling for the studio's catalogue.
QString modellingText(const std::string &english) {
    return QCoreApplication::translate("fourveo::modelling", english.c_str());
}

} // namespace

Make4dDialog::Make4dDialog(doc::Scene &scene, doc::SelectionModel &selection,
                           const sdk::PluginRegistry &plugins, doc::NodeId source, QWidget *parent)
    : QDialog(parent)
    , m_scene(scene)
    , m_selection(selection)
    , m_plugins(plugins) {
    setWindowTitle(tr("4D Shape from 3D"));
    setObjectName(QStringLiteral("make4dDialog"));

    m_operator = new QComboBox;
    m_operator->setObjectName(QStringLiteral("operator"));
    for (const modelling::Operator &op : modelling::operators())
        m_operator->addItem(modellingText(op.label), fromStd(op.id));
    m_description = new QLabel;
    m_description->setWordWrap(true);

    m_fromObject = new QRadioButton(tr("3D &object"));
    m_object = new QComboBox;
    m_object->setObjectName(QStringLiteral("sourceObject"));
    for (const doc::Node *node : m_scene.nodes())
        if (node->type() == doc::NodeType::Object3 && node->mesh3()) {
            m_objects.push_back(node->id());
            m_object->addItem(fromStd(node->name()));
            if (node->id() == source)
                m_object->setCurrentIndex(m_object->count() - 1);
        }
    m_fromFile = new QRadioButton(tr("3D mesh &file"));
    m_file = new QLineEdit;
    m_file->setObjectName(QStringLiteral("sourceFile"));
    m_browse = new QPushButton(tr("Browse..."));
    auto *fileRow = new QHBoxLayout;
    fileRow->addWidget(m_file);
    fileRow->addWidget(m_browse);
    if (m_objects.empty())
        m_fromObject->setEnabled(false);
    (m_objects.empty() ? m_fromFile : m_fromObject)->setChecked(true);

    m_name = new QLineEdit;
    m_name->setObjectName(QStringLiteral("name"));
    m_error = new QLabel;
    m_error->setObjectName(QStringLiteral("error"));
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #d04040;"));
    m_error->hide();

    auto *source_ = new QFormLayout;
    source_->addRow(tr("Operator"), m_operator);
    source_->addRow(QString(), m_description);
    source_->addRow(m_fromObject, m_object);
    source_->addRow(m_fromFile, fileRow);

    m_parameters = new QWidget;
    m_parameterForm = new QFormLayout(m_parameters);
    m_parameterForm->setContentsMargins(0, 0, 0, 0);

    auto *nameForm = new QFormLayout;
    nameForm->addRow(tr("Name"), m_name);

    auto *buttons = new QDialogButtonBox;
    m_create = buttons->addButton(tr("Create"), QDialogButtonBox::AcceptRole);
    m_create->setObjectName(QStringLiteral("create"));
    buttons->addButton(QDialogButtonBox::Cancel);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(source_);
    layout->addWidget(m_parameters);
    layout->addLayout(nameForm);
    layout->addWidget(m_error);
    layout->addStretch();
    layout->addWidget(buttons);

    connect(m_operator, &QComboBox::currentIndexChanged, this, [this] {
        rebuildParameters();
        suggestName();
    });
    connect(m_fromObject, &QRadioButton::toggled, this, [this] {
        updateSource();
        suggestName();
    });
    connect(m_object, &QComboBox::currentIndexChanged, this, [this] { suggestName(); });
    connect(m_file, &QLineEdit::textChanged, this, [this] { suggestName(); });
    connect(m_browse, &QPushButton::clicked, this, [this] { browse(); });
    connect(m_name, &QLineEdit::textEdited, this, [this] { m_nameEdited = true; });
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        if (create())
            accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    rebuildParameters();
    updateSource();
    suggestName();
}

Make4dDialog::~Make4dDialog() = default;

QWidget *Make4dDialog::parameterField(const QString &id) const {
    return m_parameters->findChild<QWidget *>(QStringLiteral("param_") + id);
}

QString Make4dDialog::errorText() const {
    return m_error->text();
}

void Make4dDialog::rebuildParameters() {
    while (m_parameterForm->rowCount() > 0)
        m_parameterForm->removeRow(0);
    m_fields.clear();
    m_specs.clear();
    const modelling::Operator *op =
        modelling::findOperator(m_operator->currentData().toString().toStdString());
    m_description->setText(op ? modellingText(op->description) : QString());
    if (!op)
        return;
    for (const sdk::ParameterSpec &declared : op->parameters) {
        sdk::ParameterSpec spec = declared; // its tip in the user's language
        spec.description = modellingText(declared.description).toStdString();
        QWidget *field = createParameterField(spec, m_parameters, this, {});
        if (!field)
            continue;
        showParameterValue(field, spec.defaultValue);
        m_parameterForm->addRow(modellingText(spec.label), field);
        m_fields.push_back(field);
        m_specs.push_back(spec);
    }
}

void Make4dDialog::updateSource() {
    const bool object = m_fromObject->isChecked();
    m_object->setEnabled(object);
    m_file->setEnabled(!object);
    m_browse->setEnabled(!object);
}

void Make4dDialog::suggestName() {
    if (m_nameEdited)
        return;
    QString base;
    if (m_fromObject->isChecked() && m_object->currentIndex() >= 0)
        base = m_object->currentText();
    else if (!m_file->text().isEmpty())
        base = QFileInfo(m_file->text()).completeBaseName();
    const QString op = m_operator->currentData().toString();
    m_name->setText(base.isEmpty() ? op : base + QLatin1Char('_') + op);
}

void Make4dDialog::browse() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("3D Mesh"), m_file->text(), meshFileFilter(m_plugins, sdk::MeshKind::Tri3));
    if (!path.isEmpty())
        m_file->setText(path);
}

void Make4dDialog::showError(const QString &message) {
    m_error->setText(message);
    m_error->show();
}

bool Make4dDialog::create() {
    const modelling::Operator *op =
        modelling::findOperator(m_operator->currentData().toString().toStdString());
    if (!op) {
        showError(tr("Choose an operator."));
        return false;
    }
    TriMesh3 surface;
    std::string error;
    if (m_fromObject->isChecked()) {
        const int index = m_object->currentIndex();
        const doc::Node *node =
            index >= 0 && index < int(m_objects.size()) ? m_scene.node(m_objects[index]) : nullptr;
        if (!node) {
            showError(tr("The 3D object is no longer in the scene."));
            return false;
        }
        surface = worldMesh(m_scene, *node, m_scene.currentFrame());
    } else {
        const QString path = m_file->text().trimmed();
        if (path.isEmpty()) {
            showError(tr("Choose a 3D mesh file."));
            return false;
        }
        const sdk::MeshImporter *importer = meshImporterFor(m_plugins, path, sdk::MeshKind::Tri3);
        if (!importer) {
            showError(tr("%1: no importer reads this file as a 3D mesh").arg(path));
            return false;
        }
        sdk::MeshData data;
        if (!readMeshFile(*importer, path, data, &error)) {
            showError(fromStd(error));
            return false;
        }
        surface = std::get<TriMesh3>(std::move(data));
    }

    sdk::ParameterValues values;
    for (std::size_t i = 0; i < m_fields.size(); ++i) {
        const sdk::ParameterSpec &spec = m_specs[i];
        const double value = parameterFieldValue(m_fields[i]);
        if (spec.type == sdk::ParameterType::Choice) {
            const int index = int(value);
            if (index >= 0 && index < int(spec.choices.size()))
                values[spec.id] = spec.choices[std::size_t(index)];
        } else {
            values[spec.id] = QString::number(value, 'g', 17).toStdString();
        }
    }
    TetMesh4 mesh;
    if (!modelling::applyOperator(*op, surface, values, mesh, &error)) {
        showError(modellingText(op->label) + QStringLiteral(": ") + fromStd(error));
        return false;
    }
    const QString name = m_name->text().trimmed();
    auto *command = new doc::ImportMeshCommand(m_scene, std::move(mesh),
                                               name.isEmpty() ? op->id : name.toStdString());
    if (!m_scene.push(command, &error)) {
        showError(fromStd(error));
        return false;
    }
    m_created = command->nodeId();
    m_selection.setSelection({m_created});
    m_error->clear();
    m_error->hide();
    return true;
}

} // namespace fourveo::ui
