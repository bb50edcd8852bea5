#include <fourveo/ui/channel_box.h>

#include "channel_box_rig.h"
#include "channel_box_shape.h"
#include "locale_number.h"
#include "number_field_keys.h"

#include <fourveo/anim/curve.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/channel_edit.h>
#include <fourveo/document/drag_step.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/selection_model.h>
#include <fourveo/ui/channel_style.h>

#include <QAction>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <optional>

namespace fourveo::ui {

using doc::Channel;

namespace {

constexpr std::array<Channel, 4> kColorChannels{Channel::ColorR, Channel::ColorG, Channel::ColorB,
                                                Channel::ColorA};

/// Maya shows three decimals; trailing zeros go ("1.5", "45", "0"), in the user's locale
/// ("1,5" in German).
QString formatValue(double value) {
    return formatNumber(value, 3);
}

QString channelName(Channel channel) {
    const auto name = doc::channelInfo(channel).name;
    return QString::fromLatin1(name.data(), qsizetype(name.size()));
}

double clampToRange(Channel channel, double value) {
    const doc::ChannelInfo &info = doc::channelInfo(channel);
    return std::clamp(value, info.minimum, info.maximum);
}

} // namespace

double virtualSliderStep(doc::ValueKind kind, Qt::KeyboardModifiers modifiers) {
    double step = 0.0;
    switch (kind) {
    case doc::ValueKind::Distance:
    case doc::ValueKind::Factor:
    case doc::ValueKind::Color:
        step = 0.01;
        break;
    case doc::ValueKind::Angle:
        step = 0.5;
        break;
    case doc::ValueKind::Bool:
    case doc::ValueKind::Enum:
        return 0.0;
    }
    if (modifiers & Qt::ControlModifier)
        step *= 0.1;
    if (modifiers & Qt::ShiftModifier)
        step *= 10.0;
    return step;
}

QColor ChannelBox::keyedColor() {
    return QColor(240, 170, 176); // Maya's pink for keyed channels
}
QColor ChannelBox::keyOnFrameColor() {
    return QColor(212, 64, 70); // a stronger red: a key sits at the current frame
}
QColor ChannelBox::unkeyedColor() {
    return QColor(230, 150, 60); // Blender's orange for a changed value not keyed yet
}
QColor ChannelBox::lockedColor() {
    return QColor(104, 112, 122);
}

struct ChannelBox::Private {
    enum class RowKind { Number, Flag, Choice, Swatch };
    enum class Tint { None, Keyed, KeyOnFrame, Unkeyed, Locked };
    struct Row {
        RowKind kind;
        std::vector<Channel> channels; ///< one, or the four colour channels for the swatch
        QWidget *editor = nullptr;
        Tint tint = Tint::None; ///< what the row shows, so playback does not repaint it
    };
    /// The virtual slider's drag: the channels' values when it began and the pixels moved
    /// (scaled by the modifiers of each move).
    struct Slide {
        bool active = false;
        std::vector<doc::ChannelValue> starts;
        std::vector<doc::ChannelValue> last;
        double pixels = 0.0;
        int lastX = 0;
        doc::DragStep step;
    };

    Private(ChannelBox *q, doc::Scene &scene, doc::SelectionModel &selection)
        : q(q)
        , scene(scene)
        , selection(selection) {}

    const doc::Node *currentNode() const {
        const doc::NodeId id = selection.current();
        return id == doc::kNoNode ? nullptr : scene.node(id);
    }
    /// The nodes an edit goes to: the current one first, then the rest of the selection (when
    /// the current node is part of it; a current node outside the selection is edited alone).
    std::vector<const doc::Node *> targetNodes() const {
        std::vector<const doc::Node *> nodes;
        const doc::Node *current = currentNode();
        if (!current)
            return nodes;
        nodes.push_back(current);
        if (!selection.isSelected(current->id()))
            return nodes;
        for (doc::NodeId id : selection.selected())
            if (id != selection.current())
                if (const doc::Node *node = scene.node(id))
                    nodes.push_back(node);
        return nodes;
    }
    bool locked(doc::NodeId node, Channel channel) const {
        const doc::Node *n = scene.node(node);
        return n && n->isLocked(channel);
    }
    /// A rotation channel of a node whose rotor track turns it: editing it would change a value
    /// that does not show, so the box treats it as locked.
    bool drivenByRotor(const doc::Node &node, Channel channel) const {
        return doc::isRotationChannel(channel) && doc::rotationFollowsRotor(node, keying());
    }
    bool editable(const doc::Node &node, Channel channel) const {
        return doc::isEditableChannel(node, channel, keying());
    }
    doc::Keying keying() const { return doc::keyingFor(autoKey); }
    /// Target nodes on which the box may edit `channel`.
    std::vector<const doc::Node *> editableNodes(Channel channel) const {
        std::vector<const doc::Node *> nodes;
        for (const doc::Node *node : targetNodes())
            if (editable(*node, channel))
                nodes.push_back(node);
        return nodes;
    }

    void showNode();
    void buildRows(const doc::Node *node);
    QWidget *makeEditor(int row);
    void updateName();
    void nameEdited();
    void refreshAll();
    void refreshChannel(Channel channel);
    void refreshRow(int row);
    Tint tintOf(const doc::Node &node, const Row &row) const;
    void applyTint(int row, Tint tint);
    void updateActions();

    std::vector<Channel> selectedChannels() const;
    std::vector<int> selectedRows() const;
    bool pushValues(const std::vector<doc::ChannelValue> &values);
    void setError(const QString &message);
    void clearError();

    void numberEdited(int row);
    void openColorDialog();
    void colorChosen(const QColor &color);

    bool slidePress(const QPoint &pos);
    void slideMove(int x, Qt::KeyboardModifiers modifiers);
    void slideRelease();

    std::vector<doc::KeySpec> keysToSet() const;
    std::vector<doc::KeyRef> keysAtFrame() const;
    std::vector<doc::KeyRef> allKeys() const;
    std::vector<doc::ChannelRef> lockTargets(bool locking) const;
    void setKey();
    void deleteKeys(const std::vector<doc::KeyRef> &keys, const QString &what);
    void setLocks(bool locking);

    ChannelBox *q;
    doc::Scene &scene;
    bool autoKey = false;
    doc::SelectionModel &selection;
    QLineEdit *name = nullptr; ///< the current node's name; typing renames it
    QLabel *others = nullptr;  ///< "and 2 more": the other selected nodes edits also go to
    QTableWidget *table = nullptr;
    ShapeParameterEditor *shape = nullptr;
    RigAttributeEditor *rig = nullptr;
    QLabel *error = nullptr;
    QMenu *menu = nullptr;
    QAction *setKeyAction = nullptr;
    QAction *deleteKeyAction = nullptr;
    QAction *breakConnectionAction = nullptr;
    QAction *lockAction = nullptr;
    QAction *unlockAction = nullptr;
    QColorDialog *colorDialog = nullptr;

    std::vector<Row> rows;
    std::optional<doc::NodeType> rowsType; ///< the node type the rows were built for
    Slide slide;
};

// --- building and showing ------------------------------------------------------------------

void ChannelBox::Private::showNode() {
    clearError();
    const doc::Node *node = currentNode();
    const std::optional<doc::NodeType> type =
        node ? std::optional<doc::NodeType>(node->type()) : std::nullopt;
    if (type != rowsType || rows.empty() != !node)
        buildRows(node);
    updateName();
    refreshAll();
    shape->setNode(node ? node->id() : doc::kNoNode);
    rig->setNode(node ? node->id() : doc::kNoNode);
}

void ChannelBox::Private::buildRows(const doc::Node *node) {
    slide = {};
    // A field losing focus as it goes must not edit the node shown next.
    for (const Row &row : rows)
        QObject::disconnect(row.editor, nullptr, q, nullptr);
    table->setRowCount(0); // deletes the cell widgets
    rows.clear();
    rowsType = node ? std::optional<doc::NodeType>(node->type()) : std::nullopt;
    if (!node)
        return;
    for (int i = 0; i < doc::kChannelCount; ++i) {
        const Channel c = doc::channelAt(i);
        if (!node->hasChannel(c))
            continue;
        if (c == Channel::ColorR)
            rows.push_back({RowKind::Swatch, {kColorChannels.begin(), kColorChannels.end()}});
        const doc::ValueKind kind = doc::channelInfo(c).kind;
        const RowKind rowKind = kind == doc::ValueKind::Bool   ? RowKind::Flag
                                : kind == doc::ValueKind::Enum ? RowKind::Choice
                                                               : RowKind::Number;
        rows.push_back({rowKind, {c}});
    }
    table->setRowCount(int(rows.size()));
    for (int r = 0; r < int(rows.size()); ++r) {
        const Row &row = rows[r];
        const bool swatch = row.kind == RowKind::Swatch;
        auto *item = new QTableWidgetItem(swatch ? ChannelBox::tr("Color")
                                                 : channelLabel(row.channels.front()));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        item->setToolTip(swatch ? QStringLiteral("colorR colorG colorB colorA")
                                : channelName(row.channels.front()));
        QPixmap mark(4, 12);
        mark.fill(channelColor(row.channels.front()));
        item->setData(Qt::DecorationRole, mark);
        table->setItem(r, 0, item);
        rows[r].editor = makeEditor(r);
        table->setCellWidget(r, 1, rows[r].editor);
    }
}

QWidget *ChannelBox::Private::makeEditor(int r) {
    const Row &row = rows[r];
    const Channel channel = row.channels.front();
    QWidget *editor = nullptr;
    switch (row.kind) {
    case RowKind::Number: {
        auto *edit = new QLineEdit;
        edit->setFrame(false);
        // The channel menu, not the text menu, as everywhere else in the channel box.
        edit->setContextMenuPolicy(Qt::NoContextMenu);
        connect(edit, &QLineEdit::editingFinished, q, [this, r] { numberEdited(r); });
        // Esc shows the channel's value again: what was typed is given up, not committed.
        installNumberFieldKeys(edit, edit, [this, r] { refreshRow(r); });
        editor = edit;
        break;
    }
    case RowKind::Flag: {
        auto *box = new QCheckBox;
        box->setContextMenuPolicy(Qt::NoContextMenu);
        connect(box, &QCheckBox::clicked, q, [this, channel](bool on) {
            std::vector<doc::ChannelValue> values;
            for (const doc::Node *node : editableNodes(channel))
                values.push_back({{node->id(), channel}, on ? 1.0 : 0.0});
            pushValues(values);
            refreshChannel(channel);
        });
        editor = box;
        break;
    }
    case RowKind::Choice: {
        auto *box = new QComboBox;
        box->setContextMenuPolicy(Qt::NoContextMenu);
        // In doc::DisplayMode order.
        box->addItems({ChannelBox::tr("Slice"), ChannelBox::tr("Projection"),
                       ChannelBox::tr("Both"), ChannelBox::tr("Hidden")});
        connect(box, &QComboBox::activated, q, [this, channel](int index) {
            std::vector<doc::ChannelValue> values;
            for (const doc::Node *node : editableNodes(channel))
                values.push_back({{node->id(), channel}, double(index)});
            pushValues(values);
            refreshChannel(channel);
        });
        editor = box;
        break;
    }
    case RowKind::Swatch: {
        auto *button = new QToolButton;
        button->setContextMenuPolicy(Qt::NoContextMenu);
        button->setIconSize(QSize(48, 12));
        button->setToolButtonStyle(Qt::ToolButtonIconOnly);
        button->setToolTip(ChannelBox::tr("Pick the display colour"));
        connect(button, &QToolButton::clicked, q, [this] { openColorDialog(); });
        editor = button;
        break;
    }
    }
    editor->setObjectName(row.kind == RowKind::Swatch ? QStringLiteral("color")
                                                      : channelName(channel));
    return editor;
}

void ChannelBox::Private::updateName() {
    const doc::Node *node = currentNode();
    name->setEnabled(node);
    name->setText(node ? QString::fromStdString(node->name()) : QString());
    name->setModified(false);
    const int count = int(targetNodes().size()) - 1;
    others->setText(ChannelBox::tr("and %n more", "", count));
    others->setVisible(count > 0);
}

void ChannelBox::Private::nameEdited() {
    const doc::Node *node = currentNode();
    if (!node || !name->isModified())
        return;
    const std::string newName = name->text().trimmed().toStdString();
    if (newName != node->name()) {
        std::string message;
        if (!scene.push(new doc::RenameNodeCommand(scene, node->id(), newName), &message))
            setError(QString::fromStdString(message));
        else
            clearError();
    }
    updateName(); // the refused or trimmed name shows as the document has it
}

void ChannelBox::Private::refreshAll() {
    for (int r = 0; r < int(rows.size()); ++r)
        refreshRow(r);
    updateActions();
}

void ChannelBox::Private::refreshChannel(Channel channel) {
    for (int r = 0; r < int(rows.size()); ++r)
        if (std::find(rows[r].channels.begin(), rows[r].channels.end(), channel) !=
            rows[r].channels.end())
            refreshRow(r);
    updateActions();
}

void ChannelBox::Private::refreshRow(int r) {
    const doc::Node *node = currentNode();
    if (!node)
        return;
    const Row &row = rows[r];
    const double frame = scene.currentFrame();
    const double value = node->valueAt(row.channels.front(), frame);
    const Tint tint = tintOf(*node, row);
    const bool editable = tint != Tint::Locked;
    switch (row.kind) {
    case RowKind::Number: {
        auto *edit = static_cast<QLineEdit *>(row.editor);
        // Do not throw away what the user is typing (playback moves the frame meanwhile).
        if (!(edit->hasFocus() && edit->isModified()))
            edit->setText(formatValue(value));
        edit->setReadOnly(!editable);
        break;
    }
    case RowKind::Flag: {
        auto *box = static_cast<QCheckBox *>(row.editor);
        const QSignalBlocker blocker(box);
        box->setChecked(value != 0.0);
        box->setEnabled(editable);
        break;
    }
    case RowKind::Choice: {
        auto *box = static_cast<QComboBox *>(row.editor);
        const QSignalBlocker blocker(box);
        box->setCurrentIndex(int(value));
        box->setEnabled(editable);
        break;
    }
    case RowKind::Swatch: {
        auto *button = static_cast<QToolButton *>(row.editor);
        QColor color;
        color.setRgbF(float(node->valueAt(Channel::ColorR, frame)),
                      float(node->valueAt(Channel::ColorG, frame)),
                      float(node->valueAt(Channel::ColorB, frame)),
                      float(node->valueAt(Channel::ColorA, frame)));
        QPixmap pixmap(button->iconSize());
        pixmap.fill(Qt::transparent);
        QPainter(&pixmap).fillRect(pixmap.rect(), color);
        button->setIcon(QIcon(pixmap));
        button->setEnabled(editable);
        break;
    }
    }
    applyTint(r, tint);
}

ChannelBox::Private::Tint ChannelBox::Private::tintOf(const doc::Node &node, const Row &row) const {
    Tint tint = Tint::None;
    for (Channel c : row.channels) {
        if (locked(node.id(), c) || drivenByRotor(node, c))
            return Tint::Locked;
        if (doc::isUnkeyed(scene, node, c))
            tint = Tint::Unkeyed;
        else if (const anim::Curve *curve = node.curve(c)) {
            if (tint == Tint::Unkeyed)
                continue;
            if (curve->findKey(scene.currentFrame()))
                tint = Tint::KeyOnFrame;
            else if (tint == Tint::None)
                tint = Tint::Keyed;
        }
    }
    return tint;
}

void ChannelBox::Private::applyTint(int r, Tint tint) {
    if (rows[r].tint == tint)
        return;
    rows[r].tint = tint;
    QTableWidgetItem *item = table->item(r, 0);
    QWidget *editor = rows[r].editor;
    if (tint == Tint::None) {
        item->setData(Qt::BackgroundRole, QVariant());
        item->setData(Qt::ForegroundRole, QVariant());
        editor->setPalette(QPalette());
        editor->setAutoFillBackground(false);
        return;
    }
    const QColor background = tint == Tint::Keyed        ? ChannelBox::keyedColor()
                              : tint == Tint::KeyOnFrame ? ChannelBox::keyOnFrameColor()
                              : tint == Tint::Unkeyed    ? ChannelBox::unkeyedColor()
                                                         : ChannelBox::lockedColor();
    const QColor text =
        tint == Tint::Keyed || tint == Tint::Unkeyed ? QColor(Qt::black) : QColor(Qt::white);
    item->setBackground(background);
    item->setForeground(text);
    QPalette palette = editor->palette();
    for (QPalette::ColorRole role : {QPalette::Base, QPalette::Window, QPalette::Button})
        palette.setColor(role, background);
    for (QPalette::ColorRole role : {QPalette::Text, QPalette::WindowText, QPalette::ButtonText})
        palette.setColor(role, text);
    editor->setPalette(palette);
    editor->setAutoFillBackground(true);
}

// --- edits ---------------------------------------------------------------------------------

std::vector<int> ChannelBox::Private::selectedRows() const {
    std::vector<int> result;
    for (const QModelIndex &index : table->selectionModel()->selectedRows())
        result.push_back(index.row());
    std::sort(result.begin(), result.end());
    return result;
}

std::vector<Channel> ChannelBox::Private::selectedChannels() const {
    std::vector<Channel> channels;
    for (int r : selectedRows())
        for (Channel c : rows[r].channels)
            if (std::find(channels.begin(), channels.end(), c) == channels.end())
                channels.push_back(c);
    return channels;
}

bool ChannelBox::Private::pushValues(const std::vector<doc::ChannelValue> &values) {
    if (values.empty())
        return false;
    std::string message;
    if (!doc::setShownValues(scene, {values, {}, {}}, keying(), &message)) {
        setError(QString::fromStdString(message));
        return false;
    }
    clearError();
    return true;
}

void ChannelBox::Private::setError(const QString &message) {
    error->setText(message);
    error->show();
    emit q->editRefused(message);
}

void ChannelBox::Private::clearError() {
    error->clear();
    error->hide();
}

void ChannelBox::Private::numberEdited(int r) {
    const Channel channel = rows[r].channels.front();
    auto *edit = static_cast<QLineEdit *>(rows[r].editor);
    const QString text = edit->text();
    const std::optional<double> value = parseNumber(text);
    if (!value || !doc::isValidValue(channel, *value)) {
        setError(
            ChannelBox::tr("%1: \"%2\" is not a valid value").arg(channelLabel(channel), text));
        edit->setModified(false);
        refreshRow(r);
        return;
    }
    // Maya: typing into a selected channel sets every selected number channel that takes it.
    std::vector<Channel> channels{channel};
    const std::vector<int> selected = selectedRows();
    if (std::find(selected.begin(), selected.end(), r) != selected.end())
        for (int other : selected)
            if (other != r && rows[other].kind == RowKind::Number &&
                doc::isValidValue(rows[other].channels.front(), *value))
                channels.push_back(rows[other].channels.front());
    std::vector<doc::ChannelValue> values;
    for (Channel c : channels)
        for (const doc::Node *node : editableNodes(c))
            values.push_back({{node->id(), c}, *value});
    pushValues(values);
    edit->setModified(false);
    refreshRow(r); // also when nothing changed: show the value in its usual form
}

void ChannelBox::Private::openColorDialog() {
    const doc::Node *node = currentNode();
    if (!node)
        return;
    if (!colorDialog) {
        colorDialog = new QColorDialog(q);
        colorDialog->setObjectName(QStringLiteral("colorDialog"));
        colorDialog->setOptions(QColorDialog::ShowAlphaChannel | QColorDialog::DontUseNativeDialog);
        connect(colorDialog, &QColorDialog::colorSelected, q,
                [this](const QColor &color) { colorChosen(color); });
    }
    const double frame = scene.currentFrame();
    QColor color;
    color.setRgbF(
        float(node->valueAt(Channel::ColorR, frame)), float(node->valueAt(Channel::ColorG, frame)),
        float(node->valueAt(Channel::ColorB, frame)), float(node->valueAt(Channel::ColorA, frame)));
    colorDialog->setCurrentColor(color);
    colorDialog->open();
}

void ChannelBox::Private::colorChosen(const QColor &color) {
    // The dialog picks 8-bit components: store them as k/255, not as their float rounding.
    const double components[4] = {color.red() / 255.0, color.green() / 255.0, color.blue() / 255.0,
                                  color.alpha() / 255.0};
    std::vector<doc::ChannelValue> values;
    for (int i = 0; i < 4; ++i)
        for (const doc::Node *node : editableNodes(kColorChannels[i]))
            values.push_back({{node->id(), kColorChannels[i]}, components[i]});
    pushValues(values);
}

// --- the virtual slider --------------------------------------------------------------------

bool ChannelBox::Private::slidePress(const QPoint &pos) {
    const QModelIndex index = table->indexAt(pos);
    if (!index.isValid() || index.column() != 0 || rows[index.row()].kind != RowKind::Number)
        return false;
    // Maya drags every selected channel when the pressed one is selected.
    std::vector<int> dragRows{index.row()};
    const std::vector<int> selected = selectedRows();
    if (std::find(selected.begin(), selected.end(), index.row()) != selected.end()) {
        dragRows.clear();
        for (int r : selected)
            if (rows[r].kind == RowKind::Number)
                dragRows.push_back(r);
    }
    slide = {};
    const double frame = scene.currentFrame();
    for (int r : dragRows) {
        const Channel channel = rows[r].channels.front();
        for (const doc::Node *node : editableNodes(channel))
            slide.starts.push_back({{node->id(), channel}, node->valueAt(channel, frame)});
    }
    slide.last = slide.starts;
    slide.lastX = pos.x();
    slide.active = true;
    return true;
}

void ChannelBox::Private::slideMove(int x, Qt::KeyboardModifiers modifiers) {
    const int dx = x - slide.lastX;
    slide.lastX = x;
    if (dx == 0 || slide.starts.empty())
        return;
    // The modifiers of each move scale that move, so pressing Ctrl mid-drag slows what follows.
    slide.pixels += dx * virtualSliderStep(doc::ValueKind::Distance, modifiers) /
                    virtualSliderStep(doc::ValueKind::Distance, {});
    std::vector<doc::ChannelValue> values = slide.starts;
    for (doc::ChannelValue &v : values) {
        const doc::ValueKind kind = doc::channelInfo(v.target.channel).kind;
        v.value =
            clampToRange(v.target.channel, v.value + slide.pixels * virtualSliderStep(kind, {}));
    }
    const bool same = std::equal(values.begin(), values.end(), slide.last.begin(), slide.last.end(),
                                 [](const auto &a, const auto &b) { return a.value == b.value; });
    if (same)
        return;
    slide.last = values;
    std::string message;
    if (!slide.step.push(scene, new doc::SetShownValuesCommand(scene, {values, {}, {}}, keying()),
                         &message))
        setError(QString::fromStdString(message));
}

void ChannelBox::Private::slideRelease() {
    slide.active = false;
    slide.step.reset();
}

// --- the channel menu ----------------------------------------------------------------------

std::vector<doc::KeySpec> ChannelBox::Private::keysToSet() const {
    std::vector<doc::KeySpec> keys;
    const std::vector<Channel> channels = selectedChannels();
    for (const doc::Node *node : targetNodes()) {
        std::vector<Channel> keyable;
        for (Channel c : channels)
            if (doc::channelInfo(c).keyable && editable(*node, c))
                keyable.push_back(c);
        const auto nodeKeys =
            doc::keysAtCurrentValues(scene, node->id(), keyable, scene.currentFrame());
        keys.insert(keys.end(), nodeKeys.begin(), nodeKeys.end());
    }
    return keys;
}

std::vector<doc::KeyRef> ChannelBox::Private::keysAtFrame() const {
    std::vector<doc::KeyRef> keys;
    const std::vector<Channel> channels = selectedChannels();
    for (const doc::Node *node : targetNodes())
        for (Channel c : channels)
            if (const anim::Curve *curve = node->curve(c); curve && editable(*node, c))
                if (const auto index = curve->findKey(scene.currentFrame()))
                    keys.push_back({node->id(), c, curve->key(*index).frame});
    return keys;
}

std::vector<doc::KeyRef> ChannelBox::Private::allKeys() const {
    std::vector<doc::KeyRef> keys;
    const std::vector<Channel> channels = selectedChannels();
    for (const doc::Node *node : targetNodes())
        for (Channel c : channels)
            if (const anim::Curve *curve = node->curve(c); curve && editable(*node, c))
                for (const anim::Key &key : curve->keys())
                    keys.push_back({node->id(), c, key.frame});
    return keys;
}

std::vector<doc::ChannelRef> ChannelBox::Private::lockTargets(bool locking) const {
    std::vector<doc::ChannelRef> targets;
    const std::vector<Channel> channels = selectedChannels();
    for (const doc::Node *node : targetNodes())
        for (Channel c : channels)
            if (node->hasChannel(c) && locked(node->id(), c) != locking)
                targets.push_back({node->id(), c});
    return targets;
}

void ChannelBox::Private::updateActions() {
    setKeyAction->setEnabled(!keysToSet().empty());
    deleteKeyAction->setEnabled(!keysAtFrame().empty());
    breakConnectionAction->setEnabled(!allKeys().empty());
    lockAction->setEnabled(!lockTargets(true).empty());
    unlockAction->setEnabled(!lockTargets(false).empty());
}

void ChannelBox::Private::setKey() {
    const std::vector<doc::KeySpec> keys = keysToSet();
    if (keys.empty())
        return;
    std::string message;
    if (!scene.push(new doc::SetKeysCommand(scene, keys), &message))
        setError(QString::fromStdString(message));
    else
        clearError();
}

void ChannelBox::Private::deleteKeys(const std::vector<doc::KeyRef> &keys, const QString &what) {
    if (keys.empty())
        return;
    auto *command = new doc::DeleteKeysCommand(scene, keys);
    command->setText(what);
    std::string message;
    if (!scene.push(command, &message))
        setError(QString::fromStdString(message));
    else
        clearError();
}

void ChannelBox::Private::setLocks(bool locking) {
    const std::vector<doc::ChannelRef> targets = lockTargets(locking);
    if (targets.empty())
        return;
    // The rows repaint from the document's change events.
    std::string message;
    if (!scene.push(new doc::SetChannelLocksCommand(scene, targets, locking), &message))
        setError(QString::fromStdString(message));
    else
        clearError();
}

// --- ChannelBox ----------------------------------------------------------------------------

ChannelBox::ChannelBox(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent)
    : QWidget(parent)
    , d(std::make_unique<Private>(this, scene, selection)) {
    setObjectName(QStringLiteral("channelBox"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);

    auto *header = new QHBoxLayout;
    d->name = new QLineEdit(this);
    d->name->setObjectName(QStringLiteral("nodeName"));
    d->name->setPlaceholderText(tr("No selection"));
    QFont bold = d->name->font();
    bold.setBold(true);
    d->name->setFont(bold);
    connect(d->name, &QLineEdit::editingFinished, this, [this] { d->nameEdited(); });
    header->addWidget(d->name, 1);
    d->others = new QLabel(this);
    d->others->setObjectName(QStringLiteral("otherNodes"));
    header->addWidget(d->others);
    layout->addLayout(header);

    d->table = new QTableWidget(0, 2, this);
    d->table->setObjectName(QStringLiteral("channels"));
    d->table->horizontalHeader()->hide();
    d->table->verticalHeader()->hide();
    d->table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    d->table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    d->table->verticalHeader()->setDefaultSectionSize(22);
    d->table->setSelectionBehavior(QAbstractItemView::SelectRows);
    d->table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    d->table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    d->table->setContextMenuPolicy(Qt::CustomContextMenu);
    d->table->viewport()->installEventFilter(this);
    layout->addWidget(d->table, 1);

    d->shape = new ShapeParameterEditor(scene, this);
    layout->addWidget(d->shape);
    d->rig = new RigAttributeEditor(scene, this);
    layout->addWidget(d->rig);

    d->error = new QLabel(this);
    d->error->setObjectName(QStringLiteral("error"));
    d->error->setWordWrap(true);
    d->error->setStyleSheet(QStringLiteral("color: #d04040"));
    d->error->hide();
    layout->addWidget(d->error);

    d->menu = new QMenu(this);
    auto addAction = [this](const QString &text, const char *objectName) {
        QAction *action = d->menu->addAction(text);
        action->setObjectName(QLatin1String(objectName));
        return action;
    };
    d->setKeyAction = addAction(tr("Set Key"), "setKeyAction");
    d->deleteKeyAction = addAction(tr("Delete Key"), "deleteKeyAction");
    d->breakConnectionAction = addAction(tr("Break Connection"), "breakConnectionAction");
    d->menu->addSeparator();
    d->lockAction = addAction(tr("Lock Selected"), "lockAction");
    d->unlockAction = addAction(tr("Unlock Selected"), "unlockAction");
    connect(d->setKeyAction, &QAction::triggered, this, [this] { d->setKey(); });
    connect(d->deleteKeyAction, &QAction::triggered, this,
            [this] { d->deleteKeys(d->keysAtFrame(), tr("Delete Key")); });
    connect(d->breakConnectionAction, &QAction::triggered, this,
            [this] { d->deleteKeys(d->allKeys(), tr("Break Connection")); });
    connect(d->lockAction, &QAction::triggered, this, [this] { d->setLocks(true); });
    connect(d->unlockAction, &QAction::triggered, this, [this] { d->setLocks(false); });
    connect(d->table, &QWidget::customContextMenuRequested, this, [this](const QPoint &pos) {
        d->updateActions();
        d->menu->popup(d->table->viewport()->mapToGlobal(pos));
    });
    connect(d->table->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this] { d->updateActions(); });

    connect(&scene, &doc::Scene::changed, this, [this](const doc::ChangeEvent &event) {
        using Kind = doc::ChangeEvent::Kind;
        const bool current = event.node != doc::kNoNode && event.node == d->selection.current();
        switch (event.kind) {
        case Kind::SceneReset:
            d->rowsType.reset();
            d->showNode();
            return;
        case Kind::NodeAdded:
        case Kind::NodeRemoved:
            if (current)
                d->showNode();
            else
                d->updateName();
            return;
        case Kind::NodeRenamed:
            if (current)
                d->updateName();
            return;
        case Kind::AttributeChanged:
        case Kind::CurveChanged:
            if (current && event.channel)
                d->refreshChannel(*event.channel);
            else
                d->updateActions(); // a key of another selected node
            return;
        case Kind::RotationChanged:
            if (current)
                d->refreshAll();
            return;
        case Kind::ShapeChanged:
            if (current)
                d->shape->shapeChanged();
            return;
        case Kind::NodeReparented:
        case Kind::ActiveCameraChanged:
        case Kind::TimeSettingsChanged:
            return;
        case Kind::JointChanged:
        case Kind::SkinChanged:
            if (current)
                d->rig->refresh();
            return;
        }
    });
    connect(&scene, &doc::Scene::currentFrameChanged, this, [this] { d->refreshAll(); });
    connect(&selection, &doc::SelectionModel::currentChanged, this, [this] { d->showNode(); });
    connect(&selection, &doc::SelectionModel::selectionChanged, this, [this] {
        d->updateName();
        d->updateActions();
    });
    connect(d->shape, &ShapeParameterEditor::editRefused, this,
            [this](const QString &message) { d->setError(message); });
    connect(d->shape, &ShapeParameterEditor::edited, this, [this] { d->clearError(); });
    connect(d->rig, &RigAttributeEditor::editRefused, this,
            [this](const QString &message) { d->setError(message); });
    connect(d->rig, &RigAttributeEditor::edited, this, [this] { d->clearError(); });

    d->showNode();
}

ChannelBox::~ChannelBox() {
    // The fields lose focus as they go: that must not reach the half-destroyed box.
    for (QObject *child : findChildren<QObject *>())
        disconnect(child, nullptr, this, nullptr);
}

void ChannelBox::setPluginRegistry(const sdk::PluginRegistry *registry) {
    d->shape->setPluginRegistry(registry);
}

QAction *ChannelBox::setKeyOnSelectedChannelsAction() const {
    return d->setKeyAction;
}

void ChannelBox::setAutoKey(bool on) {
    d->autoKey = on;
}

bool ChannelBox::autoKey() const {
    return d->autoKey;
}

bool ChannelBox::isLocked(doc::NodeId node, Channel channel) const {
    return d->locked(node, channel);
}

bool ChannelBox::eventFilter(QObject *watched, QEvent *event) {
    if (watched != d->table->viewport())
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        auto *mouse = static_cast<QMouseEvent *>(event);
        if (mouse->button() == Qt::MiddleButton)
            return d->slidePress(mouse->position().toPoint());
        break;
    }
    case QEvent::MouseMove:
        if (d->slide.active) {
            auto *mouse = static_cast<QMouseEvent *>(event);
            d->slideMove(mouse->position().toPoint().x(), mouse->modifiers());
            return true;
        }
        break;
    case QEvent::MouseButtonRelease:
        if (d->slide.active && static_cast<QMouseEvent *>(event)->button() == Qt::MiddleButton) {
            d->slideRelease();
            return true;
        }
        break;
    default:
        break;
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace fourveo::ui
