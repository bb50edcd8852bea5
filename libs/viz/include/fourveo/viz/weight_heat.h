#pragma once
// The heat colours of Paint Skin Weights (Maya's colour ramp): the weight of the painted joint
// at each vertex, black where it has none, through blue and red to yellow and white where it
// holds the vertex alone. frame_geometry.h carries the values through the slicer and projector
// so that every cut and projected vertex gets its interpolated weight's colour.
#include <fourveo/document/evaluate.h>

#include <vector>

namespace fourveo::viz {

/// 0 black, 0.25 blue, 0.5 red, 0.75 yellow, 1 white, linear between; clamped to [0, 1] (NaN
/// is 0). Opaque.
doc::Color4 heatColor(double weight);

/// Per-vertex values of one shape's mesh (same order as its vertices), shown as heat colours
/// instead of the shape's colour (FrameGeometryOptions::heat).
struct VertexHeat {
    doc::NodeId shape = doc::kNoNode;
    std::vector<double> values;
};

} // namespace fourveo::viz
