#include "tesserxel_format.h"

#include "progress.h"

#include <fourveo/mesh/validate.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <new>
#include <string_view>
#include <vector>

namespace fourveo::formats {

sdk::FileFormat tesserxelFormat() {
    return {"tesserxel",
            "tesserxel 4D OBJ tetrahedral mesh (rename tesserxel's .obj files to .obj4)",
            {"obj4"},
            sdk::MeshKind::Tet4};
}

namespace {

// Thrown inside the parser with the text after "file:line: ".
struct LineError {
    std::string message;
};

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t pos = 0;
    while (pos < line.size()) {
        const std::size_t start = line.find_first_not_of(" \t", pos);
        if (start == std::string_view::npos)
            break;
        std::size_t end = line.find_first_of(" \t", start);
        if (end == std::string_view::npos)
            end = line.size();
        fields.push_back(line.substr(start, end - start));
        pos = end;
    }
    return fields;
}

double parseCoordinate(std::string_view token) {
    const char *first = token.data();
    const char *last = first + token.size();
    if (first != last && *first == '+')
        ++first; // from_chars does not take a leading '+', OBJ writers may print one
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range)
        throw LineError{"v coordinate '" + std::string(token) + "' is out of range"};
    if (ec != std::errc() || ptr != last || first == last || *first == '+')
        throw LineError{"v coordinate '" + std::string(token) + "' is not a number"};
    if (!std::isfinite(value))
        throw LineError{"v coordinate '" + std::string(token) +
                        "' is not finite (NaN and infinity are invalid)"};
    return value;
}

std::string vertexCount(std::size_t count) {
    return std::to_string(count) + (count == 1 ? " vertex is" : " vertices are");
}

// A 1-based OBJ index (negative: relative to the end) into the `count` vertices read so far.
// "a/b/c" corners are read for their vertex part, as OBJ faces write them.
Index parseIndex(std::string_view token, std::size_t count) {
    const std::string_view vertex = token.substr(0, token.find('/'));
    long long value = 0;
    const auto [ptr, ec] = std::from_chars(vertex.data(), vertex.data() + vertex.size(), value);
    if (ec == std::errc::result_out_of_range)
        throw LineError{"t index " + std::string(token) + " is out of range (only " +
                        vertexCount(count) + " defined so far)"};
    if (ec != std::errc() || ptr != vertex.data() + vertex.size())
        throw LineError{"t has a bad index '" + std::string(token) + "'"};
    if (value == 0)
        throw LineError{"t has index 0 (indices are 1-based; negative ones count from the end)"};
    const long long n = static_cast<long long>(count);
    const long long zeroBased = value > 0 ? value - 1 : n + value;
    if (zeroBased < 0 || zeroBased >= n)
        throw LineError{"t refers to vertex " + std::string(vertex) + " but only " +
                        vertexCount(count) + " defined so far"};
    return static_cast<Index>(zeroBased);
}

bool isIgnoredKeyword(std::string_view keyword) {
    for (const std::string_view ignored : {"vn", "vt", "o", "g", "s", "usemtl", "mtllib"}) {
        if (keyword == ignored)
            return true;
    }
    return false;
}

// The parse proper; throws LineError and sets `line` to the line being read.
void parseLines(std::string_view text, TetMesh4 &mesh, std::size_t &line) {
    // A UTF-8 byte-order mark (Windows editors write one) is not part of the first line.
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    std::size_t pos = 0;
    line = 0;
    while (pos < text.size()) {
        ++line;
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view content = text.substr(pos, end - pos);
        pos = end + 1;
        if (!content.empty() && content.back() == '\r')
            content.remove_suffix(1);
        content = content.substr(0, content.find('#'));
        const std::vector<std::string_view> fields = splitFields(content);
        if (fields.empty())
            continue;
        const std::string_view keyword = fields[0];
        if (keyword == "v") {
            // tesserxel's writer (ObjFile.stringify) drops a trailing " 0.000000" and its reader
            // pads it back, so "v x y z" is a vertex at w = 0.
            if (fields.size() != 4 && fields.size() != 5)
                throw LineError{"v takes 4 coordinates (x y z w; w = 0 may be left out), found " +
                                std::to_string(fields.size() - 1)};
            mesh.positions.emplace_back(parseCoordinate(fields[1]), parseCoordinate(fields[2]),
                                        parseCoordinate(fields[3]),
                                        fields.size() == 5 ? parseCoordinate(fields[4]) : 0.0);
        } else if (keyword == "t") {
            if (fields.size() != 5)
                throw LineError{"t takes 4 vertex indices (a b c d), found " +
                                std::to_string(fields.size() - 1)};
            Tet tet{};
            for (std::size_t i = 0; i < 4; ++i)
                tet[i] = parseIndex(fields[i + 1], mesh.positions.size());
            mesh.tets.push_back(tet);
        } else if (keyword == "f") {
            throw LineError{"f is a face: this is a tesserxel face mesh, and only tetrahedral "
                            "meshes (t lines) are read"};
        } else if (!isIgnoredKeyword(keyword)) {
            throw LineError{"unknown keyword '" + std::string(keyword) +
                            "' (tesserxel 4D OBJ has v, t and #; vn, vt, o, g, s, usemtl and "
                            "mtllib are ignored)"};
        }
    }
    if (mesh.tets.empty()) {
        line = std::max<std::size_t>(line, 1);
        throw LineError{"end of file and no tetrahedra ('t a b c d' lines)"};
    }
}

// Welds, orients outward and validates; returns "" or what is wrong with the whole mesh.
std::string repairAndCheck(TetMesh4 &mesh) {
    RepairOptions repair;
    repair.dropDegenerate = false; // a flat tetrahedron is the file's error, reported below
    repairMesh(mesh, repair);
    const MeshReport report = validateMesh(mesh, repair.degenerateTolerance);
    if (report.degenerateTets > 0)
        return std::to_string(report.degenerateTets) +
               " degenerate tetrahedra (zero 3-volume or a repeated vertex)";
    if (!report.closed)
        return "the boundary is not closed (" + std::to_string(report.boundaryFaces) +
               " faces belong to one tetrahedron, " + std::to_string(report.nonManifoldFaces) +
               " to three or more)";
    if (!report.oriented)
        return "the boundary cannot be oriented consistently (" +
               std::to_string(report.misorientedFaces) + " faces disagree)";
    if (!report.valid())
        return "the boundary does not enclose a positive 4-volume";
    return {};
}

} // namespace

bool TesserxelImporter::read(const std::string &path, const sdk::ResolvedParameters &,
                             sdk::MeshData &out, const sdk::ProgressCallback &progress,
                             std::string *error) const {
    std::string text;
    if (!readTextWithProgress(progress, path, 0.3, text, error))
        return false;
    TetMesh4 mesh;
    std::size_t line = 0;
    try {
        parseLines(text, mesh, line);
    } catch (const LineError &e) {
        return fail(error, path + ":" + std::to_string(line) + ": " + e.message);
    } catch (const std::bad_alloc &) {
        return fail(error, path + ":" + std::to_string(line) + ": out of memory");
    }
    if (!reportProgress(progress, 0.7, path, error))
        return false;
    if (const std::string problem = repairAndCheck(mesh); !problem.empty())
        return fail(error, path + ": " + problem);
    out = std::move(mesh);
    finishProgress(progress);
    return true;
}

} // namespace fourveo::formats
