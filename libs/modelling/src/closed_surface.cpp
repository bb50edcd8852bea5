// Checking that a triangle mesh bounds a solid: weld, drop collapsed triangles, then every edge
// must be shared by exactly two triangles running along it in opposite directions.
#include "text.h"

#include <fourveo/modelling/operators.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>

namespace fourveo::modelling {

using detail::fail;
using detail::number;
using detail::point;

namespace {

struct DirectedEdge {
    Index lo, hi; // the undirected edge
    bool forward; // runs lo -> hi in its triangle
    bool operator<(const DirectedEdge &o) const {
        return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : forward < o.forward;
    }
};

std::string plural(std::size_t n, const char *one, const char *many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

} // namespace

bool closedSurface(const TriMesh3 &surface, ClosedSurface &out, std::string *error) {
    const std::size_t n = surface.positions.size();
    for (std::size_t t = 0; t < surface.triangles.size(); ++t)
        for (Index v : surface.triangles[t])
            if (v >= n)
                return fail(error, "triangle " + std::to_string(t + 1) + " refers to position " +
                                       std::to_string(std::size_t(v) + 1) +
                                       ", but there are only " + std::to_string(n) + " positions");
    if (surface.triangles.empty())
        return fail(error, "the mesh has no triangles, so it encloses no solid");

    // Weld exact duplicates (OBJ importers split positions at UV and normal seams), keeping only
    // the positions a triangle uses, numbered by first use.
    std::map<std::array<double, 3>, Index> byPosition;
    std::vector<Index> remap(n, Index(-1));
    ClosedSurface result;
    for (const auto &tri : surface.triangles)
        for (Index v : tri) {
            if (remap[v] != Index(-1))
                continue;
            const Vec3 &p = surface.positions[v];
            if (!p.allFinite())
                return fail(error, "position " + std::to_string(std::size_t(v) + 1) +
                                       " is not a finite number");
            auto [it, inserted] = byPosition.emplace(std::array<double, 3>{p.x(), p.y(), p.z()},
                                                     Index(result.positions.size()));
            if (inserted)
                result.positions.push_back(p);
            remap[v] = it->second;
        }
    for (const auto &tri : surface.triangles) {
        const std::array<Index, 3> t{remap[tri[0]], remap[tri[1]], remap[tri[2]]};
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
            continue; // collapsed by the weld: it covers nothing
        result.triangles.push_back(t);
    }
    if (result.triangles.empty())
        return fail(error,
                    "every triangle of the mesh has repeated corners, so it encloses no solid");

    std::vector<DirectedEdge> edges;
    edges.reserve(result.triangles.size() * 3);
    for (const auto &t : result.triangles)
        for (int i = 0; i < 3; ++i) {
            const Index a = t[i], b = t[(i + 1) % 3];
            edges.push_back({std::min(a, b), std::max(a, b), a < b});
        }
    std::sort(edges.begin(), edges.end());
    std::size_t open = 0, nonManifold = 0, misoriented = 0;
    const DirectedEdge *firstOpen = nullptr, *firstNonManifold = nullptr,
                       *firstMisoriented = nullptr;
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi)
            ++j;
        const std::size_t count = j - i;
        if (count == 1) {
            if (!open++)
                firstOpen = &edges[i];
        } else if (count > 2) {
            if (!nonManifold++)
                firstNonManifold = &edges[i];
        } else if (edges[i].forward == edges[i + 1].forward) {
            if (!misoriented++)
                firstMisoriented = &edges[i];
        }
        i = j;
    }
    auto where = [&](const DirectedEdge *e) {
        return "first from " + point(result.positions[e->lo]) + " to " +
               point(result.positions[e->hi]);
    };
    if (open)
        return fail(error,
                    "the mesh is not closed: " +
                        plural(open, "edge has only one triangle", "edges have only one triangle") +
                        ", " + where(firstOpen) + "; a solid needs a closed surface");
    if (nonManifold)
        return fail(error, "the mesh is not a manifold: " +
                               plural(nonManifold, "edge is shared by more than two triangles",
                                      "edges are shared by more than two triangles") +
                               ", " + where(firstNonManifold));
    if (misoriented)
        return fail(error, "the mesh is not consistently oriented: " +
                               plural(misoriented, "edge has", "edges have") +
                               " both its triangles running the same way along it, " +
                               where(firstMisoriented) + "; flip the triangles on one side");

    // The tolerances below are relative to what each number is made of, never to the size of
    // the whole mesh: pieces far apart (two boxes 10^8 apart) make a large bounding box, yet
    // each triangle and the volume are as exact as their own numbers allow.
    Vec3 lo = result.positions[0], hi = lo;
    for (const Vec3 &p : result.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    double volume = 0.0, volumeMagnitude = 0.0;
    Vec3 moment = Vec3::Zero();
    const Vec3 origin = 0.5 * (lo + hi); // tetrahedra from a nearby point lose less precision
    for (std::size_t t = 0; t < result.triangles.size(); ++t) {
        const Vec3 &pa = result.positions[result.triangles[t][0]];
        const Vec3 &pb = result.positions[result.triangles[t][1]];
        const Vec3 &pc = result.positions[result.triangles[t][2]];
        const Vec3 area = (pb - pa).cross(pc - pa);
        // A triangle whose corners lie on a line has a cross product of rounding only: at most
        // a few ulps of its corners' coordinates times its longest edge. Anything well above
        // that, and above 1e-14 of the longest edge squared (a needle), has an area.
        const double longest = std::sqrt(
            std::max({(pb - pa).squaredNorm(), (pc - pa).squaredNorm(), (pc - pb).squaredNorm()}));
        const double coordinates = std::max(
            {pa.cwiseAbs().maxCoeff(), pb.cwiseAbs().maxCoeff(), pc.cwiseAbs().maxCoeff()});
        if (!(area.norm() > 1e-14 * longest * (longest + coordinates)))
            return fail(error, "triangle " + std::to_string(t + 1) + " at " + point(pa) +
                                   " has no area (its corners lie on a line)");
        const Vec3 a = pa - origin, b = pb - origin, c = pc - origin;
        const double v = a.dot(b.cross(c)) / 6.0;
        volume += v;
        volumeMagnitude += std::abs(v);
        moment += v * (a + b + c) / 4.0;
    }
    // The volume is a sum of signed tetrahedra from `origin`; its rounding is a small multiple
    // of machine epsilon times the sum of their sizes, whatever the mesh's extent.
    if (!(std::abs(volume) > 1e-12 * volumeMagnitude))
        return fail(error, "the mesh encloses no volume (" + number(volume) + ")");
    if (volume < 0.0) { // wound clockwise seen from outside: turn it outward
        for (auto &t : result.triangles)
            std::swap(t[1], t[2]);
        volume = -volume;
        moment = -moment;
    }
    result.volume = volume;
    result.centroid = origin + moment / volume;
    out = std::move(result);
    return true;
}

} // namespace fourveo::modelling
