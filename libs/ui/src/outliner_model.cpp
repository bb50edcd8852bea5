#include <fourveo/ui/outliner_model.h>

#include <fourveo/document/actions.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/change_event.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/skin.h>
#include <fourveo/document/value_commands.h>

#include <QApplication>
#include <QDataStream>
#include <QFont>
#include <QIODevice>
#include <QMimeData>
#include <QPalette>
#include <QStyle>
#include <QUndoStack>

#include <algorithm>
#include <memory>

namespace fourveo::ui {

using doc::ChangeEvent;
using doc::Channel;
using doc::kNoNode;
using doc::NodeId;

// Node ids travel in QModelIndex::internalId().
static_assert(sizeof(quintptr) >= sizeof(NodeId), "node ids must fit an index's internal id");

namespace {

const QList<int> kVisibilityRoles = {Qt::CheckStateRole, Qt::ForegroundRole};

QString typeLabel(doc::NodeType type) {
    switch (type) {
    case doc::NodeType::Group:
        return QCoreApplication::translate("fourveo::ui::OutlinerModel", "Group");
    case doc::NodeType::Shape4:
        return QCoreApplication::translate("fourveo::ui::OutlinerModel", "4D Shape");
    case doc::NodeType::Object3:
        return QCoreApplication::translate("fourveo::ui::OutlinerModel", "3D Object");
    case doc::NodeType::Camera4:
        return QCoreApplication::translate("fourveo::ui::OutlinerModel", "4D Camera");
    case doc::NodeType::Joint4:
        return QCoreApplication::translate("fourveo::ui::OutlinerModel", "Joint");
    case doc::NodeType::IkHandle4:
        return QCoreApplication::translate("fourveo::ui::OutlinerModel", "IK Handle");
    }
    return {};
}

QIcon typeIcon(doc::NodeType type) {
    // Standard icons need a QApplication's style; a GUI-only process gets none.
    if (!qobject_cast<QApplication *>(QCoreApplication::instance()))
        return {};
    QStyle::StandardPixmap pixmap = QStyle::SP_FileIcon;
    switch (type) {
    case doc::NodeType::Group:
        pixmap = QStyle::SP_DirIcon;
        break;
    case doc::NodeType::Shape4:
        pixmap = QStyle::SP_FileIcon;
        break;
    case doc::NodeType::Object3:
        pixmap = QStyle::SP_DriveCDIcon;
        break;
    case doc::NodeType::Camera4:
        pixmap = QStyle::SP_ComputerIcon;
        break;
    case doc::NodeType::Joint4:
        pixmap = QStyle::SP_ArrowRight;
        break;
    case doc::NodeType::IkHandle4:
        pixmap = QStyle::SP_FileIcon;
        break;
    }
    return QApplication::style()->standardIcon(pixmap);
}

} // namespace

/// What a drop does: the ids (top-most, tree order) go under `parent`. When some of them sit
/// before the drop row under that same parent, ReparentNodesCommand's index (counted after
/// each node is taken out) cannot place them in one pass, so they are first appended and then
/// moved to `index` in a second command of the same undo step.
struct OutlinerModel::DropPlan {
    std::vector<NodeId> ids;
    NodeId parent = kNoNode;
    int index = -1;
    bool appendFirst = false;
};

OutlinerModel::OutlinerModel(doc::Scene &scene, QObject *parent)
    : QAbstractItemModel(parent)
    , m_scene(scene) {
    rebuild();
    connect(&scene, &doc::Scene::changed, this, &OutlinerModel::onSceneChanged);
    connect(&scene, &doc::Scene::currentFrameChanged, this, &OutlinerModel::onCurrentFrameChanged);
}

OutlinerModel::~OutlinerModel() = default;

NodeId OutlinerModel::nodeId(const QModelIndex &index) {
    return index.isValid() ? NodeId(index.internalId()) : kNoNode;
}

int OutlinerModel::rowOf(NodeId id) const {
    const auto it = m_items.find(id);
    if (it == m_items.end() || id == kNoNode)
        return -1;
    const auto &siblings = m_items.at(it->second.parent).children;
    const auto pos = std::find(siblings.begin(), siblings.end(), id);
    return pos == siblings.end() ? -1 : int(pos - siblings.begin());
}

QModelIndex OutlinerModel::indexOf(NodeId id) const {
    const int row = rowOf(id);
    return row < 0 ? QModelIndex() : createIndex(row, 0, quintptr(id));
}

void OutlinerModel::addSubtree(NodeId id, NodeId parent) {
    const doc::Node *node = m_scene.node(id);
    Item item;
    item.parent = parent;
    for (std::size_t i = 0; node && i < node->childCount(); ++i)
        item.children.push_back(node->child(i)->id());
    const std::vector<NodeId> children = item.children;
    m_items[id] = std::move(item);
    for (NodeId child : children)
        addSubtree(child, id);
}

void OutlinerModel::removeSubtree(NodeId id) {
    const auto it = m_items.find(id);
    if (it == m_items.end())
        return;
    const std::vector<NodeId> children = std::move(it->second.children);
    m_items.erase(it);
    for (NodeId child : children)
        removeSubtree(child);
}

void OutlinerModel::rebuild() {
    m_items.clear();
    addSubtree(kNoNode, kNoNode);
    m_activeCamera = m_scene.activeCamera();
}

void OutlinerModel::subtreeDataChanged(NodeId id, const QList<int> &roles) {
    const QModelIndex index = indexOf(id);
    if (index.isValid())
        emit dataChanged(index, index, roles);
    const auto it = m_items.find(id);
    if (it == m_items.end() || it->second.children.empty())
        return;
    const std::vector<NodeId> &children = it->second.children;
    emit dataChanged(indexOf(children.front()), indexOf(children.back()), roles);
    for (NodeId child : children)
        if (!m_items.at(child).children.empty())
            subtreeDataChanged(child, roles);
}

void OutlinerModel::onSceneChanged(const ChangeEvent &event) {
    switch (event.kind) {
    case ChangeEvent::Kind::NodeAdded: {
        // Sent for the node, then for each descendant: the first one brings the whole subtree.
        const doc::Node *node = m_scene.node(event.node);
        if (!node || m_items.count(event.node))
            return;
        const auto parent = m_items.find(node->parentId());
        if (parent == m_items.end()) {
            beginResetModel();
            rebuild();
            endResetModel();
            return;
        }
        const int row = std::min(node->indexInParent(), int(parent->second.children.size()));
        beginInsertRows(indexOf(node->parentId()), row, row);
        auto &children = parent->second.children;
        children.insert(children.begin() + row, event.node);
        addSubtree(event.node, node->parentId());
        endInsertRows();
        return;
    }
    case ChangeEvent::Kind::NodeRemoved: {
        // The node is already gone from the scene; its row is found in the mirror.
        const int row = rowOf(event.node);
        if (row < 0)
            return; // a descendant of a node removed just before
        const NodeId parent = m_items.at(event.node).parent;
        beginRemoveRows(indexOf(parent), row, row);
        auto &children = m_items.at(parent).children;
        children.erase(children.begin() + row);
        removeSubtree(event.node);
        endRemoveRows();
        return;
    }
    case ChangeEvent::Kind::NodeReparented: {
        const doc::Node *node = m_scene.node(event.node);
        const int oldRow = rowOf(event.node);
        if (!node || oldRow < 0)
            return;
        const NodeId oldParent = m_items.at(event.node).parent;
        const NodeId newParent = node->parentId();
        const int newRow = node->indexInParent();
        if (!m_items.count(newParent)) {
            beginResetModel();
            rebuild();
            endResetModel();
            return;
        }
        if (oldParent == newParent && oldRow == newRow)
            return;
        // beginMoveRows wants the destination row before the move.
        const int destination = oldParent == newParent && newRow > oldRow ? newRow + 1 : newRow;
        if (!beginMoveRows(indexOf(oldParent), oldRow, oldRow, indexOf(newParent), destination)) {
            beginResetModel();
            rebuild();
            endResetModel();
            return;
        }
        auto &from = m_items.at(oldParent).children;
        from.erase(from.begin() + oldRow);
        auto &to = m_items.at(newParent).children;
        to.insert(to.begin() + std::min(newRow, int(to.size())), event.node);
        m_items.at(event.node).parent = newParent;
        endMoveRows();
        return;
    }
    case ChangeEvent::Kind::NodeRenamed: {
        const QModelIndex index = indexOf(event.node);
        if (index.isValid())
            emit dataChanged(index, index, {Qt::DisplayRole, Qt::EditRole});
        return;
    }
    case ChangeEvent::Kind::AttributeChanged:
    case ChangeEvent::Kind::CurveChanged:
        // A hidden parent hides its children: they are drawn dimmed, so they change too.
        if (event.channel == Channel::Visibility)
            subtreeDataChanged(event.node, kVisibilityRoles);
        return;
    case ChangeEvent::Kind::ActiveCameraChanged: {
        const NodeId old = std::exchange(m_activeCamera, m_scene.activeCamera());
        for (NodeId id : {old, m_activeCamera}) {
            const QModelIndex index = indexOf(id);
            if (index.isValid())
                emit dataChanged(index, index, {Qt::FontRole});
        }
        return;
    }
    case ChangeEvent::Kind::SceneReset:
        beginResetModel();
        rebuild();
        endResetModel();
        return;
    case ChangeEvent::Kind::RotationChanged:
    case ChangeEvent::Kind::ShapeChanged:
    case ChangeEvent::Kind::TimeSettingsChanged:
    case ChangeEvent::Kind::JointChanged:
        return;
    case ChangeEvent::Kind::SkinChanged: {
        const QModelIndex index = indexOf(event.node);
        if (index.isValid())
            emit dataChanged(index, index, {Qt::DisplayRole, Qt::ToolTipRole});
        return;
    }
    }
}

void OutlinerModel::onCurrentFrameChanged() {
    // Only an animated Visibility changes with the frame.
    for (const doc::Node *node : m_scene.nodes())
        if (node->curve(Channel::Visibility))
            subtreeDataChanged(node->id(), kVisibilityRoles);
}

void OutlinerModel::setIconProvider(IconProvider provider) {
    m_iconProvider = std::move(provider);
    beginResetModel(); // every row's icon may differ now
    endResetModel();
}

bool OutlinerModel::isNodeVisible(NodeId id) const {
    return doc::isNodeVisible(m_scene, id);
}

bool OutlinerModel::isEffectivelyHidden(NodeId id) const {
    for (const doc::Node *node = m_scene.node(id); node && node->id() != kNoNode;
         node = node->parent())
        if (!isNodeVisible(node->id()))
            return true;
    return false;
}

bool OutlinerModel::setNodesVisible(const std::vector<NodeId> &ids, bool visible) {
    std::string error;
    const bool ok = doc::setNodesVisible(m_scene, ids, visible, &error);
    if (!ok)
        emit editRefused(tr("Cannot change the visibility: %1").arg(QString::fromStdString(error)));
    return ok;
}

QModelIndex OutlinerModel::index(int row, int column, const QModelIndex &parent) const {
    if (column != 0 || row < 0)
        return {};
    const auto it = m_items.find(nodeId(parent));
    if (it == m_items.end() || row >= int(it->second.children.size()))
        return {};
    return createIndex(row, column, quintptr(it->second.children[std::size_t(row)]));
}

QModelIndex OutlinerModel::parent(const QModelIndex &child) const {
    const auto it = m_items.find(nodeId(child));
    if (!child.isValid() || it == m_items.end())
        return {};
    return indexOf(it->second.parent);
}

int OutlinerModel::rowCount(const QModelIndex &parent) const {
    if (parent.column() > 0)
        return 0;
    const auto it = m_items.find(nodeId(parent));
    return it == m_items.end() ? 0 : int(it->second.children.size());
}

int OutlinerModel::columnCount(const QModelIndex &) const {
    return 1;
}

QVariant OutlinerModel::data(const QModelIndex &index, int role) const {
    const NodeId id = nodeId(index);
    // Between a scene change and its event a row may name a node that just left.
    const doc::Node *node = id == kNoNode ? nullptr : m_scene.node(id);
    if (!node)
        return {};
    switch (role) {
    case Qt::DisplayRole:
        // A skinned shape says so after its name, as Maya's outliner lists the skinCluster
        // beside the geometry it deforms; renaming edits the name alone (EditRole).
        if (node->skin())
            return QCoreApplication::translate("fourveo::ui::OutlinerModel", "%1 [skin]")
                .arg(QString::fromStdString(node->name()));
        return QString::fromStdString(node->name());
    case Qt::EditRole:
        return QString::fromStdString(node->name());
    case Qt::DecorationRole:
        if (m_iconProvider)
            if (const QIcon icon = m_iconProvider(*node); !icon.isNull())
                return icon;
        return typeIcon(node->type());
    case Qt::ToolTipRole:
        if (node->skin()) {
            const int count = int(node->skin()->data().joints.size());
            const QString method =
                node->skin()->data().method == doc::SkinMethod::Rotor
                    ? QCoreApplication::translate("fourveo::ui::OutlinerModel", "rotor blend")
                    : QCoreApplication::translate("fourveo::ui::OutlinerModel", "linear");
            return count == 1 ? QCoreApplication::translate("fourveo::ui::OutlinerModel",
                                                            "4D Shape, skinned to 1 joint (%1)")
                                    .arg(method)
                              : QCoreApplication::translate("fourveo::ui::OutlinerModel",
                                                            "4D Shape, skinned to %1 joints (%2)")
                                    .arg(count)
                                    .arg(method);
        }
        return typeLabel(node->type());
    case Qt::CheckStateRole:
        if (!node->hasChannel(Channel::Visibility))
            return {};
        return isNodeVisible(id) ? Qt::Checked : Qt::Unchecked;
    case Qt::ForegroundRole:
        // Hidden nodes, and nodes under a hidden parent, are dimmed as in Maya.
        if (isEffectivelyHidden(id))
            return QPalette().brush(QPalette::Disabled, QPalette::Text);
        return {};
    case Qt::FontRole:
        if (id == m_activeCamera) {
            QFont font;
            font.setBold(true);
            return font;
        }
        return {};
    case NodeIdRole:
        return qulonglong(id);
    default:
        return {};
    }
}

bool OutlinerModel::setData(const QModelIndex &index, const QVariant &value, int role) {
    const NodeId id = nodeId(index);
    if (id == kNoNode || !m_scene.node(id))
        return false;
    if (role == Qt::EditRole) {
        const QString name = value.toString().trimmed();
        if (name.isEmpty()) {
            emit editRefused(tr("A node needs a name."));
            return false;
        }
        std::string error;
        if (!m_scene.push(new doc::RenameNodeCommand(m_scene, id, name.toStdString()), &error)) {
            emit editRefused(tr("Cannot rename: %1").arg(QString::fromStdString(error)));
            return false;
        }
        return true;
    }
    if (role == Qt::CheckStateRole) {
        if (!m_scene.node(id)->hasChannel(Channel::Visibility))
            return false;
        return setNodesVisible({id}, value.toInt() == Qt::Checked);
    }
    return false;
}

Qt::ItemFlags OutlinerModel::flags(const QModelIndex &index) const {
    const doc::Node *node = index.isValid() ? m_scene.node(nodeId(index)) : nullptr;
    if (!node)
        return Qt::ItemIsDropEnabled; // empty space: the top level
    Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable |
                          Qt::ItemIsDragEnabled | Qt::ItemIsDropEnabled;
    if (node->hasChannel(Channel::Visibility))
        flags |= Qt::ItemIsUserCheckable;
    return flags;
}

QVariant OutlinerModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (section == 0 && orientation == Qt::Horizontal && role == Qt::DisplayRole)
        return tr("Name");
    return {};
}

QStringList OutlinerModel::mimeTypes() const {
    return {QString::fromLatin1(kNodeIdsMimeType)};
}

QMimeData *OutlinerModel::mimeData(const QModelIndexList &indexes) const {
    std::vector<NodeId> ids;
    for (const QModelIndex &index : indexes) {
        const NodeId id = nodeId(index);
        if (id != kNoNode && m_items.count(id) &&
            std::find(ids.begin(), ids.end(), id) == ids.end())
            ids.push_back(id);
    }
    if (ids.empty())
        return nullptr;
    // Tree order, whatever order the view selected them in: the moved nodes keep their order.
    auto path = [this](NodeId id) {
        std::vector<int> rows;
        for (NodeId at = id; at != kNoNode; at = m_items.at(at).parent)
            rows.insert(rows.begin(), rowOf(at));
        return rows;
    };
    std::sort(ids.begin(), ids.end(), [&](NodeId a, NodeId b) { return path(a) < path(b); });
    QByteArray bytes;
    QDataStream stream(&bytes, QIODevice::WriteOnly);
    stream << quint32(ids.size());
    for (NodeId id : ids)
        stream << quint64(id);
    auto *mime = new QMimeData;
    mime->setData(QString::fromLatin1(kNodeIdsMimeType), bytes);
    return mime;
}

std::vector<NodeId> OutlinerModel::decodeIds(const QMimeData *data) const {
    std::vector<NodeId> ids;
    if (!data || !data->hasFormat(QString::fromLatin1(kNodeIdsMimeType)))
        return ids;
    QDataStream stream(data->data(QString::fromLatin1(kNodeIdsMimeType)));
    quint32 count = 0;
    stream >> count;
    for (quint32 i = 0; i < count && stream.status() == QDataStream::Ok; ++i) {
        quint64 id = 0;
        stream >> id;
        if (stream.status() == QDataStream::Ok)
            ids.push_back(NodeId(id));
    }
    return ids;
}

Qt::DropActions OutlinerModel::supportedDragActions() const {
    return Qt::MoveAction;
}

Qt::DropActions OutlinerModel::supportedDropActions() const {
    return Qt::MoveAction;
}

bool OutlinerModel::planDrop(const QMimeData *data, Qt::DropAction action, int row,
                             const QModelIndex &parent, DropPlan &plan, QString *error) const {
    if (action != Qt::MoveAction)
        return false;
    const std::vector<NodeId> dropped = decodeIds(data);
    const NodeId target = nodeId(parent);
    if (dropped.empty() || !m_items.count(target))
        return false;
    // Nodes from another scene or gone since the drag started: the drop is not ours.
    for (NodeId id : dropped)
        if (id == kNoNode || !m_scene.node(id) || !m_items.count(id))
            return false;
    plan = DropPlan{};
    plan.parent = target;
    // A node whose ancestor moves too travels with it.
    for (NodeId id : dropped) {
        bool nested = false;
        for (NodeId at = m_items.at(id).parent; at != kNoNode && !nested;
             at = m_items.at(at).parent)
            nested = std::find(dropped.begin(), dropped.end(), at) != dropped.end();
        if (!nested)
            plan.ids.push_back(id);
    }
    const std::vector<NodeId> &children = m_items.at(target).children;
    if (row >= 0 && row < int(children.size())) {
        int movingBefore = 0;
        for (NodeId id : plan.ids)
            if (m_items.at(id).parent == target && rowOf(id) < row)
                ++movingBefore;
        plan.index = row - movingBefore;
        plan.appendFirst = movingBefore > 0;
        // Nothing moves when the nodes already sit there in this order.
        std::vector<NodeId> after;
        for (NodeId child : children)
            if (std::find(plan.ids.begin(), plan.ids.end(), child) == plan.ids.end())
                after.push_back(child);
        after.insert(after.begin() + plan.index, plan.ids.begin(), plan.ids.end());
        if (after == children)
            return false;
    }
    // The command checks cycles, 3D under 4D and keep-world; its first step is what may fail.
    const doc::ReparentNodesCommand check(m_scene, plan.ids, target, true,
                                          plan.appendFirst ? -1 : plan.index);
    if (!check.isValid()) {
        if (error)
            *error = QString::fromStdString(check.error());
        return false;
    }
    return plan.appendFirst || !check.isObsolete();
}

bool OutlinerModel::canDropMimeData(const QMimeData *data, Qt::DropAction action, int row, int,
                                    const QModelIndex &parent) const {
    DropPlan plan;
    return planDrop(data, action, row, parent, plan, nullptr);
}

bool OutlinerModel::dropMimeData(const QMimeData *data, Qt::DropAction action, int row, int,
                                 const QModelIndex &parent) {
    DropPlan plan;
    QString why;
    if (!planDrop(data, action, row, parent, plan, &why)) {
        if (!why.isEmpty())
            emit editRefused(tr("Cannot move: %1").arg(why));
        return false;
    }
    std::string error;
    bool ok = true;
    if (plan.appendFirst) {
        QUndoStack *stack = m_scene.undoStack();
        stack->beginMacro(tr("Parent"));
        ok = m_scene.push(new doc::ReparentNodesCommand(m_scene, plan.ids, plan.parent, true),
                          &error) &&
             m_scene.push(
                 new doc::ReparentNodesCommand(m_scene, plan.ids, plan.parent, true, plan.index),
                 &error);
        stack->endMacro();
    } else {
        ok = m_scene.push(
            new doc::ReparentNodesCommand(m_scene, plan.ids, plan.parent, true, plan.index),
            &error);
    }
    if (!ok)
        emit editRefused(tr("Cannot move: %1").arg(QString::fromStdString(error)));
    return ok;
}

} // namespace fourveo::ui
