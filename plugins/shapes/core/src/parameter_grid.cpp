#include "parameter_grid.h"

#include <fourveo/math/vector4.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fourveo::shapes::detail {

namespace {

// The six monotone paths through a cube, as the order the axes are stepped in, and the sign of
// each permutation (the orientation of its tetrahedron in grid coordinates).
constexpr std::array<std::array<int, 3>, 6> kPaths{
    {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
constexpr std::array<int, 6> kPathSign{1, 1, 1, -1, -1, -1};

std::string shortest(double value) {
    char buffer[64];
    auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

} // namespace

void GridMeshBuilder::reserveVertices(std::size_t count) {
    m_mesh.positions.reserve(count);
    m_normalSum.reserve(count);
    m_lastPiece.reserve(count);
}

Index GridMeshBuilder::addVertex(const Vec4 &position) {
    m_mesh.positions.push_back(position);
    m_normalSum.push_back(Vec4::Zero());
    m_lastPiece.push_back(-1);
    return static_cast<Index>(m_mesh.positions.size() - 1);
}

void GridMeshBuilder::addPiece(const GridPiece &piece) {
    const int id = m_pieces++;
    const std::array<GridAxis, 3> &axes = piece.axes;

    GridPoint p{};
    for (p[0] = 0; p[0] < axes[0].vertexCount(); ++p[0]) {
        for (p[1] = 0; p[1] < axes[1].vertexCount(); ++p[1]) {
            for (p[2] = 0; p[2] < axes[2].vertexCount(); ++p[2]) {
                const Index v = piece.vertex(p);
                if (m_lastPiece[v] != id) {
                    m_lastPiece[v] = id;
                    m_normalSum[v] += piece.normal(p);
                }
            }
        }
    }

    const std::size_t firstTet = m_mesh.tets.size();
    m_mesh.tets.reserve(firstTet + 6 * static_cast<std::size_t>(axes[0].segments) *
                                       static_cast<std::size_t>(axes[1].segments) *
                                       static_cast<std::size_t>(axes[2].segments));
    double outwardness = 0.0; // Σ det[v1 − v0, v2 − v0, v3 − v0, n(v0)] over the piece
    GridPoint c{};
    for (c[0] = 0; c[0] < axes[0].segments; ++c[0]) {
        for (c[1] = 0; c[1] < axes[1].segments; ++c[1]) {
            for (c[2] = 0; c[2] < axes[2].segments; ++c[2]) {
                // Each edge of the cube runs from its lower to its higher grid index; on a
                // circle's seam edge (n − 1 → 0) that is against the parameter direction.
                GridPoint from{}, to{};
                int seamSign = 1;
                for (int a = 0; a < 3; ++a) {
                    const int next =
                        axes[a].periodic && c[a] + 1 == axes[a].segments ? 0 : c[a] + 1;
                    from[a] = std::min(c[a], next);
                    to[a] = std::max(c[a], next);
                    if (next < c[a])
                        seamSign = -seamSign;
                }
                const int cellId = piece.cell(c);
                if (cellId >= static_cast<int>(m_cells.size()))
                    m_cells.resize(static_cast<std::size_t>(cellId) + 1);
                const Vec4 n0 = piece.normal(from);
                for (std::size_t path = 0; path < kPaths.size(); ++path) {
                    GridPoint q = from;
                    Tet tet{};
                    tet[0] = piece.vertex(q);
                    for (int step = 0; step < 3; ++step) {
                        q[kPaths[path][step]] = to[kPaths[path][step]];
                        tet[step + 1] = piece.vertex(q);
                    }
                    bool repeated = false;
                    for (int i = 0; i < 4; ++i)
                        for (int j = i + 1; j < 4; ++j)
                            repeated = repeated || tet[i] == tet[j];
                    if (repeated)
                        continue;
                    if (kPathSign[path] * seamSign < 0)
                        std::swap(tet[2], tet[3]);
                    const Vec4 &v0 = m_mesh.positions[tet[0]];
                    outwardness +=
                        det4(m_mesh.positions[tet[1]] - v0, m_mesh.positions[tet[2]] - v0,
                             m_mesh.positions[tet[3]] - v0, n0);
                    m_cells[static_cast<std::size_t>(cellId)].push_back(
                        static_cast<Index>(m_mesh.tets.size()));
                    m_mesh.tets.push_back(tet);
                }
            }
        }
    }
    // The grid's orientation is consistent within the piece; whether it is outward depends on
    // the parametrisation, which the normals settle.
    if (outwardness < 0.0) {
        for (std::size_t t = firstTet; t < m_mesh.tets.size(); ++t)
            std::swap(m_mesh.tets[t][2], m_mesh.tets[t][3]);
    }
}

void GridMeshBuilder::addGridLine(const GridPiece &piece, int axis, GridPoint point) {
    std::vector<Index> line;
    const GridAxis &a = piece.axes[static_cast<std::size_t>(axis)];
    for (point[static_cast<std::size_t>(axis)] = 0;
         point[static_cast<std::size_t>(axis)] < a.vertexCount();
         ++point[static_cast<std::size_t>(axis)])
        line.push_back(piece.vertex(point));
    if (a.periodic)
        line.push_back(line.front());
    addPolyline(line);
}

void GridMeshBuilder::addPolyline(const std::vector<Index> &vertices) {
    m_mesh.addPolyline(vertices);
}

TetMesh4 GridMeshBuilder::finish() {
    m_mesh.normals.resize(m_mesh.positions.size());
    for (std::size_t v = 0; v < m_normalSum.size(); ++v)
        m_mesh.normals[v] = m_normalSum[v].normalized();
    for (const std::vector<Index> &cell : m_cells) {
        if (!cell.empty())
            m_mesh.addCell(cell);
    }
    m_cells.clear();
    m_normalSum.clear();
    m_lastPiece.clear();
    return std::move(m_mesh);
}

std::array<double, 2> circlePoint(int i, int n) {
    i %= n;
    if ((4 * i) % n == 0) {
        switch (4 * i / n) {
        case 0:
            return {1.0, 0.0};
        case 1:
            return {0.0, 1.0};
        case 2:
            return {-1.0, 0.0};
        default:
            return {0.0, -1.0};
        }
    }
    const double angle = 2.0 * kPi * i / n;
    return {std::cos(angle), std::sin(angle)};
}

int sphereBands(int segments) {
    return std::max(2, segments / 2);
}

int radialLayers(int segments) {
    return std::max(1, (segments + 7) / 8);
}

Vec3 spherePoint(int a, int bands, int j, int segments) {
    // ϑ = π·a/bands is the angle 2π·a/(2·bands) around a circle of 2·bands edges.
    const auto [cosTheta, sinTheta] = circlePoint(a, 2 * bands);
    if (a == 0 || a == bands)
        return Vec3(0.0, 0.0, cosTheta);
    const auto [cosLambda, sinLambda] = circlePoint(j, segments);
    return Vec3(sinTheta * cosLambda, sinTheta * sinLambda, cosTheta);
}

std::vector<int> sparseLines(const GridAxis &axis) {
    std::vector<int> lines;
    const int n = axis.segments;
    for (int k = axis.periodic ? 0 : 1; k < 4; ++k) {
        const int line = (2 * k * n + 4) / 8; // round(k·n/4)
        if (!axis.periodic && (line <= 0 || line >= n))
            continue;
        if (lines.empty() || lines.back() != line)
            lines.push_back(line);
    }
    return lines;
}

int blockOf(const std::vector<int> &lines, const GridAxis &axis, int c) {
    const int below =
        static_cast<int>(std::upper_bound(lines.begin(), lines.end(), c) - lines.begin());
    // A circle's lines start at 0, so every cube lies after one of them.
    return axis.periodic ? below - 1 : below;
}

int blockCount(const std::vector<int> &lines, const GridAxis &axis) {
    return axis.periodic ? static_cast<int>(lines.size()) : static_cast<int>(lines.size()) + 1;
}

std::function<int(const GridPoint &)> sparseBlockCell(const std::array<GridAxis, 3> &axes) {
    std::array<std::vector<int>, 3> lines;
    std::array<int, 3> blocks{};
    for (std::size_t a = 0; a < 3; ++a) {
        lines[a] = sparseLines(axes[a]);
        blocks[a] = blockCount(lines[a], axes[a]);
    }
    return [axes, lines, blocks](const GridPoint &c) {
        int cell = 0;
        for (std::size_t a = 0; a < 3; ++a)
            cell = cell * blocks[a] + blockOf(lines[a], axes[a], c[a]);
        return cell;
    };
}

void addSparseLines(GridMeshBuilder &builder, const GridPiece &piece) {
    for (int axis = 0; axis < 3; ++axis) {
        const int u = axis == 0 ? 1 : 0;
        const int v = axis == 2 ? 1 : 2;
        for (int pu : sparseLines(piece.axes[static_cast<std::size_t>(u)])) {
            for (int pv : sparseLines(piece.axes[static_cast<std::size_t>(v)])) {
                GridPoint point{};
                point[static_cast<std::size_t>(u)] = pu;
                point[static_cast<std::size_t>(v)] = pv;
                builder.addGridLine(piece, axis, point);
            }
        }
    }
}

void requireBelow(const char *function, const char *argument, double value, const char *what,
                  double limit) {
    if (!(value < limit)) {
        throw std::invalid_argument(std::string(function) + ": " + argument + " must be < " + what +
                                    " = " + shortest(limit) + ", got " + shortest(value));
    }
}

} // namespace fourveo::shapes::detail
