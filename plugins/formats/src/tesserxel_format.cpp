#include "tesserxel_format.h"

#include "messages.h"
#include "progress.h"

#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/reserve.h>
#include <fourveo/mesh/text_scanner.h>
#include <fourveo/mesh/validate.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <system_error>
#include <vector>

namespace fourveo::formats {

sdk::FileFormat tesserxelFormat() {
    return {"tesserxel",
            message(QT_TRANSLATE_NOOP(
                "fourveo::formats",
                "tesserxel 4D OBJ tetrahedral mesh (rename tesserxel's .obj files to .obj4)")),
            {"obj4"},
            sdk::MeshKind::Tet4};
}

namespace {

std::string vertexCount(std::size_t count) {
    return count == 1 ? message(QT_TRANSLATE_NOOP("fourveo::formats", "1 vertex is"))
                      : message(QT_TRANSLATE_NOOP("fourveo::formats", "%1 vertices are"),
                                {std::to_string(count)});
}

// A 1-based OBJ index (negative: relative to the end) into the `count` vertices read so far.
// "a/b/c" corners are read for their vertex part, as OBJ faces write them.
Index parseIndex(std::string_view token, std::size_t count) {
    const std::string_view vertex = token.substr(0, token.find('/'));
    std::int64_t value = 0;
    const NumberStatus status = parseInt64(vertex, value);
    if (status == NumberStatus::OutOfRange)
        throw TextError{message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                  "t index %1 is out of range (only %2 defined "
                                                  "so far)"),
                                {std::string(token), vertexCount(count)})};
    if (status != NumberStatus::Ok)
        throw TextError{message(QT_TRANSLATE_NOOP("fourveo::formats", "t has a bad index '%1'"),
                                {std::string(token)})};
    if (value == 0)
        throw TextError{message(QT_TRANSLATE_NOOP(
            "fourveo::formats",
            "t has index 0 (indices are 1-based; negative ones count from the end)"))};
    const auto n = static_cast<std::int64_t>(count);
    const std::int64_t zeroBased = value > 0 ? value - 1 : n + value;
    if (zeroBased < 0 || zeroBased >= n)
        throw TextError{message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                  "t refers to vertex %1 but only %2 defined so "
                                                  "far"),
                                {std::string(vertex), vertexCount(count)})};
    return static_cast<Index>(zeroBased);
}

bool isIgnoredKeyword(std::string_view keyword) {
    for (const std::string_view ignored : {"vn", "vt", "o", "g", "s", "usemtl", "mtllib"}) {
        if (keyword == ignored)
            return true;
    }
    return false;
}

// Up to kMaxFields tokens of the current line into `fields`; returns how many the line has in all
// (more than kMaxFields when it is longer), so that a count in a message is the true one.
constexpr std::size_t kMaxFields = 5;
std::size_t lineFields(TextScanner &lines, std::string_view (&fields)[kMaxFields]) {
    std::size_t n = 0;
    while (n < kMaxFields && lines.nextToken(fields[n]))
        ++n;
    std::string_view extra;
    if (n == kMaxFields && lines.nextToken(extra))
        n += 1 + lines.countRemainingTokens();
    return n;
}

// The white space TextScanner splits tokens on.
inline bool isBlank(char c) {
    return c == ' ' || static_cast<unsigned char>(c - '\t') <= '\r' - '\t';
}

// The line's keyword when it is `keyword` followed by a blank; `p` is then past both.
inline bool startsWithKeyword(const char *&p, const char *end, char keyword) {
    while (p < end && isBlank(*p))
        ++p;
    if (end - p < 2 || p[0] != keyword || !isBlank(p[1]))
        return false;
    p += 2;
    return true;
}

// The fast paths read the lines that make up nearly all of a large file, "t a b c d" with
// 1-based indices of vertices read so far and "v x y z [w]" with finite numbers, in one pass over
// their characters, without the token views of the general path (which was two thirds of the
// parse). Anything else (a negative or bad index, a '+', too few or many fields, a number that is
// not finite) returns false with nothing read, and the general path reads the line or says what is
// wrong with it.

// The value of eight decimal digits d0 … d7 (d0 first in memory), given as the bytes of `v`
// with '0' taken off each: pairs, then fours, then the eight combined by three multiplications
// instead of eight steps of value * 10 + digit.
inline std::uint64_t eightDigitsValue(std::uint64_t v) {
    v = v * 10 + (v >> 8); // byte 2k: 10 d(2k) + d(2k+1)
    v = (((v & 0x000000FF000000FFull) * (100 + (1000000ull << 32))) +
         (((v >> 16) & 0x000000FF000000FFull) * (1 + (10000ull << 32)))) >>
        32;
    return v & 0xFFFFFFFFull;
}

// The decimal digits at `p`, at most kMaxDigits of them, into `value`; returns where they end.
// Indices are most of a large file and the byte-by-byte loop was the parse's largest cost, so
// where eight bytes are left the digits are found and valued eight at a time.
constexpr std::ptrdiff_t kMaxDigits = 11;
inline const char *readDigits(const char *p, const char *end, std::uint64_t &value) {
    value = 0;
    const char *digits = p;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    if (end - p >= 8) {
        std::uint64_t bytes;
        std::memcpy(&bytes, p, 8);
        const std::uint64_t t = bytes - 0x3030303030303030ull;
        // A byte's high bit says "not a digit": below '0' it wrapped, above '9' adding 0x76
        // reaches 0x80. A borrow or carry only goes to the bytes after the first non-digit,
        // which are not looked at.
        const std::uint64_t notDigit = ((t + 0x7676767676767676ull) | t) & 0x8080808080808080ull;
        if (notDigit != 0) {
            const int n = __builtin_ctzll(notDigit) >> 3;
            if (n > 0)
                value = eightDigitsValue(t << (8 * (8 - n))); // as if led by 8 - n zeros
            return p + n;
        }
        value = eightDigitsValue(t);
        p += 8;
    }
#endif
    while (p < end && static_cast<unsigned>(*p - '0') <= 9 && p - digits < kMaxDigits)
        value = value * 10 + static_cast<unsigned>(*p++ - '0');
    return p;
}

bool readTetLine(std::string_view line, std::size_t vertexCount, Tet &tet) {
    const char *p = line.data();
    const char *end = p + line.size();
    if (!startsWithKeyword(p, end, 't'))
        return false;
    for (std::size_t i = 0; i < 4; ++i) {
        while (p < end && isBlank(*p))
            ++p;
        const char *digits = p;
        std::uint64_t value = 0;
        p = readDigits(p, end, value);
        if (p == digits || (p < end && !isBlank(*p)) || value == 0 || value > vertexCount)
            return false;
        tet[i] = static_cast<Index>(value - 1);
    }
    while (p < end && isBlank(*p))
        ++p;
    return p == end;
}

bool readVertexLine(std::string_view line, Vec4 &position) {
    const char *p = line.data();
    const char *end = p + line.size();
    if (!startsWithKeyword(p, end, 'v'))
        return false;
    double xyzw[4] = {0.0, 0.0, 0.0, 0.0};
    int count = 0;
    for (;;) {
        while (p < end && isBlank(*p))
            ++p;
        if (p == end)
            break;
        if (count == 4 || *p == '+')
            return false;
        const auto [next, status] = std::from_chars(p, end, xyzw[count]);
        if (status != std::errc() || (next < end && !isBlank(*next)) || !std::isfinite(xyzw[count]))
            return false;
        p = next;
        ++count;
    }
    if (count < 3)
        return false;
    position = Vec4(xyzw[0], xyzw[1], xyzw[2], xyzw[3]);
    return true;
}

// The parse proper; TextScanner::run() puts the file and line before its TextErrors. The tokens
// go into a fixed array, not a vector: a large file is millions of short lines.
void parseLines(TextScanner &lines, TetMesh4 &mesh) {
    std::string_view fields[kMaxFields];
    Tet fastTet{};
    Vec4 fastPosition;
    while (lines.nextContentLine()) {
        const std::string_view line = lines.line();
        if (readTetLine(line, mesh.positions.size(), fastTet)) {
            mesh.tets.push_back(fastTet);
            continue;
        }
        if (readVertexLine(line, fastPosition)) {
            mesh.positions.push_back(fastPosition);
            continue;
        }
        const std::size_t count = lineFields(lines, fields);
        const std::string_view keyword = fields[0];
        if (keyword == "v") {
            // tesserxel's writer (ObjFile.stringify) drops a trailing " 0.000000" and its reader
            // pads it back, so "v x y z" is a vertex at w = 0.
            if (count != 4 && count != 5)
                throw TextError{message(
                    QT_TRANSLATE_NOOP("fourveo::formats",
                                      "v takes 4 coordinates (x y z w; w = 0 may be left out), "
                                      "found %1"),
                    {std::to_string(count - 1)})};
            const char *what = "v coordinate";
            mesh.positions.emplace_back(
                lines.number(fields[1], what), lines.number(fields[2], what),
                lines.number(fields[3], what), count == 5 ? lines.number(fields[4], what) : 0.0);
        } else if (keyword == "t") {
            if (count != 5)
                throw TextError{message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                          "t takes 4 vertex indices (a b c d), "
                                                          "found %1"),
                                        {std::to_string(count - 1)})};
            Tet tet{};
            for (std::size_t i = 0; i < 4; ++i)
                tet[i] = parseIndex(fields[i + 1], mesh.positions.size());
            mesh.tets.push_back(tet);
        } else if (keyword == "f") {
            throw TextError{message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                      "f is a face: this is a tesserxel face "
                                                      "mesh, and only tetrahedral meshes (t "
                                                      "lines) are read"))};
        } else if (!isIgnoredKeyword(keyword)) {
            throw TextError{message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                      "unknown keyword '%1' (tesserxel 4D OBJ "
                                                      "has v, t and #; vn, vt, o, g, s, usemtl "
                                                      "and mtllib are ignored)"),
                                    {std::string(keyword)})};
        }
    }
    if (mesh.tets.empty())
        throw TextError{message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                  "end of file and no tetrahedra ('t a b c d' "
                                                  "lines)"))};
}

// Welds, orients outward and validates; returns "" or what is wrong with the whole mesh.
// tesserxel's files promise no orientation, but most are oriented outward already: the mesh is
// checked first and oriented only when that finds it inside out or inconsistent, which spares the
// orientation's face matching and adjacency (twice the memory of the mesh) in the common case.
// A closed, consistently oriented mesh with a positive 4-volume is taken as it is, so the inner
// boundary of a hollow solid keeps facing inward.
std::string repairAndCheck(TetMesh4 &mesh) {
    RepairOptions repair;
    repair.dropDegenerate = false; // a flat tetrahedron is the file's error, reported below
    repair.orient = false;
    repairMesh(mesh, repair);
    MeshReport report = validateMesh(mesh, repair.degenerateTolerance);
    if (report.closed && report.degenerateTets == 0 && !report.outward) {
        RepairOptions orientOnly;
        orientOnly.weldVertices = false;
        orientOnly.dropDegenerate = false;
        repairMesh(mesh, orientOnly);
        report = validateMesh(mesh, repair.degenerateTolerance);
    }
    if (report.degenerateTets > 0)
        return message(QT_TRANSLATE_NOOP("fourveo::formats",
                                         "%1 degenerate tetrahedra (zero 3-volume or a repeated "
                                         "vertex)"),
                       {std::to_string(report.degenerateTets)});
    if (!report.closed)
        return message(
            QT_TRANSLATE_NOOP("fourveo::formats",
                              "the boundary is not closed (%1 faces belong to one "
                              "tetrahedron, %2 to three or more)"),
            {std::to_string(report.boundaryFaces), std::to_string(report.nonManifoldFaces)});
    if (!report.oriented)
        return message(QT_TRANSLATE_NOOP("fourveo::formats",
                                         "the boundary cannot be oriented consistently (%1 faces "
                                         "disagree)"),
                       {std::to_string(report.misorientedFaces)});
    if (!report.valid())
        return message(QT_TRANSLATE_NOOP("fourveo::formats",
                                         "the boundary does not enclose a positive 4-volume"));
    return {};
}

} // namespace

namespace {

// The parse, then the repairs and checks of the whole mesh; `out` changes only on success.
// `counts`: of the v and t lines (countLineKeywords), to reserve the arrays once; or empty.
bool importWith(TextScanner &lines, const std::vector<std::size_t> &counts, const std::string &name,
                TetMesh4 &out, std::string *error, const sdk::ProgressCallback &progress) {
    TetMesh4 mesh;
    if (counts.size() == 2) {
        // The shortest lines, "v x y z" (w = 0 left out) and "t a b c d", with their breaks.
        reserveForFilling(mesh.positions, plausibleCount(counts[0], lines.textSize(), 8));
        reserveForFilling(mesh.tets, plausibleCount(counts[1], lines.textSize(), 10));
    }
    if (!lines.run([&] { parseLines(lines, mesh); }, error))
        return false;
    if (!reportProgress(progress, 0.7, name, error))
        return false;
    if (const std::string problem = repairAndCheck(mesh); !problem.empty())
        return fail(error, name + ": " + problem);
    out = std::move(mesh);
    return true;
}

} // namespace

bool TesserxelImporter::read(const std::string &path, const sdk::ResolvedParameters &,
                             sdk::MeshData &out, const sdk::ProgressCallback &progress,
                             std::string *error) const {
    if (!reportProgress(progress, 0.0, path, error))
        return false;
    InputFile file;
    if (!file.open(path, error))
        return false;
    TextScanner lines(file, path); // read in pieces as it is parsed, never whole
    const std::vector<std::size_t> counts = file.size() >= kCountLinesFrom
                                                ? countLineKeywords(file, {"v", "t"})
                                                : std::vector<std::size_t>{};
    TetMesh4 mesh;
    if (!importWith(lines, counts, path, mesh, error, progress))
        return false;
    out = std::move(mesh);
    finishProgress(progress);
    return true;
}

bool parseTesserxel(std::string_view text, const std::string &name, TetMesh4 &out,
                    std::string *error, const sdk::ProgressCallback &progress) {
    TextScanner lines(text, name);
    return importWith(lines, {}, name, out, error, progress);
}

} // namespace fourveo::formats
