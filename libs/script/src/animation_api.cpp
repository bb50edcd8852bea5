// Animation beyond values and keys: deleting keys, tangent types, infinity, rotor keys and the
// rotation mode, each one document command.
#include "handles.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/math/rotor4.h>

#include <cmath>
#include <numbers>

using namespace fourveo;
using script::fail;
using script::pushCommand;

namespace {

constexpr double kKeyTolerance = 1e-6;

// The node, its channel and that channel's curve, or an error (no such node, attribute or curve).
bool resolveCurve(const fv_scene *scene, fv_node_id id, const char *attribute,
                  doc::Channel &channel, const anim::Curve *&curve) {
    const doc::Node *node = nullptr;
    if (!script::resolveChannel(scene, id, attribute, node, channel))
        return false;
    curve = node->curve(channel);
    if (!curve)
        return fail(node->name() + "." + attribute + " has no keys", false);
    return true;
}

// The key of `curve` at `frame`, or an error naming the frames there are.
const anim::Key *keyAt(const anim::Curve &curve, const char *attribute, double frame) {
    for (const anim::Key &key : curve.keys())
        if (std::abs(key.frame - frame) <= kKeyTolerance)
            return &key;
    std::string frames;
    for (const anim::Key &key : curve.keys())
        frames += (frames.empty() ? "" : ", ") + std::to_string(key.frame);
    return fail(std::string(attribute) + ": no key at frame " + std::to_string(frame) +
                    " (keys at " + frames + ")",
                static_cast<const anim::Key *>(nullptr));
}

// A name of the scene format, or an error listing the names; null stays unset.
template <typename T, typename FromName>
bool optionalName(const char *name, const char *what, FromName fromName, std::optional<T> &out) {
    if (!name)
        return true;
    out = fromName(name);
    if (!out)
        return fail(std::string("no ") + what + " '" + name + "'", false);
    return true;
}

// The attribute's key at `frame` with its channel, or null with the error set.
const anim::Key *keyOf(const fv_scene *scene, fv_node_id id, const char *attribute, double frame,
                       doc::Channel &channel) {
    const anim::Curve *curve = nullptr;
    if (!resolveCurve(scene, id, attribute, channel, curve))
        return nullptr;
    return keyAt(*curve, attribute, frame);
}

} // namespace

extern "C" {

int fv_node_delete_key(fv_scene *scene, fv_node_id node, const char *attribute, double frame) {
    doc::Channel channel{};
    const anim::Key *key = keyOf(scene, node, attribute, frame, channel);
    if (!key)
        return -1;
    return pushCommand(scene, new doc::DeleteKeysCommand(*scene->scene,
                                                         {doc::KeyRef{node, channel, key->frame}}))
               ? 0
               : -1;
}

int fv_node_set_tangents(fv_scene *scene, fv_node_id node, const char *attribute, double frame,
                         const char *inType, const char *outType) {
    doc::Channel channel{};
    const anim::Key *key = keyOf(scene, node, attribute, frame, channel);
    if (!key)
        return -1;
    doc::TangentChange change;
    if (!optionalName(inType, "tangent type", anim::tangentTypeFromName, change.inType) ||
        !optionalName(outType, "tangent type", anim::tangentTypeFromName, change.outType))
        return -1;
    return pushCommand(scene, new doc::SetTangentsCommand(
                                  *scene->scene, {doc::KeyRef{node, channel, key->frame}}, change))
               ? 0
               : -1;
}

int fv_node_tangents(const fv_scene *scene, fv_node_id node, const char *attribute, double frame,
                     const char **inType, const char **outType) {
    doc::Channel channel{};
    const anim::Key *key = keyOf(scene, node, attribute, frame, channel);
    if (!key)
        return -1;
    // The names are string literals (key.cpp): their views end in a NUL.
    *inType = anim::tangentTypeName(key->in.type).data();
    *outType = anim::tangentTypeName(key->out.type).data();
    return 0;
}

int fv_node_set_infinity(fv_scene *scene, fv_node_id node, const char *attribute, const char *pre,
                         const char *post) {
    doc::Channel channel{};
    const anim::Curve *curve = nullptr;
    if (!resolveCurve(scene, node, attribute, channel, curve))
        return -1;
    std::optional<anim::InfinityType> before, after;
    if (!optionalName(pre, "infinity", anim::infinityTypeFromName, before) ||
        !optionalName(post, "infinity", anim::infinityTypeFromName, after))
        return -1;
    return pushCommand(scene, new doc::SetInfinityCommand(
                                  *scene->scene, {doc::ChannelRef{node, channel}}, before, after))
               ? 0
               : -1;
}

int fv_node_infinity(const fv_scene *scene, fv_node_id node, const char *attribute,
                     const char **pre, const char **post) {
    doc::Channel channel{};
    const anim::Curve *curve = nullptr;
    if (!resolveCurve(scene, node, attribute, channel, curve))
        return -1;
    *pre = anim::infinityTypeName(curve->preInfinity()).data();
    *post = anim::infinityTypeName(curve->postInfinity()).data();
    return 0;
}

int fv_node_set_rotor_key(fv_scene *scene, fv_node_id node, double frame,
                          const double *planeAnglesDegrees) {
    if (!script::findNode(scene, node))
        return -1;
    PlaneAngles radians{};
    for (std::size_t i = 0; i < radians.size(); ++i) {
        if (!std::isfinite(planeAnglesDegrees[i]))
            return fail(std::string("rotor key: an angle is not a number"), -1);
        radians[i] = planeAnglesDegrees[i] * std::numbers::pi / 180.0;
    }
    return pushCommand(scene, new doc::SetRotorKeyCommand(*scene->scene, node, frame,
                                                          Rotor4::fromPlaneAngles(radians)))
               ? 0
               : -1;
}

int fv_node_delete_rotor_key(fv_scene *scene, fv_node_id id, double frame) {
    const doc::Node *node = script::findNode(scene, id);
    if (!node)
        return -1;
    const anim::RotorTrack *track = node->rotorTrack();
    if (track)
        for (const anim::RotorKey &key : track->keys())
            if (std::abs(key.frame - frame) <= kKeyTolerance)
                return pushCommand(scene,
                                   new doc::DeleteRotorKeysCommand(*scene->scene, id, {key.frame}))
                           ? 0
                           : -1;
    return fail(node->name() + ": no rotor key at frame " + std::to_string(frame), -1);
}

size_t fv_node_rotor_key_frames(const fv_scene *scene, fv_node_id id, double *out,
                                size_t capacity) {
    const doc::Node *node = script::findNode(scene, id);
    const anim::RotorTrack *track = node ? node->rotorTrack() : nullptr;
    if (!track)
        return 0;
    for (std::size_t i = 0; i < track->size() && i < capacity; ++i)
        out[i] = track->keys()[i].frame;
    return track->size();
}

int fv_node_orientation(const fv_scene *scene, fv_node_id id, double frame, double *matrix) {
    const doc::Node *node = script::findNode(scene, id);
    if (!node)
        return -1;
    const Mat4 rotation = node->orientationAt(frame).toMatrix();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            matrix[r * 4 + c] = rotation(r, c);
    return 0;
}

const char *fv_node_rotation_mode(const fv_scene *scene, fv_node_id id) {
    const doc::Node *node = script::findNode(scene, id);
    return node ? doc::rotationModeName(node->rotationMode()).data() : nullptr;
}

int fv_node_set_rotation_mode(fv_scene *scene, fv_node_id id, const char *mode) {
    if (!script::findNode(scene, id))
        return -1;
    const std::optional<doc::RotationMode> found = doc::rotationModeFromName(mode ? mode : "");
    if (!found)
        return fail("no rotation mode '" + std::string(mode ? mode : "") + "' (euler or rotor)",
                    -1);
    return pushCommand(scene, new doc::SetRotationModeCommand(*scene->scene, id, *found)) ? 0 : -1;
}

} // extern "C"
