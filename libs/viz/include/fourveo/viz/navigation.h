#pragma once
// 3D navigation of a viewport's Camera3 (docs/architecture.md, "The studio's conventions"): tumble,
// track and dolly as free functions on the camera, framing a box or a sphere (F frame selected, A
// frame all), and the keymap presets as data: which mouse button and modifiers do what. Qt's enums
// come from QtCore's qnamespace.h only (no Widgets).
#include <fourveo/viz/camera3.h>
#include <fourveo/viz/frame_geometry.h>

#include <QtCore/qnamespace.h>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace fourveo::viz {

// ---- camera moves -------------------------------------------------------------------------

/// Orbits the eye about the target: yaw about world +y, pitch clamped to [−89.9°, 89.9°] (the
/// turntable tumble of Maya and Blender). The distance and the target do not change.
void tumble(Camera3 &camera, double yawDeltaDegrees, double pitchDeltaDegrees);
/// Moves target and eye together so that a point at the target's depth follows the cursor by
/// (dxPixels right, dyPixels down) in a viewport `viewportHeight` pixels high.
void track(Camera3 &camera, double dxPixels, double dyPixels, double viewportHeight);
/// Moves the eye towards the target: distance ·= exp(−amount) (amount > 0 goes closer), kept in
/// [kMinDistance, kMaxDistance]. The target does not move; near/far follow the distance
/// (distance / 200 and distance · 200).
void dolly(Camera3 &camera, double amount);

constexpr double kMinDistance = 1e-3;
constexpr double kMaxDistance = 1e5;

// ---- framing ------------------------------------------------------------------------------

/// An axis-aligned box; empty until a point is added.
struct Bounds3 {
    Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());
    bool empty() const { return !(min.x() <= max.x()); }
    void add(const Vec3 &p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    void add(const Bounds3 &b) {
        if (!b.empty()) {
            add(b.min);
            add(b.max);
        }
    }
    Vec3 centre() const { return (min + max) / 2; }
};

/// Bounds of the mesh positions of the given objects (all objects when
/// `ids` is empty, so "frame selected" with nothing selected frames all, as in Maya). Non-finite
/// positions are skipped.
Bounds3 boundsOf(const FrameGeometry &geometry, const std::vector<doc::NodeId> &ids = {});

/// Points the camera at the sphere's centre and sets the distance so that the whole sphere,
/// enlarged by `margin`, is inside both the vertical and the horizontal field of view. Keeps
/// yaw and pitch; near/far follow the new distance. A radius below kMinFrameRadius (a point)
/// frames a sphere of kMinFrameRadius. Returns false (camera unchanged) for non-finite input.
bool frameSphere(Camera3 &camera, const Vec3 &centre, double radius, double aspect,
                 double margin = 1.1);
/// frameSphere of the box's circumscribed sphere; false (camera unchanged) for an empty box.
bool frameBounds(Camera3 &camera, const Bounds3 &bounds, double aspect, double margin = 1.1);

constexpr double kMinFrameRadius = 0.05;

// ---- keymaps ------------------------------------------------------------------------------

enum class NavAction { None, Tumble, Track, Dolly };
enum class KeymapPreset { Maya, Blender };

struct DragBinding {
    Qt::MouseButton button = Qt::NoButton;
    Qt::KeyboardModifiers modifiers; ///< exactly these (Keypad is ignored when matching)
    NavAction action = NavAction::None;
};

struct KeyBinding {
    int key = 0;                     ///< a Qt::Key
    Qt::KeyboardModifiers modifiers; ///< exactly these (Keypad is ignored when matching)
    enum class Action { FrameSelected, FrameAll } action = Action::FrameSelected;
};

struct Keymap {
    std::string name; ///< "Maya", "Blender"
    std::vector<DragBinding> drags;
    std::vector<KeyBinding> keys;
    double tumbleDegreesPerPixel = 0.4;
    /// Dolly drag: amount = dollyPerPixel·(dollyDx·dx + dollyDy·dy), dx right, dy down.
    double dollyPerPixel = 0.005;
    double dollyDx = 1, dollyDy = 1;
    /// Wheel: amount = wheelDollyPerStep per 120 units of QWheelEvent::angleDelta().y().
    double wheelDollyPerStep = 0.15;
};

/// Maya (default): Alt+LMB tumble, Alt+MMB track, Alt+RMB dolly (drag right or down: closer),
/// wheel dolly, F frame selected, A frame all.
/// Blender: MMB orbit, Shift+MMB pan, Ctrl+MMB zoom (drag up: closer), wheel zoom, keypad
/// period frame selected, Home frame all.
const Keymap &keymap(KeymapPreset preset);
const char *keymapPresetName(KeymapPreset preset);
std::optional<KeymapPreset> keymapPresetFromName(const std::string &name);

/// What a drag with this button and these modifiers does (None when nothing is bound).
NavAction dragAction(const Keymap &keymap, Qt::MouseButton button, Qt::KeyboardModifiers modifiers);
/// The key binding for a key press, or null.
const KeyBinding *keyAction(const Keymap &keymap, int key, Qt::KeyboardModifiers modifiers);

/// Applies one mouse move of a drag bound to `action` (dx right, dy down, in pixels).
void applyDrag(Camera3 &camera, const Keymap &keymap, NavAction action, double dxPixels,
               double dyPixels, double viewportHeight);
/// Applies a wheel turn (QWheelEvent::angleDelta().y(): +120 per step away from the user, which
/// dollies closer).
void applyWheel(Camera3 &camera, const Keymap &keymap, double angleDeltaY);

} // namespace fourveo::viz
