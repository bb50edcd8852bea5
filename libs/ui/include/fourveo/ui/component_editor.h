#pragma once
// Windows > Component Editor (Maya's, its Smooth Skins tab): a table of the selected vertices'
// skin weights, a row per vertex ("box.vtx[12]"), a column per joint of the skin (by name), each
// cell the weight (blank where the joint does not move the vertex). Typing a weight in a cell
// sets it and rescales the vertex's other weights so the row sums to 1, as Maya does, as one
// undo step (doc::setSkinWeight, a SetSkinWeightsCommand). The table follows the vertex
// selection, the skin (edits, undo and redo), renames and resets; the weights do not depend on
// the frame.
#include <fourveo/document/types.h>

#include <QWidget>

#include <cstdint>
#include <vector>

class QLabel;
class QTableWidget;
class QTableWidgetItem;

namespace fourveo::doc {
class Scene;
class SelectionModel;
struct ChangeEvent;
} // namespace fourveo::doc

namespace fourveo::ui {

class ComponentEditor : public QWidget {
    Q_OBJECT
public:
    ComponentEditor(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent = nullptr);

    /// A cell's weight as a number; its display text is "0.250", or blank for 0 (a
    /// QTableWidgetItem keeps the edit and display roles as one value). Setting it edits.
    static constexpr int kWeightRole = Qt::UserRole;

    QTableWidget *table() const { return m_table; }
    /// The line above the table: what it shows, or what to select.
    QLabel *caption() const { return m_caption; }
    /// The shape whose vertices the rows are (kNoNode: none shown) and the rows' vertices.
    doc::NodeId shape() const { return m_shape; }
    const std::vector<std::uint32_t> &vertices() const { return m_vertices; }
    /// Brings the table up to date now (normally on the next turn of the event loop).
    void refresh();

signals:
    /// Why an edit was refused, for the status bar.
    void editRefused(const QString &message);

private:
    void scheduleRefresh();
    void onSceneChanged(const doc::ChangeEvent &event);
    void onItemChanged(QTableWidgetItem *item);

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    QLabel *m_caption = nullptr;
    QTableWidget *m_table = nullptr;
    doc::NodeId m_shape = doc::kNoNode;
    std::vector<std::uint32_t> m_vertices;
    bool m_filling = false;
    bool m_pending = false;
};

} // namespace fourveo::ui
