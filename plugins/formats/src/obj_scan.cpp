#include "obj_scan.h"

#include <array>
#include <charconv>
#include <cmath>

namespace fourveo::formats {

namespace {

// Statements of the OBJ specification (polygonal and free-form) that a reader may meet.
constexpr std::array<std::string_view, 38> kKnownStatements = {
    "v",    "vt",         "vn",        "vp",     "f",      "l",      "p",        "o",
    "g",    "s",          "mg",        "usemtl", "mtllib", "usemap", "maplib",   "cstype",
    "deg",  "bmat",       "step",      "curv",   "curv2",  "surf",   "parm",     "trim",
    "hole", "scrv",       "sp",        "end",    "con",    "bevel",  "c_interp", "d_interp",
    "lod",  "shadow_obj", "trace_obj", "ctech",  "stech",  "call"};

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !isSpace(line[i]))
            ++i;
        if (i > start)
            out.push_back(line.substr(start, i - start));
    }
    return out;
}

bool parseNumber(std::string_view token, double &value) {
    const char *begin = token.data();
    const char *end = begin + token.size();
    if (begin != end && *begin == '+')
        ++begin;
    const auto result = std::from_chars(begin, end, value);
    return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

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
            long long index = 0;
            const auto result = std::from_chars(part.data(), part.data() + part.size(), index);
            if (result.ec != std::errc() || result.ptr != part.data() + part.size() || index == 0)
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
    // A UTF-8 byte-order mark (Windows editors write one) is not part of the first line.
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);
    ObjScan scan;
    scan.text.reserve(text.size());
    std::size_t lineNumber = 0;
    std::size_t pos = 0;
    auto fail = [&](const std::string &what) {
        if (error)
            *error = sourceName + ":" + std::to_string(lineNumber) + ": " + what;
        return false;
    };
    while (pos < text.size()) {
        ++lineNumber;
        std::size_t end = text.find('\n', pos);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        if (line.find('\0') != std::string_view::npos)
            return fail("binary data; this is not an OBJ text file");
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
            line = line.substr(0, hash);
        scan.text.append(line);
        scan.text.push_back('\n');
        const std::vector<std::string_view> t = tokens(line);
        if (t.empty())
            continue;
        const std::string_view keyword = t[0];
        bool known = false;
        for (std::string_view k : kKnownStatements)
            known = known || k == keyword;
        if (!known)
            return fail("unknown statement '" + std::string(keyword) + "'");

        if (keyword == "v" || keyword == "vn" || keyword == "vt") {
            // v x y z [w] (or x y z r g b), vn x y z, vt u [v [w]]
            const std::size_t minimum = keyword == "vt" ? 1 : 3;
            const std::size_t maximum = keyword == "v" ? 6 : 3;
            const std::size_t count = t.size() - 1;
            if (count < minimum || count > maximum)
                return fail("'" + std::string(keyword) + "' takes " + std::to_string(minimum) +
                            (minimum == maximum ? "" : " to " + std::to_string(maximum)) +
                            " numbers, found " + std::to_string(count));
            std::array<double, 6> numbers{};
            for (std::size_t i = 1; i < t.size(); ++i)
                if (!parseNumber(t[i], numbers[i - 1]))
                    return fail("'" + std::string(t[i]) + "' is not a number");
            const Vec3 xyz(numbers[0], numbers[1], numbers[2]);
            (keyword == "v"    ? scan.positions
             : keyword == "vn" ? scan.normals
                               : scan.texcoords)
                .push_back(xyz);
        } else if (keyword == "f" || keyword == "l") {
            const std::size_t minimum = keyword == "f" ? 3 : 2;
            if (t.size() - 1 < minimum)
                return fail("'" + std::string(keyword) + "' needs at least " +
                            std::to_string(minimum) + " vertices, found " +
                            std::to_string(t.size() - 1));
            if (keyword == "f" && t.size() - 1 > kMaxFaceCorners)
                return fail("a face with " + std::to_string(t.size() - 1) + " vertices; at most " +
                            std::to_string(kMaxFaceCorners) + " are supported");
            for (std::size_t i = 1; i < t.size(); ++i)
                if (!isCorner(t[i]))
                    return fail("'" + std::string(t[i]) +
                                "' is not a vertex reference like 3, 3/1, 3//2 or 3/1/2");
            (keyword == "f" ? scan.faceLines : scan.lineLines).push_back(lineNumber);
        }
    }
    out = std::move(scan);
    return true;
}

} // namespace fourveo::formats
