#include <fourveo/viz/usd_export.h>

#include <fourveo/document/scene.h>
#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/float_range.h>
#include <fourveo/viz/frame_range.h>
#include <fourveo/viz/frame_set.h>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace fourveo::viz {

namespace {

// USD stores points as 32-bit floats (point3f): the shortest text that reads back as the same
// float, so files stay small and round-trip exactly.
void appendFloat(std::string &out, double value) {
    // formatUsda checks every frame's geometry first (checkFrameGeometryRange): no inf is written.
    assert(fitsFloat(value));
    auto f = static_cast<float>(value);
    if (f == 0.0f)
        f = 0.0f; // -0 is written 0
    char buffer[32];
    out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, f).ptr);
}

void appendInt(std::string &out, long long value) {
    char buffer[24];
    out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

void appendColor(std::string &out, const doc::Color4 &c) {
    out += "[(";
    for (int i = 0; i < 3; ++i) {
        if (i)
            out += ", ";
        appendFloat(out, c[std::size_t(i)]);
    }
    out += ")]";
}

/// A USD string literal: backslashes, quotes and line breaks escaped.
std::string quoted(const std::string &text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\')
            out += '\\';
        if (c == '\n')
            out += "\\n";
        else if (c != '\r')
            out += c;
    }
    return out + '"';
}

bool exported(doc::NodeType type) {
    return type == doc::NodeType::Shape4 || type == doc::NodeType::Object3;
}

constexpr const char *kSampleIndent = "            ";

/// One Mesh prim's time-sampled attributes, built frame by frame in ascending order. An
/// object first seen at a later frame gets empty samples for the frames before it.
struct MeshTrack {
    std::string points, counts, indices;
    std::string extent;      ///< at the frames with points only (an empty mesh has no bounds)
    std::size_t sampled = 0; ///< frames written so far (index into the sorted frames)
    bool hasGeometry = false;
    std::vector<std::pair<double, doc::Color4>> colors; ///< at the frames where it has geometry

    void appendEmpty(double frame) {
        for (std::string *s : {&points, &counts, &indices}) {
            *s += kSampleIndent;
            *s += frameText(frame);
            *s += ": [],\n";
        }
        ++sampled;
    }

    void fillTo(const std::vector<double> &frames, std::size_t index) {
        while (sampled < index)
            appendEmpty(frames[sampled]);
    }

    void append(double frame, const ObjectGeometry &g) {
        for (std::string *s : {&points, &counts, &indices}) {
            *s += kSampleIndent;
            *s += frameText(frame);
            *s += ": [";
        }
        // A "both" object is one mesh: the projection, then the cross-section inside it.
        bool first = true;
        for (const TriMesh3 *mesh : {&g.mesh, &g.section})
            for (const Vec3 &p : mesh->positions) {
                points += first ? "(" : ", (";
                first = false;
                appendFloat(points, p.x());
                points += ", ";
                appendFloat(points, p.y());
                points += ", ";
                appendFloat(points, p.z());
                points += ')';
            }
        Eigen::Vector3f lo = Eigen::Vector3f::Constant(HUGE_VALF), hi = -lo;
        for (const TriMesh3 *mesh : {&g.mesh, &g.section})
            for (const Vec3 &p : mesh->positions) {
                lo = lo.cwiseMin(p.cast<float>());
                hi = hi.cwiseMax(p.cast<float>());
            }
        if (!first) { // some point was written
            extent += kSampleIndent;
            extent += frameText(frame);
            extent += ": [";
            for (const Eigen::Vector3f *corner : {&lo, &hi}) {
                extent += corner == &lo ? "(" : "), (";
                for (int k = 0; k < 3; ++k) {
                    if (k)
                        extent += ", ";
                    appendFloat(extent, (*corner)[k]);
                }
            }
            extent += ")],\n";
        }
        first = true;
        long long offset = 0;
        for (const TriMesh3 *mesh : {&g.mesh, &g.section}) {
            for (const auto &t : mesh->triangles) {
                counts += first ? "3" : ", 3";
                for (int k = 0; k < 3; ++k) {
                    if (!first || k)
                        indices += ", ";
                    appendInt(indices, offset + t[std::size_t(k)]);
                }
                first = false;
            }
            offset += static_cast<long long>(mesh->positions.size());
        }
        for (std::string *s : {&points, &counts, &indices})
            *s += "],\n";
        if (!g.mesh.triangles.empty() || !g.section.triangles.empty()) {
            hasGeometry = true;
            colors.emplace_back(frame, g.color);
        }
        ++sampled;
    }
};

void appendSampled(std::string &out, const char *declaration, const std::string &samples) {
    out += "        ";
    out += declaration;
    out += ".timeSamples = {\n";
    out += samples;
    out += "        }\n";
}

/// Constant interpolation: one colour for the whole mesh. An animated colour gets its samples
/// after a plain declaration that carries the metadata (USDA allows no metadata on a
/// .timeSamples statement).
void appendDisplayColor(std::string &out, const MeshTrack &track) {
    const bool constant = std::all_of(track.colors.begin(), track.colors.end(), [&](const auto &c) {
        return c.second == track.colors.front().second;
    });
    out += "        color3f[] primvars:displayColor ";
    if (constant) {
        out += "= ";
        appendColor(out, track.colors.front().second);
        out += ' ';
    }
    out += "(\n            interpolation = \"constant\"\n        )\n";
    if (constant)
        return;
    out += "        color3f[] primvars:displayColor.timeSamples = {\n";
    for (const auto &[frame, color] : track.colors) {
        out += kSampleIndent;
        out += frameText(frame);
        out += ": ";
        appendColor(out, color);
        out += ",\n";
    }
    out += "        }\n";
}

} // namespace

std::string usdIdentifier(const std::string &name) {
    std::string out = name;
    for (char &c : out) {
        const bool ok =
            (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
        if (!ok)
            c = '_';
    }
    if (out.empty() || (out[0] >= '0' && out[0] <= '9'))
        out.insert(out.begin(), '_');
    return out;
}

std::string formatUsda(const doc::Scene &scene, const UsdExportSettings &settings,
                       const UsdExportCallbacks *callbacks, std::string *error) {
    std::vector<double> frames = settings.frames;
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    if (frames.empty())
        return {};

    std::unordered_map<doc::NodeId, MeshTrack> tracks;
    doc::EvaluatedScene evaluated;
    FrameGeometry geometry;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        if (callbacks && callbacks->stopRequested && callbacks->stopRequested())
            return {};
        doc::evaluate(scene, frames[i], evaluated);
        // The whole layer is built before anything is written: a frame whose transforms
        // overflow, or whose geometry leaves the floats of point3f, refuses the export, and no
        // file is made.
        std::string refusal =
            checkFrameRange(scene, frames[i], evaluated, settings.geometry, geometry);
        if (refusal.empty()) {
            computeFrameGeometry(evaluated, settings.geometry, geometry);
            refusal = checkFrameGeometryRange(scene, frames[i], geometry);
        }
        if (!refusal.empty()) {
            if (error)
                *error = std::move(refusal);
            return {};
        }
        for (const ObjectGeometry &g : geometry.objects) {
            MeshTrack &track = tracks[g.id];
            track.fillTo(frames, i);
            track.append(frames[i], g);
        }
        if (callbacks && callbacks->frameDone)
            callbacks->frameDone(i + 1, frames.size());
    }

    // Names in id order, so the first node with a name keeps it whatever the tree looks like.
    std::unordered_map<doc::NodeId, std::string> names;
    std::unordered_set<std::string> taken;
    for (const doc::Node *node : scene.nodes()) {
        if (!exported(node->type()))
            continue;
        std::string name = usdIdentifier(node->name());
        if (!taken.insert(name).second) {
            name += "_" + std::to_string(node->id());
            while (!taken.insert(name).second)
                name += "_";
        }
        names.emplace(node->id(), std::move(name));
    }

    const std::string fps = [&] {
        std::string s;
        appendFloat(s, scene.timeSettings().fps);
        return s;
    }();
    std::string out = "#usda 1.0\n(\n    defaultPrim = \"World\"\n";
    if (!settings.program.empty() || !settings.source.empty()) {
        const char *separator = settings.program.empty() || settings.source.empty() ? "" : ": ";
        out += "    doc = " + quoted(settings.program + separator + settings.source) + '\n';
    }
    out += "    endTimeCode = ";
    out += frameText(frames.back());
    out += "\n    framesPerSecond = " + fps;
    out += "\n    metersPerUnit = 1\n    startTimeCode = ";
    out += frameText(frames.front());
    out += "\n    timeCodesPerSecond = " + fps;
    out += "\n    upAxis = \"Y\"\n)\n\ndef Xform \"World\"\n{\n";

    // Tree order, depth first like the outliner; the geometry is in view space already, so the
    // meshes sit flat under the root.
    std::vector<const doc::Node *> pending;
    const doc::Node &root = scene.root();
    for (std::size_t i = root.childCount(); i-- > 0;)
        pending.push_back(root.child(i));
    bool firstMesh = true;
    while (!pending.empty()) {
        const doc::Node *node = pending.back();
        pending.pop_back();
        for (std::size_t i = node->childCount(); i-- > 0;)
            pending.push_back(node->child(i));
        const auto it = tracks.find(node->id());
        if (it == tracks.end() || !it->second.hasGeometry)
            continue;
        MeshTrack &track = it->second;
        track.fillTo(frames, frames.size());
        if (!firstMesh)
            out += '\n';
        firstMesh = false;
        out += "    def Mesh \"" + names[node->id()] + "\"\n    {\n";
        if (!track.extent.empty())
            appendSampled(out, "float3[] extent", track.extent);
        appendSampled(out, "int[] faceVertexCounts", track.counts);
        appendSampled(out, "int[] faceVertexIndices", track.indices);
        out += "        uniform token orientation = \"rightHanded\"\n";
        appendSampled(out, "point3f[] points", track.points);
        appendDisplayColor(out, track);
        out += "        uniform token subdivisionScheme = \"none\"\n    }\n";
    }
    out += "}\n";
    return out;
}

bool writeUsda(const doc::Scene &scene, const UsdExportSettings &settings, const std::string &path,
               std::string *error, const UsdExportCallbacks *callbacks) {
    if (settings.frames.empty()) {
        if (error)
            *error = path + ": no frames to export";
        return false;
    }
    std::string refusal;
    const std::string text = formatUsda(scene, settings, callbacks, &refusal);
    if (text.empty()) { // frames were given, so only a stop or a refusal leaves nothing
        if (error)
            *error = refusal.empty() ? path + ": export cancelled, nothing written"
                                     : path + ": " + refusal;
        return false;
    }
    return writeFileAtomically(path, text, error);
}

} // namespace fourveo::viz
