#include <fourveo/mesh/obj.h>

#include "number_format.h"

#include <fourveo/mesh/float_range.h>
#include <fourveo/mesh/message_text.h>

#include <algorithm>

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

bool appendObjObject(std::string &out, const TriMesh3 &mesh, std::string_view name,
                     std::string_view material, ObjIndexBase &base, const ObjWriteOptions &options,
                     std::string *error) {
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

    // One upper bound up front, then raw writes: no per-line reallocation or bounds checks. The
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
    std::size_t bound = np * kVecLine;
    if (withTexcoords)
        bound += np * kVecLine;
    if (withNormals)
        bound += mesh.normals.size() * kVecLine;
    bound += mesh.triangles.size() * (1 + 3 * cornerChars + 1);
    if (withSegments)
        bound += mesh.segments.size() * (2 + 2 * (width(base.position + maxSegment) + 1));

    const std::size_t start = out.size();
    detail::reserveLargeBuffer(out, start + bound);
    out.resize(start + bound);
    char *const begin = out.data() + start;
    char *p = begin;

    for (const Vec3 &v : mesh.positions)
        p = writeVec3Line(p, "v ", 2, v);
    if (withTexcoords)
        for (const Vec3 &t : mesh.texcoords)
            p = writeVec3Line(p, "vt ", 3, t);
    if (withNormals)
        for (const Vec3 &n : mesh.normals)
            p = writeVec3Line(p, "vn ", 3, n);

    const std::size_t vb = base.position, tb = base.texcoord, nb = base.normal;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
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
    }
    if (withSegments) {
        for (const auto &s : mesh.segments) {
            *p++ = 'l';
            *p++ = ' ';
            p = writeUInt(p, vb + s[0]);
            *p++ = ' ';
            p = writeUInt(p, vb + s[1]);
            *p++ = '\n';
        }
    }
    out.resize(start + static_cast<std::size_t>(p - begin));

    base.position += np;
    if (withTexcoords)
        base.texcoord += np;
    if (withNormals)
        base.normal += mesh.normals.size();
    return true;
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

} // namespace fourveo
