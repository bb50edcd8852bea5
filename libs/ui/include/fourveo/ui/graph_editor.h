#pragma once
// The graph editor dock, Maya style: a channel list (node.channel, in the channel colours, a
// check box each) of the selected nodes' animated channels beside the curve view, the frame and
// value fields of the selected keys, and a tool bar of framing, normalise, tangent types, pre
// and post infinity, weighted tangents and frame snapping.
// In the view: click selects a key (Shift adds, Ctrl removes), dragging on empty space
// box-selects (with the same modifiers), dragging keys moves them (whole frames; Shift held
// keeps them on their frames or on their values), dragging a tangent handle sets that
// tangent, F frames the selected keys, A all shown curves, the wheel and Alt+right drag zoom,
// the middle button pans, Delete deletes the selected keys. Every edit is one undo step. The
// actions carry no shortcuts (the keys above work while the view has the focus), so the main
// window may put them in its menus.
#include <fourveo/document/channels.h>

#include <fourveo/anim/key.h>

#include <QWidget>

#include <map>
#include <optional>
#include <vector>

class QAction;
class QDoubleSpinBox;
class QListWidget;
class QListWidgetItem;
class QSplitter;

namespace fourveo::doc {
class DragStep;
class Scene;
class SceneCommand;
class SelectionModel;
struct ChangeEvent;
} // namespace fourveo::doc

namespace fourveo::ui {

class GraphCanvas;
class TimelineNumberField;
struct GraphView;

class GraphEditor : public QWidget {
    Q_OBJECT
public:
    GraphEditor(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent = nullptr);
    ~GraphEditor() override;

    /// The list of channels, one checkable item each (unchecked: the curve is hidden).
    QListWidget *channelList() const { return m_channelList; }
    /// The curve view widget: mouse and key events go here.
    QWidget *canvas() const;
    /// The view transform of the canvas, in canvas pixels.
    const GraphView &view() const;
    /// The frame and the value the selected keys share (blank and disabled when they differ);
    /// typing one moves the keys there, one undo step.
    QDoubleSpinBox *frameField() const;
    QDoubleSpinBox *valueField() const;

    /// The animated channels of the selected nodes, in list order.
    const std::vector<doc::ChannelRef> &channels() const { return m_channels; }
    /// The curves picked in the list (Maya's isolate): when any are, only they are shown.
    std::vector<doc::ChannelRef> isolatedCurves() const;
    /// The listed channels whose box is checked (and, while some are picked in the list, only
    /// the picked ones): the curves the graph draws and edits.
    std::vector<doc::ChannelRef> shownCurves() const;
    bool isShown(const doc::ChannelRef &channel) const;

    const std::vector<doc::KeyRef> &selectedKeys() const { return m_selectedKeys; }
    /// Keys that do not exist or belong to hidden curves are dropped.
    void setSelectedKeys(std::vector<doc::KeyRef> keys);

    /// Each curve's key value range shown as −1..1.
    bool isNormalised() const { return m_normalised; }
    void setNormalised(bool normalised);
    void frameAll();
    void frameSelected();
    void deleteSelectedKeys();

    QAction *tangentAction(anim::TangentType type) const;
    /// Maya's Break and Unify Tangents on the selected keys: broken handles are dragged one at a
    /// time; unify turns both to one direction and makes them turn together again.
    QAction *breakTangentsAction() const { return m_breakTangents; }
    QAction *unifyTangentsAction() const { return m_unifyTangents; }
    QAction *preInfinityAction(anim::InfinityType type) const;
    QAction *postInfinityAction(anim::InfinityType type) const;
    /// Checkable: checked when every curve of the selected keys is weighted.
    QAction *weightedAction() const { return m_weighted; }
    QAction *normaliseAction() const { return m_normalise; }
    QAction *frameAllAction() const { return m_frameAll; }
    QAction *frameSelectedAction() const { return m_frameSelected; }
    QAction *deleteKeysAction() const { return m_deleteKeys; }
    /// Checkable, checked at first: dragged and typed key frames snap to whole frames.
    QAction *snapAction() const { return m_snap; }
    bool snapsToFrames() const;

signals:
    /// An edit was refused; `message` says why, for the status bar.
    void editRefused(const QString &message);
    void selectedKeysChanged();

protected:
    /// The list is fitted to its names again once the editor has its real size (it is filled
    /// before the window lays its docks out).
    void resizeEvent(QResizeEvent *event) override;

private:
    friend class GraphCanvas;

    void buildActions();
    void rebuildChannels();
    void updateLabels();
    void fitListToNames();
    void onSceneChanged(const doc::ChangeEvent &event);
    void onItemChanged(QListWidgetItem *item);
    void pruneSelection();
    void followKeys(const doc::ChannelRef &changed);
    void updateActions();
    void updateFields();
    /// The frame (or value) every selected key has, or nothing.
    std::optional<double> sharedNumber(bool frame) const;
    void commitField(bool frame);
    std::vector<doc::ChannelRef> selectedCurves() const;
    void setTangentType(anim::TangentType type);
    void setTangentsBroken(bool broken);
    void setInfinity(bool pre, anim::InfinityType type);
    void setWeighted(bool weighted);
    /// Pushes one edit (through `step` for a drag's); a refused one is reported through
    /// editRefused() when `report` is set.
    bool push(doc::SceneCommand *command, bool report = true, doc::DragStep *step = nullptr);

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    QListWidget *m_channelList = nullptr;
    QSplitter *m_splitter = nullptr; ///< the curve list and the graph
    GraphCanvas *m_canvas = nullptr;
    std::vector<doc::ChannelRef> m_channels;
    /// Unchecked channels, remembered while their node stays selected or comes back.
    std::vector<doc::ChannelRef> m_hidden;
    std::vector<doc::KeyRef> m_selectedKeys;
    /// Where each selected key was in its curve when it was selected (follows undo and redo).
    struct KeySlot {
        std::size_t index;
        std::size_t curveSize;
    };
    std::vector<KeySlot> m_selectedSlots;
    bool m_normalised = false;
    bool m_updatingList = false;
    bool m_editing = false; ///< inside push(): the editor fixes its key selection itself

    std::map<anim::TangentType, QAction *> m_tangentActions;
    std::map<anim::InfinityType, QAction *> m_preActions;
    std::map<anim::InfinityType, QAction *> m_postActions;
    QAction *m_breakTangents = nullptr;
    QAction *m_unifyTangents = nullptr;
    QAction *m_weighted = nullptr;
    QAction *m_normalise = nullptr;
    QAction *m_frameAll = nullptr;
    QAction *m_frameSelected = nullptr;
    QAction *m_deleteKeys = nullptr;
    QAction *m_snap = nullptr;
    TimelineNumberField *m_frameField = nullptr;
    TimelineNumberField *m_valueField = nullptr;
    double m_shownFrame = 0.0;
    double m_shownValue = 0.0;
};

} // namespace fourveo::ui
