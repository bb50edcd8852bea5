#include <fourveo/mesh/obj.h>

#include "number_format.h"

#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/float_range.h>
#include <fourveo/mesh/message_text.h>

#include <algorithm>
#include <functional>

namespace fourveo {

namespace {

using detail::writeFloat;
using detail::writeUInt;

// Appends one text line, replacing line breaks and other control characters (which would break
// the line structure of OBJ) by spaces.
void appendLineText(std::string &out, std::string_view text) {
    for (char c : text)
        out.push_back((static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c);
}

inline char *writeText(char *p, const char *text, std::size_t n) {
    std::memcpy(p, text, n);
    return p + n;
}

// "x y z" as floats, after a keyword such as "v ".
inline char *writeVec3Line(char *p, const char *keyword, std::size_t keywordLength, const Vec3 &v) {
    p = writeText(p, keyword, keywordLength);
    p = writeFloat(p, static_cast<float>(v.x()));
    *p++ = ' ';
    p = writeFloat(p, static_cast<float>(v.y()));
    *p++ = ' ';
    p = writeFloat(p, static_cast<float>(v.z()));
    *p++ = '\n';
    return p;
}

} // namespace

void appendObjComment(std::string &out, std::string_view comment) {
    if (comment.empty())
        return;
    std::size_t start = 0;
    while (start < comment.size()) {
        std::size_t end = comment.find('\n', start);
        if (end == std::string_view::npos)
            end = comment.size();
        std::string_view line = comment.substr(start, end - start);
        if (!line.empty() && line.back() == '\r')
            line.remove_suffix(1);
        if (line.empty()) {
            out += "#\n";
        } else {
            out += "# ";
            appendLineText(out, line);
            out += '\n';
        }
        start = end + 1;
    }
}

namespace {

/// Takes the text written so far (and empties it) while a large object is written; false stops
/// the writing (the drain keeps its own error).
using Drain = std::function<bool(std::string &text)>;

// The text a drain is handed at a time.
constexpr std::size_t kDrainBytes = std::size_t(8) << 20;

bool appendObject(std::string &out, const TriMesh3 &mesh, std::string_view name,
                  std::string_view material, ObjIndexBase &base, const ObjWriteOptions &options,
                  std::string *error, const Drain *drain) {
    const std::size_t np = mesh.positions.size();
    const bool withTexcoords =
        options.texcoords && !mesh.texcoords.empty() && mesh.texcoords.size() == np;
    const bool withNormals = options.normals && !mesh.normals.empty() &&
                             mesh.triangleNormals.size() == mesh.triangles.size();
    const bool withSegments = options.segments && !mesh.segments.empty();
    if (const auto bad = findFloatOutOfRange(mesh, withNormals, withTexcoords)) {
        if (error)
            *error = meshText(
                QT_TRANSLATE_NOOP("fourveo::mesh", "OBJ: %1, which single precision cannot hold"),
                {describeOutOfRange(*bad)});
        return false;
    }

    if (!name.empty()) {
        out += "o ";
        appendLineText(out, name);
        out += '\n';
    }
    if (!material.empty()) {
        out += "usemtl ";
        appendLineText(out, material);
        out += '\n';
    }

    // An upper bound per line, then raw writes: no per-line reallocation or bounds checks. The
    // index width comes from the largest index actually present, so bad indices cannot overrun.
    constexpr std::size_t kVecLine = 3 + 3 * (detail::kMaxFloatChars + 1);
    std::size_t maxCorner = 0, maxNormal = 0, maxSegment = 0;
    for (const auto &tri : mesh.triangles)
        maxCorner = std::max<std::size_t>(maxCorner, std::max({tri[0], tri[1], tri[2]}));
    if (withNormals)
        for (const auto &tri : mesh.triangleNormals)
            maxNormal = std::max<std::size_t>(maxNormal, std::max({tri[0], tri[1], tri[2]}));
    if (withSegments)
        for (const auto &seg : mesh.segments)
            maxSegment = std::max<std::size_t>(maxSegment, std::max(seg[0], seg[1]));
    auto width = [](std::size_t v) { return static_cast<std::size_t>(detail::decimalDigits(v)); };
    const std::size_t vWidth = width(base.position + maxCorner);
    const std::size_t tWidth = width(base.texcoord + maxCorner);
    const std::size_t nWidth = width(base.normal + maxNormal);
    std::size_t cornerChars = 1 + vWidth; // " a"
    if (withTexcoords)
        cornerChars += 1 + tWidth; // "/t"
    if (withNormals)
        cornerChars += 2 + nWidth; // "//n" or "/n"
    const std::size_t faceLine = 1 + 3 * cornerChars + 1;
    const std::size_t segmentLine = 2 + 2 * (width(base.position + maxSegment) + 1);

    const std::size_t start = out.size();
    if (!drain) {
        // All of it in `out`: its room once, on huge pages where there are some.
        std::size_t bound = np * kVecLine;
        if (withTexcoords)
            bound += np * kVecLine;
        if (withNormals)
            bound += mesh.normals.size() * kVecLine;
        bound += mesh.triangles.size() * faceLine;
        if (withSegments)
            bound += mesh.segments.size() * segmentLine;
        detail::reserveLargeBuffer(out, start + bound);
    }
    // `count` lines of at most `lineBound` characters, `write(p, i)` writing line i at p, in
    // batches: each batch makes its room once and, with a drain, hands its text on when there is
    // enough, so the buffer stays a few megabytes however large the object.
    auto lines = [&](std::size_t count, std::size_t lineBound, auto &&write) {
        constexpr std::size_t kBatch = std::size_t(1) << 16;
        for (std::size_t first = 0; first < count; first += kBatch) {
            const std::size_t last = std::min(count, first + kBatch);
            const std::size_t used = out.size();
            out.resize(used + (last - first) * lineBound);
            char *p = out.data() + used;
            for (std::size_t i = first; i < last; ++i)
                p = write(p, i);
            out.resize(static_cast<std::size_t>(p - out.data()));
            if (drain && out.size() >= kDrainBytes && !(*drain)(out))
                return false;
        }
        return true;
    };

    bool written = lines(np, kVecLine, [&](char *p, std::size_t i) {
        return writeVec3Line(p, "v ", 2, mesh.positions[i]);
    });
    if (written && withTexcoords)
        written = lines(np, kVecLine, [&](char *p, std::size_t i) {
            return writeVec3Line(p, "vt ", 3, mesh.texcoords[i]);
        });
    if (written && withNormals)
        written = lines(mesh.normals.size(), kVecLine, [&](char *p, std::size_t i) {
            return writeVec3Line(p, "vn ", 3, mesh.normals[i]);
        });
    const std::size_t vb = base.position, tb = base.texcoord, nb = base.normal;
    if (written)
        written = lines(mesh.triangles.size(), faceLine, [&](char *p, std::size_t f) {
            const auto &tri = mesh.triangles[f];
            *p++ = 'f';
            for (int c = 0; c < 3; ++c) {
                *p++ = ' ';
                p = writeUInt(p, vb + tri[c]);
                if (withTexcoords) {
                    *p++ = '/';
                    p = writeUInt(p, tb + tri[c]);
                    if (withNormals) {
                        *p++ = '/';
                        p = writeUInt(p, nb + mesh.triangleNormals[f][c]);
                    }
                } else if (withNormals) {
                    *p++ = '/';
                    *p++ = '/';
                    p = writeUInt(p, nb + mesh.triangleNormals[f][c]);
                }
            }
            *p++ = '\n';
            return p;
        });
    if (written && withSegments)
        written = lines(mesh.segments.size(), segmentLine, [&](char *p, std::size_t i) {
            const auto &seg = mesh.segments[i];
            *p++ = 'l';
            *p++ = ' ';
            p = writeUInt(p, vb + seg[0]);
            *p++ = ' ';
            p = writeUInt(p, vb + seg[1]);
            *p++ = '\n';
            return p;
        });
    if (!written) {
        if (!drain)
            out.resize(start);
        return false;
    }

    base.position += np;
    if (withTexcoords)
        base.texcoord += np;
    if (withNormals)
        base.normal += mesh.normals.size();
    return true;
}

} // namespace

bool appendObjObject(std::string &out, const TriMesh3 &mesh, std::string_view name,
                     std::string_view material, ObjIndexBase &base, const ObjWriteOptions &options,
                     std::string *error) {
    return appendObject(out, mesh, name, material, base, options, error, nullptr);
}

std::string formatObj(const TriMesh3 &mesh, std::string_view headerComment,
                      std::string_view objectName, const ObjWriteOptions &options,
                      std::string *error) {
    std::string out;
    appendObjComment(out, headerComment);
    ObjIndexBase base;
    if (!appendObjObject(out, mesh, objectName, {}, base, options, error))
        return {};
    return out;
}

bool writeObjFile(const std::string &path, const TriMesh3 &mesh, std::string_view headerComment,
                  std::string_view objectName, const ObjWriteOptions &options, std::string *error) {
    AtomicFileWriter file;
    if (!file.open(path, error))
        return false;
    std::string text;
    appendObjComment(text, headerComment);
    std::string writeError;
    const Drain drain = [&](std::string &written) {
        if (!file.write(written, &writeError))
            return false;
        written.clear();
        return true;
    };
    ObjIndexBase base;
    std::string refusal;
    if (!appendObject(text, mesh, objectName, {}, base, options, &refusal, &drain)) {
        // Destroying `file` removes path.tmp: the old file stays as it was.
        if (error)
            *error = writeError.empty() ? path + ": " + refusal : writeError;
        return false;
    }
    return file.write(text, error) && file.commit(error);
}

} // namespace fourveo
