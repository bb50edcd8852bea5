// The paper's shapes (hypercube, hypersphere, hypercrystal) and the regular polytopes with
// simplicial or octahedral cells.
#include "generator.h"

#include <fourveo/shapes/shapes.h>

namespace fourveo::shapes {

void addBasicGenerators(GeneratorList &out) {
    addGenerator(out, "hypercube", "Hypercube",
                 "Tesseract [-size/2, size/2]^4: 8 cubic cells, 32 edges",
                 {length("size", "Size", "Edge length", 2.0)},
                 [](const sdk::ResolvedParameters &p) { return makeHypercube(p.number("size")); });

    const sdk::ParameterSpec segments =
        count("segments", "Segments",
              "Subdivisions per edge of each cubic cell: 48*segments^3 tetrahedra", 8, 1,
              kMaxHypersphereSegments);
    addGenerator(
        out, "hypersphere", "Hypersphere",
        "Tessellated 3-sphere with all vertices on the given radius and radial vertex normals",
        {length("radius", "Radius", "Radius of the 3-sphere", 1.0), segments},
        [](const sdk::ResolvedParameters &p) {
            return makeHypersphere(p.number("radius"), p.integer("segments"));
        });

    addGenerator(out, "hypercrystal", "Hypercrystal",
                 "Prism over a regular dodecahedron, extruded along w (the paper's hypercrystal)",
                 {length("edge", "Edge", "Edge length of the dodecahedron", 1.0),
                  length("height", "Height", "Extent along w, centred on w = 0", 1.0)},
                 [](const sdk::ResolvedParameters &p) {
                     return makeHypercrystal(p.number("edge"), p.number("height"));
                 });

    addGenerator(
        out, "5-cell", "5-cell (pentachoron)", "Regular 4-simplex: 5 tetrahedral cells",
        {length("circumradius", "Circumradius", "Distance from the centre to each vertex", 1.0)},
        [](const sdk::ResolvedParameters &p) { return makePentachoron(p.number("circumradius")); });

    addGenerator(
        out, "16-cell", "16-cell (hexadecachoron)",
        "Regular 16-cell with vertices +-circumradius*e_i: 16 tetrahedral cells",
        {length("circumradius", "Circumradius", "Distance from the centre to each vertex", 1.0)},
        [](const sdk::ResolvedParameters &p) {
            return makeHexadecachoron(p.number("circumradius"));
        });

    addGenerator(
        out, "24-cell", "24-cell (icositetrachoron)",
        "Regular 24-cell with vertices the permutations of (+-1, +-1, 0, 0)*scale: 24 "
        "octahedral cells",
        {length("scale", "Scale", "Scale of the (+-1, +-1, 0, 0) vertices", 1.0)},
        [](const sdk::ResolvedParameters &p) { return makeIcositetrachoron(p.number("scale")); });
}

} // namespace fourveo::shapes
