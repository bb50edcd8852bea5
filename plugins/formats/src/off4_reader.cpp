#include "off4_reader.h"

#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/message_text.h>
#include <fourveo/mesh/text_scanner.h>
#include <fourveo/mesh/validate.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fourveo::formats {

namespace {

// The reader builds without Qt (fourveo_formats_core), so its texts go through libs/mesh's
// translator hook, which the plugin installs (formats_plugin.cpp), in the plugin's context.
std::string readerText(const char *english, std::initializer_list<std::string_view> args = {}) {
    return translatedText("fourveo::formats", english, std::span(args.begin(), args.size()));
}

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
            numberProblem(status,
                          readerText(QT_TRANSLATE_NOOP("fourveo::formats", "vertex %1: coordinate"),
                                     {std::to_string(vertex)}),
                          token)};
    return value;
}

// A count with its noun, "1 vertex" or "%1 vertices", in the user's language.
struct Noun {
    const char *one;
    const char *many;
};
constexpr Noun kVertices = {QT_TRANSLATE_NOOP("fourveo::formats", "1 vertex"),
                            QT_TRANSLATE_NOOP("fourveo::formats", "%1 vertices")};
constexpr Noun kFaces = {QT_TRANSLATE_NOOP("fourveo::formats", "1 face"),
                         QT_TRANSLATE_NOOP("fourveo::formats", "%1 faces")};
constexpr Noun kCells = {QT_TRANSLATE_NOOP("fourveo::formats", "1 cell"),
                         QT_TRANSLATE_NOOP("fourveo::formats", "%1 cells")};
constexpr Noun kNumbers = {QT_TRANSLATE_NOOP("fourveo::formats", "1 number"),
                           QT_TRANSLATE_NOOP("fourveo::formats", "%1 numbers")};
constexpr Noun kPolygons = {QT_TRANSLATE_NOOP("fourveo::formats", "1 polygon"),
                            QT_TRANSLATE_NOOP("fourveo::formats", "%1 polygons")};

std::string plural(std::size_t count, const Noun &noun) {
    return count == 1 ? readerText(noun.one) : readerText(noun.many, {std::to_string(count)});
}

// The messages about one face (its items are vertices) or one cell (its items are faces); %1 is
// the face's or cell's number.
struct ListWords {
    const Noun &items;
    const char *badCount;   ///< %2: the count token
    const char *tooFew;     ///< %2: "2 vertices", %3: the minimum
    const char *wrongCount; ///< %2: "4 vertices", %3: how many numbers follow the count
    const char *badIndex;   ///< %2: the token
    const char *outOfRange; ///< %2: the token, %3: "5 vertices"
    const char *repeats;    ///< %2: the repeated index
};
const ListWords kFaceWords = {
    kVertices,
    QT_TRANSLATE_NOOP("fourveo::formats",
                      "face %1: the vertex count '%2' is not a non-negative integer"),
    QT_TRANSLATE_NOOP("fourveo::formats", "face %1 has %2, a face needs at least %3"),
    QT_TRANSLATE_NOOP("fourveo::formats",
                      "face %1 says %2 but the line has %3 numbers after the count (only a colour "
                      "of 1, 3 or 4 numbers may follow the indices)"),
    QT_TRANSLATE_NOOP("fourveo::formats",
                      "face %1: vertex index '%2' is not a non-negative integer"),
    QT_TRANSLATE_NOOP(
        "fourveo::formats",
        "face %1: vertex index %2 is out of range (the file has %3, numbered from 0)"),
    QT_TRANSLATE_NOOP("fourveo::formats", "face %1 repeats vertex %2")};
const ListWords kCellWords = {
    kFaces,
    QT_TRANSLATE_NOOP("fourveo::formats",
                      "cell %1: the face count '%2' is not a non-negative integer"),
    QT_TRANSLATE_NOOP("fourveo::formats", "cell %1 has %2, a cell needs at least %3"),
    QT_TRANSLATE_NOOP("fourveo::formats",
                      "cell %1 says %2 but the line has %3 numbers after the count (only a colour "
                      "of 1, 3 or 4 numbers may follow the indices)"),
    QT_TRANSLATE_NOOP("fourveo::formats", "cell %1: face index '%2' is not a non-negative integer"),
    QT_TRANSLATE_NOOP("fourveo::formats",
                      "cell %1: face index %2 is out of range (the file has %3, numbered from 0)"),
    QT_TRANSLATE_NOOP("fourveo::formats", "cell %1 repeats face %2")};

// "n i0 .. i(n-1)" as a face (items = vertices) or a cell (items = faces); a colour may follow
// as OFF allows it (a colour-map index, RGB or RGBA) and is ignored, as miratope ignores it.
std::vector<Index> parseList(const std::vector<std::string_view> &fields, const ListWords &words,
                             std::size_t number, std::size_t minimum, std::size_t available) {
    const std::string self = std::to_string(number);
    std::uint64_t n = 0;
    if (!parseCount(fields[0], n))
        throw TextError{readerText(words.badCount, {self, fields[0]})};
    if (n < minimum)
        throw TextError{
            readerText(words.tooFew, {self, plural(n, words.items), std::to_string(minimum)})};
    const std::size_t given = fields.size() - 1;
    if (given < n || (given > n && given != n + 1 && given != n + 3 && given != n + 4))
        throw TextError{
            readerText(words.wrongCount, {self, plural(n, words.items), std::to_string(given)})};
    std::vector<Index> list(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::string_view token = fields[k + 1];
        std::uint64_t value = 0;
        if (!parseCount(token, value))
            throw TextError{readerText(words.badIndex, {self, token})};
        if (value >= available)
            throw TextError{
                readerText(words.outOfRange, {self, token, plural(available, words.items)})};
        list[k] = static_cast<Index>(value);
    }
    std::vector<Index> sorted = list;
    std::sort(sorted.begin(), sorted.end());
    if (const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
        repeat != sorted.end())
        throw TextError{readerText(words.repeats, {self, std::to_string(*repeat)})};
    return list;
}

// The message for a counts line of another length: what the file is, and why it is no solid.
std::string otherFlavour(std::size_t numbers) {
    if (numbers == 3)
        return readerText(QT_TRANSLATE_NOOP(
            "fourveo::formats",
            "the counts line has 3 numbers (V F E): this is geomview's 4OFF, whose 4 numbers per "
            "vertex are homogeneous 3D coordinates (x y z w is the 3D point x/w y/w z/w) and which "
            "lists polygons but no cells; a polygon surface in 3D encloses no 4D volume, so it "
            "cannot become a 4D solid (Fourveo reads the 4OFF of Stella4D and miratope, whose "
            "counts line is V F E C)"));
    return readerText(QT_TRANSLATE_NOOP("fourveo::formats",
                                        "the counts line has %1 numbers, 4OFF needs 4: V F E C "
                                        "(vertices, faces, edges, cells)"),
                      {std::to_string(numbers)});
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
        throw TextError{readerText(
            QT_TRANSLATE_NOOP("fourveo::formats", "the file is empty, expected the header 4OFF"))};
    const std::string_view header = fields[0];
    if (header != "4OFF") {
        const bool offFamily = header.size() >= 3 && header.substr(header.size() - 3) == "OFF";
        throw TextError{
            offFamily
                ? readerText(QT_TRANSLATE_NOOP("fourveo::formats",
                                               "expected the header 4OFF, found '%1' (a 3D OFF "
                                               "polyhedron header: a 3D surface has no 4D cells, "
                                               "so it cannot become a 4D solid)"),
                             {header})
                : readerText(
                      QT_TRANSLATE_NOOP("fourveo::formats", "expected the header 4OFF, found '%1'"),
                      {header})};
    }
    // The counts may follow the header on its line or come on the next one.
    std::vector<std::string_view> counts(fields.begin() + 1, fields.end());
    if (counts.empty()) {
        if (!next())
            throw TextError{readerText(QT_TRANSLATE_NOOP(
                "fourveo::formats", "end of file after the header, expected the counts V F E C"))};
        counts = fields;
    }
    std::uint64_t value[4] = {};
    for (std::size_t k = 0; k < counts.size() && k < 4; ++k) {
        if (!parseCount(counts[k], value[k]))
            throw TextError{readerText(QT_TRANSLATE_NOOP("fourveo::formats",
                                                         "the counts V F E C must be non-negative "
                                                         "integers, found '%1'"),
                                       {counts[k]})};
        if (value[k] >= kMaxCount)
            throw TextError{readerText(
                QT_TRANSLATE_NOOP("fourveo::formats", "the count %1 is too large"), {counts[k]})};
    }
    if (counts.size() != 4)
        throw TextError{otherFlavour(counts.size())};
    const std::size_t vertexCount = value[0], faceCount = value[1], cellCount = value[3];
    if (cellCount == 0)
        throw TextError{
            readerText(QT_TRANSLATE_NOOP("fourveo::formats",
                                         "the counts say C = 0: this file lists %1 but no "
                                         "cells, a surface without the 3D cells that bound "
                                         "a 4D solid, so it cannot become a solid"),
                       {plural(faceCount, kPolygons)})};
    if (vertexCount == 0 || faceCount == 0)
        throw TextError{readerText(QT_TRANSLATE_NOOP("fourveo::formats",
                                                     "the counts say V = %1 and F = %2: cells need "
                                                     "faces and faces need vertices"),
                                   {std::to_string(vertexCount), std::to_string(faceCount)})};
    // Reserve no more than the text can hold (each item takes at least two characters).
    const auto reserve = [&](auto &vector, std::size_t count) {
        vector.reserve(std::min(count, lines.textSize() / 2));
    };
    reserve(out.vertices, vertexCount);
    const auto endOfFile = [&](std::size_t done, std::size_t total, const Noun &noun) {
        return TextError{readerText(QT_TRANSLATE_NOOP("fourveo::formats",
                                                      "end of file after %1 of the %2 the counts "
                                                      "announce"),
                                    {std::to_string(done), plural(total, noun)})};
    };
    for (std::size_t v = 0; v < vertexCount; ++v) {
        if (!next())
            throw endOfFile(v, vertexCount, kVertices);
        if (fields.size() != 4)
            throw TextError{
                readerText(QT_TRANSLATE_NOOP("fourveo::formats",
                                             "vertex %1 has %2, a 4OFF vertex has 4 (x y z w)"),
                           {std::to_string(v), plural(fields.size(), kNumbers)})};
        out.vertices.emplace_back(parseCoordinate(fields[0], v), parseCoordinate(fields[1], v),
                                  parseCoordinate(fields[2], v), parseCoordinate(fields[3], v));
    }
    // The faces (loops of at least 3 vertices), then the cells (at least 4 faces), each with its
    // line for the tetrahedraliser's messages.
    const auto readLists = [&](std::vector<std::vector<Index>> &lists,
                               std::vector<std::size_t> &lineOf, std::size_t count,
                               const Noun &noun, const ListWords &words, std::size_t minimum,
                               std::size_t available) {
        reserve(lists, count);
        reserve(lineOf, count);
        for (std::size_t k = 0; k < count; ++k) {
            if (!next())
                throw endOfFile(k, count, noun);
            lists.push_back(parseList(fields, words, k, minimum, available));
            lineOf.push_back(lines.lineNumber());
        }
    };
    readLists(out.faces, out.faceLines, faceCount, kFaces, kFaceWords, 3, vertexCount);
    readLists(out.cells, out.cellLines, cellCount, kCells, kCellWords, 4, faceCount);
    if (next())
        throw TextError{readerText(
            QT_TRANSLATE_NOOP("fourveo::formats", "unexpected content after the last of the %1 the "
                                                  "counts announce"),
            {plural(cellCount, kCells)})};
}

} // namespace

namespace {

bool parseWith(TextScanner &lines, Polytope4 &out, std::string *error) {
    Polytope4 polytope;
    if (!lines.run([&] { parse(lines, polytope); }, error))
        return false;
    out = std::move(polytope);
    return true;
}

bool importWith(TextScanner &lines, const std::string &name, TetMesh4 &out, std::string *error,
                const std::function<bool(double)> &progress) {
    const auto cancelled = [&](double fraction) {
        if (!progress || progress(fraction))
            return false;
        if (error)
            *error = readerText(QT_TRANSLATE_NOOP("fourveo::formats", "%1: cancelled"), {name});
        return true;
    };
    Polytope4 polytope;
    if (!parseWith(lines, polytope, error) || cancelled(0.4))
        return false;
    TetMesh4 mesh;
    if (!tetrahedralisePolytope(polytope, name, mesh, error) || cancelled(0.9))
        return false;
    // The construction guarantees these; checking costs little next to the parse and keeps a
    // bug here from reaching a document.
    const MeshReport report = validateMesh(mesh);
    if (!report.valid()) {
        if (error)
            *error = readerText(QT_TRANSLATE_NOOP("fourveo::formats",
                                                  "%1: internal error: the tetrahedralised "
                                                  "boundary is not valid (%2 degenerate "
                                                  "tetrahedra, %3 unpaired faces, %4 misoriented "
                                                  "faces, 4-volume %5)"),
                                {name, std::to_string(report.degenerateTets),
                                 std::to_string(report.boundaryFaces + report.nonManifoldFaces),
                                 std::to_string(report.misorientedFaces),
                                 std::to_string(report.volume)});
        return false;
    }
    out = std::move(mesh);
    return true;
}

} // namespace

bool parseOff4(std::string_view text, const std::string &name, Polytope4 &out, std::string *error) {
    TextScanner lines(text, name);
    return parseWith(lines, out, error);
}

bool importOff4(std::string_view text, const std::string &name, TetMesh4 &out, std::string *error,
                const std::function<bool(double)> &progress) {
    TextScanner lines(text, name);
    return importWith(lines, name, out, error, progress);
}

bool importOff4File(const std::string &path, TetMesh4 &out, std::string *error,
                    const std::function<bool(double)> &progress) {
    InputFile file;
    if (!file.open(path, error))
        return false;
    TextScanner lines(file, path);
    return importWith(lines, path, out, error, progress);
}

} // namespace fourveo::formats
