#include <fourveo/ui/paint_skin_weights.h>

#include <fourveo/document/evaluate.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/viz/skin_brush.h>

#include <algorithm>
#include <cmath>

namespace fourveo::ui {

namespace {

const doc::Node *skinnedShape(const doc::Scene &scene, doc::NodeId id) {
    const doc::Node *node = id == doc::kNoNode ? nullptr : scene.node(id);
    return node && node->type() == doc::NodeType::Shape4 && node->skin() && node->mesh4() ? node
                                                                                          : nullptr;
}

} // namespace

PaintSkinWeightsTool::PaintSkinWeightsTool(doc::Scene &scene, doc::SelectionModel &selection,
                                           QObject *parent)
    : QObject(parent)
    , m_scene(scene)
    , m_selection(selection) {
    connect(&m_scene, &doc::Scene::changed, this, &PaintSkinWeightsTool::sceneChanged);
}

bool PaintSkinWeightsTool::refuse(const QString &message, QString *error) {
    if (error)
        *error = message;
    emit editRefused(message);
    return false;
}

bool PaintSkinWeightsTool::start(QString *error) {
    // The current node when it is a skinned shape, else the only selected one.
    doc::NodeId shape =
        skinnedShape(m_scene, m_selection.current()) ? m_selection.current() : doc::kNoNode;
    if (shape == doc::kNoNode) {
        std::vector<doc::NodeId> found;
        for (const doc::NodeId id : m_selection.selected())
            if (skinnedShape(m_scene, id))
                found.push_back(id);
        if (found.size() == 1)
            shape = found.front();
    }
    if (shape == doc::kNoNode)
        return refuse(tr("Paint Skin Weights: select one skinned 4D shape (Skin > Bind Skin "
                         "makes one)"),
                      error);
    const doc::Node &node = *skinnedShape(m_scene, shape);
    const bool wasActive = isActive();
    m_stroke.reset();
    m_shape = shape;
    m_joints = node.skin()->data().joints;
    const TetMesh4 &mesh = node.mesh4()->mesh();
    m_neighbours = rig::vertexNeighbours(mesh.tets, mesh.vertexCount());
    if (m_dab.joint >= m_joints.size())
        m_dab.joint = 0;
    // A joint selected with the shape is the one to paint, as in Maya.
    for (const doc::NodeId id : m_selection.selected())
        chooseJoint(id);
    updateHeat();
    emit settingsChanged();
    if (!wasActive)
        emit activeChanged(true);
    return true;
}

void PaintSkinWeightsTool::finish() {
    if (!isActive())
        return;
    m_stroke.reset();
    m_shape = doc::kNoNode;
    m_joints.clear();
    m_neighbours = {};
    m_heat.clear();
    emit heatChanged();
    emit settingsChanged();
    emit activeChanged(false);
}

void PaintSkinWeightsTool::setJointIndex(int index) {
    if (index < 0 || std::size_t(index) >= m_joints.size() || rig::JointIndex(index) == m_dab.joint)
        return;
    m_dab.joint = rig::JointIndex(index);
    updateHeat();
    emit settingsChanged();
}

bool PaintSkinWeightsTool::chooseJoint(doc::NodeId joint) {
    const auto it = std::find(m_joints.begin(), m_joints.end(), joint);
    if (it == m_joints.end())
        return false;
    setJointIndex(int(it - m_joints.begin()));
    return true;
}

void PaintSkinWeightsTool::setOperation(rig::PaintOperation operation) {
    if (operation == m_dab.operation)
        return;
    m_dab.operation = operation;
    emit settingsChanged();
}

void PaintSkinWeightsTool::setValue(double value) {
    if (!std::isfinite(value))
        return;
    value = std::clamp(value, 0.0, 1.0);
    if (value == m_dab.value)
        return;
    m_dab.value = value;
    emit settingsChanged();
}

void PaintSkinWeightsTool::setOpacity(double opacity) {
    if (!std::isfinite(opacity))
        return;
    opacity = std::clamp(opacity, 0.0, 1.0);
    if (opacity == m_dab.opacity)
        return;
    m_dab.opacity = opacity;
    emit settingsChanged();
}

void PaintSkinWeightsTool::setRadius(double radius) {
    if (!(std::isfinite(radius) && radius > 0) || radius == m_radius)
        return;
    m_radius = radius;
    emit settingsChanged();
}

const rig::SkinWeights *PaintSkinWeightsTool::currentWeights() const {
    if (m_stroke)
        return &m_stroke->weights;
    const doc::Node *node = skinnedShape(m_scene, m_shape);
    return node ? &node->skin()->data().weights : nullptr;
}

void PaintSkinWeightsTool::updateHeat() {
    const rig::SkinWeights *weights = currentWeights();
    m_heat = weights ? rig::jointWeights(*weights, m_dab.joint) : std::vector<double>{};
    emit heatChanged();
}

bool PaintSkinWeightsTool::dab(const Vec4 &world, QString *error) {
    const doc::Node *node = skinnedShape(m_scene, m_shape);
    if (!node)
        return refuse(tr("Paint Skin Weights: the tool is not active"), error);
    if (!world.allFinite()) {
        m_stroke.reset(); // as every refusal: nothing of the stroke reaches the document
        updateHeat();
        return refuse(tr("Paint Skin Weights: the point is not finite"), error);
    }
    if (!m_stroke) {
        // The shape as it is posed now, in world space, and the view's hyperplane: the stroke
        // paints what the viewports show.
        Stroke stroke;
        const doc::EvaluatedScene frame = doc::evaluate(m_scene, m_scene.currentFrame());
        if (!doc::shapeWorldMesh(m_scene, frame, m_shape, stroke.mesh))
            return refuse(
                tr("Paint Skin Weights: %1 has no mesh").arg(QString::fromStdString(node->name())),
                error);
        stroke.view = frame.view;
        stroke.weights = node->skin()->data().weights;
        m_stroke = std::move(stroke);
    }
    const std::vector<std::uint32_t> vertices =
        viz::brushVertices(m_stroke->mesh, m_stroke->view, world, m_radius);
    if (vertices.empty())
        return true;
    std::string why;
    if (!rig::paintWeights(m_stroke->weights, vertices, m_dab, m_neighbours, m_joints.size(),
                           m_stroke->weights, &why)) {
        m_stroke.reset(); // nothing of the stroke reaches the document
        updateHeat();
        return refuse(tr("Paint Skin Weights: %1").arg(QString::fromStdString(why)), error);
    }
    updateHeat();
    return true;
}

bool PaintSkinWeightsTool::endStroke(QString *error) {
    if (!m_stroke)
        return true;
    rig::SkinWeights weights = std::move(m_stroke->weights);
    m_stroke.reset();
    auto *command = new doc::SetSkinWeightsCommand(m_scene, m_shape, std::move(weights));
    command->setText(tr("Paint Skin Weights"));
    std::string why;
    const bool pushed = m_scene.push(command, &why);
    updateHeat(); // the document's weights: the new ones, or the old after a refusal
    if (!pushed)
        return refuse(tr("Paint Skin Weights: %1").arg(QString::fromStdString(why)), error);
    return true;
}

void PaintSkinWeightsTool::sceneChanged(const doc::ChangeEvent &event) {
    if (!isActive())
        return;
    using Kind = doc::ChangeEvent::Kind;
    const bool ours = event.node == m_shape;
    if (event.kind == Kind::SceneReset || (ours && event.kind == Kind::NodeRemoved)) {
        finish();
        return;
    }
    if (event.kind == Kind::NodeRenamed &&
        (ours || std::find(m_joints.begin(), m_joints.end(), event.node) != m_joints.end())) {
        emit settingsChanged(); // the panel shows the names
        return;
    }
    if (!ours || (event.kind != Kind::SkinChanged && event.kind != Kind::ShapeChanged))
        return;
    // Unbound, or bound again with other joints (an undo of the bind): the tool ends, or starts
    // over on the new skin. An edit of the weights (undo of a stroke) shows in the heat.
    const doc::Node *node = skinnedShape(m_scene, m_shape);
    if (!node) {
        finish();
        return;
    }
    m_stroke.reset();
    const TetMesh4 &mesh = node->mesh4()->mesh();
    if (node->skin()->data().joints != m_joints ||
        m_neighbours.vertexCount() != mesh.vertexCount()) {
        m_joints = node->skin()->data().joints;
        m_neighbours = rig::vertexNeighbours(mesh.tets, mesh.vertexCount());
        if (m_dab.joint >= m_joints.size())
            m_dab.joint = 0;
        emit settingsChanged();
    }
    updateHeat();
}

QString PaintSkinWeightsTool::statusText() const {
    if (!isActive())
        return {};
    const doc::Node *joint =
        m_dab.joint < m_joints.size() ? m_scene.node(m_joints[m_dab.joint]) : nullptr;
    const QString name = joint ? QString::fromStdString(joint->name()) : QString();
    return tr("Paint Skin Weights on %1: drag over its cross-section to paint %2 (Esc ends the "
              "tool)")
        .arg(QString::fromStdString(m_scene.node(m_shape)->name()), name);
}

} // namespace fourveo::ui
