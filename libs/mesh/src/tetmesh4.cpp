#include <fourveo/math/vector4.h>
#include <fourveo/mesh/tetmesh4.h>

namespace fourveo {

void TetMesh4::addCell(const std::vector<Index> &tetIndices) {
    if (cellOffsets.empty())
        cellOffsets.push_back(0);
    cellTets.insert(cellTets.end(), tetIndices.begin(), tetIndices.end());
    cellOffsets.push_back(static_cast<Index>(cellTets.size()));
}

void TetMesh4::addPolyline(const std::vector<Index> &vertexIndices) {
    if (polylineOffsets.empty())
        polylineOffsets.push_back(0);
    polylineVertices.insert(polylineVertices.end(), vertexIndices.begin(), vertexIndices.end());
    polylineOffsets.push_back(static_cast<Index>(polylineVertices.size()));
}

std::vector<std::int32_t> TetMesh4::cellOfTet() const {
    std::vector<std::int32_t> cellOf(tets.size(), -1);
    for (std::size_t c = 0; c + 1 < cellOffsets.size(); ++c) {
        for (Index i = cellOffsets[c]; i < cellOffsets[c + 1]; ++i) {
            if (cellTets[i] < cellOf.size())
                cellOf[cellTets[i]] = static_cast<std::int32_t>(c);
        }
    }
    return cellOf;
}

Vec4 TetMesh4::tetNormal(std::size_t t) const {
    const Tet &k = tets[t];
    const Vec4 &v0 = positions[k[0]];
    return cross4(positions[k[1]] - v0, positions[k[2]] - v0, positions[k[3]] - v0);
}

double TetMesh4::signedVolumeTerm(std::size_t t) const {
    const Tet &k = tets[t];
    const Vec4 &v0 = positions[k[0]];
    // det[e1, e2, e3, v0] = v0 · cross4(e1, e2, e3) by the defining property of cross4.
    return v0.dot(tetNormal(t)) / 24.0;
}

void TriMesh3::clear() {
    positions.clear();
    triangles.clear();
    normals.clear();
    triangleNormals.clear();
    texcoords.clear();
    segments.clear();
    triangleGroup.clear();
    w.clear();
    topologyKey = 0;
}

} // namespace fourveo
