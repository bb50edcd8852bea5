#include "off4_reader.h"

#include <fourveo/mesh/text_scanner.h>
#include <fourveo/mesh/validate.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fourveo::formats {

namespace {

// Counts above this are refused before anything is reserved for them.
constexpr std::uint64_t kMaxCount = std::uint64_t(1) << 31;

bool parseCount(std::string_view token, std::uint64_t &value) {
    return parseUInt64(token, value) == NumberStatus::Ok;
}

double parseCoordinate(std::string_view token, std::size_t vertex) {
    double value = 0.0;
    const NumberStatus status = parseDouble(token, value);
    if (status != NumberStatus::Ok) // the message is built only for a bad number
        throw TextError{
            numberProblem(status, "vertex " + std::to_string(vertex) + ": coordinate", token)};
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
    std::uint64_t n = 0;
    if (!parseCount(fields[0], n))
        throw TextError{self + ": the " + item + " count '" + std::string(fields[0]) +
                        "' is not a non-negative integer"};
    if (n < minimum)
        throw TextError{self + " has " + plural(n, item, items) + ", a " + what +
                        " needs at least " + std::to_string(minimum)};
    const std::size_t given = fields.size() - 1;
    if (given < n || (given > n && given != n + 1 && given != n + 3 && given != n + 4))
        throw TextError{self + " says " + plural(n, item, items) + " but the line has " +
                        std::to_string(given) + " numbers after the count (only a colour of 1, " +
                        "3 or 4 numbers may follow the indices)"};
    std::vector<Index> list(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::string_view token = fields[k + 1];
        std::uint64_t value = 0;
        if (!parseCount(token, value))
            throw TextError{self + ": " + item + " index '" + std::string(token) +
                            "' is not a non-negative integer"};
        if (value >= available)
            throw TextError{self + ": " + item + " index " + std::string(token) +
                            " is out of range (the file has " + plural(available, item, items) +
                            ", numbered from 0)"};
        list[k] = static_cast<Index>(value);
    }
    std::vector<Index> sorted = list;
    std::sort(sorted.begin(), sorted.end());
    if (const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
        repeat != sorted.end())
        throw TextError{self + " repeats " + item + " " + std::to_string(*repeat)};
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

void parse(TextScanner &lines, Polytope4 &out) {
    // Each line with content as its fields; 4OFF has no keywords, only numbers.
    std::vector<std::string_view> fields;
    const auto next = [&] {
        if (!lines.nextContentLine())
            return false;
        lines.remainingTokens(fields);
        return true;
    };
    if (!next())
        throw TextError{"the file is empty, expected the header 4OFF"};
    const std::string_view header = fields[0];
    if (header != "4OFF") {
        const bool offFamily = header.size() >= 3 && header.substr(header.size() - 3) == "OFF";
        throw TextError{"expected the header 4OFF, found '" + std::string(header) + "'" +
                        (offFamily ? " (a 3D OFF polyhedron header: a 3D surface has no 4D "
                                     "cells, so it cannot become a 4D solid)"
                                   : "")};
    }
    // The counts may follow the header on its line or come on the next one.
    std::vector<std::string_view> counts(fields.begin() + 1, fields.end());
    if (counts.empty()) {
        if (!next())
            throw TextError{"end of file after the header, expected the counts V F E C"};
        counts = fields;
    }
    std::uint64_t value[4] = {};
    for (std::size_t k = 0; k < counts.size() && k < 4; ++k) {
        if (!parseCount(counts[k], value[k]))
            throw TextError{"the counts V F E C must be non-negative integers, found '" +
                            std::string(counts[k]) + "'"};
        if (value[k] >= kMaxCount)
            throw TextError{"the count " + std::string(counts[k]) + " is too large"};
    }
    if (counts.size() != 4)
        throw TextError{otherFlavour(counts.size())};
    const std::size_t vertexCount = value[0], faceCount = value[1], cellCount = value[3];
    if (cellCount == 0)
        throw TextError{"the counts say C = 0: this file lists " +
                        plural(faceCount, "polygon", "polygons") +
                        " but no cells, a surface without the 3D cells that bound a 4D solid, "
                        "so it cannot become a solid"};
    if (vertexCount == 0 || faceCount == 0)
        throw TextError{"the counts say V = " + std::to_string(vertexCount) + " and F = " +
                        std::to_string(faceCount) + ": cells need faces and faces need vertices"};

    // Reserve no more than the text can hold (each item takes at least two characters).
    const auto reserve = [&](auto &vector, std::size_t count) {
        vector.reserve(std::min(count, lines.textSize() / 2));
    };
    reserve(out.vertices, vertexCount);
    const auto endOfFile = [&](std::size_t done, std::size_t total, const char *one,
                               const char *many) {
        return TextError{"end of file after " + std::to_string(done) + " of the " +
                         plural(total, one, many) + " the counts announce"};
    };
    for (std::size_t v = 0; v < vertexCount; ++v) {
        if (!next())
            throw endOfFile(v, vertexCount, "vertex", "vertices");
        if (fields.size() != 4)
            throw TextError{"vertex " + std::to_string(v) + " has " +
                            plural(fields.size(), "number", "numbers") +
                            ", a 4OFF vertex has 4 (x y z w)"};
        out.vertices.emplace_back(parseCoordinate(fields[0], v), parseCoordinate(fields[1], v),
                                  parseCoordinate(fields[2], v), parseCoordinate(fields[3], v));
    }
    // The faces (loops of at least 3 vertices), then the cells (at least 4 faces), each with its
    // line for the tetrahedraliser's messages.
    const auto readLists = [&](std::vector<std::vector<Index>> &lists,
                               std::vector<std::size_t> &lineOf, std::size_t count,
                               const char *what, const char *whats, const char *item,
                               const char *items, std::size_t minimum, std::size_t available) {
        reserve(lists, count);
        reserve(lineOf, count);
        for (std::size_t k = 0; k < count; ++k) {
            if (!next())
                throw endOfFile(k, count, what, whats);
            lists.push_back(parseList(fields, what, k, item, items, minimum, available));
            lineOf.push_back(lines.lineNumber());
        }
    };
    readLists(out.faces, out.faceLines, faceCount, "face", "faces", "vertex", "vertices", 3,
              vertexCount);
    readLists(out.cells, out.cellLines, cellCount, "cell", "cells", "face", "faces", 4, faceCount);
    if (next())
        throw TextError{"unexpected content after the last of the " +
                        plural(cellCount, "cell", "cells") + " the counts announce"};
}

} // namespace

bool parseOff4(std::string_view text, const std::string &name, Polytope4 &out, std::string *error) {
    TextScanner lines(text, name);
    Polytope4 polytope;
    if (!lines.run([&] { parse(lines, polytope); }, error))
        return false;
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
