#pragma once
// Operators that make a 4D solid from a closed 3D surface (issue 6, point 3): prism, pyramid,
// spin and product with a circle.
//
// The input is a triangle mesh in the 3D world, the hyperplane w = 0. It must bound a solid: a
// closed, consistently oriented 2-manifold (every edge shared by exactly two triangles, in
// opposite directions) once exact duplicate positions are welded. Either winding is accepted; the
// surface is turned outward (positive enclosed volume) before it is used. Anything else is
// refused with a message that says what is wrong and where.
//
// Every output is a closed, outward, conforming TetMesh4 (winding in tetmesh4.h) with feature
// edges (the rims of the caps: the input's edges that are not flat, so a cube gives its 12 edges
// and a sphere its net; the edges or circles that the corners, where three sharp edges meet,
// sweep), cells (caps, and the sides of each smooth region of the input, split at edges sharper
// than 30°), and vertex normals (so slices of a smooth input shade smoothly).
#include <fourveo/mesh/tetmesh4.h>
#include <fourveo/parameters/parameters.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace fourveo::modelling {

/// Builds the 4D solid from `surface`. Parameters arrive resolved against the operator's
/// `parameters`. Returns false with a message (and leaves `out` unchanged) when the surface is not
/// closed, not a manifold, or does not suit the operator (a cap that cannot be tetrahedralised, a
/// solid crossing the axis plane).
using ApplyFunction = bool (*)(const TriMesh3 &surface, const sdk::ResolvedParameters &parameters,
                               TetMesh4 &out, std::string *error);

struct Operator {
    std::string id;    ///< machine name, e.g. "prism" (the CLI's `from3d prism`)
    std::string label; ///< e.g. "Prism (product with a segment)"
    std::string description;
    std::vector<sdk::ParameterSpec> parameters;
    ApplyFunction apply = nullptr;
};

/// Every operator, in the order a menu lists them.
const std::vector<Operator> &operators();

/// The operator with this id, or nullptr.
const Operator *findOperator(std::string_view id);

/// Resolves `values` against the operator's parameters, then applies it. Errors name the
/// parameter, or say what is wrong with the surface.
bool applyOperator(const Operator &op, const TriMesh3 &surface, const sdk::ParameterValues &values,
                   TetMesh4 &out, std::string *error);

/// A surface checked and ready for the operators: welded (exact duplicates), unused positions
/// dropped, degenerate (repeated-index) triangles dropped, oriented outward.
struct ClosedSurface {
    std::vector<Vec3> positions;
    std::vector<std::array<Index, 3>> triangles; ///< counter-clockwise seen from outside
    double volume = 0.0;                         ///< enclosed volume, > 0
    Vec3 centroid = Vec3::Zero();                ///< of the solid (not of the surface)
};

/// Checks that `surface` bounds a solid and orients it outward. On failure returns false with a
/// message such as "the mesh is not closed: 12 edges have only one triangle, first at (x, y, z)".
bool closedSurface(const TriMesh3 &surface, ClosedSurface &out, std::string *error);

} // namespace fourveo::modelling
