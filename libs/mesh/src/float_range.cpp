#include <fourveo/mesh/float_range.h>

#include <fourveo/mesh/message_text.h>

#include <charconv>

namespace fourveo {

namespace {

template <typename Fits, typename Vector>
bool findIn(const std::vector<Vector> &values, int axes, NumberOutOfRange::Kind kind, Fits fits,
            std::optional<NumberOutOfRange> &out) {
    for (std::size_t i = 0; i < values.size(); ++i)
        for (int a = 0; a < axes; ++a)
            if (!fits(values[i][a])) {
                out = NumberOutOfRange{kind, i, a, values[i][a]};
                return true;
            }
    return false;
}

bool finite(double value) {
    return std::isfinite(value);
}

} // namespace

std::optional<NumberOutOfRange> findFloatOutOfRange(const TriMesh3 &mesh, bool normals,
                                                    bool texcoords) {
    std::optional<NumberOutOfRange> out;
    using K = NumberOutOfRange::Kind;
    findIn(mesh.positions, 3, K::Position, fitsFloat, out) ||
        (normals && findIn(mesh.normals, 3, K::Normal, fitsFloat, out)) ||
        (texcoords && findIn(mesh.texcoords, 3, K::Texcoord, fitsFloat, out));
    return out;
}

std::optional<NumberOutOfRange> findNonFinite(const TetMesh4 &mesh) {
    std::optional<NumberOutOfRange> out;
    using K = NumberOutOfRange::Kind;
    findIn(mesh.positions, 4, K::Position, finite, out) ||
        findIn(mesh.normals, 4, K::Normal, finite, out) ||
        findIn(mesh.texcoords, 3, K::Texcoord, finite, out);
    return out;
}

const char *axisName(int axis) {
    static const char *const names[] = {"x", "y", "z", "w"};
    return axis >= 0 && axis < 4 ? names[axis] : "?";
}

std::string numberText(double value) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

std::string describeOutOfRange(const NumberOutOfRange &where) {
    const std::string index = std::to_string(where.index + 1);
    const std::string value = numberText(where.value);
    static const char *const uvw[] = {"u", "v", "w"};
    const char *axis =
        where.kind == NumberOutOfRange::Kind::Texcoord && where.axis >= 0 && where.axis < 3
            ? uvw[where.axis]
            : axisName(where.axis);
    switch (where.kind) {
    case NumberOutOfRange::Kind::Normal:
        return meshText(QT_TRANSLATE_NOOP("fourveo::mesh", "normal %1 has %2 = %3"),
                        {index, axis, value});
    case NumberOutOfRange::Kind::Texcoord:
        return meshText(QT_TRANSLATE_NOOP("fourveo::mesh", "texture coordinate %1 has %2 = %3"),
                        {index, axis, value});
    case NumberOutOfRange::Kind::Position:
        break;
    }
    return meshText(QT_TRANSLATE_NOOP("fourveo::mesh", "vertex %1 has %2 = %3"),
                    {index, axis, value});
}

} // namespace fourveo
