// The curved solids of fourveo/shapes/curved.h: duocylinder, spherinder, cubinder, tiger,
// spheritorus and torisphere.
#include "generator.h"

#include <fourveo/shapes/curved.h>

namespace fourveo::shapes {

namespace {

sdk::ParameterSpec segments(std::string id, std::string label, std::string description,
                            int defaultValue) {
    return count(std::move(id), std::move(label), std::move(description), defaultValue,
                 kMinCurvedSegments, kMaxCurvedSegments);
}

} // namespace

void addCurvedGenerators(GeneratorList &out) {
    addGenerator(
        out, "duocylinder", QT_TRANSLATE_NOOP("fourveo::shapes", "Duocylinder"),
        QT_TRANSLATE_NOOP("fourveo::shapes",
                          "Disk in xy times disk in zw: two solid tori meeting in a flat torus"),
        {length("radius1", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius XY"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Radius of the disk in the xy plane"), 1.0),
         length("radius2", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius ZW"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Radius of the disk in the zw plane"), 1.0),
         segments("segments1", QT_TRANSLATE_NOOP("fourveo::shapes", "Segments XY"),
                  QT_TRANSLATE_NOOP("fourveo::shapes", "Edges around the xy circle"), 32),
         segments("segments2", QT_TRANSLATE_NOOP("fourveo::shapes", "Segments ZW"),
                  QT_TRANSLATE_NOOP("fourveo::shapes", "Edges around the zw circle"), 32)},
        [](const sdk::ResolvedParameters &p) {
            return makeDuocylinder(p.number("radius1"), p.number("radius2"), p.integer("segments1"),
                                   p.integer("segments2"));
        });

    addGenerator(
        out, "spherinder", QT_TRANSLATE_NOOP("fourveo::shapes", "Spherinder"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "Ball in xyz extruded along w: a sphere times a segment, capped by two balls"),
        {length("radius", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Radius of the ball"), 1.0),
         length("height", QT_TRANSLATE_NOOP("fourveo::shapes", "Height"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Extent along w, centred on w = 0"), 2.0),
         segments(
             "segments", QT_TRANSLATE_NOOP("fourveo::shapes", "Segments"),
             QT_TRANSLATE_NOOP("fourveo::shapes",
                               "Edges around the sphere's equator (half as many pole to pole)"),
             32)},
        [](const sdk::ResolvedParameters &p) {
            return makeSpherinder(p.number("radius"), p.number("height"), p.integer("segments"));
        });

    addGenerator(
        out, "cubinder", QT_TRANSLATE_NOOP("fourveo::shapes", "Cubinder"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "Disk in xy times square in zw: a circle times a square, and four flat disks "
            "times the square's edges"),
        {length("radius", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Radius of the disk in the xy plane"), 1.0),
         length("side", QT_TRANSLATE_NOOP("fourveo::shapes", "Side"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "Side of the square in the zw plane"), 2.0),
         segments("segments", QT_TRANSLATE_NOOP("fourveo::shapes", "Segments"),
                  QT_TRANSLATE_NOOP("fourveo::shapes", "Edges around the circle"), 48)},
        [](const sdk::ResolvedParameters &p) {
            return makeCubinder(p.number("radius"), p.number("side"), p.integer("segments"));
        });

    addGenerator(
        out, "tiger", QT_TRANSLATE_NOOP("fourveo::shapes", "Tiger"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "(|xy| - R1)^2 + (|zw| - R2)^2 <= r^2 with r < min(R1, R2): a 3-torus boundary"),
        {length(
             "radius1", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius XY"),
             QT_TRANSLATE_NOOP("fourveo::shapes", "R1: radius of the circle swept in the xy plane"),
             1.0),
         length(
             "radius2", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius ZW"),
             QT_TRANSLATE_NOOP("fourveo::shapes", "R2: radius of the circle swept in the zw plane"),
             1.0),
         length("tubeRadius", QT_TRANSLATE_NOOP("fourveo::shapes", "Tube Radius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "r: radius of the tube, below R1 and R2"),
                0.4),
         segments("segments1", QT_TRANSLATE_NOOP("fourveo::shapes", "Segments XY"),
                  QT_TRANSLATE_NOOP("fourveo::shapes", "Edges around the xy circle"), 24),
         segments("segments2", QT_TRANSLATE_NOOP("fourveo::shapes", "Segments ZW"),
                  QT_TRANSLATE_NOOP("fourveo::shapes", "Edges around the zw circle"), 24),
         segments("tubeSegments", QT_TRANSLATE_NOOP("fourveo::shapes", "Tube Segments"),
                  QT_TRANSLATE_NOOP("fourveo::shapes", "Edges around the tube"), 12)},
        [](const sdk::ResolvedParameters &p) {
            return makeTiger(p.number("radius1"), p.number("radius2"), p.number("tubeRadius"),
                             p.integer("segments1"), p.integer("segments2"),
                             p.integer("tubeSegments"));
        });

    addGenerator(
        out, "spheritorus", QT_TRANSLATE_NOOP("fourveo::shapes", "Spheritorus"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "(|xyz| - R)^2 + w^2 <= r^2 with r < R: a sphere in xyz swept by a circle, boundary "
            "S^2 x S^1"),
        {length("radius", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "R: radius of the sphere swept in xyz"), 1.0),
         length("tubeRadius", QT_TRANSLATE_NOOP("fourveo::shapes", "Tube Radius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "r: radius of the tube circle, below R"), 0.4),
         segments(
             "segments", QT_TRANSLATE_NOOP("fourveo::shapes", "Segments"),
             QT_TRANSLATE_NOOP("fourveo::shapes",
                               "Edges around the sphere's equator (half as many pole to pole)"),
             24),
         segments("tubeSegments", QT_TRANSLATE_NOOP("fourveo::shapes", "Tube Segments"),
                  QT_TRANSLATE_NOOP("fourveo::shapes", "Edges around the tube circle"), 16)},
        [](const sdk::ResolvedParameters &p) {
            return makeSpheritorus(p.number("radius"), p.number("tubeRadius"),
                                   p.integer("segments"), p.integer("tubeSegments"));
        });

    addGenerator(
        out, "torisphere", QT_TRANSLATE_NOOP("fourveo::shapes", "Torisphere"),
        QT_TRANSLATE_NOOP(
            "fourveo::shapes",
            "(|xy| - R)^2 + z^2 + w^2 <= r^2 with r < R: a circle in xy swept by a sphere, "
            "boundary S^1 x S^2"),
        {length("radius", QT_TRANSLATE_NOOP("fourveo::shapes", "Radius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "R: radius of the circle swept in xy"), 1.0),
         length("tubeRadius", QT_TRANSLATE_NOOP("fourveo::shapes", "Tube Radius"),
                QT_TRANSLATE_NOOP("fourveo::shapes", "r: radius of the tube sphere, below R"), 0.4),
         segments("segments", QT_TRANSLATE_NOOP("fourveo::shapes", "Segments"),
                  QT_TRANSLATE_NOOP("fourveo::shapes", "Edges around the xy circle"), 32),
         segments("tubeSegments", QT_TRANSLATE_NOOP("fourveo::shapes", "Tube Segments"),
                  QT_TRANSLATE_NOOP(
                      "fourveo::shapes",
                      "Edges around the tube sphere's equator (half as many pole to pole)"),
                  16)},
        [](const sdk::ResolvedParameters &p) {
            return makeTorisphere(p.number("radius"), p.number("tubeRadius"), p.integer("segments"),
                                  p.integer("tubeSegments"));
        });
}

} // namespace fourveo::shapes
