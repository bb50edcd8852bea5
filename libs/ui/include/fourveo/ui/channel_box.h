#pragma once
// The attribute editor as Maya's channel box: the current node's name (typing renames it, one
// undo step), one row per channel it
// has with its value at the scene's current frame, and the 4D shape's generator parameters.
// Every edit is one undo step on the scene's stack; with several nodes selected an edit goes to
// each selected node that has the channel, while the rows show the current node.
//
// Rows (the channels, labelled with channelLabel()): numbers as line edits (a typed value follows
// the document's rule, channel_edit.h: a static value, a key on an animated channel with auto
// key on, else a "changed, not keyed" value until S or a frame change; invalid text is refused),
// flags as check boxes, the display mode as a combo box, the colour as a swatch that opens a
// colour dialog (the four colour channels in one step), followed by the four colour numbers.
// Middle-drag on a channel's name is the virtual slider (see virtualSliderStep()). The row tint
// says keyed (has a curve), key at the current frame, changed not keyed, or locked. The context menu on selected
// rows: Set Key, Delete Key, Break Connection, Lock and Unlock. Lock and Unlock are document
// edits (SetChannelLocksCommand, one undo step, saved with the scene); a locked channel is
// read-only here and every command refuses to change it. The rotation channels of a node turned
// by its rotor track show as locked too (they do not move it).
#include <fourveo/document/channels.h>

#include <QColor>
#include <QWidget>

#include <memory>

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc

namespace fourveo::sdk {
class PluginRegistry;
}

class QAction;

namespace fourveo::ui {

/// The virtual slider's change per pixel of horizontal drag: distances and factors 0.01, angles
/// 0.5 degrees, colour components 0.01; Ctrl makes it 10 times finer, Shift 10 times coarser.
/// Flags and enums do not slide (0).
double virtualSliderStep(doc::ValueKind kind, Qt::KeyboardModifiers modifiers);

class ChannelBox : public QWidget {
    Q_OBJECT
public:
    /// Both must outlive the channel box.
    ChannelBox(doc::Scene &scene, doc::SelectionModel &selection, QWidget *parent = nullptr);
    ~ChannelBox() override;

    /// Where the shape parameters' labels and ranges come from (the generators' declarations);
    /// without one the box shows the parameters the shape stores, by id, unbounded. Not owned.
    void setPluginRegistry(const sdk::PluginRegistry *registry);

    /// Set Key on the channels selected in the box (Maya's "Key Selected"), for menus: keys the
    /// current node's selected channels at the current frame, one undo step.
    QAction *setKeyOnSelectedChannelsAction() const;

    /// The channel shows as locked: locked in the document, or turned by the rotor track.
    bool isLocked(doc::NodeId node, doc::Channel channel) const;

    /// Auto key (the studio's Animate > Auto Key): edits key the animated channels they change.
    void setAutoKey(bool on);
    bool autoKey() const;

    /// The row tints (name cell and editor background).
    static QColor keyedColor();
    static QColor keyOnFrameColor();
    static QColor lockedColor();
    /// Changed at this frame, not keyed (Blender's orange field).
    static QColor unkeyedColor();

signals:
    /// An edit was refused: the message says why (also shown in the box until the next edit).
    void editRefused(const QString &message);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace fourveo::ui
