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
        out, "duoprism", QT_TRANSLATE_NOOP("fourveo::shapes", "Duoprism"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "Product of a regular p-gon (xy) and a regular q-gon (zw): p q-gonal prisms and q "
            "p-gonal prisms as cells"),
        {count(
             "p", QT_TRANSLATE_NOOP("fourveo::shapes", "Sides p"),
             QT_TRANSLATE_NOOP("fourveo::shapes", "Number of sides of the polygon in the xy plane"),
             3, 3, kMaxDuoprismSides),
         count(
             "q", QT_TRANSLATE_NOOP("fourveo::shapes", "Sides q"),
             QT_TRANSLATE_NOOP("fourveo::shapes", "Number of sides of the polygon in the zw plane"),
             4, 3, kMaxDuoprismSides),
         length(
             "radius_p", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius p"),
             QT_TRANSLATE_NOOP("fourveo::shapes", "Circumradius of the p-gon (centre to vertex)"),
             1.0),
         length(
             "radius_q", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius q"),
             QT_TRANSLATE_NOOP("fourveo::shapes", "Circumradius of the q-gon (centre to vertex)"),
             1.0)},
        [](const sdk::ResolvedParameters &p) {
            return makeDuoprism(p.integer("p"), p.integer("q"), p.number("radius_p"),
                                p.number("radius_q"));
        });

    addGenerator(
        out, "120-cell", QT_TRANSLATE_NOOP("fourveo::shapes", "120-cell (hecatonicosachoron)"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "Regular 120-cell, standard coordinates: 120 dodecahedral cells, 1200 edges"),
        {length(
            "circumradius", QT_TRANSLATE_NOOP("fourveo::shapes", "Circumradius"),
            QT_TRANSLATE_NOOP(
                "fourveo::shapes",
                "Distance from the centre to each vertex (edge = circumradius / (phi^2 sqrt 2))"),
            1.0)},
        [](const sdk::ResolvedParameters &p) { return make120Cell(p.number("circumradius")); });

    addGenerator(
        out, "600-cell", QT_TRANSLATE_NOOP("fourveo::shapes", "600-cell (hexacosichoron)"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "Regular 600-cell, standard coordinates: 600 tetrahedral cells, 720 edges"),
        {length("circumradius", QT_TRANSLATE_NOOP("fourveo::shapes", "Circumradius"),
                QT_TRANSLATE_NOOP(
                    "fourveo::shapes",
                    "Distance from the centre to each vertex (edge = circumradius / phi)"),
                1.0)},
        [](const sdk::ResolvedParameters &p) { return make600Cell(p.number("circumradius")); });

    // Separate tesseracts rather than one subdivided box: a connected grid's boundary would only
    // be the outside of the box, so its slices would show no cubes at all.
    auto axisCount = [](const char *id, const char *label, const char *description) {
        return count(id, label, description, 2, 1, kMaxGridCountPerAxis);
    };
    addGenerator(
        out, "hypercube-grid", QT_TRANSLATE_NOOP("fourveo::shapes", "Hypercube grid"),
        QT_TRANSLATE_NOOP("fourveo::shapes",
                          "nx*ny*nz*nw separate tesseracts on a grid centred on the origin"),
        {axisCount("nx", QT_TRANSLATE_NOOP("fourveo::shapes", "Count x"),
                   QT_TRANSLATE_NOOP("fourveo::shapes", "Number of hypercubes along x")),
         axisCount("ny", QT_TRANSLATE_NOOP("fourveo::shapes", "Count y"),
                   QT_TRANSLATE_NOOP("fourveo::shapes", "Number of hypercubes along y")),
         axisCount("nz", QT_TRANSLATE_NOOP("fourveo::shapes", "Count z"),
                   QT_TRANSLATE_NOOP("fourveo::shapes", "Number of hypercubes along z")),
         axisCount("nw", QT_TRANSLATE_NOOP("fourveo::shapes", "Count w"),
                   QT_TRANSLATE_NOOP("fourveo::shapes", "Number of hypercubes along w")),
         length("size", QT_TRANSLATE_NOOP("fourveo::shapes", "Size"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Edge length of each hypercube"), 1.0),
         length("spacing", QT_TRANSLATE_NOOP("fourveo::shapes", "Spacing"),
                QT_TRANSLATE_NOOP(
                    "fourveo::shapes",
                    "Distance between neighbouring hypercube centres (at least the size)"),
                2.0)},
        [](const sdk::ResolvedParameters &p) {
            return makeHypercubeGrid(p.integer("nx"), p.integer("ny"), p.integer("nz"),
                                     p.integer("nw"), p.number("size"), p.number("spacing"));
        });
}

} // namespace fourveo::shapes
