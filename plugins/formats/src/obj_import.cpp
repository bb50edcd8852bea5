#include "obj_import.h"

#include "messages.h"
#include "obj_scan.h"

#include <fourveo/mesh/polygon_triangulation.h>

#include <tiny_obj_loader.h>

#include <cmath>
#include <map>
#include <regex>

namespace fourveo::formats {

namespace {

struct Corner {
    int v = -1;
    int vt = -1;
    int vn = -1;
};

// tinyobjloader writes "… line 12.)" or "line: 12" into its messages.
std::string tinyobjMessage(const std::string &message, const std::string &sourceName) {
    std::string text = message;
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '.'))
        text.pop_back();
    if (const std::size_t newline = text.find('\n'); newline != std::string::npos)
        text = text.substr(0, newline); // the first problem is enough
    static const std::regex linePattern(R"(line:? ([0-9]+))");
    std::smatch match;
    if (std::regex_search(text, match, linePattern))
        return sourceName + ":" + match[1].str() + ": " + text;
    return sourceName + ": " + (text.empty() ? std::string("tinyobjloader failed") : text);
}

class Converter {
public:
    Converter(const ObjScan &scan, const std::string &sourceName)
        : m_scan(scan)
        , m_sourceName(sourceName) {}

    bool run(const std::vector<tinyobj::shape_t> &shapes, TriMesh3 &out, std::string *error);

private:
    // "<file>:<line>: " for the n-th face (or `l` statement), from the first pass.
    std::string where(const std::vector<std::size_t> &lines, std::size_t n,
                      const char *what) const {
        if (n < lines.size())
            return m_sourceName + ":" + std::to_string(lines[n]) + ": ";
        return m_sourceName + ": " + what + " " + std::to_string(n + 1) + ": ";
    }
    bool checkCorner(const Corner &c, const std::string &at, std::string *error) const;
    bool collect(const std::vector<tinyobj::shape_t> &shapes, std::string *error);
    Index positionOf(const Corner &c, TriMesh3 &mesh);

    const ObjScan &m_scan;
    const std::string &m_sourceName;

    std::vector<std::vector<Corner>> m_faces;
    std::vector<int> m_faceShape;
    std::vector<std::vector<Corner>> m_polylines;
    bool m_withTexcoords = true;
    bool m_withNormals = true;
    std::vector<int> m_texcoordOfPosition;         // the vt each position carries, −1 none
    std::map<std::pair<int, int>, Index> m_splits; // (v, vt) -> duplicated position
};

bool Converter::checkCorner(const Corner &c, const std::string &at, std::string *error) const {
    // `outOfRange` says "<kind> index %1 is out of range (the file has %2)".
    auto check = [&](int index, std::size_t count, const char *outOfRange) {
        if (index >= 0 && static_cast<std::size_t>(index) < count)
            return true;
        if (error)
            *error = at + message(outOfRange, {std::to_string(index + 1), std::to_string(count)});
        return false;
    };
    // tinyobjloader resolved negative (relative) indices; the counts are those of the first pass.
    return check(c.v, m_scan.positions.size(),
                 QT_TRANSLATE_NOOP("fourveo::formats",
                                   "vertex index %1 is out of range (the file has %2)")) &&
           (c.vt < 0 || check(c.vt, m_scan.texcoords.size(),
                              QT_TRANSLATE_NOOP("fourveo::formats",
                                                "texture coordinate index %1 is out of range "
                                                "(the file has %2)"))) &&
           (c.vn < 0 || check(c.vn, m_scan.normals.size(),
                              QT_TRANSLATE_NOOP("fourveo::formats",
                                                "normal index %1 is out of range (the file has "
                                                "%2)")));
}

bool Converter::collect(const std::vector<tinyobj::shape_t> &shapes, std::string *error) {
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        const tinyobj::mesh_t &mesh = shapes[s].mesh;
        std::size_t offset = 0;
        for (unsigned char count : mesh.num_face_vertices) {
            const std::string at = where(m_scan.faceLines, m_faces.size(), "face");
            std::vector<Corner> face;
            for (std::size_t k = 0; k < count; ++k) {
                const tinyobj::index_t &i = mesh.indices.at(offset + k);
                const Corner c{i.vertex_index, i.texcoord_index, i.normal_index};
                if (!checkCorner(c, at, error))
                    return false;
                m_withTexcoords = m_withTexcoords && c.vt >= 0;
                m_withNormals = m_withNormals && c.vn >= 0;
                face.push_back(c);
            }
            offset += count;
            m_faces.push_back(std::move(face));
            m_faceShape.push_back(static_cast<int>(s));
        }
        const tinyobj::lines_t &lines = shapes[s].lines;
        offset = 0;
        for (int count : lines.num_line_vertices) {
            const std::string at = where(m_scan.lineLines, m_polylines.size(), "line");
            std::vector<Corner> polyline;
            for (int k = 0; k < count; ++k) {
                const tinyobj::index_t &i = lines.indices.at(offset + k);
                const Corner c{i.vertex_index, -1, -1}; // a line's vt/vn mean nothing here
                if (!checkCorner(c, at, error))
                    return false;
                polyline.push_back(c);
            }
            offset += static_cast<std::size_t>(count);
            m_polylines.push_back(std::move(polyline));
        }
    }
    if (m_faces.empty())
        m_withTexcoords = m_withNormals = false;
    return true;
}

Index Converter::positionOf(const Corner &c, TriMesh3 &mesh) {
    if (!m_withTexcoords)
        return static_cast<Index>(c.v);
    int &carried = m_texcoordOfPosition[c.v];
    if (carried < 0 || carried == c.vt) {
        carried = c.vt;
        return static_cast<Index>(c.v);
    }
    auto [it, added] = m_splits.try_emplace({c.v, c.vt}, static_cast<Index>(mesh.positions.size()));
    if (added) {
        mesh.positions.push_back(mesh.positions[c.v]);
        m_texcoordOfPosition.push_back(c.vt);
    }
    return it->second;
}

bool Converter::run(const std::vector<tinyobj::shape_t> &shapes, TriMesh3 &out,
                    std::string *error) {
    if (!collect(shapes, error))
        return false;

    TriMesh3 mesh;
    mesh.positions = m_scan.positions;
    m_texcoordOfPosition.assign(mesh.positions.size(), -1);
    if (m_withNormals) {
        mesh.normals = m_scan.normals;
        // Keep normals that are unit to float precision (OBJ holds floats) bit for bit; scale
        // the others (TriMesh3 holds unit normals).
        for (Vec3 &normal : mesh.normals)
            if (normal.squaredNorm() > 0 && std::abs(normal.squaredNorm() - 1.0) > 1e-6)
                normal.normalize();
    }

    const bool grouped = !shapes.empty() && shapes.size() > 1;
    std::vector<Vec3> polygon;
    for (std::size_t f = 0; f < m_faces.size(); ++f) {
        const std::vector<Corner> &face = m_faces[f];
        polygon.clear();
        for (const Corner &c : face)
            polygon.push_back(mesh.positions[c.v]);
        for (const auto &tri : triangulatePolygon(polygon)) {
            std::array<Index, 3> triangle{};
            std::array<Index, 3> normals{};
            for (int k = 0; k < 3; ++k) {
                triangle[k] = positionOf(face[tri[k]], mesh);
                normals[k] = static_cast<Index>(face[tri[k]].vn);
            }
            mesh.triangles.push_back(triangle);
            if (m_withNormals)
                mesh.triangleNormals.push_back(normals);
            if (grouped)
                mesh.triangleGroup.push_back(m_faceShape[f]);
        }
    }
    for (const auto &polyline : m_polylines)
        for (std::size_t k = 0; k + 1 < polyline.size(); ++k)
            mesh.segments.push_back(
                {static_cast<Index>(polyline[k].v), static_cast<Index>(polyline[k + 1].v)});

    if (m_withTexcoords) {
        mesh.texcoords.reserve(mesh.positions.size());
        for (int vt : m_texcoordOfPosition) // −1: a vertex no face uses
            mesh.texcoords.push_back(vt < 0 ? Vec3::Zero() : m_scan.texcoords[vt]);
    }
    out = std::move(mesh);
    return true;
}

} // namespace

bool parseObj(std::string_view text, const std::string &sourceName, TriMesh3 &out,
              std::string *error) {
    ObjScan scan;
    if (!scanObj(text, sourceName, scan, error))
        return false;

    tinyobj::ObjReaderConfig config;
    config.triangulate = false; // we triangulate ourselves, keeping each face's line for errors
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(scan.text, std::string(), config)) {
        if (error)
            *error = tinyobjMessage(reader.Error(), sourceName);
        return false;
    }
    // Both passes must have seen the same statements, or the indices would not match.
    const tinyobj::attrib_t &attrib = reader.GetAttrib();
    if (attrib.vertices.size() != 3 * scan.positions.size() ||
        attrib.normals.size() != 3 * scan.normals.size() ||
        attrib.texcoords.size() != 2 * scan.texcoords.size()) {
        if (error)
            *error = sourceName + ": tinyobjloader read a different number of v, vn or vt";
        return false;
    }
    // Warnings are about materials (no .mtl is read) and indices, which Converter checks itself.
    Converter converter(scan, sourceName);
    return converter.run(reader.GetShapes(), out, error);
}

} // namespace fourveo::formats
