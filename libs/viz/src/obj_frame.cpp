#include <fourveo/viz/obj_frame.h>

#include <fourveo/viz/frame_geometry.h>

#include <fourveo/anim/rotor_track.h>
#include <fourveo/document/scene.h>

#include <charconv>
#include <unordered_set>

namespace fourveo::viz {

namespace {

void appendNumber(std::string &out, double value) {
    if (value == 0.0)
        value = 0.0; // -0 is written 0
    char buffer[32];
    out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

void appendVec4(std::string &out, const Vec4 &v) {
    for (int i = 0; i < 4; ++i) {
        if (i)
            out += ',';
        appendNumber(out, v[i]);
    }
}

std::string sanitized(const std::string &name) {
    std::string out = name;
    for (char &c : out) {
        const auto u = static_cast<unsigned char>(c);
        if (u <= 0x20 || u == 0x7f)
            c = '_';
    }
    return out;
}

bool exported(doc::NodeType type) {
    return type == doc::NodeType::Shape4 || type == doc::NodeType::Object3;
}

// "tx,ty,tz,tw"-style list of the node's channels at `frame`, only those its type has.
template <std::size_t N>
void appendChannels(std::string &out, const doc::Node &node, double frame,
                    const doc::Channel (&channels)[N], bool withNames) {
    bool first = true;
    for (const doc::Channel c : channels) {
        if (!node.hasChannel(c))
            continue;
        if (!first)
            out += ',';
        first = false;
        if (withNames) {
            // "rxy" → "xy=": the plane, as the CLI's --rotate and --shear flags take it.
            out += doc::channelInfo(c).name.substr(1);
            out += '=';
        }
        appendNumber(out, node.valueAt(c, frame));
    }
}

using doc::Channel;

void appendTransform(std::string &out, const doc::Node &node, double frame) {
    out += "translate ";
    appendChannels(out, node, frame, {Channel::Tx, Channel::Ty, Channel::Tz, Channel::Tw}, false);
    out += " rotate ";
    if (node.rotationMode() == doc::RotationMode::Rotor && node.rotorTrack()) {
        const Rotor4 r = node.rotorTrack()->evaluate(frame).canonical();
        const auto quaternion = [&](const Eigen::Quaterniond &q) {
            appendVec4(out, Vec4(q.w(), q.x(), q.y(), q.z()));
        };
        out += "rotor left=";
        quaternion(r.left());
        out += " right=";
        quaternion(r.right());
    } else {
        appendChannels(out, node, frame, doc::kRotationChannels, true);
    }
    if (node.hasChannel(Channel::Sx)) {
        out += " scale ";
        appendChannels(out, node, frame, {Channel::Sx, Channel::Sy, Channel::Sz, Channel::Sw},
                       false);
    }
    if (node.hasChannel(Channel::Hxy)) {
        out += " shear ";
        appendChannels(
            out, node, frame,
            {Channel::Hxy, Channel::Hxz, Channel::Hxw, Channel::Hyz, Channel::Hyw, Channel::Hzw},
            true);
    }
}

void appendCamera(std::string &out, const doc::Scene &scene, const doc::EvaluatedScene &frame) {
    out += "camera: ";
    const doc::EvaluatedNode *camera = frame.find(frame.camera);
    const doc::Node *node = scene.node(frame.camera);
    Mat5 world = Mat5::Identity();
    if (camera && node && frame.camera != doc::kNoNode) {
        out += node->name();
        world = camera->world;
    } else {
        out += "default";
    }
    // View space is the camera's frame: To at its origin, the eye (From) on its w axis at the
    // eye distance, Up and Over its y and z axes.
    const double d = frame.perspectiveDistance;
    const Vec4 to = world.block<4, 1>(0, 4);
    const Vec4 from = to + world.block<4, 1>(0, 3) * d;
    out += ": from ";
    appendVec4(out, from);
    out += " to ";
    appendVec4(out, to);
    out += " up ";
    appendVec4(out, world.block<4, 1>(0, 1));
    out += " over ";
    appendVec4(out, world.block<4, 1>(0, 2));
    out += ", eye distance ";
    appendNumber(out, d);
    out += '\n';
}

/// A "both" object as one OBJ group: the projection, then the cross-section (its vertices,
/// triangles and normals after the projection's). Faces without normals next to a section with
/// normals all refer to one zero normal, so the section's normals keep their corners.
const TriMesh3 &withSection(const ObjectGeometry &g, TriMesh3 &merged) {
    if (g.section.empty())
        return g.mesh;
    const TriMesh3 &p = g.mesh, &c = g.section;
    merged = p;
    merged.topologyKey = 0;
    const auto vertexOffset = static_cast<Index>(p.positions.size());
    merged.positions.insert(merged.positions.end(), c.positions.begin(), c.positions.end());
    for (const auto &t : c.triangles)
        merged.triangles.push_back({t[0] + vertexOffset, t[1] + vertexOffset, t[2] + vertexOffset});
    const bool textured = !p.texcoords.empty() || !c.texcoords.empty();
    merged.texcoords.resize(textured ? p.positions.size() : 0, Vec3::Zero());
    if (textured) {
        if (c.texcoords.size() == c.positions.size())
            merged.texcoords.insert(merged.texcoords.end(), c.texcoords.begin(), c.texcoords.end());
        else
            merged.texcoords.resize(merged.positions.size(), Vec3::Zero());
    }
    const bool sectionNormals =
        !c.normals.empty() && c.triangleNormals.size() == c.triangles.size();
    if (sectionNormals) {
        if (p.normals.empty() || p.triangleNormals.size() != p.triangles.size()) {
            merged.normals.assign(p.triangles.empty() ? 0 : 1, Vec3::Zero());
            merged.triangleNormals.assign(p.triangles.size(), {0, 0, 0});
        }
        const auto normalOffset = static_cast<Index>(merged.normals.size());
        merged.normals.insert(merged.normals.end(), c.normals.begin(), c.normals.end());
        for (const auto &t : c.triangleNormals)
            merged.triangleNormals.push_back(
                {t[0] + normalOffset, t[1] + normalOffset, t[2] + normalOffset});
    } else {
        merged.normals.clear();
        merged.triangleNormals.clear();
    }
    merged.triangleGroup.assign(p.triangles.size(), 0);
    merged.triangleGroup.resize(merged.triangles.size(), 1);
    merged.w.clear();
    return merged;
}

} // namespace

ObjNames::ObjNames(const doc::Scene &scene) {
    std::unordered_set<std::string> taken;
    // Id order, so the first node with a name keeps it whatever the tree looks like.
    for (const doc::Node *node : scene.nodes()) {
        if (!exported(node->type()))
            continue;
        std::string name = sanitized(node->name());
        if (!taken.insert(name).second) {
            name += "_" + std::to_string(node->id());
            while (!taken.insert(name).second)
                name += "_";
        }
        m_names.emplace(node->id(), std::move(name));
    }
}

std::string ObjNames::name(doc::NodeId id) const {
    const auto it = m_names.find(id);
    return it != m_names.end() ? it->second : "node" + std::to_string(id);
}

void MaterialLibrary::add(const doc::EvaluatedScene &frame, const ObjNames &names) {
    auto addOne = [&](doc::NodeId id, const doc::Color4 &color) {
        if (m_index.count({id, color}))
            return;
        const int n = ++m_countPerNode[id];
        std::string name = names.name(id);
        if (n > 1)
            name += "_" + std::to_string(n);
        m_index.emplace(std::make_pair(id, color), m_order.size());
        m_order.push_back({std::move(name), color});
    };
    for (const auto &shape : frame.shapes)
        addOne(shape.id, shape.color);
    for (const auto &object : frame.objects)
        addOne(object.id, object.color);
}

const std::string *MaterialLibrary::material(doc::NodeId id, const doc::Color4 &color) const {
    const auto it = m_index.find({id, color});
    return it == m_index.end() ? nullptr : &m_order[it->second].name;
}

std::string MaterialLibrary::format(const std::string &comment) const {
    std::string out;
    appendObjComment(out, comment);
    for (const Entry &e : m_order) {
        out += "\nnewmtl ";
        out += e.name;
        out += "\nKd ";
        for (int i = 0; i < 3; ++i) {
            if (i)
                out += ' ';
            appendNumber(out, e.color[i]);
        }
        out += "\nd ";
        appendNumber(out, e.color[3]);
        out += '\n';
    }
    return out;
}

std::string objFrameHeader(const doc::Scene &scene, const doc::EvaluatedScene &frame,
                           const FrameGeometry &geometry, const ObjNames &names,
                           const ObjFrameSettings &settings) {
    std::string out;
    out.reserve(256 + 160 * geometry.objects.size());
    out += settings.program;
    out += "\nsource: ";
    out += settings.source;
    out += "\nframe: ";
    appendNumber(out, frame.frame);
    out += '\n';
    appendCamera(out, scene, frame);
    out += "view: ";
    out += settings.view;

    // Visible groups and the drawn objects, depth first like the outliner, indented by depth.
    std::unordered_map<doc::NodeId, const ObjectGeometry *> drawn;
    for (const ObjectGeometry &g : geometry.objects)
        drawn.emplace(g.id, &g);
    std::vector<std::pair<const doc::Node *, int>> pending;
    const doc::Node &root = scene.root();
    for (std::size_t i = root.childCount(); i-- > 0;)
        pending.push_back({root.child(i), 0});
    while (!pending.empty()) {
        const auto [node, depth] = pending.back();
        pending.pop_back();
        const doc::EvaluatedNode *e = frame.find(node->id());
        const auto it = drawn.find(node->id());
        const bool isGroup = node->type() == doc::NodeType::Group;
        if (!e || !e->visible || (!isGroup && it == drawn.end()))
            continue; // hidden nodes hide their children too
        out += '\n';
        out.append(2 * static_cast<std::size_t>(depth), ' ');
        if (isGroup) {
            out += "group ";
            out += sanitized(node->name());
        } else {
            const ObjectGeometry &g = *it->second;
            out += "object ";
            out += names.name(node->id());
            out += g.is3D ? " (3D" : " (4D, ";
            if (!g.is3D)
                out += geometryModeName(g.mode);
            out += g.empty() ? ", nothing at this frame)" : ")";
        }
        out += ": ";
        appendTransform(out, *node, frame.frame);
        for (std::size_t i = node->childCount(); i-- > 0;)
            pending.push_back({node->child(i), depth + 1});
    }
    return out;
}

bool appendObjFrame(std::string &out, const doc::Scene &scene, const doc::EvaluatedScene &frame,
                    const FrameGeometry &geometry, const ObjNames &names,
                    const MaterialLibrary &materials, const ObjFrameSettings &settings,
                    std::string *error) {
    appendObjComment(out, objFrameHeader(scene, frame, geometry, names, settings));
    if (!settings.materialLibrary.empty()) {
        out += "mtllib ";
        out += settings.materialLibrary;
        out += '\n';
    }
    ObjIndexBase base;
    thread_local TriMesh3 merged; // a "both" object's two meshes as one; its storage is reused
    for (const ObjectGeometry &g : geometry.objects) {
        if (g.empty())
            continue; // an object away from the hyperplane leaves no group behind
        const std::string *material =
            settings.materialLibrary.empty() ? nullptr : materials.material(g.id, g.color);
        std::string refusal;
        if (!appendObjObject(out, withSection(g, merged), names.name(g.id),
                             material ? std::string_view(*material) : std::string_view(), base,
                             settings.write, &refusal)) {
            if (error)
                *error = "object '" + names.name(g.id) + "': " + refusal;
            return false;
        }
    }
    return true;
}

std::string describeView(const FrameGeometryOptions &options, double eyeDistance) {
    std::string text = options.mode
                           ? std::string("every shape as ") + geometryModeName(*options.mode)
                           : std::string("display modes from the scene");
    text += "; slices at view w = 0; ";
    if (options.projection == ProjectionKind::Parallel) {
        text += "parallel projection";
    } else {
        text += "perspective projection from the eye at view w = ";
        appendNumber(text, eyeDistance);
    }
    return text;
}

} // namespace fourveo::viz
