// 4D navigation: edits of the scene's active 4D camera, like any other edit of a node's
// channels (undoable, keyed with auto-key or when the camera is animated).
//
// The camera's local matrix is T·R (node.h). Moving the hyperplane by δ along view w moves the
// camera along its own w axis: T' = T + δ·R·e_w. Turning the view in the plane (a, w) turns the
// camera about its origin in its own frame: R' = R·R_aw(θ), so the view turns by −θ.
#include "viewport_private.h"

#include <fourveo/anim/rotor_track.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/channel_edit.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/math/transform.h>

namespace fourveo::viewport {

namespace {

constexpr doc::Channel kTranslate[] = {doc::Channel::Tx, doc::Channel::Ty, doc::Channel::Tz,
                                       doc::Channel::Tw};
using doc::kRotationChannels;

} // namespace

doc::NodeId ViewportPrivate::ensureCamera() {
    if (scene.activeCamera() != doc::kNoNode)
        return scene.activeCamera();
    // The new camera is the default one (From (0,0,0,2), To 0: the identity view), so the
    // picture does not change; the first camera of a scene becomes active by itself.
    auto *add = new doc::AddNodeCommand(scene, doc::NodeType::Camera4, "camera4d");
    std::string error;
    if (!scene.push(add, &error)) {
        message = QString::fromStdString(error);
        return doc::kNoNode;
    }
    const doc::NodeId id = add->nodeId();
    if (scene.activeCamera() != id &&
        !scene.push(new doc::SetActiveCameraCommand(scene, id), &error)) {
        message = QString::fromStdString(error);
        return doc::kNoNode;
    }
    drag.reset();
    emit q.announced(Viewport::tr("Created the 4D camera %1, which 4D navigation moves: a shape's "
                                  "marker is red above its hyperplane, blue below, white on it")
                         .arg(QString::fromStdString(scene.node(id)->name())));
    return id;
}

QString ViewportPrivate::cameraEditText(int kind, const doc::Node &camera) const {
    const QString name = QString::fromStdString(camera.name());
    if (kind == ShiftW)
        return Viewport::tr("Move %1 along w").arg(name);
    const char *plane = kind == TurnXW ? "xw" : kind == TurnYW ? "yw" : "zw";
    return Viewport::tr("Turn %1 (%2)").arg(name, QLatin1String(plane));
}

bool ViewportPrivate::editCamera(int kind, double amount, doc::DragStep &step) {
    if (!std::isfinite(amount))
        return false;
    const doc::NodeId id = ensureCamera();
    const doc::Node *camera = scene.node(id);
    if (!camera)
        return false;
    const double frame = scene.currentFrame();
    Vec4 t;
    PlaneAngles angles;
    for (int i = 0; i < 4; ++i)
        t[i] = camera->valueAt(kTranslate[i], frame);
    for (int i = 0; i < 6; ++i)
        angles[std::size_t(i)] = degToRad(camera->valueAt(kRotationChannels[i], frame));
    // A camera in rotor mode turns on its rotor track while it has keys (Set Key makes the
    // first); otherwise its rotation is still the channels' (node.h).
    const bool rotor = doc::rotationFollowsRotor(*camera, doc::keyingFor(autoKey));
    const Rotor4 orientation = camera->orientationAt(frame);
    std::string error;
    if (rotor && kind != ShiftW) {
        const Plane plane = kind == TurnXW ? Plane::XW : kind == TurnYW ? Plane::YW : Plane::ZW;
        const Rotor4 turned = orientation * Rotor4::fromPlaneAngle(plane, degToRad(amount));
        doc::ShownValues shown;
        shown.orientations.push_back({id, turned});
        auto *command = new doc::SetShownValuesCommand(scene, shown, doc::keyingFor(autoKey));
        command->setText(cameraEditText(kind, *camera));
        if (!step.push(scene, command, &error)) {
            message = QString::fromStdString(error);
            updateHeadsUp();
            return false;
        }
        return true;
    }

    std::vector<doc::Channel> channels;
    std::vector<double> values;
    if (kind == ShiftW) {
        t += amount * orientation.toMatrix().col(3);
        for (int i = 0; i < 4; ++i) {
            channels.push_back(kTranslate[i]);
            values.push_back(t[i]);
        }
    } else {
        const Plane plane = kind == TurnXW ? Plane::XW : kind == TurnYW ? Plane::YW : Plane::ZW;
        const PlaneAngles turned = viz::rotateAfterDrag(angles, plane, degToRad(amount));
        for (int i = 0; i < 6; ++i) {
            channels.push_back(kRotationChannels[i]);
            values.push_back(radToDeg(turned[std::size_t(i)]));
        }
    }
    auto *command = new doc::SetShownValuesCommand(scene, doc::shownValues(id, channels, values),
                                                   doc::keyingFor(autoKey));
    command->setText(cameraEditText(kind, *camera));
    if (!step.push(scene, command, &error)) {
        message = QString::fromStdString(error);
        updateHeadsUp();
        return false;
    }
    return true;
}

double ViewportPrivate::hyperplaneOffset() const {
    // The camera's world frame is the inverse of the view; the hyperplane passes through its
    // origin To, and its offset along its own w axis is To · w.
    const Mat5 world = inverseAffine(evaluated.view);
    const Vec4 to = world.topRightCorner<4, 1>();
    const Vec4 w = world.topLeftCorner<4, 4>().col(3).normalized();
    const double offset = to.dot(w);
    return std::abs(offset) < 5e-13 ? 0.0 : offset;
}

} // namespace fourveo::viewport
