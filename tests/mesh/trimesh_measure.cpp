#include "trimesh_measure.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

namespace fourveo::test {

std::string TriMeshMeasure::summary() const {
    std::ostringstream s;
    s << "triangles " << triangles << ", invalid " << invalidIndices << ", repeated "
      << repeatedIndexTriangles << ", zero-area " << zeroAreaTriangles << ", boundary edges "
      << boundaryEdges << ", non-manifold " << nonManifoldEdges << ", misoriented "
      << misorientedEdges << ", unused vertices " << unusedVertices << ", volume " << volume
      << ", area " << area;
    return s.str();
}

TriMeshMeasure measureTriMesh(const TriMesh3 &mesh) {
    TriMeshMeasure r;
    r.triangles = mesh.triangles.size();
    const std::size_t nv = mesh.positions.size();
    // Directed edges as (low, high, direction) with direction 0 for low → high.
    std::vector<std::array<Index, 3>> edges;
    edges.reserve(3 * mesh.triangles.size());
    std::vector<std::uint8_t> used(nv, 0);
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto &t : mesh.triangles) {
        if (t[0] >= nv || t[1] >= nv || t[2] >= nv) {
            ++r.invalidIndices;
            continue;
        }
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            ++r.repeatedIndexTriangles;
        const Vec3 &p0 = mesh.positions[t[0]], &p1 = mesh.positions[t[1]],
                   &p2 = mesh.positions[t[2]];
        r.volume += p0.dot(p1.cross(p2)) / 6.0;
        const Vec3 n = (p1 - p0).cross(p2 - p0);
        r.area += 0.5 * n.norm();
        r.zeroAreaTriangles += n.isZero(0.0);
        for (int i = 0; i < 3; ++i) {
            const Index a = t[i], b = t[(i + 1) % 3];
            used[a] = 1;
            lo = lo.cwiseMin(mesh.positions[a]);
            hi = hi.cwiseMax(mesh.positions[a]);
            edges.push_back({std::min(a, b), std::max(a, b), a < b ? 0u : 1u});
        }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1])
            ++j;
        const std::size_t n = j - i;
        if (n == 1)
            ++r.boundaryEdges;
        else if (n > 2)
            ++r.nonManifoldEdges;
        else if (edges[i][2] == edges[i + 1][2])
            ++r.misorientedEdges;
        i = j;
    }
    r.unusedVertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
    if (r.triangles > r.invalidIndices) {
        r.boundsMin = lo;
        r.boundsMax = hi;
    }
    r.watertight = r.invalidIndices == 0 && r.repeatedIndexTriangles == 0 && r.boundaryEdges == 0 &&
                   r.nonManifoldEdges == 0 && r.misorientedEdges == 0 && r.triangles > 0;
    return r;
}

} // namespace fourveo::test
