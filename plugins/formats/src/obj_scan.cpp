#include "obj_scan.h"

#include "messages.h"

#include <fourveo/mesh/text_scanner.h>

#include <array>
#include <cstdint>

namespace fourveo::formats {

namespace {

// Statements of the OBJ specification (polygonal and free-form) that a reader may meet.
constexpr std::array<std::string_view, 38> kKnownStatements = {
    "v",    "vt",         "vn",        "vp",     "f",      "l",      "p",        "o",
    "g",    "s",          "mg",        "usemtl", "mtllib", "usemap", "maplib",   "cstype",
    "deg",  "bmat",       "step",      "curv",   "curv2",  "surf",   "parm",     "trim",
    "hole", "scrv",       "sp",        "end",    "con",    "bevel",  "c_interp", "d_interp",
    "lod",  "shadow_obj", "trace_obj", "ctech",  "stech",  "call"};

// "v", "v/vt", "v//vn", "v/vt/vn" with non-zero integers (negative ones count from the end).
bool isCorner(std::string_view token) {
    int parts = 0;
    std::size_t start = 0;
    for (;;) {
        const std::size_t slash = token.find('/', start);
        const std::string_view part = token.substr(
            start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
        ++parts;
        if (part.empty()) {
            if (parts != 2 || slash == std::string_view::npos) // only "v//vn" may leave a gap
                return false;
        } else {
            std::int64_t index = 0;
            if (parseInt64(part, index) != NumberStatus::Ok || index == 0)
                return false;
        }
        if (slash == std::string_view::npos)
            return parts <= 3;
        start = slash + 1;
    }
}

} // namespace

bool scanObj(std::string_view text, const std::string &sourceName, ObjScan &out,
             std::string *error) {
    TextScanner lines(text, sourceName);
    ObjScan scan;
    scan.text.reserve(text.size());
    std::vector<std::string_view> t;
    const auto parse = [&] {
        while (lines.nextLine()) {
            if (lines.wholeLine().find('\0') != std::string_view::npos)
                TextScanner::fail(message(QT_TRANSLATE_NOOP(
                    "fourveo::formats", "binary data; this is not an OBJ text file")));
            scan.text.append(lines.line());
            scan.text.push_back('\n');
            lines.remainingTokens(t);
            if (t.empty())
                continue;
            const std::string_view keyword = t[0];
            bool known = false;
            for (std::string_view k : kKnownStatements)
                known = known || k == keyword;
            if (!known)
                TextScanner::fail(
                    message(QT_TRANSLATE_NOOP("fourveo::formats", "unknown statement '%1'"),
                            {std::string(keyword)}));

            if (keyword == "v" || keyword == "vn" || keyword == "vt") {
                // v x y z [w] (or x y z r g b), vn x y z, vt u [v [w]]
                const std::size_t minimum = keyword == "vt" ? 1 : 3;
                const std::size_t maximum = keyword == "v" ? 6 : 3;
                const std::size_t count = t.size() - 1;
                if (count < minimum || count > maximum)
                    TextScanner::fail(
                        minimum == maximum
                            ? message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                        "'%1' takes %2 numbers, found %3"),
                                      {std::string(keyword), std::to_string(minimum),
                                       std::to_string(count)})
                            : message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                        "'%1' takes %2 to %3 numbers, found %4"),
                                      {std::string(keyword), std::to_string(minimum),
                                       std::to_string(maximum), std::to_string(count)}));
                std::array<double, 6> numbers{};
                for (std::size_t i = 1; i < t.size(); ++i)
                    numbers[i - 1] = lines.number(t[i], {});
                const Vec3 xyz(numbers[0], numbers[1], numbers[2]);
                (keyword == "v"    ? scan.positions
                 : keyword == "vn" ? scan.normals
                                   : scan.texcoords)
                    .push_back(xyz);
            } else if (keyword == "f" || keyword == "l") {
                const std::size_t minimum = keyword == "f" ? 3 : 2;
                if (t.size() - 1 < minimum)
                    TextScanner::fail(
                        message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                  "'%1' needs at least %2 vertices, found %3"),
                                {std::string(keyword), std::to_string(minimum),
                                 std::to_string(t.size() - 1)}));
                if (keyword == "f" && t.size() - 1 > kMaxFaceCorners)
                    TextScanner::fail(message(
                        QT_TRANSLATE_NOOP("fourveo::formats",
                                          "a face with %1 vertices; at most %2 are supported"),
                        {std::to_string(t.size() - 1), std::to_string(kMaxFaceCorners)}));
                for (std::size_t i = 1; i < t.size(); ++i)
                    if (!isCorner(t[i]))
                        TextScanner::fail(
                            message(QT_TRANSLATE_NOOP("fourveo::formats",
                                                      "'%1' is not a vertex reference like 3, "
                                                      "3/1, 3//2 or 3/1/2"),
                                    {std::string(t[i])}));
                (keyword == "f" ? scan.faceLines : scan.lineLines).push_back(lines.lineNumber());
            }
        }
    };
    if (!lines.run(parse, error))
        return false;
    out = std::move(scan);
    return true;
}

} // namespace fourveo::formats
