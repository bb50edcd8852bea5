#pragma once
// The outliner's item model: the scene's node tree (the invisible root's children at the top
// level), one column with the node's name, a type icon and a check box for its Visibility
// channel. Every edit (rename, visibility, drag and drop) is a command on the scene's undo stack;
// the rows follow Scene::changed one event at a time.
#include <fourveo/document/types.h>

#include <QAbstractItemModel>
#include <QIcon>

#include <functional>

#include <unordered_map>
#include <vector>

namespace fourveo::doc {
class Node;
class Scene;
struct ChangeEvent;
} // namespace fourveo::doc

namespace fourveo::ui {

class OutlinerModel : public QAbstractItemModel {
    Q_OBJECT
public:
    /// Drag and drop payload: the dragged node ids (quint64, tree order) in a QDataStream.
    static constexpr const char *kNodeIdsMimeType = "application/x-fourveo-node-ids";
    enum Role {
        NodeIdRole = Qt::UserRole + 1, ///< the node id as a qulonglong
    };

    explicit OutlinerModel(doc::Scene &scene, QObject *parent = nullptr);
    ~OutlinerModel() override;

    doc::Scene &scene() const { return m_scene; }
    /// The row of a node (column 0); invalid for the root and for ids not in the tree.
    QModelIndex indexOf(doc::NodeId id) const;
    /// kNoNode for an invalid index.
    static doc::NodeId nodeId(const QModelIndex &index);

    /// Shows or hides nodes at the scene's current frame, one undo step: a static Visibility
    /// value where the channel is not animated, a key at the current frame where it is. Nodes
    /// already in that state are left alone; returns false (and emits editRefused) when the
    /// document refuses.
    bool setNodesVisible(const std::vector<doc::NodeId> &ids, bool visible);
    /// The node's own Visibility at the current frame (not its parents').
    bool isNodeVisible(doc::NodeId id) const;

    /// The icon of a node's row: the studio gives each shape its Create menu icon. Without one
    /// (or when it returns a null icon) a row shows its type's standard icon.
    using IconProvider = std::function<QIcon(const doc::Node &node)>;
    void setIconProvider(IconProvider provider);

    QModelIndex index(int row, int column, const QModelIndex &parent = {}) const override;
    QModelIndex parent(const QModelIndex &child) const override;
    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    /// EditRole: renames (RenameNodeCommand; a blank name is refused). CheckStateRole: shows or
    /// hides (setNodesVisible).
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    QStringList mimeTypes() const override;
    QMimeData *mimeData(const QModelIndexList &indexes) const override;
    Qt::DropActions supportedDragActions() const override;
    Qt::DropActions supportedDropActions() const override;
    /// Onto a node (row −1): under it, last. Between rows: under `parent` at `row`. Onto empty
    /// space (invalid parent, row −1): the top level, last. Always keep-world; refused moves
    /// (cycles, 3D objects under 4D nodes and the reverse) are not offered.
    bool canDropMimeData(const QMimeData *data, Qt::DropAction action, int row, int column,
                         const QModelIndex &parent) const override;
    /// One undo step; false when refused or when nothing would move.
    bool dropMimeData(const QMimeData *data, Qt::DropAction action, int row, int column,
                      const QModelIndex &parent) override;

signals:
    /// An edit the document refused, with its reason (for the status bar).
    void editRefused(const QString &message);

private:
    struct Item {
        doc::NodeId parent = doc::kNoNode;
        std::vector<doc::NodeId> children;
    };
    struct DropPlan;

    void onSceneChanged(const doc::ChangeEvent &event);
    void onCurrentFrameChanged();
    void rebuild();
    void addSubtree(doc::NodeId id, doc::NodeId parent);
    void removeSubtree(doc::NodeId id);
    int rowOf(doc::NodeId id) const;
    void subtreeDataChanged(doc::NodeId id, const QList<int> &roles);
    bool planDrop(const QMimeData *data, Qt::DropAction action, int row, const QModelIndex &parent,
                  DropPlan &plan, QString *error) const;
    bool isEffectivelyHidden(doc::NodeId id) const;
    std::vector<doc::NodeId> decodeIds(const QMimeData *data) const;

    doc::Scene &m_scene;
    IconProvider m_iconProvider;
    /// The tree as the views last saw it, the root (kNoNode) included. Events arrive after the
    /// scene has changed, so the rows to remove or move are found here, not in the scene.
    std::unordered_map<doc::NodeId, Item> m_items;
    doc::NodeId m_activeCamera = doc::kNoNode;
};

} // namespace fourveo::ui
