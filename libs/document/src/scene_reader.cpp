// parseScene: the .fourveo reader. Every check names the line and the JSON pointer of what is
// wrong; nothing is built until the whole file has been checked.
#include <fourveo/document/scene_file.h>

#include <fourveo/document/scene.h>

#include "edit_rules.h"
#include "json_lines.h"
#include "scene_editor.h"

#include <fourveo/anim/curve.h>
#include <fourveo/anim/rotor_track.h>
#include <fourveo/mesh/fourdo.h>
#include <fourveo/mesh/message_text.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

namespace fourveo::doc {

namespace {

/// A whole number as it was written, however large (no conversion to an integer type).
std::string numberText(double value) {
    char buffer[400];
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
    return buffer;
}

std::string str(const QString &s) {
    return s.toStdString();
}

const char *typeName(const QJsonValue &v) {
    switch (v.type()) {
    case QJsonValue::Null:
        return "null";
    case QJsonValue::Bool:
        return "a boolean";
    case QJsonValue::Double:
        return "a number";
    case QJsonValue::String:
        return "a string";
    case QJsonValue::Array:
        return "an array";
    case QJsonValue::Object:
        return "an object";
    case QJsonValue::Undefined:
        break;
    }
    return "nothing";
}

/// A value of the file in a message, in double quotes and cut as message arguments are (a
/// 10 MB string in a broken scene must not be echoed whole).
std::string quoted(const std::string &value) {
    return "\"" + shortenedForMessage(value) + "\"";
}

/// One node as read, before the tree is built.
struct NodeRecord {
    std::string pointer;
    NodeId id = kNoNode;
    NodeId parent = kNoNode;
    std::unique_ptr<Node> node;
    Node *built = nullptr; ///< the node, also once the scene owns it
    QJsonValue skin;       ///< read once every node is in the scene (it names joints)
    QJsonValue ik;         ///< an IK handle's chain, likewise
};

class Reader {
public:
    Reader(std::string_view text, std::string source, Scene &scene,
           std::vector<std::string> *warnings)
        : m_text(text)
        , m_source(std::move(source))
        , m_scene(scene)
        , m_warnings(warnings) {}

    bool read(const QJsonObject &root);
    const std::string &error() const { return m_error; }

private:
    /// "file:line: /pointer: what"; a pointer through a huge key is cut as message arguments are.
    std::string place(const std::string &pointer) const {
        return m_source + ":" + std::to_string(detail::lineOfPointer(m_text, pointer)) + ": " +
               (pointer.empty() ? std::string("/") : shortenedForMessage(pointer));
    }
    bool fail(const std::string &pointer, const std::string &what) {
        m_error = place(pointer) + ": " + what;
        return false;
    }
    bool expected(const std::string &pointer, const char *what, const QJsonValue &got) {
        return fail(pointer, std::string("expected ") + what + ", got " + typeName(got));
    }
    void warn(const std::string &pointer, const std::string &what) {
        if (m_warnings)
            m_warnings->push_back(place(pointer) + ": " + what);
    }

    bool onlyKeys(const QJsonObject &object, const std::string &pointer,
                  std::initializer_list<const char *> allowed);
    bool number(const QJsonObject &object, const std::string &pointer, const char *key, double &out,
                bool required = true);
    bool string(const QJsonObject &object, const std::string &pointer, const char *key,
                std::string &out);
    bool nodeId(const QJsonValue &value, const std::string &pointer, NodeId &out, bool nullAllowed);

    bool readTime(const QJsonObject &root);
    bool readNode(const QJsonValue &value, const std::string &pointer, NodeRecord &record);
    bool readAttributes(const QJsonValue &value, const std::string &pointer, Node &node);
    bool readLocks(const QJsonValue &value, const std::string &pointer, Node &node);
    bool readStatic(const QJsonValue &value, const std::string &pointer, Channel channel,
                    double &out);
    bool readCurve(const QJsonValue &value, const std::string &pointer, Channel channel,
                   anim::Curve &out);
    bool readTangent(const QJsonValue &value, const std::string &pointer, anim::Tangent &out);
    bool readRotation(const QJsonValue &value, const std::string &pointer, Node &node);
    bool readQuaternion(const QJsonValue &value, const std::string &pointer,
                        Eigen::Quaterniond &out);
    bool readShape(const QJsonObject &object, const std::string &pointer, Node &node);
    bool readMesh3(const QJsonValue &value, const std::string &pointer, Node &node);
    bool readJoint(const QJsonValue &value, const std::string &pointer, Node &node);
    bool readSkin(const QJsonValue &value, const std::string &pointer, Node &node);
    bool readIk(const QJsonValue &value, const std::string &pointer, Node &node);
    bool numbers(const QJsonValue &value, const std::string &pointer, std::size_t count,
                 double *out);
    bool readAffine(const QJsonValue &value, const std::string &pointer, Mat5 &out);
    bool buildTree(std::vector<NodeRecord> &records);
    bool readViews(const QJsonValue &value, SceneViews &out);
    bool readViewport(const QJsonValue &value, const std::string &pointer, ViewportView &out);
    bool readViewCamera(const QJsonValue &value, const std::string &pointer, ViewCamera &out);

    std::string_view m_text;
    std::string m_source;
    Scene &m_scene;
    std::vector<std::string> *m_warnings;
    std::string m_error;
    int m_version = 1;
};

bool Reader::onlyKeys(const QJsonObject &object, const std::string &pointer,
                      std::initializer_list<const char *> allowed) {
    for (auto it = object.begin(); it != object.end(); ++it) {
        bool known = false;
        for (const char *key : allowed)
            known = known || it.key() == QLatin1String(key);
        if (!known)
            return fail(pointer + "/" + str(it.key()), "unknown key");
    }
    return true;
}

bool Reader::number(const QJsonObject &object, const std::string &pointer, const char *key,
                    double &out, bool required) {
    const QJsonValue v = object.value(QLatin1String(key));
    if (v.isUndefined()) {
        if (!required)
            return true;
        return fail(pointer + "/" + key, "missing");
    }
    if (!v.isDouble())
        return expected(pointer + "/" + key, "a number", v);
    out = v.toDouble();
    if (!std::isfinite(out))
        return fail(pointer + "/" + key, "expected a finite number");
    return true;
}

bool Reader::string(const QJsonObject &object, const std::string &pointer, const char *key,
                    std::string &out) {
    const QJsonValue v = object.value(QLatin1String(key));
    if (v.isUndefined())
        return fail(pointer + "/" + key, "missing");
    if (!v.isString())
        return expected(pointer + "/" + key, "a string", v);
    out = str(v.toString());
    return true;
}

bool Reader::nodeId(const QJsonValue &v, const std::string &pointer, NodeId &out,
                    bool nullAllowed) {
    if (nullAllowed && v.isNull()) {
        out = kNoNode;
        return true;
    }
    if (v.isUndefined())
        return fail(pointer, "missing");
    const double d = v.toDouble(-1.0);
    // Ids are positive integers below 2^53, where doubles hold every integer.
    if (!v.isDouble() || d < 1.0 || d != std::floor(d) || d > 9007199254740992.0)
        return fail(pointer, nullAllowed ? "expected a node id (a positive integer) or null"
                                         : "expected a node id (a positive integer)");
    out = NodeId(d);
    return true;
}

bool Reader::read(const QJsonObject &root) {
    const QJsonValue format = root.value(QLatin1String("format"));
    if (format.isUndefined())
        return fail("/format", "missing (not a Fourveo scene)");
    if (format.toString() != QLatin1String("fourveo-scene"))
        return fail("/format", "expected \"fourveo-scene\" (not a Fourveo scene)");
    const QJsonValue version = root.value(QLatin1String("version"));
    if (version.isUndefined())
        return fail("/version", "missing");
    const double v = version.toDouble(-1.0);
    if (!version.isDouble() || v != std::floor(v) || v < 1.0)
        return fail("/version", "expected a positive integer");
    if (v > kSceneFormatVersion)
        return fail("/version", "version " + numberText(v) +
                                    " is newer than this program reads (up to " +
                                    std::to_string(kSceneFormatVersion) + ")");
    m_version = int(v);
    if (!onlyKeys(root, "", {"format", "version", "time", "activeCamera", "nodes", "views"}))
        return false;
    if (!readTime(root))
        return false;

    const QJsonValue nodes = root.value(QLatin1String("nodes"));
    if (nodes.isUndefined())
        return fail("/nodes", "missing");
    if (!nodes.isArray())
        return expected("/nodes", "an array", nodes);
    const QJsonArray list = nodes.toArray();
    std::vector<NodeRecord> records(std::size_t(list.size()));
    for (qsizetype i = 0; i < list.size(); ++i)
        if (!readNode(list.at(i), "/nodes/" + std::to_string(i), records[std::size_t(i)]))
            return false;
    if (!buildTree(records))
        return false;
    for (NodeRecord &r : records) {
        if (!r.skin.isUndefined() && !readSkin(r.skin, r.pointer + "/skin", *r.built))
            return false;
        if (r.built->type() == NodeType::IkHandle4 && !readIk(r.ik, r.pointer + "/ik", *r.built))
            return false;
    }

    NodeId camera = kNoNode;
    const QJsonValue active = root.value(QLatin1String("activeCamera"));
    if (!active.isUndefined()) {
        if (!nodeId(active, "/activeCamera", camera, true))
            return false;
        const Node *node = m_scene.node(camera);
        if (camera != kNoNode && (!node || node->type() != NodeType::Camera4))
            return fail("/activeCamera", "no camera with id " + std::to_string(camera));
    }
    SceneEditor::setActiveCamera(m_scene, camera);

    const QJsonValue views = root.value(QLatin1String("views"));
    if (!views.isUndefined()) {
        SceneViews read;
        if (!readViews(views, read))
            return false;
        m_scene.setViews(std::move(read));
    }
    return true;
}

bool Reader::readViews(const QJsonValue &value, SceneViews &out) {
    const std::string p = "/views";
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p, {"split", "viewports"}) ||
        !number(object, p, "split", out.split, false))
        return false;
    if (out.split < 0.0 || out.split > 1.0)
        return fail(p + "/split", "expected a number from 0 to 1");
    const QJsonValue list = object.value(QLatin1String("viewports"));
    if (list.isUndefined())
        return fail(p + "/viewports", "missing");
    if (!list.isArray())
        return expected(p + "/viewports", "an array", list);
    const QJsonArray viewports = list.toArray();
    if (viewports.isEmpty())
        return fail(p + "/viewports", "expected at least one viewport");
    out.viewports.resize(std::size_t(viewports.size()));
    for (qsizetype i = 0; i < viewports.size(); ++i) {
        const std::string q = p + "/viewports/" + std::to_string(i);
        if (!readViewport(viewports.at(i), q, out.viewports[std::size_t(i)]))
            return false;
        if (i < 2 && !out.viewports[std::size_t(i)].shown)
            return fail(q + "/shown", "the first two viewports are always shown (see split)");
    }
    return true;
}

bool Reader::readViewport(const QJsonValue &value, const std::string &p, ViewportView &out) {
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p, {"mode", "projection", "shown", "camera"}))
        return false;
    std::string mode, projection;
    if (!string(object, p, "mode", mode) || !string(object, p, "projection", projection))
        return false;
    const std::optional<ViewportMode> m = viewportModeFromName(mode);
    if (!m)
        return fail(p + "/mode", "unknown viewport mode " + quoted(mode) +
                                     " (slice, projection, both, per-shape)");
    const std::optional<ProjectionKind> k = projectionKindFromName(projection);
    if (!k)
        return fail(p + "/projection",
                    "unknown projection " + quoted(projection) + " (perspective, parallel)");
    out.mode = *m;
    out.projection = *k;
    const QJsonValue shown = object.value(QLatin1String("shown"));
    if (!shown.isUndefined() && !shown.isBool())
        return expected(p + "/shown", "true or false", shown);
    out.shown = shown.toBool(true);
    const QJsonValue camera = object.value(QLatin1String("camera"));
    if (camera.isUndefined())
        return fail(p + "/camera", "missing");
    return readViewCamera(camera, p + "/camera", out.camera);
}

bool Reader::readViewCamera(const QJsonValue &value, const std::string &p, ViewCamera &out) {
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p, {"target", "distance", "yaw", "pitch", "fieldOfView", "near", "far"}))
        return false;
    const QJsonValue target = object.value(QLatin1String("target"));
    if (target.isUndefined())
        return fail(p + "/target", "missing");
    const QJsonArray xyz = target.toArray();
    if (!target.isArray() || xyz.size() != 3)
        return fail(p + "/target", "expected [x, y, z]");
    for (int k = 0; k < 3; ++k) {
        if (!xyz.at(k).isDouble() || !std::isfinite(xyz.at(k).toDouble()))
            return fail(p + "/target/" + std::to_string(k), "expected a number");
        out.target[k] = xyz.at(k).toDouble();
    }
    if (!number(object, p, "distance", out.distance) || !number(object, p, "yaw", out.yawDegrees) ||
        !number(object, p, "pitch", out.pitchDegrees) ||
        !number(object, p, "fieldOfView", out.fovYDegrees) ||
        !number(object, p, "near", out.nearPlane) || !number(object, p, "far", out.farPlane))
        return false;
    if (out.distance <= 0.0)
        return fail(p + "/distance", "expected a number > 0");
    if (out.pitchDegrees < -90.0 || out.pitchDegrees > 90.0)
        return fail(p + "/pitch", "expected degrees from -90 to 90");
    if (out.fovYDegrees <= 0.0 || out.fovYDegrees >= 180.0)
        return fail(p + "/fieldOfView", "expected degrees between 0 and 180");
    if (out.nearPlane <= 0.0)
        return fail(p + "/near", "expected a number > 0");
    if (out.farPlane <= out.nearPlane)
        return fail(p + "/far", "expected a number greater than near");
    return true;
}

bool Reader::readTime(const QJsonObject &root) {
    const QJsonValue value = root.value(QLatin1String("time"));
    if (value.isUndefined())
        return fail("/time", "missing");
    if (!value.isObject())
        return expected("/time", "an object", value);
    const QJsonObject time = value.toObject();
    if (!onlyKeys(time, "/time", {"start", "end", "fps", "current"}))
        return false;
    TimeSettings settings;
    double current = settings.start;
    if (!number(time, "/time", "start", settings.start) ||
        !number(time, "/time", "end", settings.end) ||
        !number(time, "/time", "fps", settings.fps) ||
        !number(time, "/time", "current", current, false))
        return false;
    if (settings.end < settings.start)
        return fail("/time/end", "the end comes before the start");
    if (settings.fps <= 0.0)
        return fail("/time/fps", "expected a number > 0");
    SceneEditor::setTimeSettings(m_scene, settings);
    m_scene.setCurrentFrame(current);
    return true;
}

bool Reader::readNode(const QJsonValue &value, const std::string &p, NodeRecord &record) {
    record.pointer = p;
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p,
                  {"id", "name", "type", "parent", "attributes", "locked", "rotation", "shape",
                   "mesh4", "mesh3", "joint", "skin", "ik"}))
        return false;
    if (!nodeId(object.value(QLatin1String("id")), p + "/id", record.id, false) ||
        !nodeId(object.value(QLatin1String("parent")), p + "/parent", record.parent, true))
        return false;
    std::string name, type;
    if (!string(object, p, "name", name) || !string(object, p, "type", type))
        return false;
    if (name.empty())
        return fail(p + "/name", "the name is empty");
    const std::optional<NodeType> nodeType = nodeTypeFromName(type);
    if (!nodeType)
        return fail(p + "/type", "unknown node type " + quoted(type));
    if (*nodeType == NodeType::Joint4 && m_version < 2)
        return fail(p + "/type", "joint4 nodes need version 2 of the format");
    if (*nodeType == NodeType::IkHandle4 && m_version < 2)
        return fail(p + "/type", "ikHandle4 nodes need version 2 of the format");
    record.node = SceneEditor::createNode(record.id, *nodeType, name);
    record.built = record.node.get();
    Node &node = *record.node;

    const QJsonValue attributes = object.value(QLatin1String("attributes"));
    if (!attributes.isUndefined() && !readAttributes(attributes, p + "/attributes", node))
        return false;
    const QJsonValue locked = object.value(QLatin1String("locked"));
    if (!locked.isUndefined() && !readLocks(locked, p + "/locked", node))
        return false;
    const QJsonValue rotation = object.value(QLatin1String("rotation"));
    if (!rotation.isUndefined()) {
        if (*nodeType == NodeType::Object3)
            return fail(p + "/rotation", "a 3D object has no rotor rotation");
        if (!readRotation(rotation, p + "/rotation", node))
            return false;
    }
    const bool hasShape = object.contains(QLatin1String("shape"));
    const bool hasMesh4 = object.contains(QLatin1String("mesh4"));
    const bool hasMesh3 = object.contains(QLatin1String("mesh3"));
    if (*nodeType == NodeType::Shape4) {
        if (hasShape == hasMesh4)
            return fail(p, "a 4D shape needs either \"shape\" or \"mesh4\"");
        if (hasMesh3)
            return fail(p + "/mesh3", "a 4D shape has no 3D mesh");
        if (!readShape(object, p, node))
            return false;
    } else if (hasShape || hasMesh4) {
        return fail(p + (hasShape ? "/shape" : "/mesh4"), "only 4D shapes have one");
    }
    if (*nodeType == NodeType::Object3) {
        if (!hasMesh3)
            return fail(p + "/mesh3", "missing");
        if (!readMesh3(object.value(QLatin1String("mesh3")), p + "/mesh3", node))
            return false;
    } else if (hasMesh3) {
        return fail(p + "/mesh3", "only 3D objects have one");
    }
    const QJsonValue joint = object.value(QLatin1String("joint"));
    if (!joint.isUndefined()) {
        if (*nodeType != NodeType::Joint4)
            return fail(p + "/joint", "only joints (joint4) have one");
        if (!readJoint(joint, p + "/joint", node))
            return false;
    }
    record.ik = object.value(QLatin1String("ik"));
    if (!record.ik.isUndefined() && *nodeType != NodeType::IkHandle4)
        return fail(p + "/ik", "only IK handles (ikHandle4) have one");
    record.skin = object.value(QLatin1String("skin"));
    if (!record.skin.isUndefined()) {
        if (m_version < 2)
            return fail(p + "/skin", "skins need version 2 of the format");
        if (*nodeType != NodeType::Shape4)
            return fail(p + "/skin", "a " + std::string(nodeTypeName(*nodeType)) +
                                         " has no skin (only 4D shapes, shape4, have one)");
    }
    return true;
}

bool Reader::numbers(const QJsonValue &value, const std::string &p, std::size_t count,
                     double *out) {
    const QJsonArray a = value.toArray();
    if (!value.isArray() || std::size_t(a.size()) != count)
        return fail(p, "expected an array of " + std::to_string(count) + " numbers");
    for (std::size_t k = 0; k < count; ++k) {
        const QJsonValue v = a.at(qsizetype(k));
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return fail(p + "/" + std::to_string(k), "expected a finite number");
        out[k] = v.toDouble();
    }
    return true;
}

bool Reader::readAffine(const QJsonValue &value, const std::string &p, Mat5 &out) {
    double m[20];
    if (!numbers(value, p, 20, m))
        return false;
    out = Mat5::Identity();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 5; ++c)
            out(r, c) = m[r * 5 + c];
    const double det = out.topLeftCorner<4, 4>().determinant();
    if (!std::isfinite(det) || std::abs(det) <= 1e-12)
        return fail(p, "the matrix is singular");
    return true;
}

bool Reader::readJoint(const QJsonValue &value, const std::string &p, Node &node) {
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p, {"orient", "radius"}))
        return false;
    JointAttributes joint;
    const QJsonValue orient = object.value(QLatin1String("orient"));
    if (!orient.isUndefined() && !numbers(orient, p + "/orient", 6, joint.orient.data()))
        return false;
    if (!number(object, p, "radius", joint.radius, false))
        return false;
    if (joint.radius <= 0.0)
        return fail(p + "/radius", "expected a number > 0");
    SceneEditor::setJointOf(node, joint);
    return true;
}

bool Reader::readSkin(const QJsonValue &value, const std::string &p, Node &node) {
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p,
                  {"method", "maxInfluences", "joints", "geomBindMatrix", "bindMatrices",
                   "bindPose", "weights"}))
        return false;
    SkinData data;
    std::string methodName;
    if (!string(object, p, "method", methodName))
        return false;
    const std::optional<SkinMethod> method = skinMethodFromName(methodName);
    if (!method)
        return fail(p + "/method", "expected linear or rotor");
    data.method = *method;
    double maxInfluences = rig::kDefaultMaxInfluences;
    if (!number(object, p, "maxInfluences", maxInfluences, false))
        return false;
    if (maxInfluences < 1 || maxInfluences > 64 || maxInfluences != std::floor(maxInfluences))
        return fail(p + "/maxInfluences", "expected a whole number from 1 to 64");
    data.weights.maxInfluences = int(maxInfluences);

    const QJsonValue joints = object.value(QLatin1String("joints"));
    if (!joints.isArray())
        return joints.isUndefined() ? fail(p + "/joints", "missing")
                                    : expected(p + "/joints", "an array of node ids", joints);
    const QJsonArray jointList = joints.toArray();
    if (jointList.isEmpty())
        return fail(p + "/joints", "a skin needs at least one joint");
    for (qsizetype j = 0; j < jointList.size(); ++j) {
        const std::string q = p + "/joints/" + std::to_string(j);
        NodeId id = kNoNode;
        if (!nodeId(jointList.at(j), q, id, false))
            return false;
        const Node *joint = m_scene.node(id);
        if (!joint)
            return fail(q, "unknown joint id " + std::to_string(id));
        if (joint->type() != NodeType::Joint4)
            return fail(q, "node " + std::to_string(id) + " is a " +
                               std::string(nodeTypeName(joint->type())) + ", not a joint4");
        if (std::find(data.joints.begin(), data.joints.end(), id) != data.joints.end())
            return fail(q, "joint " + std::to_string(id) + " is listed twice");
        data.joints.push_back(id);
    }
    const std::size_t jointCount = data.joints.size();

    if (!object.contains(QLatin1String("geomBindMatrix")))
        return fail(p + "/geomBindMatrix", "missing");
    if (!readAffine(object.value(QLatin1String("geomBindMatrix")), p + "/geomBindMatrix",
                    data.geomBindMatrix))
        return false;
    const QJsonValue bind = object.value(QLatin1String("bindMatrices"));
    const QJsonArray bindList = bind.toArray();
    if (!bind.isArray() || std::size_t(bindList.size()) != jointCount)
        return fail(p + "/bindMatrices", "expected one matrix per joint");
    data.bindMatrices.resize(jointCount);
    for (std::size_t j = 0; j < jointCount; ++j)
        if (!readAffine(bindList.at(qsizetype(j)), p + "/bindMatrices/" + std::to_string(j),
                        data.bindMatrices[j]))
            return false;
    const QJsonValue pose = object.value(QLatin1String("bindPose"));
    const QJsonArray poseList = pose.toArray();
    if (!pose.isArray() || std::size_t(poseList.size()) != jointCount)
        return fail(p + "/bindPose", "expected one pose per joint");
    data.bindPose.resize(jointCount);
    for (std::size_t j = 0; j < jointCount; ++j) {
        const std::string q = p + "/bindPose/" + std::to_string(j);
        const QJsonValue item = poseList.at(qsizetype(j));
        if (!item.isObject())
            return expected(q, "an object", item);
        const QJsonObject o = item.toObject();
        double *v = data.bindPose[j].values.data();
        if (!onlyKeys(o, q, {"translate", "rotate", "scale", "rotor"}) ||
            !numbers(o.value(QLatin1String("translate")), q + "/translate", 4, v) ||
            !numbers(o.value(QLatin1String("rotate")), q + "/rotate", 6, v + 4) ||
            !numbers(o.value(QLatin1String("scale")), q + "/scale", 4, v + 10))
            return false;
        const QJsonValue rotor = o.value(QLatin1String("rotor"));
        if (!rotor.isUndefined()) {
            if (!rotor.isObject())
                return expected(q + "/rotor", "an object", rotor);
            const QJsonObject r = rotor.toObject();
            Eigen::Quaterniond left, right;
            if (!onlyKeys(r, q + "/rotor", {"left", "right"}) ||
                !readQuaternion(r.value(QLatin1String("left")), q + "/rotor/left", left) ||
                !readQuaternion(r.value(QLatin1String("right")), q + "/rotor/right", right))
                return false;
            data.bindPose[j].rotor = Rotor4(left, right);
        }
    }

    // Weights: one array per vertex, [joint index, weight, joint index, weight, ...].
    const QJsonValue weights = object.value(QLatin1String("weights"));
    if (!weights.isArray())
        return weights.isUndefined() ? fail(p + "/weights", "missing")
                                     : expected(p + "/weights", "an array", weights);
    const QJsonArray rows = weights.toArray();
    const TetMesh4 *mesh = node.mesh4() ? &node.mesh4()->mesh() : nullptr;
    const std::size_t vertexCount = mesh ? mesh->vertexCount() : std::size_t(rows.size());
    if (std::size_t(rows.size()) > vertexCount)
        return fail(p + "/weights/" + std::to_string(vertexCount),
                    "vertex " + std::to_string(vertexCount) + " is past the mesh (" +
                        std::to_string(vertexCount) + " vertices)");
    if (std::size_t(rows.size()) < vertexCount)
        return fail(p + "/weights", "expected one entry per vertex (" +
                                        std::to_string(vertexCount) + "), got " +
                                        std::to_string(rows.size()));
    rig::SkinWeights &table = data.weights;
    table.offsets.assign(1, 0);
    bool needsNormalising = false;
    for (std::size_t v = 0; v < vertexCount; ++v) {
        const std::string q = p + "/weights/" + std::to_string(v);
        const QJsonValue row = rows.at(qsizetype(v));
        const QJsonArray pairs = row.toArray();
        if (!row.isArray() || pairs.isEmpty() || pairs.size() % 2 != 0)
            return fail(q, "expected [joint, weight, ...] with at least one joint");
        if (pairs.size() / 2 > table.maxInfluences)
            return fail(q, "more influences than maxInfluences (" +
                               std::to_string(table.maxInfluences) + ")");
        const std::size_t first = table.entries.size();
        double sum = 0.0;
        for (qsizetype k = 0; k < pairs.size(); k += 2) {
            const std::string qj = q + "/" + std::to_string(k);
            const std::string qw = q + "/" + std::to_string(k + 1);
            const double j = pairs.at(k).toDouble(-1.0);
            if (!pairs.at(k).isDouble() || j < 0 || j != std::floor(j) || j >= double(jointCount))
                return fail(qj, "expected a joint index below " + std::to_string(jointCount));
            const QJsonValue wv = pairs.at(k + 1);
            const double w = wv.toDouble();
            if (!wv.isDouble() || !std::isfinite(w))
                return fail(qw, "expected a finite weight");
            if (w < 0.0)
                return fail(qw, "negative weight");
            for (std::size_t e = first; e < table.entries.size(); ++e)
                if (table.entries[e].joint == rig::JointIndex(j))
                    return fail(qj, "joint " + numberText(j) + " is listed twice");
            table.entries.push_back({rig::JointIndex(j), w});
            sum += w;
        }
        if (!(std::abs(sum - 1.0) <= 1e-6))
            return fail(q, "the weights sum to " + std::to_string(sum) + ", not 1 (within 1e-6)");
        for (std::size_t e = first + 1; e < table.entries.size(); ++e)
            needsNormalising =
                needsNormalising || table.entries[e].weight > table.entries[e - 1].weight;
        needsNormalising = needsNormalising || std::abs(sum - 1.0) > 1e-9;
        table.offsets.push_back(std::uint32_t(table.entries.size()));
    }
    std::string why;
    // A table written by a tool that rounds (sums within 1e-6) or does not sort is made exact;
    // one this program wrote is taken bit for bit, so its round trip gives the same bytes.
    if (needsNormalising && !rig::normalizeWeights(table, &why))
        return fail(p + "/weights", why);
    SkinPtr skin;
    if (!makeSkin(std::move(data), mesh, skin, &why))
        return fail(p, why);
    if (!mesh)
        warn(p, "the shape has no mesh: the skin is kept but deforms nothing");
    SceneEditor::setSkinOf(node, std::move(skin));
    return true;
}

bool Reader::readIk(const QJsonValue &value, const std::string &p, Node &node) {
    if (value.isUndefined())
        return fail(p, "missing (an IK handle names its root and end joints)");
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p, {"root", "end"}))
        return false;
    IkHandleAttributes ik;
    if (!nodeId(object.value(QLatin1String("root")), p + "/root", ik.root, false) ||
        !nodeId(object.value(QLatin1String("end")), p + "/end", ik.end, false))
        return false;
    for (const auto &[key, id] : {std::pair{"/root", ik.root}, std::pair{"/end", ik.end}}) {
        const Node *joint = m_scene.node(id);
        if (!joint)
            return fail(p + key, "unknown joint id " + std::to_string(id));
        if (joint->type() != NodeType::Joint4)
            return fail(p + key, "node " + std::to_string(id) + " is a " +
                                     std::string(nodeTypeName(joint->type())) + ", not a joint4");
    }
    const Node *middle = m_scene.node(ik.end)->parent();
    if (ik.root == ik.end || !middle || middle->id() == kNoNode ||
        middle->type() != NodeType::Joint4)
        return fail(p + "/end", "joint " + std::to_string(ik.end) +
                                    " does not hang from a middle joint (the chain must be root "
                                    "→ middle → end)");
    if (middle->id() == ik.root || middle->parentId() != ik.root)
        return fail(p + "/root", "the middle joint " + std::to_string(middle->id()) +
                                     " does not hang from joint " + std::to_string(ik.root) +
                                     " (the chain must be root → middle → end)");
    SceneEditor::setIkHandleOf(node, ik);
    return true;
}

bool Reader::readLocks(const QJsonValue &value, const std::string &p, Node &node) {
    if (!value.isArray())
        return expected(p, "an array of channel names", value);
    const QJsonArray names = value.toArray();
    std::bitset<kChannelCount> &locked = SceneEditor::animationOf(node).locked;
    for (qsizetype i = 0; i < names.size(); ++i) {
        const std::string q = p + "/" + std::to_string(i);
        if (!names[i].isString())
            return expected(q, "a channel name", names[i]);
        const std::string name = str(names[i].toString());
        const std::optional<Channel> channel = channelFromName(name);
        if (!channel)
            return fail(q, "unknown attribute " + quoted(name));
        if (!node.hasChannel(*channel))
            return fail(q, "a " + std::string(nodeTypeName(node.type())) + " has no attribute " +
                               name);
        if (locked[channelIndex(*channel)])
            return fail(q, name + " is listed twice");
        locked[channelIndex(*channel)] = true;
    }
    return true;
}

bool Reader::readAttributes(const QJsonValue &value, const std::string &p, Node &node) {
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    Animation &animation = SceneEditor::animationOf(node);
    for (auto it = object.begin(); it != object.end(); ++it) {
        const std::string name = str(it.key());
        const std::string q = p + "/" + name;
        const std::optional<Channel> channel = channelFromName(name);
        if (!channel)
            return fail(q, "unknown attribute");
        if (!node.hasChannel(*channel))
            return fail(q, "a " + std::string(nodeTypeName(node.type())) + " has no attribute " +
                               name);
        const int i = channelIndex(*channel);
        if (!it.value().isObject()) {
            if (!readStatic(it.value(), q, *channel, animation.values[i]))
                return false;
            continue;
        }
        const QJsonObject animated = it.value().toObject();
        if (!onlyKeys(animated, q, {"value", "curve"}))
            return false;
        const QJsonValue staticValue = animated.value(QLatin1String("value"));
        if (!staticValue.isUndefined() &&
            !readStatic(staticValue, q + "/value", *channel, animation.values[i]))
            return false;
        const QJsonValue curve = animated.value(QLatin1String("curve"));
        if (curve.isUndefined())
            return fail(q + "/curve", "missing");
        if (!channelInfo(*channel).keyable)
            return fail(q + "/curve", name + " is not keyable");
        auto c = std::make_shared<anim::Curve>();
        if (!readCurve(curve, q + "/curve", *channel, *c))
            return false;
        animation.curves[i] = std::move(c);
    }
    return true;
}

bool Reader::readStatic(const QJsonValue &v, const std::string &p, Channel channel, double &out) {
    const ChannelInfo &info = channelInfo(channel);
    switch (info.kind) {
    case ValueKind::Bool:
        if (!v.isBool())
            return expected(p, "true or false", v);
        out = v.toBool() ? 1.0 : 0.0;
        return true;
    case ValueKind::Enum: {
        if (!v.isString())
            return expected(p, "a display mode name", v);
        const std::optional<DisplayMode> mode = displayModeFromName(str(v.toString()));
        if (!mode)
            return fail(p, "unknown display mode " + quoted(str(v.toString())) +
                               " (slice, projection, both, hidden)");
        out = double(int(*mode));
        return true;
    }
    default:
        if (!v.isDouble())
            return expected(p, "a number", v);
        if (!isValidValue(channel, v.toDouble()))
            return fail(p, "the value is out of range");
        out = v.toDouble();
        return true;
    }
}

bool Reader::readTangent(const QJsonValue &value, const std::string &p, anim::Tangent &out) {
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p, {"type", "x", "y"}))
        return false;
    std::string type;
    if (!string(object, p, "type", type) || !number(object, p, "x", out.x) ||
        !number(object, p, "y", out.y))
        return false;
    const auto t = anim::tangentTypeFromName(type);
    if (!t)
        return fail(p + "/type", "unknown tangent type " + quoted(type));
    out.type = *t;
    return true;
}

bool Reader::readCurve(const QJsonValue &value, const std::string &p, Channel channel,
                       anim::Curve &out) {
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p, {"weighted", "preInfinity", "postInfinity", "keys"}))
        return false;
    const QJsonValue weighted = object.value(QLatin1String("weighted"));
    if (!weighted.isUndefined() && !weighted.isBool())
        return expected(p + "/weighted", "true or false", weighted);
    out.setWeighted(weighted.toBool(false));
    for (const char *side : {"preInfinity", "postInfinity"}) {
        const QJsonValue v = object.value(QLatin1String(side));
        if (v.isUndefined())
            continue;
        const auto type = anim::infinityTypeFromName(str(v.toString()));
        if (!v.isString() || !type)
            return fail(p + "/" + side,
                        "expected constant, linear, cycle, cycle-with-offset or oscillate");
        if (side[1] == 'r')
            out.setPreInfinity(*type);
        else
            out.setPostInfinity(*type);
    }
    const QJsonValue keysValue = object.value(QLatin1String("keys"));
    if (!keysValue.isArray())
        return expected(p + "/keys", "an array", keysValue);
    const QJsonArray list = keysValue.toArray();
    if (list.isEmpty())
        return fail(p + "/keys", "a curve needs at least one key");
    std::vector<anim::Key> keys(std::size_t(list.size()));
    for (qsizetype i = 0; i < list.size(); ++i) {
        const std::string q = p + "/keys/" + std::to_string(i);
        if (!list.at(i).isObject())
            return expected(q, "an object", list.at(i));
        const QJsonObject k = list.at(i).toObject();
        anim::Key &key = keys[std::size_t(i)];
        if (!onlyKeys(k, q, {"time", "value", "in", "out", "broken"}) ||
            !number(k, q, "time", key.frame) || !number(k, q, "value", key.value))
            return false;
        if (!isValidValue(channel, key.value))
            return fail(q + "/value", "the value is out of range");
        if (!readTangent(k.value(QLatin1String("in")), q + "/in", key.in) ||
            !readTangent(k.value(QLatin1String("out")), q + "/out", key.out))
            return false;
        const QJsonValue broken = k.value(QLatin1String("broken"));
        if (!broken.isUndefined() && !broken.isBool())
            return expected(q + "/broken", "true or false", broken);
        key.broken = broken.toBool(false);
    }
    std::string error;
    if (!out.setKeys(std::move(keys), &error))
        return fail(p + "/keys", error);
    return true;
}

bool Reader::readQuaternion(const QJsonValue &value, const std::string &p,
                            Eigen::Quaterniond &out) {
    const QJsonArray a = value.toArray();
    if (!value.isArray() || a.size() != 4)
        return fail(p, "expected [w, x, y, z]");
    double c[4];
    for (int k = 0; k < 4; ++k) {
        if (!a.at(k).isDouble())
            return fail(p + "/" + std::to_string(k), "expected a number");
        c[k] = a.at(k).toDouble();
    }
    out = Eigen::Quaterniond(c[0], c[1], c[2], c[3]);
    if (!std::isfinite(out.norm()) || out.norm() < 0.5 || out.norm() > 2.0)
        return fail(p, "expected a unit quaternion");
    return true;
}

bool Reader::readRotation(const QJsonValue &value, const std::string &p, Node &node) {
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p, {"mode", "keys"}))
        return false;
    std::string modeName;
    if (!string(object, p, "mode", modeName))
        return false;
    const auto mode = rotationModeFromName(modeName);
    if (!mode)
        return fail(p + "/mode", "expected euler or rotor");
    Animation &animation = SceneEditor::animationOf(node);
    animation.rotationMode = *mode;
    const QJsonValue keysValue = object.value(QLatin1String("keys"));
    if (keysValue.isUndefined())
        return true;
    if (!keysValue.isArray())
        return expected(p + "/keys", "an array", keysValue);
    const QJsonArray list = keysValue.toArray();
    auto track = std::make_shared<anim::RotorTrack>();
    for (qsizetype i = 0; i < list.size(); ++i) {
        const std::string q = p + "/keys/" + std::to_string(i);
        if (!list.at(i).isObject())
            return expected(q, "an object", list.at(i));
        const QJsonObject k = list.at(i).toObject();
        double frame = 0.0;
        Eigen::Quaterniond left, right;
        if (!onlyKeys(k, q, {"time", "left", "right"}) || !number(k, q, "time", frame) ||
            !readQuaternion(k.value(QLatin1String("left")), q + "/left", left) ||
            !readQuaternion(k.value(QLatin1String("right")), q + "/right", right))
            return false;
        const std::size_t before = track->size();
        if (!track->setKey(frame, Rotor4(left, right)) || track->size() == before)
            return fail(q + "/time", "two rotor keys at one frame");
    }
    if (!track->empty())
        animation.rotorTrack = std::move(track);
    return true;
}

bool Reader::readShape(const QJsonObject &object, const std::string &p, Node &node) {
    if (object.contains(QLatin1String("mesh4"))) {
        const QJsonValue text = object.value(QLatin1String("mesh4"));
        if (!text.isString())
            return expected(p + "/mesh4", "4DO text (a string)", text);
        TetMesh4 mesh;
        std::string error;
        if (!parse4do(text.toString().toStdString(), "4DO", mesh, &error))
            return fail(p + "/mesh4", error);
        SceneEditor::setShapeOf(node, ShapeSpec{}, makeMesh4(std::move(mesh)));
        return true;
    }
    const std::string q = p + "/shape";
    const QJsonValue value = object.value(QLatin1String("shape"));
    if (!value.isObject())
        return expected(q, "an object", value);
    const QJsonObject shape = value.toObject();
    if (!onlyKeys(shape, q, {"generator", "parameters"}))
        return false;
    ShapeSpec spec;
    if (!string(shape, q, "generator", spec.generatorId))
        return false;
    if (spec.generatorId.empty())
        return fail(q + "/generator", "the generator id is empty");
    const QJsonValue params = shape.value(QLatin1String("parameters"));
    if (!params.isUndefined()) {
        if (!params.isObject())
            return expected(q + "/parameters", "an object", params);
        const QJsonObject map = params.toObject();
        for (auto it = map.begin(); it != map.end(); ++it) {
            if (!it.value().isDouble())
                return expected(q + "/parameters/" + str(it.key()), "a number", it.value());
            spec.parameters[str(it.key())] = it.value().toDouble();
        }
    }
    Mesh4Ptr mesh;
    TetMesh4 generated;
    std::string error;
    if (!m_scene.shapeSource())
        warn(q, "no shape source: " + spec.generatorId + " was not generated");
    else if (!m_scene.shapeSource()->generate(spec.generatorId, spec.parameters, generated, &error))
        warn(q, spec.generatorId + ": " + error);
    else
        mesh = makeMesh4(std::move(generated));
    SceneEditor::setShapeOf(node, std::move(spec), std::move(mesh));
    return true;
}

bool Reader::readMesh3(const QJsonValue &value, const std::string &p, Node &node) {
    if (!value.isObject())
        return expected(p, "an object", value);
    const QJsonObject object = value.toObject();
    if (!onlyKeys(object, p,
                  {"positions", "triangles", "normals", "triangleNormals", "texcoords", "segments",
                   "triangleGroups"}))
        return false;
    // Reads a flat array of numbers, `width` per item.
    auto numbers = [&](const char *key, int width, bool required, std::vector<double> &out) {
        const QJsonValue v = object.value(QLatin1String(key));
        const std::string q = p + "/" + key;
        if (v.isUndefined())
            return !required || fail(q, "missing");
        if (!v.isArray())
            return expected(q, "an array", v);
        const QJsonArray a = v.toArray();
        if (a.size() % width != 0)
            return fail(q, "expected a multiple of " + std::to_string(width) + " numbers");
        out.resize(std::size_t(a.size()));
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (!a.at(i).isDouble() || !std::isfinite(a.at(i).toDouble()))
                return fail(q + "/" + std::to_string(i), "expected a number");
            out[std::size_t(i)] = a.at(i).toDouble();
        }
        return true;
    };
    auto indices = [&](const char *key, const std::vector<double> &in, std::size_t limit) {
        for (std::size_t i = 0; i < in.size(); ++i)
            if (in[i] < 0 || in[i] != std::floor(in[i]) || in[i] >= double(limit))
                return fail(p + "/" + key + "/" + std::to_string(i),
                            "expected an index below " + std::to_string(limit));
        return true;
    };
    std::vector<double> positions, triangles, normals, triangleNormals, texcoords, segments, groups;
    if (!numbers("positions", 3, true, positions) || !numbers("triangles", 3, true, triangles) ||
        !numbers("normals", 3, false, normals) ||
        !numbers("triangleNormals", 3, false, triangleNormals) ||
        !numbers("texcoords", 3, false, texcoords) || !numbers("segments", 2, false, segments) ||
        !numbers("triangleGroups", 1, false, groups))
        return false;
    const std::size_t vertexCount = positions.size() / 3;
    if (!indices("triangles", triangles, vertexCount) ||
        !indices("segments", segments, vertexCount) ||
        !indices("triangleNormals", triangleNormals, normals.size() / 3))
        return false;
    if (!triangleNormals.empty() && triangleNormals.size() != triangles.size())
        return fail(p + "/triangleNormals", "expected three per triangle");
    if (!texcoords.empty() && texcoords.size() != positions.size())
        return fail(p + "/texcoords", "expected one per position");
    if (!groups.empty() && groups.size() * 3 != triangles.size())
        return fail(p + "/triangleGroups", "expected one per triangle");
    for (std::size_t i = 0; i < groups.size(); ++i)
        if (groups[i] != std::floor(groups[i]) || std::abs(groups[i]) > 2147483647.0)
            return fail(p + "/triangleGroups/" + std::to_string(i), "expected an integer");
    TriMesh3 mesh;
    for (std::size_t i = 0; i < positions.size(); i += 3)
        mesh.positions.emplace_back(positions[i], positions[i + 1], positions[i + 2]);
    for (std::size_t i = 0; i < normals.size(); i += 3)
        mesh.normals.emplace_back(normals[i], normals[i + 1], normals[i + 2]);
    for (std::size_t i = 0; i < texcoords.size(); i += 3)
        mesh.texcoords.emplace_back(texcoords[i], texcoords[i + 1], texcoords[i + 2]);
    for (std::size_t i = 0; i < triangles.size(); i += 3)
        mesh.triangles.push_back(
            {Index(triangles[i]), Index(triangles[i + 1]), Index(triangles[i + 2])});
    for (std::size_t i = 0; i < triangleNormals.size(); i += 3)
        mesh.triangleNormals.push_back({Index(triangleNormals[i]), Index(triangleNormals[i + 1]),
                                        Index(triangleNormals[i + 2])});
    for (std::size_t i = 0; i < segments.size(); i += 2)
        mesh.segments.push_back({Index(segments[i]), Index(segments[i + 1])});
    for (double g : groups)
        mesh.triangleGroup.push_back(std::int32_t(g));
    SceneEditor::setMesh3Of(node, makeMesh3(std::move(mesh)));
    return true;
}

bool Reader::buildTree(std::vector<NodeRecord> &records) {
    std::map<NodeId, std::size_t> byId;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const auto [it, inserted] = byId.emplace(records[i].id, i);
        if (!inserted)
            return fail(records[i].pointer + "/id", "duplicate id " +
                                                        std::to_string(records[i].id) + " (also " +
                                                        records[it->second].pointer + ")");
    }
    for (const NodeRecord &r : records) {
        if (r.parent == kNoNode)
            continue;
        const auto it = byId.find(r.parent);
        if (it == byId.end())
            return fail(r.pointer + "/parent", "unknown parent id " + std::to_string(r.parent));
        // Walk up: a chain longer than the node count is a cycle.
        NodeId up = r.parent;
        for (std::size_t steps = 0; up != kNoNode; ++steps) {
            if (up == r.id || steps > records.size())
                return fail(r.pointer + "/parent", "cyclic parents (node " + std::to_string(r.id) +
                                                       " ends up under itself)");
            const auto next = byId.find(up);
            up = next == byId.end() ? kNoNode : records[next->second].parent;
        }
        const Node &parent = *records[it->second].node;
        if (!canParent(parent, r.node->type()))
            return fail(r.pointer + "/parent", "a " + std::string(nodeTypeName(r.node->type())) +
                                                   " cannot go under a " +
                                                   std::string(nodeTypeName(parent.type())));
    }
    // Insert in file order, a parent before its children wherever it is listed.
    std::set<NodeId> inserted;
    std::function<void(std::size_t)> insert = [&](std::size_t i) {
        NodeRecord &r = records[i];
        if (inserted.count(r.id))
            return;
        if (r.parent != kNoNode)
            insert(byId.at(r.parent));
        inserted.insert(r.id);
        SceneEditor::insertNode(m_scene, r.parent, -1, std::move(r.node));
    };
    for (std::size_t i = 0; i < records.size(); ++i)
        insert(i);
    return true;
}

} // namespace

bool parseScene(std::string_view text, const std::string &sourceName, Scene &scene,
                std::string *error, std::vector<std::string> *warnings) {
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(
        QByteArray::fromRawData(text.data(), qsizetype(text.size())), &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        if (error)
            *error = sourceName + ":" +
                     std::to_string(detail::lineOfOffset(text, std::size_t(parseError.offset))) +
                     ": " + str(parseError.errorString());
        return false;
    }
    if (!document.isObject()) {
        if (error)
            *error = sourceName + ":" + std::to_string(detail::lineOfPointer(text, "")) +
                     ": /: expected an object (not a Fourveo scene)";
        return false;
    }
    // The parser keeps the last of two equal keys without a word; a second "nodes" would drop
    // every node. Unknown keys are errors so that nothing is dropped silently: so are these.
    if (const auto duplicate = detail::firstDuplicateKey(text)) {
        if (error)
            *error = sourceName + ":" + std::to_string(duplicate->line) + ": " +
                     shortenedForMessage(duplicate->pointer) +
                     ": given twice (each key may appear once)";
        return false;
    }
    Reader reader(text, sourceName, scene, warnings);
    if (!reader.read(document.object())) {
        if (error)
            *error = reader.error();
        return false;
    }
    return true;
}

} // namespace fourveo::doc
