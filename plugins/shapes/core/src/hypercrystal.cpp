// The paper's hypercrystal: a regular dodecahedron extruded along w (a dodecahedral prism).
#include "arguments.h"
#include "convex_polytope.h"

#include <fourveo/shapes/shapes.h>

#include <algorithm>
#include <cmath>

namespace fourveo::shapes {

namespace {

struct Dodecahedron {
    std::vector<Vec3> vertices;
    std::vector<std::vector<Index>> faces; ///< pentagons as vertex loops
};

// The regular dodecahedron with edge `edge`, centred on the origin.
Dodecahedron dodecahedron(double edge) {
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    const double ip = 1.0 / phi;
    // The standard coordinates have edge 2/φ: the cube (±1, ±1, ±1) and the cyclic permutations
    // of (0, ±1/φ, ±φ).
    Dodecahedron d;
    for (double x : {-1.0, 1.0}) {
        for (double y : {-1.0, 1.0}) {
            for (double z : {-1.0, 1.0})
                d.vertices.emplace_back(x, y, z);
        }
    }
    for (double a : {-ip, ip}) {
        for (double b : {-phi, phi}) {
            d.vertices.emplace_back(0.0, a, b);
            d.vertices.emplace_back(a, b, 0.0);
            d.vertices.emplace_back(b, 0.0, a);
        }
    }
    const double scale = edge / (2.0 * ip);
    for (Vec3 &v : d.vertices)
        v *= scale;

    // Face centres point at the icosahedron's vertices, the cyclic permutations of (0, ±φ, ±1);
    // a face is the five vertices furthest along its centre direction.
    std::vector<Vec3> directions;
    for (double a : {-phi, phi}) {
        for (double b : {-1.0, 1.0}) {
            directions.emplace_back(0.0, a, b);
            directions.emplace_back(a, b, 0.0);
            directions.emplace_back(b, 0.0, a);
        }
    }
    for (const Vec3 &n : directions) {
        double best = 0.0;
        for (const Vec3 &v : d.vertices)
            best = std::max(best, v.dot(n));
        std::vector<Index> face;
        for (Index v = 0; v < d.vertices.size(); ++v) {
            if (d.vertices[v].dot(n) > best * (1.0 - 1e-9))
                face.push_back(v);
        }
        d.faces.push_back(face);
    }
    return d;
}

} // namespace

TetMesh4 makeHypercrystal(double edge, double height) {
    detail::requirePositive("makeHypercrystal", "edge", edge);
    detail::requirePositive("makeHypercrystal", "height", height);
    const Dodecahedron d = dodecahedron(edge);
    const auto n = static_cast<Index>(d.vertices.size());

    // Vertex v of the dodecahedron gives v (bottom, w = −h/2) and v + n (top, w = +h/2).
    Polytope4 polytope;
    for (double w : {-0.5 * height, 0.5 * height}) {
        for (const Vec3 &v : d.vertices)
            polytope.vertices.emplace_back(v.x(), v.y(), v.z(), w);
    }
    std::vector<std::vector<Index>> bottom, top;
    for (const std::vector<Index> &face : d.faces) {
        bottom.push_back(detail::orderedLoop(polytope.vertices, face));
        std::vector<Index> lifted = bottom.back();
        for (Index &v : lifted)
            v += n;
        top.push_back(lifted);
    }
    detail::addCell(polytope, bottom);
    detail::addCell(polytope, top);
    // One pentagonal prism per pentagon: its two copies and a square per pentagon edge.
    for (std::size_t f = 0; f < bottom.size(); ++f) {
        std::vector<std::vector<Index>> prism{bottom[f], top[f]};
        const std::vector<Index> &loop = bottom[f];
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const Index a = loop[i], b = loop[(i + 1) % loop.size()];
            prism.push_back({a, b, b + n, a + n});
        }
        detail::addCell(polytope, prism);
    }
    return detail::tetrahedralise(polytope, "makeHypercrystal");
}

} // namespace fourveo::shapes
