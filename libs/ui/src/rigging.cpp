#include <fourveo/ui/rigging.h>

#include <fourveo/document/channel_edit.h>
#include <fourveo/document/node.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/math/transform.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QUndoStack>

#include <algorithm>
#include <functional>
#include <memory>

namespace fourveo::ui {

namespace {

QString fromStd(const std::string &s) {
    return QString::fromStdString(s);
}

QString nodeName(const doc::Scene &scene, doc::NodeId id) {
    const doc::Node *node = scene.node(id);
    return node ? fromStd(node->name()) : QString::number(id);
}

bool isJoint(const doc::Scene &scene, doc::NodeId id) {
    const doc::Node *node = id == doc::kNoNode ? nullptr : scene.node(id);
    return node && node->type() == doc::NodeType::Joint4;
}

/// Pushes one command per shape as one undo step (a macro when there are several); on a
/// refusal the steps pushed so far are undone, so nothing changes.
bool pushEach(doc::Scene &scene, const std::vector<doc::NodeId> &shapes, const QString &text,
              const std::function<doc::SceneCommand *(doc::NodeId)> &make, QString *error) {
    QUndoStack *stack = scene.undoStack();
    const bool macro = shapes.size() > 1;
    if (macro)
        stack->beginMacro(text);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
        std::string why;
        if (!scene.push(make(shapes[i]), &why)) {
            if (macro) {
                stack->endMacro();
                if (i > 0)
                    stack->undo(); // the shapes done so far, back as they were
            }
            if (error)
                *error = fromStd(why);
            return false;
        }
    }
    if (macro)
        stack->endMacro();
    return true;
}

} // namespace

// ---- Joint Tool ---------------------------------------------------------------------------

JointTool::JointTool(doc::Scene &scene, doc::SelectionModel &selection, QObject *parent)
    : QObject(parent)
    , m_scene(scene)
    , m_selection(selection) {}

void JointTool::start() {
    m_chain.clear();
    if (!m_active) {
        m_active = true;
        emit activeChanged(true);
    }
    emit statusChanged(statusText());
}

void JointTool::finish() {
    if (!m_active)
        return;
    m_active = false;
    m_chain.clear();
    emit activeChanged(false);
}

doc::NodeId JointTool::lastJoint() const {
    // Undo may have taken the last joints away: the chain goes on from the last one left.
    for (auto it = m_chain.rbegin(); it != m_chain.rend(); ++it)
        if (isJoint(m_scene, *it))
            return *it;
    return doc::kNoNode;
}

bool JointTool::place(const Vec4 &world, QString *error) {
    auto refuse = [&](const QString &why) {
        if (error)
            *error = why;
        emit editRefused(why);
        return false;
    };
    if (!m_active)
        return refuse(tr("Joint Tool: the tool is not active"));
    if (!world.allFinite())
        return refuse(tr("Joint Tool: the point is not finite"));
    const doc::NodeId parent = lastJoint();
    const double frame = m_scene.currentFrame();
    const Mat5 parentWorld = m_scene.worldMatrix(parent, frame);
    const Vec4 local = transformPoint(inverseAffine(parentWorld), world);
    if (!local.allFinite())
        return refuse(
            tr("Joint Tool: %1 cannot be inverted (scaled to 0?)").arg(nodeName(m_scene, parent)));

    QUndoStack *stack = m_scene.undoStack();
    stack->beginMacro(tr("Joint Tool"));
    // Maya's names: joint1, joint2, ... (the document numbers on from the first free one).
    auto *add = new doc::AddNodeCommand(m_scene, doc::NodeType::Joint4, "joint1", parent);
    const doc::NodeId id = add->nodeId();
    std::string why;
    bool ok = m_scene.push(add, &why);
    if (ok) {
        const std::vector<doc::Channel> channels{doc::Channel::Tx, doc::Channel::Ty,
                                                 doc::Channel::Tz, doc::Channel::Tw};
        const std::vector<double> values{local[0], local[1], local[2], local[3]};
        ok = doc::setShownValues(m_scene, doc::shownValues(id, channels, values), doc::Keying::Off,
                                 &why);
        stack->endMacro();
        if (!ok)
            stack->undo(); // the joint goes again: nothing changed
    } else {
        stack->endMacro();
    }
    if (!ok)
        return refuse(tr("Joint Tool: %1").arg(fromStd(why)));
    m_chain.push_back(id);
    m_selection.setSelection({id});
    emit statusChanged(statusText());
    return true;
}

QString JointTool::statusText() const {
    const doc::NodeId last = lastJoint();
    if (last == doc::kNoNode)
        return tr("Joint Tool: click in a viewport to place the first joint on its hyperplane "
                  "(Enter or Esc ends the chain)");
    return tr("Joint Tool: %1 placed; click to place the next joint under it (Enter or Esc "
              "ends the chain, Ctrl+Z takes the last joint back)")
        .arg(nodeName(m_scene, last));
}

// ---- Skin ---------------------------------------------------------------------------------

bool bindSkinTargets(const doc::Scene &scene, const std::vector<doc::NodeId> &selected,
                     doc::NodeId &shape, std::vector<doc::NodeId> &joints, QString *error) {
    auto refuse = [&](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    std::vector<doc::NodeId> shapes, found;
    std::function<void(const doc::Node &)> below = [&](const doc::Node &joint) {
        if (std::find(found.begin(), found.end(), joint.id()) == found.end())
            found.push_back(joint.id());
        for (std::size_t c = 0; c < joint.childCount(); ++c)
            if (joint.child(c)->type() == doc::NodeType::Joint4)
                below(*joint.child(c));
    };
    for (doc::NodeId id : selected) {
        const doc::Node *node = scene.node(id);
        if (!node || id == doc::kNoNode)
            continue;
        if (node->type() == doc::NodeType::Shape4)
            shapes.push_back(id);
        else if (node->type() == doc::NodeType::Joint4)
            below(*node);
    }
    if (shapes.size() != 1 || found.empty())
        return refuse(QCoreApplication::translate(
            "fourveo::ui::Rigging",
            "Bind Skin: select the root joint of a skeleton (or some of its joints) and one 4D "
            "shape"));
    shape = shapes.front();
    joints = std::move(found);
    return true;
}

std::vector<doc::NodeId> skinnedShapesOf(const doc::Scene &scene,
                                         const std::vector<doc::NodeId> &selected) {
    std::vector<doc::NodeId> out;
    auto isSelected = [&](doc::NodeId id) {
        return std::find(selected.begin(), selected.end(), id) != selected.end();
    };
    for (const doc::Node *node : scene.nodes()) {
        if (node->type() != doc::NodeType::Shape4 || !node->skin())
            continue;
        const auto &joints = node->skin()->data().joints;
        if (isSelected(node->id()) || std::any_of(joints.begin(), joints.end(), isSelected))
            out.push_back(node->id());
    }
    return out;
}

bool bindSkin(doc::Scene &scene, doc::SelectionModel &selection, const BindSkinOptions &options,
              QWidget *parent, QString *note, QString *error) {
    doc::NodeId shape = doc::kNoNode;
    std::vector<doc::NodeId> joints;
    if (!bindSkinTargets(scene, selection.selected(), shape, joints, error))
        return false;
    std::unique_ptr<QProgressDialog> progress;
    rig::WeightsProgress report;
    if (parent) {
        progress = std::make_unique<QProgressDialog>(
            QCoreApplication::translate("fourveo::ui::Rigging",
                                        "Computing the weights of %1 (bone heat)...")
                .arg(nodeName(scene, shape)),
            QCoreApplication::translate("fourveo::ui::Rigging", "Cancel"), 0, 1000, parent);
        progress->setWindowTitle(QCoreApplication::translate("fourveo::ui::Rigging", "Bind Skin"));
        progress->setWindowModality(Qt::WindowModal);
        progress->setMinimumDuration(400);
        progress->setAutoClose(false);
        progress->setAutoReset(false);
        progress->setValue(0);
        report = [&progress](double fraction) {
            progress->setValue(int(std::clamp(fraction, 0.0, 1.0) * 1000.0));
            QCoreApplication::processEvents();
            return !progress->wasCanceled();
        };
    }
    doc::SkinPtr skin;
    std::string why, heatNote;
    const bool prepared = doc::prepareBindSkin(
        scene, shape, joints, options.method, options.maxInfluences, skin, &heatNote, &why, report);
    progress.reset();
    if (!prepared) {
        if (error)
            *error = fromStd(why);
        return false;
    }
    if (!scene.push(new doc::BindSkinCommand(scene, shape, std::move(skin)), &why)) {
        if (error)
            *error = fromStd(why);
        return false;
    }
    if (note)
        *note = fromStd(heatNote);
    selection.setSelection({shape});
    return true;
}

bool unbindSkin(doc::Scene &scene, const doc::SelectionModel &selection, QString *error) {
    const std::vector<doc::NodeId> shapes = skinnedShapesOf(scene, selection.selected());
    if (shapes.empty()) {
        if (error)
            *error = QCoreApplication::translate(
                "fourveo::ui::Rigging",
                "Unbind Skin: select a skinned 4D shape or a joint that moves one");
        return false;
    }
    return pushEach(
        scene, shapes, QCoreApplication::translate("fourveo::ui::Rigging", "Unbind Skin"),
        [&](doc::NodeId s) { return new doc::UnbindSkinCommand(scene, s); }, error);
}

bool goToBindPose(doc::Scene &scene, const doc::SelectionModel &selection, QString *error) {
    const std::vector<doc::NodeId> shapes = skinnedShapesOf(scene, selection.selected());
    if (shapes.empty()) {
        if (error)
            *error = QCoreApplication::translate(
                "fourveo::ui::Rigging",
                "Go to Bind Pose: select a skinned 4D shape or a joint that moves one");
        return false;
    }
    return pushEach(
        scene, shapes, QCoreApplication::translate("fourveo::ui::Rigging", "Go to Bind Pose"),
        [&](doc::NodeId s) { return new doc::GoToBindPoseCommand(scene, s); }, error);
}

// ---- Bind Skin options --------------------------------------------------------------------

BindSkinOptionsDialog::BindSkinOptionsDialog(const BindSkinOptions &options, QWidget *parent)
    : QDialog(parent)
    , m_method(new QComboBox)
    , m_maxInfluences(new QSpinBox) {
    setWindowTitle(tr("Bind Skin Options"));
    // In the order of doc::SkinMethod.
    m_method->addItems({tr("Linear (classic linear)"), tr("Rotor blend (dual quaternion)")});
    m_method->setCurrentIndex(options.method == doc::SkinMethod::Rotor ? 1 : 0);
    m_method->setToolTip(tr("How the joints' movements blend at a vertex: linear blends the "
                            "matrices (volume may shrink at bends), rotor blend the rotations"));
    m_maxInfluences->setRange(1, 16);
    m_maxInfluences->setValue(std::clamp(options.maxInfluences, 1, 16));
    m_maxInfluences->setToolTip(tr("The most joints a vertex follows"));
    auto *form = new QFormLayout(this);
    form->addRow(tr("Skinning &method:"), m_method);
    form->addRow(tr("Max &influences:"), m_maxInfluences);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Bind Skin"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

BindSkinOptions BindSkinOptionsDialog::options() const {
    BindSkinOptions out;
    out.method = m_method->currentIndex() == 1 ? doc::SkinMethod::Rotor : doc::SkinMethod::Linear;
    out.maxInfluences = m_maxInfluences->value();
    return out;
}

} // namespace fourveo::ui
