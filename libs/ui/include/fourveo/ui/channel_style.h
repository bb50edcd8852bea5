#pragma once
// How the panels show a channel: its translated label and its colour. The outliner, the channel
// box, the graph editor and the timeline all use these, so a channel looks the same everywhere.
#include <fourveo/document/channels.h>

#include <QColor>
#include <QString>

namespace fourveo::ui {

/// "Translate X", "Rotate XW", … through tr() (context "fourveo::ui::Channels"), so the German
/// translation covers them; the document's own labels stay untranslated for files and the CLI.
QString channelLabel(doc::Channel channel);

/// The studio's colours (docs/architecture.md): translate and scale x red, y green, z blue, w
/// yellow; planes yz red, xz green, xy blue, xw yellow, zw cyan, yw magenta; shear as the plane it
/// shares axes with; colour channels their own colour; the rest a neutral grey.
QColor channelColor(doc::Channel channel);

} // namespace fourveo::ui
