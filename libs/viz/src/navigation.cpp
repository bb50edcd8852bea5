#include <fourveo/viz/navigation.h>

#include <algorithm>
#include <cmath>

namespace fourveo::viz {

namespace {

constexpr double kMaxPitch = 89.9;

/// Near and far planes around the orbit distance: a ratio of 4·10⁴ keeps a 24-bit depth buffer
/// precise at the target while the ground grid and framed objects stay inside.
void followDistance(Camera3 &camera) {
    camera.nearPlane = camera.distance / 200;
    camera.farPlane = camera.distance * 200;
}

Qt::KeyboardModifiers withoutKeypad(Qt::KeyboardModifiers m) {
    return m & ~Qt::KeyboardModifiers(Qt::KeypadModifier);
}

Keymap makeMaya() {
    Keymap k;
    k.name = "Maya";
    k.drags = {{Qt::LeftButton, Qt::AltModifier, NavAction::Tumble},
               {Qt::MiddleButton, Qt::AltModifier, NavAction::Track},
               {Qt::RightButton, Qt::AltModifier, NavAction::Dolly}};
    k.keys = {{Qt::Key_F, Qt::NoModifier, KeyBinding::Action::FrameSelected},
              {Qt::Key_A, Qt::NoModifier, KeyBinding::Action::FrameAll}};
    k.dollyDx = 1;
    k.dollyDy = 1;
    return k;
}

Keymap makeBlender() {
    Keymap k;
    k.name = "Blender";
    k.drags = {{Qt::MiddleButton, Qt::NoModifier, NavAction::Tumble},
               {Qt::MiddleButton, Qt::ShiftModifier, NavAction::Track},
               {Qt::MiddleButton, Qt::ControlModifier, NavAction::Dolly}};
    k.keys = {{Qt::Key_Period, Qt::NoModifier, KeyBinding::Action::FrameSelected},
              {Qt::Key_Home, Qt::NoModifier, KeyBinding::Action::FrameAll}};
    k.dollyDx = 0;
    k.dollyDy = -1; // Blender zooms in when the mouse moves up
    return k;
}

} // namespace

void tumble(Camera3 &camera, double yawDeltaDegrees, double pitchDeltaDegrees) {
    if (!std::isfinite(yawDeltaDegrees) || !std::isfinite(pitchDeltaDegrees))
        return;
    camera.yawDegrees = std::remainder(camera.yawDegrees + yawDeltaDegrees, 360.0);
    camera.pitchDegrees =
        std::clamp(camera.pitchDegrees + pitchDeltaDegrees, -kMaxPitch, kMaxPitch);
}

void track(Camera3 &camera, double dxPixels, double dyPixels, double viewportHeight) {
    if (!std::isfinite(dxPixels) || !std::isfinite(dyPixels))
        return;
    const double perPixel = camera.worldPerPixel(camera.distance, viewportHeight);
    // The scene follows the cursor, so the camera moves the other way.
    camera.target += perPixel * (-dxPixels * camera.right() + dyPixels * camera.up());
}

void dolly(Camera3 &camera, double amount) {
    if (!std::isfinite(amount))
        return;
    camera.distance = std::clamp(camera.distance * std::exp(-amount), kMinDistance, kMaxDistance);
    followDistance(camera);
}

Bounds3 boundsOf(const FrameGeometry &geometry, const std::vector<doc::NodeId> &ids) {
    Bounds3 b;
    for (const ObjectGeometry &object : geometry.objects) {
        if (!ids.empty() && std::find(ids.begin(), ids.end(), object.id) == ids.end())
            continue;
        for (const TriMesh3 *mesh : {&object.mesh, &object.section})
            for (const Vec3 &p : mesh->positions)
                if (p.allFinite())
                    b.add(p);
    }
    return b;
}

bool frameSphere(Camera3 &camera, const Vec3 &centre, double radius, double aspect, double margin) {
    if (!centre.allFinite() || !std::isfinite(radius) || !std::isfinite(margin) || !(margin > 0))
        return false;
    if (!(aspect > 0) || !std::isfinite(aspect))
        aspect = 1;
    const double r = std::max(radius, kMinFrameRadius) * margin;
    // A sphere is inside a view cone of half-angle a when its centre is r / sin a away.
    const double halfY = degToRad(camera.fovYDegrees) / 2;
    const double halfX = std::atan(std::tan(halfY) * aspect);
    const double distance = r / std::sin(std::min(halfX, halfY));
    if (!std::isfinite(distance))
        return false;
    camera.target = centre;
    camera.distance = std::clamp(distance, kMinDistance, kMaxDistance);
    followDistance(camera);
    return true;
}

bool frameBounds(Camera3 &camera, const Bounds3 &bounds, double aspect, double margin) {
    if (bounds.empty())
        return false;
    return frameSphere(camera, bounds.centre(), (bounds.max - bounds.min).norm() / 2, aspect,
                       margin);
}

const Keymap &keymap(KeymapPreset preset) {
    static const Keymap maya = makeMaya(), blender = makeBlender();
    return preset == KeymapPreset::Blender ? blender : maya;
}

const char *keymapPresetName(KeymapPreset preset) {
    return preset == KeymapPreset::Blender ? "Blender" : "Maya";
}

std::optional<KeymapPreset> keymapPresetFromName(const std::string &name) {
    for (const KeymapPreset p : {KeymapPreset::Maya, KeymapPreset::Blender})
        if (name == keymapPresetName(p))
            return p;
    return std::nullopt;
}

NavAction dragAction(const Keymap &keymap, Qt::MouseButton button,
                     Qt::KeyboardModifiers modifiers) {
    for (const DragBinding &b : keymap.drags)
        if (b.button == button && b.modifiers == withoutKeypad(modifiers))
            return b.action;
    return NavAction::None;
}

const KeyBinding *keyAction(const Keymap &keymap, int key, Qt::KeyboardModifiers modifiers) {
    for (const KeyBinding &b : keymap.keys)
        if (b.key == key && b.modifiers == withoutKeypad(modifiers))
            return &b;
    return nullptr;
}

void applyDrag(Camera3 &camera, const Keymap &keymap, NavAction action, double dxPixels,
               double dyPixels, double viewportHeight) {
    switch (action) {
    case NavAction::Tumble:
        // Drag right turns the scene right (the eye goes left); drag down shows more of the top.
        tumble(camera, -dxPixels * keymap.tumbleDegreesPerPixel,
               dyPixels * keymap.tumbleDegreesPerPixel);
        break;
    case NavAction::Track:
        track(camera, dxPixels, dyPixels, viewportHeight);
        break;
    case NavAction::Dolly:
        dolly(camera,
              keymap.dollyPerPixel * (keymap.dollyDx * dxPixels + keymap.dollyDy * dyPixels));
        break;
    case NavAction::None:
        break;
    }
}

void applyWheel(Camera3 &camera, const Keymap &keymap, double angleDeltaY) {
    dolly(camera, keymap.wheelDollyPerStep * angleDeltaY / 120.0);
}

} // namespace fourveo::viz
