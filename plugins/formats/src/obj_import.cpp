// The OBJ reader: one pass over the lines (libs/mesh text_scanner.h), building the triangle mesh
// as it goes. Triangles are stored as they come; a polygon is triangulated as soon as its corners'
// positions are known (at once unless it refers to a vertex further down the file, which is then
// done at the end in the slots kept for it). Texture coordinates and normals are kept per triangle
// corner while every face corner has one and dropped the moment one has none. What needs the
// whole file waits for its end: indices to vertices defined later, and the split of a position
// used with two texture coordinates.
#include "obj_import.h"

#include "messages.h"

#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/message_text.h>
#include <fourveo/mesh/polygon_triangulation.h>
#include <fourveo/mesh/reserve.h>
#include <fourveo/mesh/text_scanner.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

namespace fourveo::formats {

namespace {

// Statements of the OBJ specification (polygonal and free-form) that a reader may meet.
constexpr std::array<std::string_view, 38> kKnownStatements = {
    "v",    "vt",         "vn",        "vp",     "f",      "l",      "p",        "o",
    "g",    "s",          "mg",        "usemtl", "mtllib", "usemap", "maplib",   "cstype",
    "deg",  "bmat",       "step",      "curv",   "curv2",  "surf",   "parm",     "trim",
    "hole", "scrv",       "sp",        "end",    "con",    "bevel",  "c_interp", "d_interp",
    "lod",  "shadow_obj", "trace_obj", "ctech",  "stech",  "call"};

// Faces have at most this many corners (a bound on the triangulation's work per line).
constexpr std::size_t kMaxFaceCorners = 255;

constexpr Index kAbsent = std::numeric_limits<Index>::max();

// The indices of one face or `l` corner, 0-based; kAbsent when not given.
struct Corner {
    std::int64_t v = 0;
    std::int64_t vt = kAbsent;
    std::int64_t vn = kAbsent;
};

enum Kind { kPosition, kTexcoord, kNormal };

// The messages for an index past the end, "%1": the 1-based index, "%2": how many there are.
constexpr const char *kOutOfRange[3] = {
    QT_TRANSLATE_NOOP("fourveo::formats", "vertex index %1 is out of range (the file has %2)"),
    QT_TRANSLATE_NOOP("fourveo::formats",
                      "texture coordinate index %1 is out of range (the file has %2)"),
    QT_TRANSLATE_NOOP("fourveo::formats", "normal index %1 is out of range (the file has %2)")};

// An index to a vertex, texture coordinate or normal not defined yet, checked at the end.
struct LaterIndex {
    std::size_t line;
    Kind kind;
    std::int64_t index; ///< 0-based
};

// A polygon with a corner defined later in the file: its triangles go into the slots kept for it.
struct LaterPolygon {
    std::size_t firstTriangle;
    std::vector<Corner> corners;
};

class Reader {
public:
    Reader(TextScanner &lines, const std::string &sourceName)
        : m_lines(lines)
        , m_sourceName(sourceName) {}

    bool run(TriMesh3 &out, std::string *error);
    /// Reserves the arrays of a large file once, from the counts of its v, vn, vt and f lines
    /// (countLines): a face is at least one triangle.
    void reserve(const std::vector<std::size_t> &counts, std::uint64_t textBytes) {
        // The shortest line of each: "v a b c", "vn a b c", "vt u", "f a b c", with its break.
        auto count = [&](std::size_t i, std::size_t shortest) {
            return plausibleCount(counts[i], textBytes, shortest);
        };
        const std::size_t faces = count(3, 8);
        reserveForFilling(m_positions, count(0, 8));
        reserveForFilling(m_normals, count(1, 9));
        reserveForFilling(m_texcoords, count(2, 5));
        reserveForFilling(m_triangles, faces);
        if (counts[1] > 0)
            reserveForFilling(m_triNormals, faces);
        if (counts[2] > 0)
            reserveForFilling(m_triTexcoords, faces);
    }
    template <typename Text>
    static std::vector<std::size_t> countLines(Text &text) {
        return countLineKeywords(text, {"v", "vn", "vt", "f"});
    }

private:
    void parse();
    void statement(std::string_view keyword);
    void vertexData(std::string_view keyword);
    void face();
    void polyline();
    /// `attributes`: vt and vn are resolved too (a face's; a line's are checked for form only).
    Corner corner(std::string_view token, bool attributes = true);
    std::int64_t resolve(std::int64_t index, Kind kind);
    void addPolygon(const std::vector<Corner> &corners, std::size_t firstTriangle);
    std::string laterIndexProblem() const;
    void build(TriMesh3 &mesh);
    Index positionOf(Index v, Index vt, TriMesh3 &mesh);

    std::size_t count(Kind kind) const {
        return kind == kPosition   ? m_positions.size()
               : kind == kTexcoord ? m_texcoords.size()
                                   : m_normals.size();
    }

    TextScanner &m_lines;
    const std::string &m_sourceName;
    std::vector<std::string_view> m_tokens;
    std::vector<Corner> m_corners;

    std::vector<Vec3> m_positions, m_normals, m_texcoords;
    std::vector<std::array<Index, 3>> m_triangles;    ///< positions
    std::vector<std::array<Index, 3>> m_triTexcoords; ///< while every corner has one
    std::vector<std::array<Index, 3>> m_triNormals;   ///< likewise
    bool m_everyCornerTextured = true, m_everyCornerNormal = true;
    std::vector<std::array<Index, 2>> m_segments;
    std::vector<LaterIndex> m_laterIndices;
    std::vector<LaterPolygon> m_laterPolygons;

    // Groups: each `o` or `g` starts a section; those with faces are numbered in order, and the
    // triangles carry their section's number once there is more than one.
    std::int32_t m_sections = 0;
    std::int32_t m_section = -1; ///< the number of the current section, −1 before its first face
    std::vector<std::int32_t> m_groups;

    std::vector<int> m_texcoordOfPosition;             // the vt each position carries, −1 none
    std::map<std::pair<Index, Index>, Index> m_splits; // (v, vt) -> duplicated position
};

// "v", "v/vt", "v//vn", "v/vt/vn" with non-zero integers (negative ones count back from the
// last one defined so far).
Corner Reader::corner(std::string_view token, bool attributes) {
    std::int64_t parts[3] = {0, 0, 0};
    int n = 0;
    std::size_t start = 0;
    bool good = true;
    for (;;) {
        const std::size_t slash = token.find('/', start);
        const std::string_view part = token.substr(
            start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
        if (n == 3) {
            good = false;
            break;
        }
        if (part.empty()) {
            // Only "v//vn" may leave a gap.
            good = n == 1 && slash != std::string_view::npos;
        } else {
            good = parseInt64(part, parts[n]) == NumberStatus::Ok && parts[n] != 0;
        }
        ++n;
        if (!good || slash == std::string_view::npos)
            break;
        start = slash + 1;
    }
    if (!good)
        TextScanner::fail(
            message(QT_TRANSLATE_NOOP("fourveo::formats", "'%1' is not a vertex reference like 3, "
                                                          "3/1, 3//2 or 3/1/2"),
                    {std::string(token)}));
    Corner c;
    c.v = resolve(parts[0], kPosition);
    if (!attributes)
        return c;
    if (n >= 2 && parts[1] != 0)
        c.vt = resolve(parts[1], kTexcoord);
    if (n == 3)
        c.vn = resolve(parts[2], kNormal);
    return c;
}

std::int64_t Reader::resolve(std::int64_t index, Kind kind) {
    const auto defined = static_cast<std::int64_t>(count(kind));
    if (index < 0) {
        if (defined + index < 0)
            TextScanner::fail(
                message(kOutOfRange[kind], {std::to_string(index), std::to_string(defined)}));
        return defined + index;
    }
    if (index > std::int64_t(kAbsent) - 1)
        TextScanner::fail(message(kOutOfRange[kind], {std::to_string(index), "?"}));
    if (index > defined) // defined further down, or never: the end will tell
        m_laterIndices.push_back({m_lines.lineNumber(), kind, index - 1});
    return index - 1;
}

void Reader::vertexData(std::string_view keyword) {
    // v x y z [w] (or x y z r g b), vn x y z, vt u [v [w]]
    const std::size_t minimum = keyword == "vt" ? 1 : 3;
    const std::size_t maximum = keyword == "v" ? 6 : 3;
    const std::size_t given = m_tokens.size() - 1;
    if (given < minimum || given > maximum)
        TextScanner::fail(
            minimum == maximum
                ? message(QT_TRANSLATE_NOOP("fourveo::formats", "'%1' takes %2 numbers, found %3"),
                          {std::string(keyword), std::to_string(minimum), std::to_string(given)})
                : message(QT_TRANSLATE_NOOP("fourveo::formats",
                                            "'%1' takes %2 to %3 numbers, found %4"),
                          {std::string(keyword), std::to_string(minimum), std::to_string(maximum),
                           std::to_string(given)}));
    double numbers[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t i = 1; i < m_tokens.size(); ++i)
        numbers[i - 1] = m_lines.number(m_tokens[i], {});
    const Vec3 xyz(numbers[0], numbers[1], numbers[2]);
    (keyword == "v" ? m_positions : keyword == "vn" ? m_normals : m_texcoords).push_back(xyz);
}

void Reader::addPolygon(const std::vector<Corner> &corners, std::size_t firstTriangle) {
    std::vector<Vec3> polygon;
    polygon.reserve(corners.size());
    for (const Corner &c : corners)
        polygon.push_back(m_positions[static_cast<std::size_t>(c.v)]);
    std::size_t t = firstTriangle;
    for (const auto &tri : triangulatePolygon(polygon)) {
        for (int k = 0; k < 3; ++k) {
            const Corner &c = corners[static_cast<std::size_t>(tri[k])];
            m_triangles[t][k] = static_cast<Index>(c.v);
            if (m_everyCornerTextured)
                m_triTexcoords[t][k] = static_cast<Index>(c.vt);
            if (m_everyCornerNormal)
                m_triNormals[t][k] = static_cast<Index>(c.vn);
        }
        ++t;
    }
}

void Reader::face() {
    const std::size_t n = m_tokens.size() - 1;
    if (n < 3)
        TextScanner::fail(message(
            QT_TRANSLATE_NOOP("fourveo::formats", "'%1' needs at least %2 vertices, found %3"),
            {std::string("f"), std::string("3"), std::to_string(n)}));
    if (n > kMaxFaceCorners)
        TextScanner::fail(
            message(QT_TRANSLATE_NOOP("fourveo::formats",
                                      "a face with %1 vertices; at most %2 are supported"),
                    {std::to_string(n), std::to_string(kMaxFaceCorners)}));
    m_corners.clear();
    bool known = true; // every corner's position is defined already
    for (std::size_t i = 1; i <= n; ++i) {
        const Corner c = corner(m_tokens[i]);
        known = known && c.v < static_cast<std::int64_t>(m_positions.size());
        m_corners.push_back(c);
    }
    // Texture coordinates and normals are kept only when every corner of every face has one.
    for (const Corner &c : m_corners) {
        if (m_everyCornerTextured && c.vt == kAbsent) {
            m_everyCornerTextured = false;
            m_triTexcoords = {};
        }
        if (m_everyCornerNormal && c.vn == kAbsent) {
            m_everyCornerNormal = false;
            m_triNormals = {};
        }
    }
    if (m_section < 0) {
        m_section = m_sections++;
        if (m_sections == 2)
            m_groups.assign(m_triangles.size(), 0);
    }
    const std::size_t first = m_triangles.size();
    const std::size_t triangles = n - 2;
    m_triangles.resize(first + triangles);
    if (m_everyCornerTextured)
        m_triTexcoords.resize(first + triangles);
    if (m_everyCornerNormal)
        m_triNormals.resize(first + triangles);
    if (m_sections > 1)
        m_groups.resize(first + triangles, m_section);
    if (n == 3) {
        const Corner *c = m_corners.data();
        m_triangles[first] = {static_cast<Index>(c[0].v), static_cast<Index>(c[1].v),
                              static_cast<Index>(c[2].v)};
        if (m_everyCornerTextured)
            m_triTexcoords[first] = {static_cast<Index>(c[0].vt), static_cast<Index>(c[1].vt),
                                     static_cast<Index>(c[2].vt)};
        if (m_everyCornerNormal)
            m_triNormals[first] = {static_cast<Index>(c[0].vn), static_cast<Index>(c[1].vn),
                                   static_cast<Index>(c[2].vn)};
    } else if (known) {
        addPolygon(m_corners, first);
    } else {
        m_laterPolygons.push_back({first, m_corners});
    }
}

void Reader::polyline() {
    const std::size_t n = m_tokens.size() - 1;
    if (n < 2)
        TextScanner::fail(message(
            QT_TRANSLATE_NOOP("fourveo::formats", "'%1' needs at least %2 vertices, found %3"),
            {std::string("l"), std::string("2"), std::to_string(n)}));
    // A line's vt means nothing here: only its positions are kept, as segments.
    Index previous = kAbsent;
    for (std::size_t i = 1; i <= n; ++i) {
        const auto v = static_cast<Index>(corner(m_tokens[i], false).v);
        if (previous != kAbsent)
            m_segments.push_back({previous, v});
        previous = v;
    }
}

void Reader::statement(std::string_view keyword) {
    if (keyword == "v" || keyword == "vn" || keyword == "vt") {
        vertexData(keyword);
    } else if (keyword == "f") {
        face();
    } else if (keyword == "l") {
        polyline();
    } else if (keyword == "o" || keyword == "g") {
        m_section = -1; // a new section; it is numbered at its first face
    } else if (std::find(kKnownStatements.begin(), kKnownStatements.end(), keyword) ==
               kKnownStatements.end()) {
        TextScanner::fail(message(QT_TRANSLATE_NOOP("fourveo::formats", "unknown statement '%1'"),
                                  {std::string(keyword)}));
    }
    // Materials, smoothing groups, points and free-form statements are not kept.
}

void Reader::parse() {
    while (m_lines.nextContentLine()) {
        m_lines.remainingTokens(m_tokens);
        statement(m_tokens[0]);
    }
}

// The first index, in file order, to something the file never defines; empty when none.
std::string Reader::laterIndexProblem() const {
    for (const LaterIndex &later : m_laterIndices) {
        const std::size_t defined = count(later.kind);
        if (static_cast<std::size_t>(later.index) >= defined)
            return m_sourceName + ":" + std::to_string(later.line) + ": " +
                   message(kOutOfRange[later.kind],
                           {std::to_string(later.index + 1), std::to_string(defined)});
    }
    return {};
}

Index Reader::positionOf(Index v, Index vt, TriMesh3 &mesh) {
    int &carried = m_texcoordOfPosition[v];
    if (carried < 0 || carried == static_cast<int>(vt)) {
        carried = static_cast<int>(vt);
        return v;
    }
    auto [it, added] = m_splits.try_emplace({v, vt}, static_cast<Index>(mesh.positions.size()));
    if (added) {
        mesh.positions.push_back(mesh.positions[v]);
        m_texcoordOfPosition.push_back(static_cast<int>(vt));
    }
    return it->second;
}

void Reader::build(TriMesh3 &mesh) {
    for (const LaterPolygon &polygon : m_laterPolygons)
        addPolygon(polygon.corners, polygon.firstTriangle);
    const bool withFaces = !m_triangles.empty();
    const bool withTexcoords = withFaces && m_everyCornerTextured;
    const bool withNormals = withFaces && m_everyCornerNormal;

    mesh.positions = std::move(m_positions);
    mesh.triangles = std::move(m_triangles);
    if (withNormals) {
        mesh.normals = std::move(m_normals);
        // Keep normals that are unit to float precision (OBJ holds floats) bit for bit; scale
        // the others (TriMesh3 holds unit normals).
        for (Vec3 &normal : mesh.normals)
            if (normal.squaredNorm() > 0 && std::abs(normal.squaredNorm() - 1.0) > 1e-6)
                normal.normalize();
        mesh.triangleNormals = std::move(m_triNormals);
    }
    if (m_sections > 1)
        mesh.triangleGroup = std::move(m_groups);
    mesh.segments = std::move(m_segments);
    if (withTexcoords) {
        // TriMesh3 holds texture coordinates per position: a position used with two of them is
        // duplicated for the second.
        m_texcoordOfPosition.assign(mesh.positions.size(), -1);
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k)
                mesh.triangles[t][k] = positionOf(mesh.triangles[t][k], m_triTexcoords[t][k], mesh);
        mesh.texcoords.reserve(mesh.positions.size());
        for (int vt : m_texcoordOfPosition) // −1: a vertex no face uses
            mesh.texcoords.push_back(vt < 0 ? Vec3::Zero() : m_texcoords[vt]);
    }
}

bool Reader::run(TriMesh3 &out, std::string *error) {
    if (!m_lines.run([&] { parse(); }, error))
        return false;
    if (const std::string problem = laterIndexProblem(); !problem.empty()) {
        if (error)
            *error = problem;
        return false;
    }
    try {
        TriMesh3 mesh;
        build(mesh);
        out = std::move(mesh);
        return true;
    } catch (const std::bad_alloc &) {
        if (error)
            *error =
                m_sourceName + ": " + meshText(QT_TRANSLATE_NOOP("fourveo::mesh", "out of memory"));
        return false;
    }
}

} // namespace

bool parseObj(std::string_view text, const std::string &sourceName, TriMesh3 &out,
              std::string *error) {
    TextScanner lines(text, sourceName);
    Reader reader(lines, sourceName);
    if (text.size() >= kCountLinesFrom)
        reader.reserve(Reader::countLines(text), text.size());
    return reader.run(out, error);
}

bool readObj(const std::string &path, TriMesh3 &out, std::string *error) {
    InputFile file;
    if (!file.open(path, error))
        return false;
    TextScanner lines(file, path);
    Reader reader(lines, path);
    if (file.size() >= kCountLinesFrom)
        reader.reserve(Reader::countLines(file), file.size());
    return reader.run(out, error);
}

} // namespace fourveo::formats
