#include <fourveo/document/key_frames.h>

#include <fourveo/document/change_event.h>
#include <fourveo/document/scene.h>

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>

#include <algorithm>

namespace fourveo::doc {

std::vector<double> keyFramesOf(const Scene &scene, const std::vector<NodeId> &nodes) {
    std::vector<double> frames;
    for (const NodeId id : nodes) {
        const Node *node = id == kNoNode ? nullptr : scene.node(id);
        if (!node)
            continue;
        for (const auto &curve : node->animation().curves)
            if (curve)
                for (const anim::Key &key : curve->keys())
                    frames.push_back(key.frame);
        if (const anim::RotorTrack *track = node->rotorTrack())
            for (const anim::RotorKey &key : track->keys())
                frames.push_back(key.frame);
    }
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    return frames;
}

bool affectsKeyFrames(const ChangeEvent &event, const std::vector<NodeId> &nodes) {
    using Kind = ChangeEvent::Kind;
    switch (event.kind) {
    case Kind::SceneReset:
        return true;
    case Kind::CurveChanged:
    case Kind::RotationChanged:
    case Kind::NodeAdded: // undoing a delete brings a selected node's keys back
    case Kind::NodeRemoved:
        return std::find(nodes.begin(), nodes.end(), event.node) != nodes.end();
    default:
        return false;
    }
}

} // namespace fourveo::doc
