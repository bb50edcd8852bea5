// The flat-celled polytopes of issue 6: duoprisms, the 120-cell, the 600-cell and a grid of
// hypercubes.
#include "generator.h"

#include <fourveo/shapes/polytopes.h>
#include <fourveo/shapes/shapes.h>

namespace fourveo::shapes {

namespace {

// Counts per axis of the hypercube grid in the UI; makeHypercubeGrid still refuses a product
// above kMaxHypercubeGridCount (64⁴ would be), with a message naming the product.
constexpr int kMaxGridCountPerAxis = 64;

} // namespace

void addPolytopeGenerators(GeneratorList &out) {
    addGenerator(
        out, "duoprism", "Duoprism",
        "Product of a regular p-gon (xy) and a regular q-gon (zw): p q-gonal prisms and q "
        "p-gonal prisms as cells",
        {count("p", "Sides p", "Number of sides of the polygon in the xy plane", 3, 3,
               kMaxDuoprismSides),
         count("q", "Sides q", "Number of sides of the polygon in the zw plane", 4, 3,
               kMaxDuoprismSides),
         length("radius_p", "Radius p", "Circumradius of the p-gon (centre to vertex)", 1.0),
         length("radius_q", "Radius q", "Circumradius of the q-gon (centre to vertex)", 1.0)},
        [](const sdk::ResolvedParameters &p) {
            return makeDuoprism(p.integer("p"), p.integer("q"), p.number("radius_p"),
                                p.number("radius_q"));
        });

    addGenerator(
        out, "120-cell", "120-cell (hecatonicosachoron)",
        "Regular 120-cell, standard coordinates: 120 dodecahedral cells, 1200 edges",
        {length("circumradius", "Circumradius",
                "Distance from the centre to each vertex (edge = circumradius / (phi^2 sqrt 2))",
                1.0)},
        [](const sdk::ResolvedParameters &p) { return make120Cell(p.number("circumradius")); });

    addGenerator(
        out, "600-cell", "600-cell (hexacosichoron)",
        "Regular 600-cell, standard coordinates: 600 tetrahedral cells, 720 edges",
        {length("circumradius", "Circumradius",
                "Distance from the centre to each vertex (edge = circumradius / phi)", 1.0)},
        [](const sdk::ResolvedParameters &p) { return make600Cell(p.number("circumradius")); });

    // Separate tesseracts rather than one subdivided box: a connected grid's boundary would only
    // be the outside of the box, so its slices would show no cubes at all.
    auto axisCount = [](const char *id, const char *axis) {
        return count(id, std::string("Count ") + axis,
                     std::string("Number of hypercubes along ") + axis, 2, 1, kMaxGridCountPerAxis);
    };
    addGenerator(
        out, "hypercube-grid", "Hypercube grid",
        "nx*ny*nz*nw separate tesseracts on a grid centred on the origin",
        {axisCount("nx", "x"), axisCount("ny", "y"), axisCount("nz", "z"), axisCount("nw", "w"),
         length("size", "Size", "Edge length of each hypercube", 1.0),
         length("spacing", "Spacing",
                "Distance between neighbouring hypercube centres (at least the size)", 2.0)},
        [](const sdk::ResolvedParameters &p) {
            return makeHypercubeGrid(p.integer("nx"), p.integer("ny"), p.integer("nz"),
                                     p.integer("nw"), p.number("size"), p.number("spacing"));
        });
}

} // namespace fourveo::shapes
