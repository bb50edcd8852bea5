// An example exporter plugin: writes a 3D triangle mesh (a slice or a projection of a 4D mesh,
// fourveo-cli slice / project) as ASCII PLY, which MeshLab, Blender and most 3D tools read.
// Vertices x y z, triangles as faces, projected feature edges as PLY "edge" elements.
#include <fourveo/mesh/file_io.h>
#include <fourveo/sdk/plugin.h>

#include <QObject>

#include <charconv>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

namespace {

using fourveo::TriMesh3;
namespace sdk = fourveo::sdk;

// Shortest text that reads back as the same double, independent of the locale.
void appendNumber(std::string &out, double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

void appendIndex(std::string &out, std::uint32_t value) {
    char buffer[16];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

/// Builds the whole file in memory. Returns false when the progress callback cancels.
bool formatPly(const TriMesh3 &mesh, const std::string &comment,
               const sdk::ProgressCallback &progress, std::string &out) {
    out = "ply\nformat ascii 1.0\n";
    // A PLY comment ends at the line's end: one comment line per line of the text.
    std::size_t start = 0;
    while (start < comment.size()) {
        std::size_t end = comment.find('\n', start);
        if (end == std::string::npos)
            end = comment.size();
        out += "comment " + comment.substr(start, end - start) + "\n";
        start = end + 1;
    }
    out += "element vertex " + std::to_string(mesh.positions.size()) +
           "\nproperty double x\nproperty double y\nproperty double z\n";
    out += "element face " + std::to_string(mesh.triangles.size()) +
           "\nproperty list uchar int vertex_indices\n";
    if (!mesh.segments.empty())
        out += "element edge " + std::to_string(mesh.segments.size()) +
               "\nproperty int vertex1\nproperty int vertex2\n";
    out += "end_header\n";

    const double total =
        static_cast<double>(mesh.positions.size() + mesh.triangles.size() + mesh.segments.size());
    std::size_t done = 0;
    // Asks the callback every 64k elements: often enough to cancel quickly, rarely enough to
    // cost nothing.
    auto step = [&]() {
        ++done;
        return !progress || done % 65536 != 0 || progress(static_cast<double>(done) / total);
    };
    for (const auto &p : mesh.positions) {
        appendNumber(out, p.x());
        out += ' ';
        appendNumber(out, p.y());
        out += ' ';
        appendNumber(out, p.z());
        out += '\n';
        if (!step())
            return false;
    }
    for (const auto &t : mesh.triangles) {
        out += '3';
        for (const auto index : t) {
            out += ' ';
            appendIndex(out, index);
        }
        out += '\n';
        if (!step())
            return false;
    }
    for (const auto &s : mesh.segments) {
        appendIndex(out, s[0]);
        out += ' ';
        appendIndex(out, s[1]);
        out += '\n';
        if (!step())
            return false;
    }
    return !progress || progress(1.0);
}

class PlyExporter final : public sdk::MeshExporter {
public:
    sdk::FileFormat format() const override {
        return {"example.ply", "ASCII PLY (example plugin)", {"ply"}, sdk::MeshKind::Tri3};
    }

    std::vector<sdk::ParameterSpec> options() const override {
        // fourveo-cli fills an option named "comment" with what produced the mesh.
        sdk::ParameterSpec comment;
        comment.id = "comment";
        comment.label = "Comment";
        comment.description = "text written as PLY comment lines in the header";
        comment.type = sdk::ParameterType::String;
        return {comment};
    }

    bool write(const std::string &path, const sdk::MeshData &data,
               const sdk::ResolvedParameters &options, const sdk::ProgressCallback &progress,
               std::string *error) const override {
        auto fail = [&](const std::string &message) {
            if (error)
                *error = path + ": " + message;
            return false;
        };
        const auto *mesh = std::get_if<TriMesh3>(&data);
        if (!mesh)
            return fail("PLY holds 3D triangle meshes; slice or project the 4D mesh first");
        // The header declares indices as PLY "int" (signed 32-bit), which every reader knows.
        if (mesh->positions.size() >
            static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
            return fail("too many vertices for PLY int indices");
        // No exception may leave a plugin: the host is built separately and cannot catch it.
        try {
            std::string text;
            if (!formatPly(*mesh, options.text("comment"), progress, text))
                return fail("cancelled");
            // path.tmp, flushed, then renamed over path: a reader never sees half a file and a
            // failed write leaves the old file as it was.
            return fourveo::writeFileAtomically(path, text, error);
        } catch (const std::exception &e) {
            return fail(e.what());
        }
    }
};

} // namespace

class ExampleExporterPlugin : public QObject, public sdk::Plugin {
    Q_OBJECT
    // example_exporter.json is generated by fourveo_add_plugin() from example_exporter.json.in.
    Q_PLUGIN_METADATA(IID FOURVEO_PLUGIN_IID FILE "example_exporter.json")
    Q_INTERFACES(fourveo::sdk::Plugin)

public:
    std::vector<std::unique_ptr<sdk::MeshExporter>> exporters() override {
        std::vector<std::unique_ptr<sdk::MeshExporter>> list;
        list.push_back(std::make_unique<PlyExporter>());
        return list;
    }
};

#include "ply_exporter_plugin.moc"
