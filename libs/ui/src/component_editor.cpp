#include <fourveo/ui/component_editor.h>

#include <fourveo/document/change_event.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/document/skin_weight_edits.h>

#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLabel>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace fourveo::ui {

namespace {

/// Maya shows three decimals; the editor takes four (a finer weight is a script's job).
constexpr int kShownDecimals = 3;
constexpr int kEditDecimals = 4;
constexpr int kWeightRole = ComponentEditor::kWeightRole;

/// A weight cell's editor: a spin box from 0 to 1 in steps of 0.05.
class WeightDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    QWidget *createEditor(QWidget *parent, const QStyleOptionViewItem &,
                          const QModelIndex &) const override {
        auto *box = new QDoubleSpinBox(parent);
        box->setObjectName(QStringLiteral("weightEditor"));
        box->setRange(0.0, 1.0);
        box->setDecimals(kEditDecimals);
        box->setSingleStep(0.05);
        box->setFrame(false);
        return box;
    }
    void setEditorData(QWidget *editor, const QModelIndex &index) const override {
        static_cast<QDoubleSpinBox *>(editor)->setValue(index.data(kWeightRole).toDouble());
    }
    void setModelData(QWidget *editor, QAbstractItemModel *model,
                      const QModelIndex &index) const override {
        auto *box = static_cast<QDoubleSpinBox *>(editor);
        box->interpretText();
        model->setData(index, box->value(), kWeightRole);
    }
};

} // namespace

ComponentEditor::ComponentEditor(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent)
    : QWidget(parent)
    , m_scene(scene)
    , m_selection(selection)
    , m_caption(new QLabel(this))
    , m_table(new QTableWidget(this)) {
    m_caption->setObjectName(QStringLiteral("caption"));
    m_caption->setWordWrap(true);
    m_table->setObjectName(QStringLiteral("weights"));
    m_table->setItemDelegate(new WeightDelegate(m_table));
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                             QAbstractItemView::AnyKeyPressed);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_caption);
    layout->addWidget(m_table, 1);

    connect(&scene, &doc::Scene::changed, this, &ComponentEditor::onSceneChanged);
    connect(&selection, &doc::SelectionModel::vertexSelectionChanged, this,
            &ComponentEditor::scheduleRefresh);
    connect(&selection, &doc::SelectionModel::selectionChanged, this,
            &ComponentEditor::scheduleRefresh);
    connect(m_table, &QTableWidget::itemChanged, this, &ComponentEditor::onItemChanged);
    refresh();
}

void ComponentEditor::scheduleRefresh() {
    if (m_pending)
        return;
    m_pending = true;
    QTimer::singleShot(0, this, [this] {
        if (m_pending)
            refresh();
    });
}

void ComponentEditor::onSceneChanged(const doc::ChangeEvent &event) {
    using Kind = doc::ChangeEvent::Kind;
    // The rows' shape: its skin, its name and its mesh; a joint's name heads a column.
    if (event.kind == Kind::SceneReset || event.kind == Kind::NodeRemoved ||
        event.kind == Kind::NodeRenamed ||
        ((event.kind == Kind::SkinChanged || event.kind == Kind::ShapeChanged) &&
         event.node == m_shape))
        scheduleRefresh();
}

void ComponentEditor::refresh() {
    m_pending = false;
    m_filling = true;
    const doc::Node *node = m_selection.vertexShape() == doc::kNoNode
                                ? nullptr
                                : m_scene.node(m_selection.vertexShape());
    m_table->clear();
    if (!node || !node->skin()) {
        m_shape = doc::kNoNode;
        m_vertices.clear();
        m_table->setRowCount(0);
        m_table->setColumnCount(0);
        m_caption->setText(node ? tr("%1 has no skin: bind it to joints first (Skin > Bind Skin)")
                                      .arg(QString::fromStdString(node->name()))
                                : tr("Select vertices of a skinned 4D shape (F9 in a viewport, "
                                     "then click or drag on its cross-section)"));
        m_filling = false;
        return;
    }
    m_shape = node->id();
    m_vertices = m_selection.selectedVertices();
    const doc::SkinData &data = node->skin()->data();
    const QString name = QString::fromStdString(node->name());
    m_caption->setText(tr("%1: %n selected vertices; a weight typed in rescales the vertex's "
                          "other weights so they sum to 1",
                          nullptr, int(m_vertices.size()))
                           .arg(name));
    m_table->setColumnCount(int(data.joints.size()));
    QStringList joints;
    for (doc::NodeId id : data.joints) {
        const doc::Node *joint = m_scene.node(id);
        joints << (joint ? QString::fromStdString(joint->name()) : QString::number(id));
    }
    m_table->setHorizontalHeaderLabels(joints);
    m_table->setRowCount(int(m_vertices.size()));
    QStringList rows;
    for (int r = 0; r < int(m_vertices.size()); ++r) {
        const std::uint32_t v = m_vertices[std::size_t(r)];
        rows << QStringLiteral("%1.vtx[%2]").arg(name).arg(v);
        std::vector<double> weights(data.joints.size(), 0.0);
        if (v < data.weights.vertexCount())
            for (const rig::Influence &inf : data.weights.influences(v))
                if (inf.joint < weights.size())
                    weights[inf.joint] = inf.weight;
        for (int c = 0; c < int(weights.size()); ++c) {
            auto *item = new QTableWidgetItem;
            item->setData(kWeightRole, weights[std::size_t(c)]);
            // Blank where the joint does not move the vertex, as Maya leaves zeros dim.
            item->setData(Qt::DisplayRole,
                          weights[std::size_t(c)] > 0.0
                              ? QString::number(weights[std::size_t(c)], 'f', kShownDecimals)
                              : QString());
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            item->setToolTip(tr("%1 of %2: %3")
                                 .arg(rows.back(), joints[c])
                                 .arg(weights[std::size_t(c)], 0, 'g', 12));
            m_table->setItem(r, c, item);
        }
    }
    m_table->setVerticalHeaderLabels(rows);
    m_filling = false;
}

void ComponentEditor::onItemChanged(QTableWidgetItem *item) {
    if (m_filling || m_shape == doc::kNoNode)
        return;
    const int row = item->row(), column = item->column();
    if (row < 0 || row >= int(m_vertices.size()))
        return;
    bool ok = false;
    const double weight = item->data(kWeightRole).toDouble(&ok);
    std::string why;
    if (!ok || !doc::setSkinWeight(m_scene, m_shape, m_vertices[std::size_t(row)],
                                   std::size_t(column), weight, &why))
        emit editRefused(ok ? QString::fromStdString(why) : tr("Component Editor: not a number"));
    // The skin's change (or the refusal) redraws the row; refresh now so the cell never shows
    // what was typed instead of what the skin holds.
    scheduleRefresh();
}

} // namespace fourveo::ui
