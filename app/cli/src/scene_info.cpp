// fourveo-cli info SCENE.fourveo: what a scene holds and which channels are keyed.
#include "command.h"
#include "exit_codes.h"
#include "scene_files.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/document/channels.h>
#include <fourveo/document/scene.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

namespace fourveo::cli {

namespace {

struct KeyedChannel {
    std::string name; ///< channel name, or "rotor" for the rotor track
    std::size_t keys = 0;
    double first = 0, last = 0;
};

std::vector<KeyedChannel> keyedChannels(const doc::Node &node) {
    std::vector<KeyedChannel> list;
    for (int i = 0; i < doc::kChannelCount; ++i) {
        const doc::Channel c = doc::channelAt(i);
        const anim::Curve *curve = node.curve(c);
        if (!curve || curve->empty())
            continue;
        list.push_back({std::string(doc::channelInfo(c).name), curve->size(),
                        curve->keys().front().frame, curve->keys().back().frame});
    }
    if (const anim::RotorTrack *track = node.rotorTrack(); track && !track->empty())
        list.push_back(
            {"rotor", track->size(), track->keys().front().frame, track->keys().back().frame});
    return list;
}

std::string shapeText(const doc::Node &node) {
    if (node.type() == doc::NodeType::Object3) {
        if (!node.mesh3())
            return "no mesh";
        return std::to_string(node.mesh3()->positions.size()) + " vertices, " +
               std::to_string(node.mesh3()->triangles.size()) + " triangles";
    }
    if (node.type() != doc::NodeType::Shape4)
        return {};
    std::string text;
    if (node.shape().isImported()) {
        text = "imported mesh";
    } else {
        text = node.shape().generatorId;
        for (const auto &[name, value] : node.shape().parameters)
            text += " " + name + "=" + formatNumber(value);
    }
    if (node.mesh4())
        text += ", " + std::to_string(node.mesh4()->mesh().tetCount()) + " tetrahedra";
    else
        text += ", no mesh (generator missing)";
    const int mode = static_cast<int>(node.value(doc::Channel::DisplayMode));
    text += ", " + std::string(doc::displayModeName(static_cast<doc::DisplayMode>(mode)));
    return text;
}

/// "101 frames": the whole frames from start to end, counted in double precision and range-checked
/// before any conversion (an end of 1e20 is a valid scene, and a cast of it to an integer is
/// undefined). Beyond 2^53, where a double no longer counts every frame, the count is "about".
std::string wholeFramesText(const doc::TimeSettings &time) {
    const double count = std::floor(time.end) - std::ceil(time.start) + 1;
    if (!(count > 0))
        return "0 frames";
    constexpr double kExact = 9007199254740992.0; // 2^53
    if (count <= kExact) {
        const auto n = static_cast<unsigned long long>(count);
        return std::to_string(n) + (n == 1 ? " frame" : " frames");
    }
    return "about " + formatNumber(count) + " frames";
}

} // namespace

int reportScene(Context &context, const std::string &path, bool json) {
    LoadedScene loaded;
    if (const int code = loadSceneFile(context, "info", path, loaded); code != ExitOk)
        return code;
    const doc::Scene &scene = *loaded.scene;
    const doc::TimeSettings &time = scene.timeSettings();
    const doc::Node *camera = scene.node(scene.activeCamera());
    if (scene.activeCamera() == doc::kNoNode)
        camera = nullptr;

    // Depth first, like the outliner.
    std::vector<std::pair<const doc::Node *, int>> order, pending;
    for (std::size_t i = scene.root().childCount(); i-- > 0;)
        pending.push_back({scene.root().child(i), 0});
    while (!pending.empty()) {
        const auto item = pending.back();
        pending.pop_back();
        order.push_back(item);
        for (std::size_t i = item.first->childCount(); i-- > 0;)
            pending.push_back({item.first->child(i), item.second + 1});
    }
    std::size_t keyedCount = 0, keyedNodes = 0;
    double firstKey = std::numeric_limits<double>::infinity();
    double lastKey = -firstKey;
    std::size_t typeCounts[4] = {0, 0, 0, 0};
    for (const auto &[node, depth] : order) {
        ++typeCounts[static_cast<int>(node->type())];
        const auto keyed = keyedChannels(*node);
        keyedCount += keyed.size();
        keyedNodes += keyed.empty() ? 0 : 1;
        for (const auto &k : keyed) {
            firstKey = std::min(firstKey, k.first);
            lastKey = std::max(lastKey, k.last);
        }
    }

    if (json) {
        QJsonObject o;
        o["file"] = QString::fromStdString(path);
        o["kind"] = "scene";
        o["time"] = QJsonObject{{"start", time.start},
                                {"end", time.end},
                                {"fps", time.fps},
                                {"current", scene.currentFrame()}};
        o["activeCamera"] = camera ? QJsonValue(static_cast<qint64>(camera->id())) : QJsonValue();
        QJsonArray nodes;
        for (const auto &[node, depth] : order) {
            QJsonObject n;
            n["id"] = static_cast<qint64>(node->id());
            n["name"] = QString::fromStdString(node->name());
            n["type"] = QString::fromStdString(std::string(doc::nodeTypeName(node->type())));
            n["parent"] = node->parentId() == doc::kNoNode
                              ? QJsonValue()
                              : QJsonValue(static_cast<qint64>(node->parentId()));
            if (const std::string shape = shapeText(*node); !shape.empty())
                n["shape"] = QString::fromStdString(shape);
            QJsonArray keyed;
            for (const auto &k : keyedChannels(*node))
                keyed.append(QJsonObject{{"channel", QString::fromStdString(k.name)},
                                         {"keys", static_cast<qint64>(k.keys)},
                                         {"first", k.first},
                                         {"last", k.last}});
            n["keyed"] = keyed;
            nodes.append(n);
        }
        o["nodes"] = nodes;
        o["keyedChannels"] = static_cast<qint64>(keyedCount);
        if (keyedCount)
            o["keyRange"] = QJsonArray{firstKey, lastKey};
        std::cout << QJsonDocument(o).toJson(QJsonDocument::Indented).toStdString();
        return ExitOk;
    }

    std::string out;
    out += "file:          " + path + "\n";
    out += "kind:          Fourveo scene\n";
    out += "frames:        " + formatNumber(time.start) + " .. " + formatNumber(time.end) + " (" +
           wholeFramesText(time) + ") at " + formatNumber(time.fps) +
           " fps, current " + formatNumber(scene.currentFrame()) + "\n";
    out += "camera:        " +
           (camera ? "'" + camera->name() + "' (#" + std::to_string(camera->id()) + ")"
                   : std::string("none (view space is the world)")) +
           "\n";
    out += "nodes:         " + std::to_string(order.size()) + " (" + std::to_string(typeCounts[0]) +
           " groups, " + std::to_string(typeCounts[1]) + " 4D shapes, " +
           std::to_string(typeCounts[2]) + " 3D objects, " + std::to_string(typeCounts[3]) +
           " cameras)\n";
    out += "keyed:         " + std::to_string(keyedCount) + " channels on " +
           std::to_string(keyedNodes) + " nodes";
    if (keyedCount)
        out += ", keys from frame " + formatNumber(firstKey) + " to " + formatNumber(lastKey);
    out += "\ntree:\n";
    for (const auto &[node, depth] : order) {
        out += std::string(2 + 2 * static_cast<std::size_t>(depth), ' ') + node->name() + " (#" +
               std::to_string(node->id()) + ", " + std::string(doc::nodeTypeName(node->type()));
        if (const std::string shape = shapeText(*node); !shape.empty())
            out += ": " + shape;
        out += ")";
        if (node->value(doc::Channel::Visibility) < 0.5 && !node->curve(doc::Channel::Visibility))
            out += " hidden";
        const auto keyed = keyedChannels(*node);
        for (std::size_t i = 0; i < keyed.size(); ++i)
            out += (i ? ", " : " keyed: ") + keyed[i].name + " " + std::to_string(keyed[i].keys) +
                   " keys " + formatNumber(keyed[i].first) + ".." + formatNumber(keyed[i].last);
        out += "\n";
    }
    std::cout << out;
    return ExitOk;
}

} // namespace fourveo::cli
