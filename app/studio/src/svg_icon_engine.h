#pragma once
// The studio's icons (resources/icons/*.svg), drawn with QSvgRenderer at whatever size a widget
// asks for. Qt could draw them through its SVG icon-engine plugin, but then nothing in the
// program's binary would show that it needs QtSvg: the linker drops the unused library, so
// dpkg-shlibdeps would leave libqt6svg6 (which has the plugin) out of the package's Depends
// and a bare system would show no icons (docs/packaging.md).

#include <QIcon>
#include <QString>

namespace fourveo::studio {

/// The SVG file at `path` (a resource or a file) as an icon; disabled and selected pixmaps are
/// made from it by the style, as for any pixmap icon.
QIcon svgIcon(const QString &path);

} // namespace fourveo::studio
