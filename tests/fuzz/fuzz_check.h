#pragma once
// What every fuzz target checks besides "nothing crashes": a broken invariant is reported on
// stderr and ends the run with abort(), which libFuzzer records as a crash with its input.
#include <fourveo/mesh/tetmesh4.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace fourveo::fuzz {

[[noreturn]] inline void broken(std::string_view what, std::string_view detail = {}) {
    std::fprintf(stderr, "fuzz invariant broken: %.*s\n%.*s\n", int(what.size()), what.data(),
                 int(detail.size()), detail.data());
    std::abort();
}

inline void check(bool condition, std::string_view what, std::string_view detail = {}) {
    if (!condition)
        broken(what, detail);
}

/// A reader's message names the input and, where a line applies, the line: "name:12: what" or
/// "name: what", with some text after the prefix.
inline void checkMessage(const std::string &message, const std::string &name) {
    check(message.compare(0, name.size() + 1, name + ":") == 0,
          "message does not start with name:", message);
    std::size_t i = name.size() + 1;
    if (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i]))) {
        check(message[i] != '0', "line number 0 or with a leading zero", message);
        while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i])))
            ++i;
        check(i < message.size() && message[i] == ':', "no ':' after the line number", message);
        ++i;
    }
    check(i + 1 < message.size() && message[i] == ' ' && message[i + 1] != ' ',
          "no ' what' after the location", message);
}

/// Every index of a mesh a reader accepted points into its arrays, and every optional array is
/// empty or as long as the one it belongs to.
inline void checkTetMesh(const TetMesh4 &m) {
    const std::size_t nv = m.positions.size(), nt = m.tets.size();
    for (const Tet &t : m.tets)
        for (const Index i : t)
            check(i < nv, "tetrahedron index out of range");
    check(m.normals.empty() || m.normals.size() == nv, "normals not one per vertex");
    check(m.texcoords.empty() || m.texcoords.size() == nv, "texcoords not one per vertex");
    check(m.colors.empty() || m.colors.size() == nv, "colours not one per vertex");
    check(m.tetColors.empty() || m.tetColors.size() == nt, "tet colours not one per tetrahedron");
    check(m.tetMaterial.empty() || m.tetMaterial.size() == nt, "materials not one per tetrahedron");
    for (const std::int32_t material : m.tetMaterial)
        check(material >= -1 && material < std::int32_t(m.materials.size()),
              "material index out of range");
    if (!m.cellOffsets.empty()) {
        check(m.cellOffsets.front() == 0 && m.cellOffsets.back() == m.cellTets.size(),
              "cell offsets do not span the cell list");
        for (std::size_t c = 1; c < m.cellOffsets.size(); ++c)
            check(m.cellOffsets[c - 1] <= m.cellOffsets[c], "cell offsets fall");
    }
    for (const Index t : m.cellTets)
        check(t < nt, "cell names a tetrahedron out of range");
    if (!m.polylineOffsets.empty()) {
        check(m.polylineOffsets.front() == 0 &&
                  m.polylineOffsets.back() == m.polylineVertices.size(),
              "polyline offsets do not span the vertex list");
        for (std::size_t p = 1; p < m.polylineOffsets.size(); ++p)
            check(m.polylineOffsets[p - 1] <= m.polylineOffsets[p], "polyline offsets fall");
    }
    for (const Index v : m.polylineVertices)
        check(v < nv, "polyline vertex out of range");
}

/// The same for a triangle mesh.
inline void checkTriMesh(const TriMesh3 &m) {
    const std::size_t nv = m.positions.size();
    for (const auto &t : m.triangles)
        for (const Index i : t)
            check(i < nv, "triangle index out of range");
    for (const auto &s : m.segments)
        for (const Index i : s)
            check(i < nv, "segment index out of range");
    check(m.triangleNormals.empty() || m.triangleNormals.size() == m.triangles.size(),
          "normal indices not one triple per triangle");
    for (const auto &t : m.triangleNormals)
        for (const Index i : t)
            check(i < m.normals.size(), "normal index out of range");
    check(m.texcoords.empty() || m.texcoords.size() == nv, "texcoords not one per position");
    check(m.triangleGroup.empty() || m.triangleGroup.size() == m.triangles.size(),
          "groups not one per triangle");
}

} // namespace fourveo::fuzz
