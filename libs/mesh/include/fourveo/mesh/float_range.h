#pragma once
// Whether geometry fits the numbers a file holds. OBJ and USD store single-precision floats, so a
// view-space coordinate beyond ±FLT_MAX (3.4e38) has no float; converting it is undefined
// behaviour and in practice writes `inf`, which an importer refuses far from the cause. 4DO and
// scene files store doubles, which must be finite. The computations that make such numbers check
// with these functions and refuse (naming the object, frame and value); the writers check again,
// as a last line of defence, and write nothing rather than inf or NaN.
#include <fourveo/mesh/tetmesh4.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace fourveo {

/// The largest magnitude a float holds.
inline constexpr double kFloatLimit = double(std::numeric_limits<float>::max());

/// Whether `value` converts to a finite float (false for inf and NaN too).
inline bool fitsFloat(double value) {
    return std::abs(value) <= kFloatLimit;
}

/// The first number of a mesh that does not fit, and where it is.
struct NumberOutOfRange {
    enum class Kind { Position, Normal, Texcoord };
    Kind kind = Kind::Position;
    std::size_t index = 0; ///< of the vertex, normal or texture coordinate
    int axis = 0;          ///< 0 x, 1 y, 2 z, 3 w
    double value = 0;
};

/// The first position, normal (when `normals`) or texture coordinate (when `texcoords`) of `mesh`
/// that is not a finite float.
std::optional<NumberOutOfRange> findFloatOutOfRange(const TriMesh3 &mesh, bool normals = true,
                                                    bool texcoords = true);
/// The first position, normal or texture coordinate of `mesh` that is not a finite double.
std::optional<NumberOutOfRange> findNonFinite(const TetMesh4 &mesh);

/// "x", "y", "z" or "w".
const char *axisName(int axis);
/// The value as a message shows it: the shortest round-trip text ("4e+38", "inf", "nan").
std::string numberText(double value);

/// "vertex 7's x is 4e+38" (English, translated through meshText), for a message that goes on
/// "… which single precision cannot hold".
std::string describeOutOfRange(const NumberOutOfRange &where);

} // namespace fourveo
