#include "tet_text_export.h"

#include "messages.h"
#include "off4_format.h"
#include "tesserxel_format.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

namespace fourveo::formats {

namespace {

void appendNumber(std::string &out, double value) {
    char buffer[32];
    out.append(buffer,
               std::to_chars(buffer, buffer + sizeof buffer, value == 0.0 ? 0.0 : value).ptr);
}

// The first vertex with a coordinate no text format holds, as the refusal says it.
bool finitePositions(const TetMesh4 &mesh, std::string *refusal) {
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        if (!mesh.positions[v].allFinite()) {
            if (refusal)
                *refusal = message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                     "vertex %1 has a coordinate that is not a "
                                                     "finite number"),
                                   {std::to_string(v + 1)});
            return false;
        }
    }
    return true;
}

void appendComment(std::string &out, const std::string &comment) {
    std::size_t start = 0;
    while (start <= comment.size() && !comment.empty()) {
        const std::size_t end = std::min(comment.find('\n', start), comment.size());
        out += "# ";
        out.append(comment, start, end - start);
        out += '\n';
        start = end + 1;
    }
}

void appendVertex(std::string &out, const Vec4 &p) {
    for (int a = 0; a < 4; ++a) {
        if (a)
            out += ' ';
        appendNumber(out, p[a]);
    }
}

bool writeMesh(const std::string &path, const sdk::MeshData &data,
               const sdk::ResolvedParameters &options, const sdk::ProgressCallback &progress,
               std::string *error, const char *formatName,
               std::string (*format)(const TetMesh4 &, const std::string &, std::string *)) {
    const auto *mesh = std::get_if<TetMesh4>(&data);
    if (!mesh)
        return fail(error, message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                     "%1: %2 holds 4D tetrahedral meshes and "
                                                     "this is a 3D triangle mesh; export it as "
                                                     "OBJ instead"),
                                   {path, formatName}));
    if (!reportProgress(progress, 0.0, path, error))
        return false;
    std::string refusal;
    const std::string text = format(*mesh, headerComment(options), &refusal);
    if (!refusal.empty())
        return fail(error, path + ": " + refusal);
    return writeTextWithProgress(progress, path, text, error);
}

} // namespace

std::string formatTesserxel(const TetMesh4 &mesh, const std::string &comment,
                            std::string *refusal) {
    if (!finitePositions(mesh, refusal))
        return {};
    std::string out;
    out.reserve(mesh.positions.size() * 64 + mesh.tets.size() * 32);
    appendComment(out, comment);
    for (const Vec4 &p : mesh.positions) {
        out += "v ";
        appendVertex(out, p);
        out += '\n';
    }
    for (const Tet &t : mesh.tets) {
        out += 't';
        for (const Index v : t) {
            out += ' ';
            out += std::to_string(std::uint64_t(v) + 1);
        }
        out += '\n';
    }
    return out;
}

std::string formatOff4(const TetMesh4 &mesh, const std::string &comment, std::string *refusal) {
    if (!finitePositions(mesh, refusal))
        return {};
    // Each triangle once, by its sorted corners; the cells refer to them by number.
    std::map<std::array<Index, 3>, std::size_t> faceIndex;
    std::vector<std::array<Index, 3>> faces;
    std::vector<std::array<std::size_t, 4>> cells;
    cells.reserve(mesh.tets.size());
    std::set<std::pair<Index, Index>> edges;
    for (const Tet &t : mesh.tets) {
        std::array<std::size_t, 4> cell{};
        for (int f = 0; f < 4; ++f) {
            std::array<Index, 3> tri{};
            int n = 0;
            for (int c = 0; c < 4; ++c)
                if (c != f)
                    tri[std::size_t(n++)] = t[std::size_t(c)];
            std::array<Index, 3> key = tri;
            std::sort(key.begin(), key.end());
            const auto [it, added] = faceIndex.emplace(key, faces.size());
            if (added) {
                faces.push_back(tri);
                for (int e = 0; e < 3; ++e)
                    edges.insert(std::minmax(key[std::size_t(e)], key[std::size_t((e + 1) % 3)]));
            }
            cell[std::size_t(f)] = it->second;
        }
        cells.push_back(cell);
    }
    std::string out = "4OFF\n";
    appendComment(out, comment);
    out += std::to_string(mesh.positions.size()) + ' ' + std::to_string(faces.size()) + ' ' +
           std::to_string(edges.size()) + ' ' + std::to_string(cells.size()) + '\n';
    for (const Vec4 &p : mesh.positions) {
        appendVertex(out, p);
        out += '\n';
    }
    for (const auto &f : faces)
        out += "3 " + std::to_string(f[0]) + ' ' + std::to_string(f[1]) + ' ' +
               std::to_string(f[2]) + '\n';
    for (const auto &c : cells)
        out += "4 " + std::to_string(c[0]) + ' ' + std::to_string(c[1]) + ' ' +
               std::to_string(c[2]) + ' ' + std::to_string(c[3]) + '\n';
    return out;
}

sdk::FileFormat TesserxelExporter::format() const {
    return tesserxelFormat();
}

bool TesserxelExporter::write(const std::string &path, const sdk::MeshData &data,
                              const sdk::ResolvedParameters &options,
                              const sdk::ProgressCallback &progress, std::string *error) const {
    return writeMesh(path, data, options, progress, error, "tesserxel's 4D OBJ", &formatTesserxel);
}

sdk::FileFormat Off4Exporter::format() const {
    return off4Format();
}

bool Off4Exporter::write(const std::string &path, const sdk::MeshData &data,
                         const sdk::ResolvedParameters &options,
                         const sdk::ProgressCallback &progress, std::string *error) const {
    return writeMesh(path, data, options, progress, error, "4OFF", &formatOff4);
}

} // namespace fourveo::formats
