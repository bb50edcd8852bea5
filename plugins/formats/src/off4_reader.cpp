#include "off4_reader.h"

#include <fourveo/mesh/validate.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <new>
#include <vector>

namespace fourveo::formats {

namespace {

// Thrown inside the parser with the text after "file:line: ".
struct LineError {
    std::string message;
};

// Counts above this are refused before anything is reserved for them.
constexpr unsigned long long kMaxCount = 1ull << 31;

// The file as lines of fields, comments and blank lines skipped, each with its line number.
class Lines {
public:
    explicit Lines(std::string_view text)
        : m_text(text) {
        if (m_text.substr(0, 3) == "\xEF\xBB\xBF")
            m_text.remove_prefix(3); // a UTF-8 byte order mark, as some Windows editors write
    }

    /// Moves to the next line with content; false at the end of the file.
    bool next() {
        while (m_pos < m_text.size()) {
            ++m_line;
            std::size_t end = m_text.find('\n', m_pos);
            if (end == std::string_view::npos)
                end = m_text.size();
            std::string_view content = m_text.substr(m_pos, end - m_pos);
            m_pos = end + 1;
            content = content.substr(0, content.find('#'));
            split(content);
            if (!m_fields.empty())
                return true;
        }
        m_fields.clear();
        return false;
    }
    const std::vector<std::string_view> &fields() const { return m_fields; }
    std::size_t textSize() const { return m_text.size(); }
    /// The current line; at the end of the file, the last line (at least 1).
    std::size_t line() const { return std::max<std::size_t>(m_line, 1); }

private:
    void split(std::string_view line) {
        m_fields.clear();
        std::size_t pos = 0;
        while (pos < line.size()) {
            const std::size_t start = line.find_first_not_of(" \t\r\f\v", pos);
            if (start == std::string_view::npos)
                break;
            std::size_t end = line.find_first_of(" \t\r\f\v", start);
            if (end == std::string_view::npos)
                end = line.size();
            m_fields.push_back(line.substr(start, end - start));
            pos = end;
        }
    }

    std::string_view m_text;
    std::size_t m_pos = 0;
    std::size_t m_line = 0;
    std::vector<std::string_view> m_fields;
};

bool parseCount(std::string_view token, unsigned long long &value) {
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    return ec == std::errc() && ptr == token.data() + token.size();
}

double parseCoordinate(std::string_view token, std::size_t vertex) {
    const char *first = token.data();
    const char *last = first + token.size();
    if (first != last && *first == '+')
        ++first; // from_chars does not take a leading '+', some writers print one
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    const std::string what =
        "vertex " + std::to_string(vertex) + ": coordinate '" + std::string(token) + "' ";
    if (ec == std::errc::result_out_of_range)
        throw LineError{what + "is out of range"};
    if (ec != std::errc() || ptr != last || first == last || *first == '+')
        throw LineError{what + "is not a number"};
    if (!std::isfinite(value))
        throw LineError{what + "is not finite (NaN and infinity are invalid)"};
    return value;
}

std::string plural(std::size_t count, const char *one, const char *many) {
    return std::to_string(count) + " " + (count == 1 ? one : many);
}

// "n i0 .. i(n-1)" as a face (items = vertices) or a cell (items = faces); a colour may follow
// as OFF allows it (a colour-map index, RGB or RGBA) and is ignored, as miratope ignores it.
std::vector<Index> parseList(const std::vector<std::string_view> &fields, const char *what,
                             std::size_t number, const char *item, const char *items,
                             std::size_t minimum, std::size_t available) {
    const std::string self = std::string(what) + " " + std::to_string(number);
    unsigned long long n = 0;
    if (!parseCount(fields[0], n))
        throw LineError{self + ": the " + item + " count '" + std::string(fields[0]) +
                        "' is not a non-negative integer"};
    if (n < minimum)
        throw LineError{self + " has " + plural(n, item, items) + ", a " + what +
                        " needs at least " + std::to_string(minimum)};
    const std::size_t given = fields.size() - 1;
    if (given < n || (given > n && given != n + 1 && given != n + 3 && given != n + 4))
        throw LineError{self + " says " + plural(n, item, items) + " but the line has " +
                        std::to_string(given) + " numbers after the count (only a colour of 1, " +
                        "3 or 4 numbers may follow the indices)"};
    std::vector<Index> list(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::string_view token = fields[k + 1];
        unsigned long long value = 0;
        if (!parseCount(token, value))
            throw LineError{self + ": " + item + " index '" + std::string(token) +
                            "' is not a non-negative integer"};
        if (value >= available)
            throw LineError{self + ": " + item + " index " + std::string(token) +
                            " is out of range (the file has " + plural(available, item, items) +
                            ", numbered from 0)"};
        list[k] = static_cast<Index>(value);
    }
    std::vector<Index> sorted = list;
    std::sort(sorted.begin(), sorted.end());
    if (const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
        repeat != sorted.end())
        throw LineError{self + " repeats " + item + " " + std::to_string(*repeat)};
    return list;
}

// The message for a counts line of another length: what the file is, and why it is no solid.
std::string otherFlavour(std::size_t numbers) {
    if (numbers == 3)
        return "the counts line has 3 numbers (V F E): this is geomview's 4OFF, whose 4 numbers "
               "per vertex are homogeneous 3D coordinates (x y z w is the 3D point x/w y/w z/w) "
               "and which lists polygons but no cells; a polygon surface in 3D encloses no 4D "
               "volume, so it cannot become a 4D solid (Fourveo reads the 4OFF of Stella4D and "
               "miratope, whose counts line is V F E C)";
    return "the counts line has " + std::to_string(numbers) +
           " numbers, 4OFF needs 4: V F E C (vertices, faces, edges, cells)";
}

void parse(Lines &lines, Polytope4 &out) {
    if (!lines.next())
        throw LineError{"the file is empty, expected the header 4OFF"};
    const std::string_view header = lines.fields()[0];
    if (header != "4OFF") {
        const bool offFamily = header.size() >= 3 && header.substr(header.size() - 3) == "OFF";
        throw LineError{"expected the header 4OFF, found '" + std::string(header) + "'" +
                        (offFamily ? " (a 3D OFF polyhedron header: a 3D surface has no 4D "
                                     "cells, so it cannot become a 4D solid)"
                                   : "")};
    }
    // The counts may follow the header on its line or come on the next one.
    std::vector<std::string_view> counts(lines.fields().begin() + 1, lines.fields().end());
    if (counts.empty()) {
        if (!lines.next())
            throw LineError{"end of file after the header, expected the counts V F E C"};
        counts = lines.fields();
    }
    unsigned long long value[4] = {};
    for (std::size_t k = 0; k < counts.size() && k < 4; ++k) {
        if (!parseCount(counts[k], value[k]))
            throw LineError{"the counts V F E C must be non-negative integers, found '" +
                            std::string(counts[k]) + "'"};
        if (value[k] >= kMaxCount)
            throw LineError{"the count " + std::string(counts[k]) + " is too large"};
    }
    if (counts.size() != 4)
        throw LineError{otherFlavour(counts.size())};
    const std::size_t vertexCount = value[0], faceCount = value[1], cellCount = value[3];
    if (cellCount == 0)
        throw LineError{"the counts say C = 0: this file lists " +
                        plural(faceCount, "polygon", "polygons") +
                        " but no cells, a surface without the 3D cells that bound a 4D solid, "
                        "so it cannot become a solid"};
    if (vertexCount == 0 || faceCount == 0)
        throw LineError{"the counts say V = " + std::to_string(vertexCount) + " and F = " +
                        std::to_string(faceCount) + ": cells need faces and faces need vertices"};

    // Reserve no more than the text can hold (each item takes at least two characters).
    const auto reserve = [&](auto &vector, std::size_t count) {
        vector.reserve(std::min(count, lines.textSize() / 2));
    };
    reserve(out.vertices, vertexCount);
    const auto endOfFile = [&](std::size_t done, std::size_t total, const char *one,
                               const char *many) {
        return LineError{"end of file after " + std::to_string(done) + " of the " +
                         plural(total, one, many) + " the counts announce"};
    };
    for (std::size_t v = 0; v < vertexCount; ++v) {
        if (!lines.next())
            throw endOfFile(v, vertexCount, "vertex", "vertices");
        const std::vector<std::string_view> &fields = lines.fields();
        if (fields.size() != 4)
            throw LineError{"vertex " + std::to_string(v) + " has " +
                            plural(fields.size(), "number", "numbers") +
                            ", a 4OFF vertex has 4 (x y z w)"};
        out.vertices.emplace_back(parseCoordinate(fields[0], v), parseCoordinate(fields[1], v),
                                  parseCoordinate(fields[2], v), parseCoordinate(fields[3], v));
    }
    reserve(out.faces, faceCount);
    reserve(out.faceLines, faceCount);
    for (std::size_t f = 0; f < faceCount; ++f) {
        if (!lines.next())
            throw endOfFile(f, faceCount, "face", "faces");
        out.faces.push_back(
            parseList(lines.fields(), "face", f, "vertex", "vertices", 3, vertexCount));
        out.faceLines.push_back(lines.line());
    }
    reserve(out.cells, cellCount);
    reserve(out.cellLines, cellCount);
    for (std::size_t c = 0; c < cellCount; ++c) {
        if (!lines.next())
            throw endOfFile(c, cellCount, "cell", "cells");
        out.cells.push_back(parseList(lines.fields(), "cell", c, "face", "faces", 4, faceCount));
        out.cellLines.push_back(lines.line());
    }
    if (lines.next())
        throw LineError{"unexpected content after the last of the " +
                        plural(cellCount, "cell", "cells") + " the counts announce"};
}

} // namespace

bool parseOff4(std::string_view text, const std::string &name, Polytope4 &out, std::string *error) {
    Lines lines(text);
    Polytope4 polytope;
    try {
        parse(lines, polytope);
    } catch (const LineError &e) {
        if (error)
            *error = name + ":" + std::to_string(lines.line()) + ": " + e.message;
        return false;
    } catch (const std::bad_alloc &) {
        if (error)
            *error = name + ":" + std::to_string(lines.line()) + ": out of memory";
        return false;
    }
    out = std::move(polytope);
    return true;
}

bool importOff4(std::string_view text, const std::string &name, TetMesh4 &out, std::string *error,
                const std::function<bool(double)> &progress) {
    const auto cancelled = [&](double fraction) {
        if (!progress || progress(fraction))
            return false;
        if (error)
            *error = name + ": cancelled";
        return true;
    };
    Polytope4 polytope;
    if (!parseOff4(text, name, polytope, error) || cancelled(0.4))
        return false;
    TetMesh4 mesh;
    if (!tetrahedralisePolytope(polytope, name, mesh, error) || cancelled(0.9))
        return false;
    // The construction guarantees these; checking costs little next to the parse and keeps a
    // bug here from reaching a document.
    const MeshReport report = validateMesh(mesh);
    if (!report.valid()) {
        if (error)
            *error = name + ": internal error: the tetrahedralised boundary is not valid (" +
                     std::to_string(report.degenerateTets) + " degenerate tetrahedra, " +
                     std::to_string(report.boundaryFaces + report.nonManifoldFaces) +
                     " unpaired faces, " + std::to_string(report.misorientedFaces) +
                     " misoriented faces, 4-volume " + std::to_string(report.volume) + ")";
        return false;
    }
    out = std::move(mesh);
    return true;
}

} // namespace fourveo::formats
