#include <fourveo/ui/graph_editor.h>

#include "graph_editor_canvas.h"
#include "key_text.h"
#include "timeline_number_field.h"

#include <fourveo/ui/channel_style.h>

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/change_event.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>

#include <fourveo/anim/curve.h>

#include <QAction>
#include <QBoxLayout>
#include <QFormLayout>
#include <QListWidget>
#include <QMenu>
#include <QScrollBar>
#include <QSplitter>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>

#include <algorithm>

namespace fourveo::ui {

namespace {

constexpr int kNodeRole = Qt::UserRole;
constexpr int kChannelRole = Qt::UserRole + 1;
constexpr double kFrameMargin = 30.0; // pixels around framed keys
constexpr double kFieldLimit = 1e9;   // the key fields' range; its minimum shows as blank

bool contains(const std::vector<doc::ChannelRef> &refs, const doc::ChannelRef &ref) {
    return std::find(refs.begin(), refs.end(), ref) != refs.end();
}

doc::ChannelRef refOf(const QListWidgetItem *item) {
    return {item->data(kNodeRole).toULongLong(), doc::channelAt(item->data(kChannelRole).toInt())};
}

} // namespace

GraphEditor::GraphEditor(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent)
    : QWidget(parent)
    , m_scene(scene)
    , m_selection(selection)
    , m_channelList(new QListWidget(this))
    , m_canvas(new GraphCanvas(*this)) {
    setObjectName(QStringLiteral("graphEditor"));
    m_channelList->setObjectName(QStringLiteral("graphChannels"));
    m_channelList->setToolTip(tr("Animated channels of the selection: select some to show only "
                                 "those, uncheck one to hide its curve"));
    // Maya's isolate: the curves picked in the list are the ones the graph shows.
    m_channelList->setSelectionMode(QAbstractItemView::ExtendedSelection);
    buildActions();

    auto *toolBar = new QToolBar(this);
    toolBar->setIconSize(QSize(16, 16));
    toolBar->addAction(m_frameAll);
    toolBar->addAction(m_frameSelected);
    toolBar->addAction(m_normalise);
    toolBar->addSeparator();
    // Drop-down buttons keep the bar narrow enough for a dock.
    auto *tangents = new QMenu(tr("Tangents"), this);
    for (int t = 0; t <= int(anim::TangentType::Fixed); ++t)
        tangents->addAction(m_tangentActions.at(anim::TangentType(t)));
    tangents->addSeparator();
    tangents->addAction(m_breakTangents);
    tangents->addAction(m_unifyTangents);
    auto *tangentButton = new QToolButton(toolBar);
    tangentButton->setText(tangents->title());
    tangentButton->setToolTip(tr("The tangent type of the selected keys"));
    tangentButton->setMenu(tangents);
    tangentButton->setPopupMode(QToolButton::InstantPopup);
    toolBar->addWidget(tangentButton);
    for (const bool pre : {true, false}) {
        auto *menu = new QMenu(pre ? tr("Pre Infinity") : tr("Post Infinity"), this);
        for (int t = 0; t <= int(anim::InfinityType::Oscillate); ++t)
            menu->addAction((pre ? m_preActions : m_postActions).at(anim::InfinityType(t)));
        auto *button = new QToolButton(toolBar);
        button->setText(menu->title());
        button->setToolTip(pre ? tr("What the selected keys' curves do before their first key")
                               : tr("What the selected keys' curves do after their last key"));
        button->setMenu(menu);
        button->setPopupMode(QToolButton::InstantPopup);
        toolBar->addWidget(button);
    }
    toolBar->addAction(m_weighted);
    toolBar->addSeparator();
    toolBar->addAction(m_snap);

    // Maya's stats fields: the frame and value the selected keys share, typed in exactly.
    m_frameField = new TimelineNumberField(-kFieldLimit, kFieldLimit, 3, this);
    m_frameField->setObjectName(QStringLiteral("graphKeyFrame"));
    m_frameField->setToolTip(tr("The frame of the selected keys (when they share one)"));
    m_valueField = new TimelineNumberField(-kFieldLimit, kFieldLimit, 6, this);
    m_valueField->setObjectName(QStringLiteral("graphKeyValue"));
    m_valueField->setToolTip(tr("The value of the selected keys (when they share one)"));
    for (TimelineNumberField *field : {m_frameField, m_valueField})
        field->setSpecialValueText(QStringLiteral(" ")); // blank at the minimum: no shared number
    connect(m_frameField, &QAbstractSpinBox::editingFinished, this, [this] { commitField(true); });
    connect(m_valueField, &QAbstractSpinBox::editingFinished, this, [this] { commitField(false); });
    auto *left = new QWidget(this);
    auto *fields = new QFormLayout;
    fields->setContentsMargins(4, 4, 4, 4);
    fields->addRow(tr("Frame"), m_frameField);
    fields->addRow(tr("Value"), m_valueField);
    auto *leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->setSpacing(0);
    leftLayout->addLayout(fields);
    leftLayout->addWidget(m_channelList, 1);

    m_splitter = new QSplitter(Qt::Horizontal, this);
    m_splitter->addWidget(left);
    m_splitter->addWidget(m_canvas);
    m_splitter->setStretchFactor(0, 0);
    m_splitter->setStretchFactor(1, 1);
    m_splitter->setSizes({160, 600});
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(toolBar);
    layout->addWidget(m_splitter, 1);

    connect(&m_scene, &doc::Scene::changed, this, &GraphEditor::onSceneChanged);
    connect(&m_scene, &doc::Scene::currentFrameChanged, m_canvas,
            static_cast<void (QWidget::*)()>(&QWidget::update));
    connect(&m_selection, &doc::SelectionModel::selectionChanged, this, [this] {
        rebuildChannels();
        frameAll();
    });
    connect(m_channelList, &QListWidget::itemChanged, this, &GraphEditor::onItemChanged);
    connect(m_channelList, &QListWidget::itemSelectionChanged, this, [this] {
        pruneSelection(); // keys of curves no longer shown are no longer picked
        updateActions();
        m_canvas->update();
    });
    rebuildChannels();
    frameAll();
}

GraphEditor::~GraphEditor() = default;

QWidget *GraphEditor::canvas() const {
    return m_canvas;
}

const GraphView &GraphEditor::view() const {
    return m_canvas->view();
}

bool GraphEditor::snapsToFrames() const {
    return m_snap->isChecked();
}

QDoubleSpinBox *GraphEditor::frameField() const {
    return m_frameField;
}

QDoubleSpinBox *GraphEditor::valueField() const {
    return m_valueField;
}

void GraphEditor::buildActions() {
    struct Named {
        anim::TangentType type;
        const char *text;
        const char *tip;
    };
    const Named tangents[] = {
        {anim::TangentType::Auto, QT_TR_NOOP("Auto"),
         QT_TR_NOOP("Clamped auto tangents: smooth, never overshooting the keys")},
        {anim::TangentType::Spline, QT_TR_NOOP("Spline"),
         QT_TR_NOOP("Spline tangents: the slope of the neighbouring keys")},
        {anim::TangentType::Linear, QT_TR_NOOP("Linear"),
         QT_TR_NOOP("Linear tangents: straight to the neighbouring keys")},
        {anim::TangentType::Flat, QT_TR_NOOP("Flat"), QT_TR_NOOP("Flat tangents: zero slope")},
        {anim::TangentType::Stepped, QT_TR_NOOP("Stepped"),
         QT_TR_NOOP("Stepped: hold the key's value until the next key")},
        {anim::TangentType::SteppedNext, QT_TR_NOOP("Stepped Next"),
         QT_TR_NOOP("Stepped next: jump to the next key's value right after the key")},
        {anim::TangentType::Fixed, QT_TR_NOOP("Fixed"),
         QT_TR_NOOP("Fixed tangents: keep their vectors when keys change")},
    };
    for (const Named &n : tangents) {
        auto *action = new QAction(tr(n.text), this);
        action->setToolTip(tr(n.tip));
        action->setStatusTip(tr(n.tip));
        const anim::TangentType type = n.type;
        connect(action, &QAction::triggered, this, [this, type] { setTangentType(type); });
        m_tangentActions[type] = action;
    }
    struct NamedInfinity {
        anim::InfinityType type;
        const char *text;
    };
    const NamedInfinity infinities[] = {
        {anim::InfinityType::Constant, QT_TR_NOOP("Constant")},
        {anim::InfinityType::Linear, QT_TR_NOOP("Linear")},
        {anim::InfinityType::Cycle, QT_TR_NOOP("Cycle")},
        {anim::InfinityType::CycleWithOffset, QT_TR_NOOP("Cycle with Offset")},
        {anim::InfinityType::Oscillate, QT_TR_NOOP("Oscillate")},
    };
    for (const NamedInfinity &n : infinities) {
        const anim::InfinityType type = n.type;
        auto *pre = new QAction(tr(n.text), this);
        connect(pre, &QAction::triggered, this, [this, type] { setInfinity(true, type); });
        m_preActions[type] = pre;
        auto *post = new QAction(tr(n.text), this);
        connect(post, &QAction::triggered, this, [this, type] { setInfinity(false, type); });
        m_postActions[type] = post;
    }
    m_breakTangents = new QAction(tr("Break Tangents"), this);
    m_breakTangents->setToolTip(tr("The selected keys' in and out handles move on their own"));
    connect(m_breakTangents, &QAction::triggered, this, [this] { setTangentsBroken(true); });
    m_unifyTangents = new QAction(tr("Unify Tangents"), this);
    m_unifyTangents->setToolTip(
        tr("The selected keys' in and out handles point one way and turn together"));
    connect(m_unifyTangents, &QAction::triggered, this, [this] { setTangentsBroken(false); });
    m_weighted = new QAction(tr("Weighted"), this);
    m_weighted->setCheckable(true);
    m_weighted->setToolTip(tr("Weighted tangents on the selected keys' curves: handle "
                              "lengths shape the curve"));
    connect(m_weighted, &QAction::triggered, this, &GraphEditor::setWeighted);
    m_normalise = new QAction(tr("Normalise"), this);
    m_normalise->setCheckable(true);
    m_normalise->setToolTip(tr("Show every curve's key values as -1 to 1"));
    connect(m_normalise, &QAction::triggered, this, &GraphEditor::setNormalised);
    m_frameAll = new QAction(tr("Frame All"), this);
    m_frameAll->setToolTip(
        tr("Frame all shown curves (%1)").arg(keysText({QKeySequence(Qt::Key_A)})));
    connect(m_frameAll, &QAction::triggered, this, &GraphEditor::frameAll);
    m_frameSelected = new QAction(tr("Frame Selected"), this);
    m_frameSelected->setToolTip(
        tr("Frame the selected keys (%1)").arg(keysText({QKeySequence(Qt::Key_F)})));
    connect(m_frameSelected, &QAction::triggered, this, &GraphEditor::frameSelected);
    m_snap = new QAction(tr("Snap"), this);
    m_snap->setCheckable(true);
    m_snap->setChecked(true);
    m_snap->setToolTip(tr("Moved keys land on whole frames"));
    m_deleteKeys = new QAction(tr("Delete Keys"), this);
    m_deleteKeys->setToolTip(
        tr("Delete the selected keys (%1)").arg(keysText({QKeySequence(Qt::Key_Delete)})));
    connect(m_deleteKeys, &QAction::triggered, this, &GraphEditor::deleteSelectedKeys);
    updateActions();
}

QAction *GraphEditor::tangentAction(anim::TangentType type) const {
    return m_tangentActions.at(type);
}

QAction *GraphEditor::preInfinityAction(anim::InfinityType type) const {
    return m_preActions.at(type);
}

QAction *GraphEditor::postInfinityAction(anim::InfinityType type) const {
    return m_postActions.at(type);
}

// --- Channels ------------------------------------------------------------------------------

void GraphEditor::rebuildChannels() {
    std::vector<doc::ChannelRef> channels;
    for (const doc::NodeId id : m_selection.selected()) {
        const doc::Node *node = m_scene.node(id);
        if (!node)
            continue;
        for (int c = 0; c < doc::kChannelCount; ++c)
            if (node->curve(doc::channelAt(c)))
                channels.push_back({id, doc::channelAt(c)});
    }
    if (channels != m_channels) {
        m_channels = std::move(channels);
        m_updatingList = true;
        m_channelList->clear();
        for (const doc::ChannelRef &ref : m_channels) {
            auto *item = new QListWidgetItem(m_channelList);
            item->setData(kNodeRole, QVariant::fromValue<qulonglong>(ref.node));
            item->setData(kChannelRole, doc::channelIndex(ref.channel));
            item->setForeground(channelColor(ref.channel));
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
            item->setCheckState(contains(m_hidden, ref) ? Qt::Unchecked : Qt::Checked);
        }
        m_updatingList = false;
    }
    updateLabels();
    pruneSelection();
    updateActions();
    m_canvas->update();
}

void GraphEditor::updateLabels() {
    for (int row = 0; row < m_channelList->count(); ++row) {
        QListWidgetItem *item = m_channelList->item(row);
        const doc::ChannelRef ref = refOf(item);
        const doc::Node *node = m_scene.node(ref.node);
        const QString label = (node ? QString::fromStdString(node->name()) : QString()) +
                              QLatin1Char('.') + channelLabel(ref.channel);
        if (item->text() != label) {
            m_updatingList = true;
            item->setText(label);
            m_updatingList = false;
        }
    }
    fitListToNames();
}

void GraphEditor::resizeEvent(QResizeEvent *event) {
    QWidget::resizeEvent(event);
    // After the splitter has laid its children out at the new size.
    QTimer::singleShot(0, this, &GraphEditor::fitListToNames);
}

void GraphEditor::fitListToNames() {
    if (!m_splitter)
        return; // still being built
    // "hypercube.Rotate XW" whole: a list too narrow for its longest name widens by what is
    // missing, up to a third of the editor; the user may drag it wider still.
    // The delegate's width of the widest row: its text, check box, icon and margins.
    const int rows = m_channelList->count();
    const int needed = rows ? m_channelList->sizeHintForColumn(0) : 0;
    // A list longer than it is high gets a vertical scroll bar, which takes its width from the
    // names: count it before it shows.
    const int frame = 2 * m_channelList->frameWidth();
    const bool scrolls = rows * m_channelList->sizeHintForRow(0) > m_channelList->height() - frame;
    const int scrollBar =
        scrolls ? m_channelList->style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr,
                                                      m_channelList->verticalScrollBar())
                : 0;
    const int missing = needed - (m_channelList->width() - frame - scrollBar);
    const QList<int> sizes = m_splitter->sizes();
    const int total = sizes.value(0) + sizes.value(1);
    if (missing <= 0 || total <= 0)
        return;
    const int left = std::min(sizes.value(0) + missing, std::max(sizes.value(0), total / 3));
    m_splitter->setSizes({left, total - left});
}

void GraphEditor::onItemChanged(QListWidgetItem *item) {
    if (m_updatingList)
        return;
    const doc::ChannelRef ref = refOf(item);
    const bool hide = item->checkState() != Qt::Checked;
    const auto it = std::find(m_hidden.begin(), m_hidden.end(), ref);
    if (hide && it == m_hidden.end())
        m_hidden.push_back(ref);
    else if (!hide && it != m_hidden.end())
        m_hidden.erase(it);
    pruneSelection();
    m_canvas->update();
}

std::vector<doc::ChannelRef> GraphEditor::isolatedCurves() const {
    std::vector<doc::ChannelRef> picked;
    for (const QListWidgetItem *item : m_channelList->selectedItems())
        picked.push_back(refOf(item));
    return picked;
}

std::vector<doc::ChannelRef> GraphEditor::shownCurves() const {
    const std::vector<doc::ChannelRef> isolated = isolatedCurves();
    std::vector<doc::ChannelRef> shown;
    for (const doc::ChannelRef &ref : m_channels)
        if (!contains(m_hidden, ref) && (isolated.empty() || contains(isolated, ref)))
            shown.push_back(ref);
    return shown;
}

bool GraphEditor::isShown(const doc::ChannelRef &channel) const {
    return contains(shownCurves(), channel);
}

void GraphEditor::onSceneChanged(const doc::ChangeEvent &event) {
    using Kind = doc::ChangeEvent::Kind;
    switch (event.kind) {
    case Kind::SceneReset:
        m_hidden.clear(); // another document: its ids name other nodes
        rebuildChannels();
        frameAll(); // and its range, not the last scene's view
        break;
    case Kind::NodeAdded:
    case Kind::NodeRemoved:
        rebuildChannels();
        break;
    case Kind::NodeRenamed:
        if (m_selection.isSelected(event.node))
            updateLabels();
        break;
    case Kind::CurveChanged: {
        if (!m_selection.isSelected(event.node) || !event.channel)
            break;
        const doc::Node *node = m_scene.node(event.node);
        const bool animated = node && node->curve(*event.channel);
        if (animated != contains(m_channels, {event.node, *event.channel})) {
            rebuildChannels(); // a curve came or went
        } else {
            if (!m_editing)
                followKeys({event.node, *event.channel});
            updateActions();
            m_canvas->update();
        }
        break;
    }
    default:
        break;
    }
}

// --- Key selection -------------------------------------------------------------------------

void GraphEditor::setSelectedKeys(std::vector<doc::KeyRef> keys) {
    std::vector<doc::KeyRef> kept;
    std::vector<KeySlot> places;
    const std::vector<doc::ChannelRef> shown = shownCurves(); // once, not once a key
    for (const doc::KeyRef &key : keys) {
        const doc::Node *node = m_scene.node(key.node);
        const anim::Curve *curve = node ? node->curve(key.channel) : nullptr;
        const auto index = curve ? curve->findKey(key.frame) : std::nullopt;
        if (index && contains(shown, {key.node, key.channel}) &&
            std::find(kept.begin(), kept.end(), key) == kept.end()) {
            kept.push_back(key);
            places.push_back({*index, curve->size()});
        }
    }
    m_selectedSlots = std::move(places);
    if (kept == m_selectedKeys)
        return;
    m_selectedKeys = std::move(kept);
    updateActions();
    m_canvas->update();
    emit selectedKeysChanged();
}

void GraphEditor::followKeys(const doc::ChannelRef &changed) {
    // An undo or redo moved keys under the selection: a curve with as many keys as when they
    // were picked keeps its order (a move never reorders keys that stay apart), so the key at
    // the same index is the one that was selected.
    const doc::Node *node = m_scene.node(changed.node);
    const anim::Curve *curve = node ? node->curve(changed.channel) : nullptr;
    std::vector<doc::KeyRef> keys = m_selectedKeys;
    for (std::size_t i = 0; curve && i < keys.size(); ++i) {
        doc::KeyRef &key = keys[i];
        const KeySlot &slot = m_selectedSlots[i];
        if (key.node == changed.node && key.channel == changed.channel &&
            !curve->findKey(key.frame) && curve->size() == slot.curveSize)
            key.frame = curve->key(slot.index).frame;
    }
    setSelectedKeys(std::move(keys));
}

void GraphEditor::pruneSelection() {
    setSelectedKeys(m_selectedKeys);
}

std::vector<doc::ChannelRef> GraphEditor::selectedCurves() const {
    std::vector<doc::ChannelRef> curves;
    for (const doc::KeyRef &key : m_selectedKeys)
        if (!contains(curves, {key.node, key.channel}))
            curves.push_back({key.node, key.channel});
    return curves;
}

void GraphEditor::updateActions() {
    const bool keys = !m_selectedKeys.empty();
    for (auto &[type, action] : m_tangentActions)
        action->setEnabled(keys);
    m_breakTangents->setEnabled(keys);
    m_unifyTangents->setEnabled(keys);
    for (auto *actions : {&m_preActions, &m_postActions})
        for (auto &[type, action] : *actions)
            action->setEnabled(keys);
    m_deleteKeys->setEnabled(keys);
    m_weighted->setEnabled(keys);
    bool weighted = keys;
    for (const doc::ChannelRef &ref : selectedCurves()) {
        const doc::Node *node = m_scene.node(ref.node);
        const anim::Curve *curve = node ? node->curve(ref.channel) : nullptr;
        weighted = weighted && curve && curve->isWeighted();
    }
    m_weighted->setChecked(weighted);
    updateFields();
}

std::optional<double> GraphEditor::sharedNumber(bool frame) const {
    // The frame (or value) every selected key has, or nothing.
    std::optional<double> shared;
    for (const doc::KeyRef &ref : m_selectedKeys) {
        const doc::Node *node = m_scene.node(ref.node);
        const anim::Curve *curve = node ? node->curve(ref.channel) : nullptr;
        const auto index = curve ? curve->findKey(ref.frame) : std::nullopt;
        if (!index)
            return std::nullopt;
        const double number = frame ? curve->key(*index).frame : curve->key(*index).value;
        if (shared && *shared != number)
            return std::nullopt;
        shared = number;
    }
    return shared;
}

void GraphEditor::updateFields() {
    if (!m_frameField)
        return; // still building the actions
    for (const bool frame : {true, false}) {
        TimelineNumberField *field = frame ? m_frameField : m_valueField;
        const auto shared = sharedNumber(frame);
        field->setEnabled(shared.has_value());
        field->showValue(shared ? *shared : field->minimum());
        // What the field shows, rounded to its decimals: leaving it unchanged is no edit.
        (frame ? m_shownFrame : m_shownValue) = field->value();
    }
}

void GraphEditor::commitField(bool frame) {
    TimelineNumberField *field = frame ? m_frameField : m_valueField;
    const auto shared = sharedNumber(frame);
    const double shown = frame ? m_shownFrame : m_shownValue;
    if (!shared || field->value() == field->minimum() || field->value() == shown)
        return;
    const double offset = field->value() - *shared;
    std::vector<doc::KeyRef> moved = m_selectedKeys;
    if (push(new doc::MoveKeysCommand(m_scene, m_selectedKeys, frame ? offset : 0.0,
                                      frame ? 0.0 : offset, snapsToFrames()))) {
        if (frame)
            for (doc::KeyRef &key : moved)
                key.frame =
                    snapsToFrames() ? anim::snapToFrame(key.frame + offset) : key.frame + offset;
        setSelectedKeys(std::move(moved));
    }
    updateFields(); // a refused or snapped number shows what the keys have
}

// --- View ----------------------------------------------------------------------------------

void GraphEditor::setNormalised(bool normalised) {
    m_normalise->setChecked(normalised);
    if (normalised == m_normalised)
        return;
    m_normalised = normalised;
    frameAll();
}

void GraphEditor::frameAll() {
    if (const auto bounds = m_canvas->keyBounds(m_canvas->allShownKeys())) {
        m_canvas->view().frameRect(*bounds, kFrameMargin);
    } else {
        // No curves to fit: the playback range, as Maya's graph editor shows an empty one.
        const doc::TimeSettings &t = m_scene.timeSettings();
        m_canvas->view().frameRect(QRectF(QPointF(t.start, -1.0), QPointF(t.end, 1.0)),
                                   kFrameMargin);
    }
    m_canvas->update();
}

void GraphEditor::frameSelected() {
    const auto bounds = m_canvas->keyBounds(m_selectedKeys);
    if (!bounds) {
        frameAll(); // as Maya's F without a selection
        return;
    }
    m_canvas->view().frameRect(*bounds, kFrameMargin);
    m_canvas->update();
}

// --- Edits ---------------------------------------------------------------------------------

bool GraphEditor::push(doc::SceneCommand *command, bool report, doc::DragStep *step) {
    std::string error;
    m_editing = true;
    const bool pushed = step ? step->push(m_scene, command, &error) : m_scene.push(command, &error);
    m_editing = false;
    if (!pushed && report)
        emit editRefused(tr("The graph editor could not make that change: %1")
                             .arg(QString::fromStdString(error)));
    return pushed;
}

void GraphEditor::deleteSelectedKeys() {
    if (m_selectedKeys.empty())
        return;
    if (push(new doc::DeleteKeysCommand(m_scene, m_selectedKeys)))
        setSelectedKeys({});
}

void GraphEditor::setTangentType(anim::TangentType type) {
    if (m_selectedKeys.empty())
        return;
    doc::TangentChange change;
    // Stepping is a property of a key's out side, as Maya's stepped buttons set it.
    if (type != anim::TangentType::Stepped && type != anim::TangentType::SteppedNext)
        change.inType = type;
    change.outType = type;
    push(new doc::SetTangentsCommand(m_scene, m_selectedKeys, change));
}

void GraphEditor::setTangentsBroken(bool broken) {
    if (m_selectedKeys.empty())
        return;
    doc::TangentChange change;
    change.broken = broken;
    auto *command = new doc::SetTangentsCommand(m_scene, m_selectedKeys, change);
    command->setText(broken ? tr("Break Tangents") : tr("Unify Tangents"));
    push(command);
}

void GraphEditor::setInfinity(bool pre, anim::InfinityType type) {
    const std::vector<doc::ChannelRef> curves = selectedCurves();
    if (curves.empty())
        return;
    push(new doc::SetInfinityCommand(m_scene, curves, pre ? std::optional(type) : std::nullopt,
                                     pre ? std::nullopt : std::optional(type)));
}

void GraphEditor::setWeighted(bool weighted) {
    const std::vector<doc::ChannelRef> curves = selectedCurves();
    if (!curves.empty())
        push(new doc::SetCurveWeightedCommand(m_scene, curves, weighted));
    updateActions(); // the check mark shows the curves, also when nothing changed
}

} // namespace fourveo::ui
