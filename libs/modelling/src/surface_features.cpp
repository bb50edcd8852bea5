#include "surface_features.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fourveo::modelling::detail {

namespace {

int findRoot(std::vector<int> &parent, int i) {
    while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
    return i;
}

} // namespace

SurfaceFeatures analyseSurface(const ClosedSurface &surface, double sharpDegrees) {
    SurfaceFeatures f;
    const auto &P = surface.positions;
    const auto &T = surface.triangles;
    f.faceNormals.reserve(T.size());
    for (const auto &t : T)
        f.faceNormals.push_back((P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]).normalized());

    // Each edge of a closed surface has exactly two triangles (closedSurface checked it).
    struct Use {
        Index lo, hi;
        int triangle;
    };
    std::vector<Use> uses;
    uses.reserve(T.size() * 3);
    for (std::size_t t = 0; t < T.size(); ++t)
        for (int i = 0; i < 3; ++i) {
            const Index a = T[t][i], b = T[t][(i + 1) % 3];
            uses.push_back({std::min(a, b), std::max(a, b), int(t)});
        }
    std::sort(uses.begin(), uses.end(),
              [](const Use &x, const Use &y) { return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi; });
    const double cosSharp = std::cos(sharpDegrees * kPi / 180.0);
    const double cosFlat = std::cos(1.0 * kPi / 180.0);
    std::vector<int> parent(T.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<int> sharpDegree(P.size(), 0);
    for (std::size_t i = 0; i + 1 < uses.size(); i += 2) {
        const Use &u = uses[i], &v = uses[i + 1];
        const double cosAngle = f.faceNormals[u.triangle].dot(f.faceNormals[v.triangle]);
        if (cosAngle < cosFlat)
            f.rimEdges.push_back({u.lo, u.hi});
        if (cosAngle < cosSharp) {
            f.sharpEdges.push_back({u.lo, u.hi});
            ++sharpDegree[u.lo];
            ++sharpDegree[u.hi];
        } else {
            parent[findRoot(parent, u.triangle)] = findRoot(parent, v.triangle);
        }
    }
    // Regions numbered by their first triangle, so the cells come in the input's order.
    std::vector<int> number(T.size(), -1);
    f.region.resize(T.size());
    for (std::size_t t = 0; t < T.size(); ++t) {
        const int root = findRoot(parent, int(t));
        if (number[root] < 0)
            number[root] = f.regionCount++;
        f.region[t] = number[root];
    }
    f.corner.resize(P.size());
    for (std::size_t v = 0; v < P.size(); ++v)
        f.corner[v] = sharpDegree[v] >= 3;
    return f;
}

} // namespace fourveo::modelling::detail
