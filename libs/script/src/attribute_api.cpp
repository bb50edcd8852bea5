// Attributes: reading them at any real frame, setting them as Maya's setAttr does, keys and locks.
#include "handles.h"

#include <fourveo/anim/curve.h>
#include <fourveo/document/animation_commands.h>
#include <fourveo/document/channel_edit.h>

using namespace fourveo;
using script::fail;
using script::pushCommand;

namespace fourveo::script {

bool resolveChannel(const fv_scene *scene, fv_node_id id, const char *attribute,
                    const doc::Node *&node, doc::Channel &channel) {
    node = findNode(scene, id);
    if (!node)
        return false;
    const std::optional<doc::Channel> found = doc::channelFromName(attribute ? attribute : "");
    if (!found || !node->hasChannel(*found))
        return fail(node->name() + ": no attribute '" + std::string(attribute ? attribute : "") +
                        "' on a " + std::string(doc::nodeTypeName(node->type())),
                    false);
    channel = *found;
    return true;
}

} // namespace fourveo::script

extern "C" {

int fv_node_get(const fv_scene *scene, fv_node_id id, const char *attribute, double frame,
                double *value) {
    const doc::Node *node = nullptr;
    doc::Channel channel{};
    if (!script::resolveChannel(scene, id, attribute, node, channel))
        return -1;
    *value = node->valueAt(channel, frame);
    return 0;
}

int fv_node_set(fv_scene *scene, fv_node_id id, const char *attribute, double value) {
    const doc::Node *node = nullptr;
    doc::Channel channel{};
    if (!script::resolveChannel(scene, id, attribute, node, channel))
        return -1;
    doc::ShownValues shown;
    shown.channels.push_back({doc::ChannelRef{id, channel}, value});
    std::string error;
    if (!doc::setShownValues(*scene->scene, shown, doc::Keying::Off, &error))
        return fail(error, -1);
    return 0;
}

int fv_node_set_key(fv_scene *scene, fv_node_id id, const char *attribute, double frame,
                    double value) {
    const doc::Node *node = nullptr;
    doc::Channel channel{};
    if (!script::resolveChannel(scene, id, attribute, node, channel))
        return -1;
    return pushCommand(scene, new doc::SetKeysCommand(*scene->scene,
                                                      {doc::KeySpec{id, channel, frame, value}}))
               ? 0
               : -1;
}

size_t fv_node_key_frames(const fv_scene *scene, fv_node_id id, const char *attribute, double *out,
                          size_t capacity) {
    const doc::Node *node = nullptr;
    doc::Channel channel{};
    if (!script::resolveChannel(scene, id, attribute, node, channel))
        return 0;
    const anim::Curve *curve = node->curve(channel);
    if (!curve)
        return 0;
    const auto &keys = curve->keys();
    for (std::size_t i = 0; i < keys.size() && i < capacity; ++i)
        out[i] = keys[i].frame;
    return keys.size();
}

int fv_node_locked(const fv_scene *scene, fv_node_id id, const char *attribute) {
    const doc::Node *node = nullptr;
    doc::Channel channel{};
    if (!script::resolveChannel(scene, id, attribute, node, channel))
        return -1;
    return node->isLocked(channel) ? 1 : 0;
}

int fv_node_set_locked(fv_scene *scene, fv_node_id id, const char *attribute, int locked) {
    const doc::Node *node = nullptr;
    doc::Channel channel{};
    if (!script::resolveChannel(scene, id, attribute, node, channel))
        return -1;
    return pushCommand(scene, new doc::SetChannelLocksCommand(
                                  *scene->scene, {doc::ChannelRef{id, channel}}, locked != 0))
               ? 0
               : -1;
}

} // extern "C"
