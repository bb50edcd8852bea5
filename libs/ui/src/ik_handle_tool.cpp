#include <fourveo/ui/ik_handle_tool.h>

#include <fourveo/document/ik_handle_commands.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>

#include <string>
#include <utility>
#include <vector>

namespace fourveo::ui {

namespace {

bool isJoint(const doc::Scene &scene, doc::NodeId id) {
    const doc::Node *node = id == doc::kNoNode ? nullptr : scene.node(id);
    return node && node->type() == doc::NodeType::Joint4;
}

QString nodeName(const doc::Scene &scene, doc::NodeId id) {
    const doc::Node *node = scene.node(id);
    return node ? QString::fromStdString(node->name()) : QString::number(id);
}

/// Whether `end` hangs two bones below `root`, through a joint.
bool twoBelow(const doc::Scene &scene, doc::NodeId root, doc::NodeId end) {
    if (!isJoint(scene, root) || !isJoint(scene, end))
        return false;
    const doc::NodeId middle = scene.node(end)->parentId();
    return isJoint(scene, middle) && scene.node(middle)->parentId() == root;
}

} // namespace

bool ikChainOf(const doc::Scene &scene, doc::NodeId a, doc::NodeId b, doc::NodeId &root,
               doc::NodeId &end) {
    for (const auto &[r, e] : {std::pair{a, b}, std::pair{b, a}})
        if (twoBelow(scene, r, e)) {
            root = r;
            end = e;
            return true;
        }
    return false;
}

bool createIkHandle(doc::Scene &scene, doc::SelectionModel &selection, doc::NodeId root,
                    doc::NodeId end, QString *error, doc::NodeId *handle) {
    auto *command = new doc::CreateIkHandleCommand(scene, root, end);
    const doc::NodeId id = command->nodeId();
    std::string why;
    if (!scene.push(command, &why)) {
        if (error)
            *error = QString::fromStdString(why);
        return false;
    }
    // The handle is what the artist moves next (W), as after Maya's tool.
    selection.setSelection({id});
    if (handle)
        *handle = id;
    return true;
}

IkHandleTool::IkHandleTool(doc::Scene &scene, doc::SelectionModel &selection, QObject *parent)
    : QObject(parent)
    , m_scene(scene)
    , m_selection(selection) {
    // The current node changes last in every selection edit (setSelection, select, toggle):
    // picking then, and selecting the new handle from there, leaves no half-done edit of the
    // selection behind (a pick on selectionChanged would have its current node reset after).
    connect(&m_selection, &doc::SelectionModel::currentChanged, this,
            &IkHandleTool::onCurrentChanged);
}

bool IkHandleTool::start() {
    const std::vector<doc::NodeId> &selected = m_selection.selected();
    if (selected.size() == 2 && isJoint(m_scene, selected[0]) && isJoint(m_scene, selected[1])) {
        doc::NodeId root = doc::kNoNode, end = doc::kNoNode;
        if (!ikChainOf(m_scene, selected[0], selected[1], root, end)) {
            emit editRefused(
                tr("Create IK Handle: %1 and %2 are not a two-bone chain (select a "
                   "joint and the joint two bones below it)")
                    .arg(nodeName(m_scene, selected[0]), nodeName(m_scene, selected[1])));
            return false;
        }
        setActive(false);
        return make(root, end);
    }
    // One selected joint is the start already: clicking it again would change no selection.
    m_start = selected.size() == 1 && isJoint(m_scene, selected[0]) ? selected[0] : doc::kNoNode;
    setActive(true);
    emit statusChanged(statusText());
    return false;
}

void IkHandleTool::finish() {
    m_start = doc::kNoNode;
    setActive(false);
}

void IkHandleTool::setActive(bool on) {
    if (m_active == on)
        return;
    m_active = on;
    emit activeChanged(on);
}

bool IkHandleTool::pick(doc::NodeId joint) {
    if (!m_active || !isJoint(m_scene, joint) || joint == m_start)
        return false;
    if (!isJoint(m_scene, m_start)) { // none yet, or undone since
        m_start = joint;
        emit statusChanged(statusText());
        return false;
    }
    doc::NodeId root = doc::kNoNode, end = doc::kNoNode;
    if (!ikChainOf(m_scene, m_start, joint, root, end)) {
        const QString why = tr("Create IK Handle: %1 is not two bones below %2 (or above it); "
                               "click a start joint again")
                                .arg(nodeName(m_scene, joint), nodeName(m_scene, m_start));
        m_start = doc::kNoNode;
        emit editRefused(why);
        return false;
    }
    m_start = doc::kNoNode;
    setActive(false);
    return make(root, end);
}

bool IkHandleTool::make(doc::NodeId root, doc::NodeId end) {
    QString error;
    doc::NodeId handle = doc::kNoNode;
    m_selecting = true;
    const bool ok = createIkHandle(m_scene, m_selection, root, end, &error, &handle);
    m_selecting = false;
    if (!ok) {
        emit editRefused(tr("Create IK Handle: %1").arg(error));
        return false;
    }
    emit statusChanged(
        tr("Created %1 on %2 → %3: move it with the move tool (W) to pull the "
           "chain")
            .arg(nodeName(m_scene, handle), nodeName(m_scene, root), nodeName(m_scene, end)));
    emit created(handle);
    return true;
}

void IkHandleTool::onCurrentChanged(doc::NodeId current) {
    if (!m_active || m_selecting || !m_selection.isSelected(current))
        return;
    // A click selects one joint; Shift+click adds one: either way it becomes the current node.
    pick(current);
}

QString IkHandleTool::statusText() const {
    if (!isJoint(m_scene, m_start))
        return tr("Create IK Handle: click the start joint of the chain");
    return tr("Create IK Handle: start joint %1; click the end joint two bones below it")
        .arg(nodeName(m_scene, m_start));
}

} // namespace fourveo::ui
