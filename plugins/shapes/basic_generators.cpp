// The paper's shapes (hypercube, hypersphere, hypercrystal) and the regular polytopes with
// simplicial or octahedral cells.
#include "generator.h"

#include <fourveo/shapes/shapes.h>

namespace fourveo::shapes {

void addBasicGenerators(GeneratorList &out) {
    addGenerator(out, "hypercube", QT_TRANSLATE_NOOP("fourveo::shapes", "Hypercube"),
                 QT_TRANSLATE_NOOP("fourveo::shapes",
                                   "Tesseract [-size/2, size/2]^4: 8 cubic cells, 32 edges"),
                 {length("size", QT_TRANSLATE_NOOP("fourveo::shapes", "Size"),
                         QT_TRANSLATE_NOOP("fourveo::shapes", "Edge length"), 2.0)},
                 [](const sdk::ResolvedParameters &p) { return makeHypercube(p.number("size")); });

    const sdk::ParameterSpec segments = count(
        "segments", QT_TRANSLATE_NOOP("fourveo::shapes", "Segments"),
        QT_TRANSLATE_NOOP("fourveo::shapes",
                          "Subdivisions per edge of each cubic cell: 48*segments^3 tetrahedra"),
        8, 1, kMaxHypersphereSegments);
    addGenerator(
        out, "hypersphere", QT_TRANSLATE_NOOP("fourveo::shapes", "Hypersphere"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "Tessellated 3-sphere with all vertices on the given radius and radial vertex normals"),
        {length("radius", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Radius of the 3-sphere"), 1.0),
         segments},
        [](const sdk::ResolvedParameters &p) {
            return makeHypersphere(p.number("radius"), p.integer("segments"));
        });

    addGenerator(
        out, "hypercrystal", QT_TRANSLATE_NOOP("fourveo::shapes", "Hypercrystal"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "Prism over a regular dodecahedron, extruded along w (the paper's hypercrystal)"),
        {length("edge", QT_TRANSLATE_NOOP("fourveo::shapes", "Edge"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Edge length of the dodecahedron"), 1.0),
         length("height", QT_TRANSLATE_NOOP("fourveo::shapes", "Height"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Extent along w, centred on w = 0"), 1.0)},
        [](const sdk::ResolvedParameters &p) {
            return makeHypercrystal(p.number("edge"), p.number("height"));
        });

    addGenerator(
        out, "5-cell", QT_TRANSLATE_NOOP("fourveo::shapes", "5-cell (pentachoron)"),
        QT_TRANSLATE_NOOP("fourveo::shapes", "Regular 4-simplex: 5 tetrahedral cells"),
        {length("circumradius", QT_TRANSLATE_NOOP("fourveo::shapes", "Circumradius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Distance from the centre to each vertex"),
                1.0)},
        [](const sdk::ResolvedParameters &p) { return makePentachoron(p.number("circumradius")); });

    addGenerator(
        out, "16-cell", QT_TRANSLATE_NOOP("fourveo::shapes", "16-cell (hexadecachoron)"),
        QT_TRANSLATE_NOOP("fourveo::shapes",
                          "Regular 16-cell with vertices +-circumradius*e_i: 16 tetrahedral cells"),
        {length("circumradius", QT_TRANSLATE_NOOP("fourveo::shapes", "Circumradius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Distance from the centre to each vertex"),
                1.0)},
        [](const sdk::ResolvedParameters &p) {
            return makeHexadecachoron(p.number("circumradius"));
        });

    addGenerator(
        out, "24-cell", QT_TRANSLATE_NOOP("fourveo::shapes", "24-cell (icositetrachoron)"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "Regular 24-cell with vertices the permutations of (+-1, +-1, 0, 0)*scale: 24 "
            "octahedral cells"),
        {length("scale", QT_TRANSLATE_NOOP("fourveo::shapes", "Scale"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Scale of the (+-1, +-1, 0, 0) vertices"),
                1.0)},
        [](const sdk::ResolvedParameters &p) { return makeIcositetrachoron(p.number("scale")); });
}

} // namespace fourveo::shapes
