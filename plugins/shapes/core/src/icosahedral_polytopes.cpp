// The 600-cell and the 120-cell. Both come from the combinatorics of a 600-cell found with
// neighbour lists: edges are the vertex pairs at the edge length (120·119/2 distance tests), a
// triangle is an edge plus a common neighbour, a tetrahedron a triangle plus a common neighbour
// (each vertex has 12 neighbours, so this is linear in the triangles). The 120-cell is its dual:
// a vertex per tetrahedron, a pentagon per edge (the ring of 5 tetrahedra around it) and a
// dodecahedron per vertex (its 12 edges).
#include "arguments.h"
#include "convex_polytope.h"

#include <fourveo/shapes/polytopes.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace fourveo::shapes {

namespace {

constexpr Index kVertices = 120;

struct SixHundredCell {
    std::vector<Vec4> vertices;                  ///< circumradius 1
    std::vector<std::array<Index, 3>> triangles; ///< ascending vertex indices
    std::vector<std::array<Index, 4>> tets;      ///< ascending vertex indices
    std::vector<std::array<Index, 4>> tetFaces;  ///< indices into triangles
    /// Edge id of each adjacent vertex pair (kNoEdge otherwise), kVertices × kVertices.
    std::vector<Index> edgeId;
    std::vector<std::array<Index, 2>> edges;
};

constexpr Index kNoEdge = ~Index(0);

bool isEvenPermutation(const std::array<int, 4> &p) {
    int inversions = 0;
    for (int i = 0; i < 4; ++i) {
        for (int j = i + 1; j < 4; ++j)
            inversions += p[i] > p[j];
    }
    return inversions % 2 == 0;
}

// The 600-cell of circumradius 1 in the standard orientation, or (mirrored) with the odd instead
// of the even permutations of (±φ, ±1, ±1/φ, 0)/2 — the mirror image under swapping two axes.
// The mirrored one's dual is the 120-cell in its standard coordinates.
SixHundredCell sixHundredCell(bool mirrored) {
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    SixHundredCell c;
    c.vertices.reserve(kVertices);
    for (int axis = 0; axis < 4; ++axis) {
        c.vertices.push_back(Vec4::Unit(axis));
        c.vertices.push_back(-Vec4::Unit(axis));
    }
    for (int signs = 0; signs < 16; ++signs) {
        Vec4 v;
        for (int axis = 0; axis < 4; ++axis)
            v[axis] = ((signs >> axis) & 1) ? -0.5 : 0.5;
        c.vertices.push_back(v);
    }
    const std::array<double, 3> magnitudes{phi / 2.0, 0.5, 0.5 / phi};
    std::array<int, 4> perm{0, 1, 2, 3};
    do {
        if (isEvenPermutation(perm) == mirrored)
            continue;
        // Value k of (φ, 1, 1/φ, 0)/2 goes to axis perm[k]; the zero takes no sign.
        for (int signs = 0; signs < 8; ++signs) {
            Vec4 v = Vec4::Zero();
            for (int k = 0; k < 3; ++k)
                v[perm[k]] = ((signs >> k) & 1) ? -magnitudes[k] : magnitudes[k];
            c.vertices.push_back(v);
        }
    } while (std::next_permutation(perm.begin(), perm.end()));

    // Neighbours: the edge length is 1/φ; the next distance between vertices is 1, so a loose
    // tolerance on the squared distance is exact.
    const double edge2 = 1.0 / (phi * phi);
    std::array<std::vector<Index>, kVertices> neighbours;
    c.edgeId.assign(std::size_t(kVertices) * kVertices, kNoEdge);
    for (Index a = 0; a < kVertices; ++a) {
        for (Index b = a + 1; b < kVertices; ++b) {
            if (std::abs((c.vertices[a] - c.vertices[b]).squaredNorm() - edge2) < 1e-6) {
                neighbours[a].push_back(b);
                neighbours[b].push_back(a);
                const auto id = static_cast<Index>(c.edges.size());
                c.edgeId[a * kVertices + b] = c.edgeId[b * kVertices + a] = id;
                c.edges.push_back({a, b});
            }
        }
    }
    auto adjacent = [&c](Index a, Index b) { return c.edgeId[a * kVertices + b] != kNoEdge; };

    // Triangles a < b < x and tetrahedra a < b < x < d, each found once from its lowest edge.
    std::unordered_map<std::uint32_t, Index> triangleId;
    triangleId.reserve(2048);
    auto key = [](Index a, Index b, Index x) { return (a * kVertices + b) * kVertices + x; };
    for (const auto &[a, b] : c.edges) {
        for (Index x : neighbours[b]) {
            if (x > b && adjacent(a, x)) {
                triangleId.emplace(key(a, b, x), static_cast<Index>(c.triangles.size()));
                c.triangles.push_back({a, b, x});
            }
        }
    }
    for (const auto &[a, b, x] : c.triangles) {
        for (Index d : neighbours[x]) {
            if (d > x && adjacent(a, d) && adjacent(b, d)) {
                c.tets.push_back({a, b, x, d});
                c.tetFaces.push_back({triangleId.at(key(a, b, x)), triangleId.at(key(a, b, d)),
                                      triangleId.at(key(a, x, d)), triangleId.at(key(b, x, d))});
            }
        }
    }
    return c;
}

} // namespace

TetMesh4 make600Cell(double circumradius) {
    detail::requirePositive("make600Cell", "circumradius", circumradius);
    const SixHundredCell c = sixHundredCell(false);
    Polytope4 polytope;
    polytope.vertices.reserve(c.vertices.size());
    for (const Vec4 &v : c.vertices)
        polytope.vertices.push_back(circumradius * v);
    polytope.faces.reserve(c.triangles.size());
    for (const std::array<Index, 3> &t : c.triangles)
        polytope.faces.push_back({t[0], t[1], t[2]});
    polytope.cells.reserve(c.tetFaces.size());
    for (const std::array<Index, 4> &f : c.tetFaces)
        polytope.cells.push_back({f[0], f[1], f[2], f[3]});
    return detail::tetrahedralise(polytope, "make600Cell");
}

TetMesh4 make120Cell(double circumradius) {
    detail::requirePositive("make120Cell", "circumradius", circumradius);
    const SixHundredCell c = sixHundredCell(true);
    Polytope4 polytope;
    // Vertex t is the direction of tetrahedron t's centroid, at the circumradius.
    polytope.vertices.reserve(c.tets.size());
    for (const std::array<Index, 4> &t : c.tets) {
        const Vec4 centroid =
            c.vertices[t[0]] + c.vertices[t[1]] + c.vertices[t[2]] + c.vertices[t[3]];
        polytope.vertices.push_back(circumradius * centroid.normalized());
    }
    // Pentagon e: the 5 tetrahedra around the 600-cell's edge e, ordered around their centre.
    std::vector<std::vector<Index>> ring(c.edges.size());
    for (Index t = 0; t < c.tets.size(); ++t) {
        const std::array<Index, 4> &v = c.tets[t];
        for (int i = 0; i < 4; ++i) {
            for (int j = i + 1; j < 4; ++j)
                ring[c.edgeId[v[i] * kVertices + v[j]]].push_back(t);
        }
    }
    polytope.faces.reserve(ring.size());
    for (std::vector<Index> &r : ring)
        polytope.faces.push_back(detail::orderedLoop(polytope.vertices, std::move(r)));
    // Dodecahedron v: the pentagons of the 12 edges at the 600-cell's vertex v.
    polytope.cells.resize(kVertices);
    for (Index e = 0; e < c.edges.size(); ++e) {
        polytope.cells[c.edges[e][0]].push_back(e);
        polytope.cells[c.edges[e][1]].push_back(e);
    }
    return detail::tetrahedralise(polytope, "make120Cell");
}

} // namespace fourveo::shapes
