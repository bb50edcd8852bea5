#include "tesserxel_format.h"

#include "progress.h"

#include <fourveo/mesh/text_scanner.h>
#include <fourveo/mesh/validate.h>

#include <cstdint>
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

std::string vertexCount(std::size_t count) {
    return std::to_string(count) + (count == 1 ? " vertex is" : " vertices are");
}

// A 1-based OBJ index (negative: relative to the end) into the `count` vertices read so far.
// "a/b/c" corners are read for their vertex part, as OBJ faces write them.
Index parseIndex(std::string_view token, std::size_t count) {
    const std::string_view vertex = token.substr(0, token.find('/'));
    std::int64_t value = 0;
    const NumberStatus status = parseInt64(vertex, value);
    if (status == NumberStatus::OutOfRange)
        throw TextError{"t index " + std::string(token) + " is out of range (only " +
                        vertexCount(count) + " defined so far)"};
    if (status != NumberStatus::Ok)
        throw TextError{"t has a bad index '" + std::string(token) + "'"};
    if (value == 0)
        throw TextError{"t has index 0 (indices are 1-based; negative ones count from the end)"};
    const auto n = static_cast<std::int64_t>(count);
    const std::int64_t zeroBased = value > 0 ? value - 1 : n + value;
    if (zeroBased < 0 || zeroBased >= n)
        throw TextError{"t refers to vertex " + std::string(vertex) + " but only " +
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

// The parse proper; TextScanner::run() puts the file and line before its TextErrors.
void parseLines(TextScanner &lines, TetMesh4 &mesh) {
    std::vector<std::string_view> fields;
    while (lines.nextContentLine()) {
        lines.remainingTokens(fields);
        const std::string_view keyword = fields[0];
        if (keyword == "v") {
            // tesserxel's writer (ObjFile.stringify) drops a trailing " 0.000000" and its reader
            // pads it back, so "v x y z" is a vertex at w = 0.
            if (fields.size() != 4 && fields.size() != 5)
                throw TextError{"v takes 4 coordinates (x y z w; w = 0 may be left out), found " +
                                std::to_string(fields.size() - 1)};
            const char *what = "v coordinate";
            mesh.positions.emplace_back(lines.number(fields[1], what),
                                        lines.number(fields[2], what),
                                        lines.number(fields[3], what),
                                        fields.size() == 5 ? lines.number(fields[4], what) : 0.0);
        } else if (keyword == "t") {
            if (fields.size() != 5)
                throw TextError{"t takes 4 vertex indices (a b c d), found " +
                                std::to_string(fields.size() - 1)};
            Tet tet{};
            for (std::size_t i = 0; i < 4; ++i)
                tet[i] = parseIndex(fields[i + 1], mesh.positions.size());
            mesh.tets.push_back(tet);
        } else if (keyword == "f") {
            throw TextError{"f is a face: this is a tesserxel face mesh, and only tetrahedral "
                            "meshes (t lines) are read"};
        } else if (!isIgnoredKeyword(keyword)) {
            throw TextError{"unknown keyword '" + std::string(keyword) +
                            "' (tesserxel 4D OBJ has v, t and #; vn, vt, o, g, s, usemtl and "
                            "mtllib are ignored)"};
        }
    }
    if (mesh.tets.empty())
        throw TextError{"end of file and no tetrahedra ('t a b c d' lines)"};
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
    TextScanner lines(text, path);
    if (!lines.run([&] { parseLines(lines, mesh); }, error))
        return false;
    if (!reportProgress(progress, 0.7, path, error))
        return false;
    if (const std::string problem = repairAndCheck(mesh); !problem.empty())
        return fail(error, path + ": " + problem);
    out = std::move(mesh);
    finishProgress(progress);
    return true;
}

} // namespace fourveo::formats
