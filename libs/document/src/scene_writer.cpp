// serializeScene: the .fourveo writer. The layout is fixed (docs/scene-format.md) so that
// writing a scene that was just read gives the same bytes.
#include <fourveo/document/scene_file.h>

#include <fourveo/document/scene.h>

#include "json_writer.h"
#include "message.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/mesh/float_range.h>
#include <fourveo/mesh/fourdo.h>

namespace fourveo::doc {

namespace {

using detail::JsonWriter;

void writeTangent(JsonWriter &w, const anim::Tangent &t) {
    w.beginObject(true);
    w.key("type");
    w.value(anim::tangentTypeName(t.type));
    w.key("x");
    w.value(t.x);
    w.key("y");
    w.value(t.y);
    w.endObject();
}

void writeCurve(JsonWriter &w, const anim::Curve &curve) {
    w.beginObject();
    w.key("weighted");
    w.value(curve.isWeighted());
    w.key("preInfinity");
    w.value(anim::infinityTypeName(curve.preInfinity()));
    w.key("postInfinity");
    w.value(anim::infinityTypeName(curve.postInfinity()));
    w.key("keys");
    w.beginArray();
    for (const anim::Key &key : curve.keys()) {
        w.beginObject(true);
        w.key("time");
        w.value(key.frame);
        w.key("value");
        w.value(key.value);
        w.key("in");
        writeTangent(w, key.in);
        w.key("out");
        writeTangent(w, key.out);
        if (key.broken) { // unified is the default
            w.key("broken");
            w.value(true);
        }
        w.endObject();
    }
    w.endArray();
    w.endObject();
}

void writeStaticValue(JsonWriter &w, Channel channel, double value) {
    switch (channelInfo(channel).kind) {
    case ValueKind::Bool:
        w.value(value != 0.0);
        break;
    case ValueKind::Enum:
        w.value(displayModeName(static_cast<DisplayMode>(int(value))));
        break;
    default:
        w.value(value);
    }
}

// What a refused number belongs to, as the save's message names it (json_writer.h).
std::string nodeSubject(const Node &node) {
    return message(QT_TRANSLATE_NOOP("fourveo::doc", "node '%1'"), {node.name()});
}

std::string nodeSubject(const Node &node, const char *what, const std::string &name = {}) {
    return message(what, {node.name(), name});
}

void writeAttributes(JsonWriter &w, const Node &node) {
    // Only what differs from a new node: defaults are implied.
    bool any = false;
    for (int i = 0; i < kChannelCount; ++i) {
        const Channel c = channelAt(i);
        const anim::Curve *curve = node.curve(c);
        const double value = node.value(c);
        if (!node.hasChannel(c) || (!curve && value == channelInfo(c).defaultValue))
            continue;
        if (!any) {
            w.key("attributes");
            w.beginObject();
            any = true;
        }
        w.key(channelInfo(c).name);
        w.setSubject(nodeSubject(node, QT_TRANSLATE_NOOP("fourveo::doc", "node '%1', channel %2"),
                                 std::string(channelInfo(c).name)));
        if (!curve) {
            writeStaticValue(w, c, value);
            continue;
        }
        w.beginObject();
        w.key("value");
        writeStaticValue(w, c, value);
        w.key("curve");
        writeCurve(w, *curve);
        w.endObject();
    }
    if (any)
        w.endObject();
}

/// "locked": the names of the locked channels, in channel order; absent when none is.
void writeLocks(JsonWriter &w, const Node &node) {
    if (node.animation().locked.none())
        return;
    w.key("locked");
    w.beginArray(true);
    for (int i = 0; i < kChannelCount; ++i)
        if (node.animation().locked[i])
            w.value(std::string(channelInfo(channelAt(i)).name));
    w.endArray();
}

void writeQuaternion(JsonWriter &w, const Eigen::Quaterniond &q) {
    w.beginArray(true);
    w.value(q.w());
    w.value(q.x());
    w.value(q.y());
    w.value(q.z());
    w.endArray();
}

void writeRotation(JsonWriter &w, const Node &node) {
    const anim::RotorTrack *track = node.rotorTrack();
    if (node.rotationMode() == RotationMode::Euler && !track)
        return;
    w.key("rotation");
    w.setSubject(nodeSubject(node, QT_TRANSLATE_NOOP("fourveo::doc", "node '%1', rotation keys")));
    w.beginObject();
    w.key("mode");
    w.value(rotationModeName(node.rotationMode()));
    w.key("keys");
    w.beginArray();
    if (track) {
        for (const anim::RotorKey &key : track->keys()) {
            w.beginObject(true);
            w.key("time");
            w.value(key.frame);
            w.key("left");
            writeQuaternion(w, key.rotor.left());
            w.key("right");
            writeQuaternion(w, key.rotor.right());
            w.endObject();
        }
    }
    w.endArray();
    w.endObject();
}

template <typename Vector>
void writeVectors(JsonWriter &w, const char *name, const std::vector<Vector> &vectors) {
    if (vectors.empty())
        return;
    w.key(name);
    w.beginArray(true);
    for (const Vector &v : vectors)
        for (int k = 0; k < v.size(); ++k)
            w.value(v[k]);
    w.endArray();
}

template <typename Indices>
void writeIndices(JsonWriter &w, const char *name, const std::vector<Indices> &items) {
    if (items.empty())
        return;
    w.key(name);
    w.beginArray(true);
    for (const Indices &item : items)
        for (auto index : item)
            w.value(std::uint64_t(index));
    w.endArray();
}

void writeMesh3(JsonWriter &w, const TriMesh3 &mesh) {
    w.key("mesh3");
    w.beginObject();
    w.key("positions");
    w.beginArray(true);
    for (const Vec3 &p : mesh.positions)
        for (int k = 0; k < 3; ++k)
            w.value(p[k]);
    w.endArray();
    w.key("triangles");
    w.beginArray(true);
    for (const auto &t : mesh.triangles)
        for (Index i : t)
            w.value(std::uint64_t(i));
    w.endArray();
    writeVectors(w, "normals", mesh.normals);
    writeIndices(w, "triangleNormals", mesh.triangleNormals);
    writeVectors(w, "texcoords", mesh.texcoords);
    writeIndices(w, "segments", mesh.segments);
    if (!mesh.triangleGroup.empty()) {
        w.key("triangleGroups");
        w.beginArray(true);
        for (std::int32_t g : mesh.triangleGroup)
            w.value(double(g));
        w.endArray();
    }
    w.endObject();
}

void writeNumbers(JsonWriter &w, std::initializer_list<double> numbers) {
    w.beginArray(true);
    for (double v : numbers)
        w.value(v);
    w.endArray();
}

/// The top four rows of an affine 5×5 matrix, row by row (the fifth row is 0 0 0 0 1).
void writeAffine(JsonWriter &w, const Mat5 &m) {
    w.beginArray(true);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 5; ++c)
            w.value(m(r, c));
    w.endArray();
}

void writeJoint(JsonWriter &w, const Node &node) {
    const JointAttributes &joint = node.joint();
    w.setSubject(nodeSubject(node, QT_TRANSLATE_NOOP("fourveo::doc", "node '%1', joint")));
    w.key("joint");
    w.beginObject(true);
    w.key("orient");
    w.beginArray(true);
    for (double angle : joint.orient)
        w.value(angle);
    w.endArray();
    w.key("radius");
    w.value(joint.radius);
    w.endObject();
}

void writeIk(JsonWriter &w, const Node &node) {
    w.key("ik");
    w.beginObject(true);
    w.key("root");
    w.value(std::uint64_t(node.ikHandle().root));
    w.key("end");
    w.value(std::uint64_t(node.ikHandle().end));
    w.endObject();
}

void writeSkin(JsonWriter &w, const Node &node) {
    const SkinData &skin = node.skin()->data();
    w.setSubject(nodeSubject(node, QT_TRANSLATE_NOOP("fourveo::doc", "node '%1', skin")));
    w.key("skin");
    w.beginObject();
    w.key("method");
    w.value(skinMethodName(skin.method));
    w.key("maxInfluences");
    w.value(std::uint64_t(skin.weights.maxInfluences));
    w.key("joints");
    w.beginArray(true);
    for (NodeId joint : skin.joints)
        w.value(std::uint64_t(joint));
    w.endArray();
    w.key("geomBindMatrix");
    writeAffine(w, skin.geomBindMatrix);
    w.key("bindMatrices");
    w.beginArray();
    for (const Mat5 &m : skin.bindMatrices)
        writeAffine(w, m);
    w.endArray();
    w.key("bindPose");
    w.beginArray();
    for (const JointBindPose &pose : skin.bindPose) {
        const auto &v = pose.values;
        w.beginObject(true);
        w.key("translate");
        writeNumbers(w, {v[0], v[1], v[2], v[3]});
        w.key("rotate");
        writeNumbers(w, {v[4], v[5], v[6], v[7], v[8], v[9]});
        w.key("scale");
        writeNumbers(w, {v[10], v[11], v[12], v[13]});
        if (pose.rotor) {
            w.key("rotor");
            w.beginObject(true);
            w.key("left");
            writeQuaternion(w, pose.rotor->left());
            w.key("right");
            writeQuaternion(w, pose.rotor->right());
            w.endObject();
        }
        w.endObject();
    }
    w.endArray();
    // One line per vertex: joint index (into "joints"), weight, joint index, weight, …
    w.key("weights");
    w.beginArray();
    for (std::size_t v = 0; v < skin.weights.vertexCount(); ++v) {
        w.beginArray(true);
        for (const rig::Influence &influence : skin.weights.influences(v)) {
            w.value(std::uint64_t(influence.joint));
            w.value(influence.weight);
        }
        w.endArray();
    }
    w.endArray();
    w.endObject();
}

void writeNode(JsonWriter &w, const Node &node) {
    w.setSubject(nodeSubject(node));
    w.beginObject();
    w.key("id");
    w.value(std::uint64_t(node.id()));
    w.key("name");
    w.value(node.name());
    w.key("type");
    w.value(nodeTypeName(node.type()));
    w.key("parent");
    if (node.parentId() == kNoNode)
        w.null();
    else
        w.value(std::uint64_t(node.parentId()));
    writeAttributes(w, node);
    writeLocks(w, node);
    writeRotation(w, node);
    if (node.type() == NodeType::Joint4)
        writeJoint(w, node);
    if (node.type() == NodeType::IkHandle4)
        writeIk(w, node);
    if (node.type() == NodeType::Shape4) {
        if (node.shape().isImported()) {
            w.key("mesh4");
            if (node.mesh4())
                if (const auto bad = findNonFinite(node.mesh4()->mesh()))
                    w.refuse(
                        nodeSubject(node, QT_TRANSLATE_NOOP("fourveo::doc", "node '%1', mesh4")),
                        describeOutOfRange(*bad));
            w.value(node.mesh4() ? format4do(node.mesh4()->mesh()) : format4do(TetMesh4{}));
        } else {
            w.key("shape");
            w.beginObject();
            w.key("generator");
            w.value(node.shape().generatorId);
            w.key("parameters");
            w.beginObject();
            for (const auto &[id, value] : node.shape().parameters) {
                w.key(id);
                w.setSubject(nodeSubject(
                    node, QT_TRANSLATE_NOOP("fourveo::doc", "node '%1', parameter %2"), id));
                w.value(value);
            }
            w.endObject();
            w.endObject();
        }
        if (node.skin())
            writeSkin(w, node);
    }
    w.setSubject(nodeSubject(node, QT_TRANSLATE_NOOP("fourveo::doc", "node '%1', mesh3")));
    if (node.type() == NodeType::Object3)
        writeMesh3(w, node.mesh3() ? *node.mesh3() : TriMesh3{});
    w.endObject();
}

void writeSubtree(JsonWriter &w, const Node &node) {
    writeNode(w, node);
    for (std::size_t i = 0; i < node.childCount(); ++i)
        writeSubtree(w, *node.child(i));
}

void writeVec3(JsonWriter &w, const Vec3 &v) {
    w.beginArray(true);
    for (int k = 0; k < 3; ++k)
        w.value(v[k]);
    w.endArray();
}

/// "views": how the studio showed the scene (scene_views.h); absent when the scene has none.
void writeViews(JsonWriter &w, const SceneViews &views) {
    w.setSubject(message(QT_TRANSLATE_NOOP("fourveo::doc", "the views")));
    w.key("views");
    w.beginObject();
    w.key("split");
    w.value(views.split);
    w.key("viewports");
    w.beginArray();
    for (const ViewportView &v : views.viewports) {
        w.beginObject();
        w.key("mode");
        w.value(viewportModeName(v.mode));
        w.key("projection");
        w.value(projectionKindName(v.projection));
        if (!v.shown) { // shown is the default
            w.key("shown");
            w.value(false);
        }
        w.key("camera");
        w.beginObject(true);
        w.key("target");
        writeVec3(w, v.camera.target);
        w.key("distance");
        w.value(v.camera.distance);
        w.key("yaw");
        w.value(v.camera.yawDegrees);
        w.key("pitch");
        w.value(v.camera.pitchDegrees);
        w.key("fieldOfView");
        w.value(v.camera.fovYDegrees);
        w.key("near");
        w.value(v.camera.nearPlane);
        w.key("far");
        w.value(v.camera.farPlane);
        w.endObject();
        w.endObject();
    }
    w.endArray();
    w.endObject();
}

} // namespace

std::string serializeScene(const Scene &scene, std::string *error) {
    JsonWriter w;
    w.setSubject(message(QT_TRANSLATE_NOOP("fourveo::doc", "the time settings")));
    w.beginObject();
    w.key("format");
    w.value("fourveo-scene");
    w.key("version");
    w.value(std::uint64_t(kSceneFormatVersion));
    w.key("time");
    w.beginObject();
    const TimeSettings &time = scene.timeSettings();
    w.key("start");
    w.value(time.start);
    w.key("end");
    w.value(time.end);
    w.key("fps");
    w.value(time.fps);
    w.key("current");
    w.value(scene.currentFrame());
    w.endObject();
    w.key("activeCamera");
    if (scene.activeCamera() == kNoNode)
        w.null();
    else
        w.value(std::uint64_t(scene.activeCamera()));
    // Parents before children, siblings in order: reading the list back rebuilds the tree.
    w.key("nodes");
    w.beginArray();
    const Node &root = scene.root();
    for (std::size_t i = 0; i < root.childCount(); ++i)
        writeSubtree(w, *root.child(i));
    w.endArray();
    if (scene.views())
        writeViews(w, *scene.views());
    w.endObject();
    if (!w.refused().subject.empty()) {
        if (error)
            *error = message(QT_TRANSLATE_NOOP("fourveo::doc",
                                               "%1: %2, which is not a finite number; a scene "
                                               "file holds finite numbers only, so nothing was "
                                               "written"),
                             {w.refused().subject, w.refused().what});
        return {};
    }
    return w.take();
}

} // namespace fourveo::doc
