#pragma once
// What a program that shows viewports sets up before it creates its QApplication.

namespace fourveo::viewport {

/// Picks Qt3D's OpenGL renderer unless QT3D_RENDERER names another (Qt 6.4's default RHI
/// renderer crashes on Xvfb's software GL, docs/architecture.md), and Qt's offscreen platform
/// when the command line asks only for --help or --version (-h, -v, --help-all) and no platform
/// is set, so those work without a display: over ssh, and when help2man makes the man pages.
void prepareProcessEnvironment(int argc, const char *const *argv);

} // namespace fourveo::viewport
