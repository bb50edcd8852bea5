#include <fourveo/mesh/polytope_tetrahedralise.h>

#include <fourveo/math/vector4.h>
#include <fourveo/mesh/message_text.h>
#include <fourveo/mesh/polygon_triangulation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <tuple>
#include <utility>

namespace fourveo {

namespace {

using Triangle = std::array<Index, 3>;

// A failure inside the build, already formatted as the whole message.
struct Failure {
    std::string message;
};

// Relative tolerances. miratope's files print 15 significant digits; these leave room for files
// written with fewer without accepting visibly bent faces or cells.
constexpr double kFlatTolerance = 1e-6;  // distance off a face's plane or a cell's hyperplane
constexpr double kAreaTolerance = 1e-10; // triangle area / (face diameter)²
constexpr double kConeTolerance = 1e-9;  // cone 3-volume / (longest edge)³

class Builder {
public:
    Builder(const Polytope4 &polytope, const std::string &name)
        : m_p(polytope)
        , m_name(name) {}

    TetMesh4 build() {
        checkIndices();
        checkIncidence();
        m_mesh.positions = m_p.vertices;
        m_faceTriangles.resize(m_p.faces.size());
        m_fanned.assign(m_p.faces.size(), false);
        for (std::size_t f = 0; f < m_p.faces.size(); ++f)
            triangulateFace(f);
        m_plans.resize(m_p.cells.size());
        for (std::size_t c = 0; c < m_p.cells.size(); ++c)
            planCell(c);
        keepPulledSidesApart();
        // Each temporary goes as soon as it is used: on a large polytope fresh memory costs more
        // than the arithmetic, and the orientation needs the most.
        m_faceTriangles = {};
        std::size_t tets = 0; // a cone from a cell's vertex skips the triangles through it
        for (const CellPlan &plan : m_plans)
            for (const Triangle &t : plan.triangles)
                tets += !plan.pull || std::find(t.begin(), t.end(), plan.lowest) == t.end();
        m_mesh.tets.reserve(tets);
        m_tetCell.reserve(tets);
        m_mesh.cellTets.reserve(tets);
        m_mesh.cellOffsets.reserve(m_p.cells.size() + 1);
        for (std::size_t c = 0; c < m_p.cells.size(); ++c)
            coneCell(c);
        m_plans = {};
        orientByPropagation();
        addFeatureEdges();
        return std::move(m_mesh);
    }

private:
    const Polytope4 &m_p;
    const std::string &m_name;
    TetMesh4 m_mesh;
    std::vector<std::vector<Triangle>> m_faceTriangles;
    std::vector<bool> m_fanned; // triangulated as a fan from its lowest-index vertex
    std::vector<std::uint32_t> m_tetCell;

    // How a cell will be coned: its triangles wound outward in its 3-space, and the points it
    // may be coned from.
    struct CellPlan {
        std::vector<Triangle> triangles;
        Vec4 normal = Vec4::Zero(); // of the cell's hyperplane
        Vec4 centroid = Vec4::Zero();
        Vec4 centre = Vec4::Zero(); // mean of the vertices
        Index lowest = 0;
        bool pull = false; // coned from `lowest`, adding no vertex
    };
    std::vector<CellPlan> m_plans;

    std::string at(const std::vector<std::size_t> &lines, std::size_t i) const {
        if (i < lines.size())
            return m_name + ":" + std::to_string(lines[i]) + ": ";
        return m_name + ": ";
    }
    // `english` (marked for "fourveo::mesh") names the face or cell as %1; `args` are %2 on.
    [[noreturn]] void failAt(const std::vector<std::size_t> &lines, std::size_t i,
                             const char *english,
                             std::initializer_list<std::string_view> args) const {
        const std::string number = std::to_string(i);
        std::vector<std::string_view> all{number};
        all.insert(all.end(), args.begin(), args.end());
        throw Failure{at(lines, i) + meshText(english, all)};
    }
    [[noreturn]] void faceFailure(std::size_t f, const char *english,
                                  std::initializer_list<std::string_view> args = {}) const {
        failAt(m_p.faceLines, f, english, args);
    }
    [[noreturn]] void cellFailure(std::size_t c, const char *english,
                                  std::initializer_list<std::string_view> args = {}) const {
        failAt(m_p.cellLines, c, english, args);
    }
    // A failure of the whole polytope: "name: what".
    [[noreturn]] void failWhole(const char *english,
                                std::initializer_list<std::string_view> args = {}) const {
        throw Failure{m_name + ": " + meshText(english, args)};
    }

    // Parsers check these already; a caller building a Polytope4 by hand gets a message too.
    void checkIndices() const {
        if (m_p.cells.empty())
            failWhole(QT_TRANSLATE_NOOP("fourveo::mesh", "the polytope has no cells"));
        for (std::size_t f = 0; f < m_p.faces.size(); ++f) {
            const std::vector<Index> &loop = m_p.faces[f];
            if (loop.size() < 3)
                faceFailure(f,
                            QT_TRANSLATE_NOOP("fourveo::mesh",
                                              "face %1 has %2 vertices, a face needs at least 3"),
                            {std::to_string(loop.size())});
            std::vector<Index> sorted = loop;
            std::sort(sorted.begin(), sorted.end());
            if (sorted.back() >= m_p.vertices.size())
                faceFailure(f,
                            QT_TRANSLATE_NOOP("fourveo::mesh",
                                              "face %1 refers to vertex %2, which does not exist"),
                            {std::to_string(sorted.back())});
            if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
                faceFailure(f, QT_TRANSLATE_NOOP("fourveo::mesh", "face %1 repeats a vertex"));
        }
        for (std::size_t c = 0; c < m_p.cells.size(); ++c) {
            std::vector<Index> sorted = m_p.cells[c];
            std::sort(sorted.begin(), sorted.end());
            if (sorted.size() < 4)
                cellFailure(c,
                            QT_TRANSLATE_NOOP("fourveo::mesh",
                                              "cell %1 has %2 faces, a polyhedral cell needs at "
                                              "least 4"),
                            {std::to_string(sorted.size())});
            if (sorted.back() >= m_p.faces.size())
                cellFailure(c,
                            QT_TRANSLATE_NOOP("fourveo::mesh",
                                              "cell %1 refers to face %2, which does not exist"),
                            {std::to_string(sorted.back())});
            if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
                cellFailure(c, QT_TRANSLATE_NOOP("fourveo::mesh", "cell %1 repeats a face"));
        }
    }

    // Every face in exactly two cells, and no two faces with the same vertices.
    void checkIncidence() const {
        std::vector<std::vector<std::size_t>> cellsOfFace(m_p.faces.size());
        for (std::size_t c = 0; c < m_p.cells.size(); ++c) {
            for (Index f : m_p.cells[c])
                cellsOfFace[f].push_back(c);
        }
        for (std::size_t f = 0; f < m_p.faces.size(); ++f) {
            const std::vector<std::size_t> &cells = cellsOfFace[f];
            if (cells.size() == 2)
                continue;
            std::string list;
            for (std::size_t c : cells)
                list += (list.empty() ? "" : ", ") + std::to_string(c);
            if (cells.empty())
                faceFailure(f, QT_TRANSLATE_NOOP("fourveo::mesh",
                                                 "face %1 belongs to no cell; in a closed polytope "
                                                 "every face is shared by exactly two cells"));
            if (cells.size() == 1)
                faceFailure(f,
                            QT_TRANSLATE_NOOP("fourveo::mesh",
                                              "face %1 belongs to one cell only (cell %2); in a "
                                              "closed polytope every face is shared by exactly "
                                              "two cells"),
                            {list});
            faceFailure(f,
                        QT_TRANSLATE_NOOP("fourveo::mesh",
                                          "face %1 belongs to %2 cells (cells %3); in a closed "
                                          "polytope every face is shared by exactly two cells"),
                        {std::to_string(cells.size()), list});
        }
        std::vector<std::pair<std::vector<Index>, std::size_t>> keys;
        keys.reserve(m_p.faces.size());
        for (std::size_t f = 0; f < m_p.faces.size(); ++f) {
            std::vector<Index> key = m_p.faces[f];
            std::sort(key.begin(), key.end());
            keys.emplace_back(std::move(key), f);
        }
        std::sort(keys.begin(), keys.end());
        for (std::size_t k = 1; k < keys.size(); ++k) {
            if (keys[k].first == keys[k - 1].first)
                faceFailure(
                    keys[k].second,
                    QT_TRANSLATE_NOOP("fourveo::mesh", "face %1 has the same vertices as face %2"),
                    {std::to_string(keys[k - 1].second)});
        }
    }

    static double cross2(const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
        return a.x() * b.y() - a.y() * b.x();
    }

    void triangulateFace(std::size_t f) {
        const std::vector<Index> &loop = m_p.faces[f];
        const std::size_t n = loop.size();
        Vec4 centre = Vec4::Zero();
        for (Index v : loop)
            centre += m_p.vertices[v];
        centre /= static_cast<double>(n);
        // An orthonormal frame (u, v) of the face's plane from its two most spread directions.
        Vec4 u = Vec4::Zero();
        for (Index i : loop) {
            const Vec4 d = m_p.vertices[i] - centre;
            if (d.squaredNorm() > u.squaredNorm())
                u = d;
        }
        const double radius = u.norm();
        if (radius == 0.0)
            faceFailure(f, QT_TRANSLATE_NOOP("fourveo::mesh",
                                             "face %1 is degenerate: all its vertices are at the "
                                             "same point"));
        u /= radius;
        Vec4 v = Vec4::Zero();
        for (Index i : loop) {
            const Vec4 d = m_p.vertices[i] - centre;
            const Vec4 off = d - d.dot(u) * u;
            if (off.squaredNorm() > v.squaredNorm())
                v = off;
        }
        if (v.norm() <= kFlatTolerance * radius)
            faceFailure(f,
                        QT_TRANSLATE_NOOP("fourveo::mesh",
                                          "face %1 is degenerate: its vertices lie on one line"));
        v.normalize();
        std::vector<Eigen::Vector2d> flat(n);
        for (std::size_t k = 0; k < n; ++k) {
            const Vec4 d = m_p.vertices[loop[k]] - centre;
            flat[k] = Eigen::Vector2d(d.dot(u), d.dot(v));
            const double off = (d - flat[k].x() * u - flat[k].y() * v).norm();
            if (off > kFlatTolerance * radius)
                faceFailure(f,
                            QT_TRANSLATE_NOOP("fourveo::mesh",
                                              "face %1 is not planar: vertex %2 lies %3 off the "
                                              "plane of the others"),
                            {std::to_string(loop[k]), std::to_string(off)});
        }

        double area = 0.0; // twice the signed area (shoelace)
        double turning = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            const Eigen::Vector2d &a = flat[k], &b = flat[(k + 1) % n], &c = flat[(k + 2) % n];
            area += cross2(a, b);
            turning += std::atan2(cross2(b - a, c - b), (b - a).dot(c - b));
        }
        const double sign = area >= 0.0 ? 1.0 : -1.0;
        const double minimumTwice = kAreaTolerance * 4.0 * radius * radius;
        // A simple polygon turns once (2π); a star polygon such as {5/2} turns twice and a
        // bow tie not at all.
        const double turns = std::abs(turning) / (2.0 * std::numbers::pi);
        const bool simple = std::abs(turns - 1.0) < 1e-6;
        const bool star = turns > 1.5 && std::abs(turns - std::round(turns)) < 1e-6;
        if (star) {
            // A star polygon (the faces of the Schläfli–Hess star polychora) is fanned from its
            // centre, a vertex of its own that both cells on the face use: the triangles overlap,
            // all wound alike, and cover each point as often as the loop winds around it, which
            // is what the star polytope's boundary is. (A fan from a corner would wind some
            // triangles the other way.)
            for (std::size_t k = 0; k < n; ++k)
                if (cross2(flat[k], flat[(k + 1) % n]) * sign <= kAreaTolerance * radius * radius)
                    faceFailure(f, QT_TRANSLATE_NOOP("fourveo::mesh",
                                                     "face %1 winds around its centre more than "
                                                     "once but not as a star polygon: its centre "
                                                     "does not see every edge the same way"));
            const Index middle = static_cast<Index>(m_mesh.positions.size());
            m_mesh.positions.push_back(centre);
            for (std::size_t k = 0; k < n; ++k)
                m_faceTriangles[f].push_back({middle, loop[k], loop[(k + 1) % n]});
            return;
        }
        // Triangles are accepted when all are wound like the face, none is flat and they add up
        // to its area (no overlap); a fan from a corner is proper exactly when that corner sees
        // the whole face.
        using Corners = std::vector<std::array<int, 3>>;
        const auto proper = [&](const Corners &corners) {
            if (!simple || corners.size() != n - 2)
                return false;
            double total = 0.0;
            for (const std::array<int, 3> &t : corners) {
                const double twice =
                    cross2(flat[t[1]] - flat[t[0]], flat[t[2]] - flat[t[0]]) * sign;
                if (twice <= minimumTwice)
                    return false;
                total += twice;
            }
            return std::abs(total - std::abs(area)) <= 1e-9 * std::abs(area);
        };
        const auto fan = [n](std::size_t from) {
            Corners corners;
            for (std::size_t k = 1; k + 1 < n; ++k)
                corners.push_back({static_cast<int>(from), static_cast<int>((from + k) % n),
                                   static_cast<int>((from + k + 1) % n)});
            return corners;
        };
        // First the fan from the lowest-index vertex (every convex face), which lets a cell be
        // pulled from that vertex; then ear clipping; then a fan from another corner, which
        // handles corners in a straight line that ear clipping may leave in a flat triangle.
        const std::size_t lowest =
            static_cast<std::size_t>(std::min_element(loop.begin(), loop.end()) - loop.begin());
        Corners corners = fan(lowest);
        m_fanned[f] = proper(corners);
        if (!m_fanned[f]) {
            std::vector<Vec3> points(n);
            for (std::size_t k = 0; k < n; ++k)
                points[k] = Vec3(flat[k].x(), flat[k].y(), 0.0);
            corners = triangulatePolygon(points);
            for (std::size_t k = 0; k < n && !proper(corners); ++k)
                corners = fan(k);
            if (!proper(corners))
                faceFailure(f, QT_TRANSLATE_NOOP("fourveo::mesh",
                                                 "face %1 cannot be split into triangles: it is "
                                                 "self-intersecting, or has corners in a straight "
                                                 "line where no corner sees the whole face"));
        }
        for (const std::array<int, 3> &t : corners)
            m_faceTriangles[f].push_back({loop[t[0]], loop[t[1]], loop[t[2]]});
    }

    struct CellEdge {
        Index a, b;      // a < b
        std::size_t pos; // the face's position in the cell
        bool forward;    // the face's loop runs a → b
        bool operator<(const CellEdge &o) const {
            return std::tie(a, b, pos) < std::tie(o.a, o.b, o.pos);
        }
    };

    // Orients the cell's faces consistently (shared edges run opposite ways); returns one flip
    // flag per face of the cell, relative to the first face.
    std::vector<bool> orientCellFaces(std::size_t c) const {
        const std::vector<Index> &cell = m_p.cells[c];
        std::vector<CellEdge> edges;
        for (std::size_t pos = 0; pos < cell.size(); ++pos) {
            const std::vector<Index> &loop = m_p.faces[cell[pos]];
            for (std::size_t k = 0; k < loop.size(); ++k) {
                const Index a = loop[k], b = loop[(k + 1) % loop.size()];
                edges.push_back({std::min(a, b), std::max(a, b), pos, a < b});
            }
        }
        std::sort(edges.begin(), edges.end());
        // The neighbours of the face at position pos, one per edge of its loop, from
        // neighbours[first[pos]]: (other face position, whether the two must differ in flip).
        std::vector<std::size_t> first(cell.size() + 1, 0);
        for (std::size_t pos = 0; pos < cell.size(); ++pos)
            first[pos + 1] = first[pos] + m_p.faces[cell[pos]].size();
        std::vector<std::pair<std::size_t, bool>> neighbours(edges.size());
        std::vector<std::size_t> filled(first.begin(), first.end() - 1);
        for (std::size_t k = 0; k < edges.size();) {
            std::size_t end = k;
            while (end < edges.size() && edges[end].a == edges[k].a && edges[end].b == edges[k].b)
                ++end;
            if (end - k != 2)
                cellFailure(c,
                            QT_TRANSLATE_NOOP("fourveo::mesh",
                                              "cell %1 is not closed: its edge %2-%3 belongs to %4 "
                                              "of its faces (a closed cell has each edge in "
                                              "exactly two)"),
                            {std::to_string(edges[k].a), std::to_string(edges[k].b),
                             std::to_string(end - k)});
            const CellEdge &e0 = edges[k], &e1 = edges[k + 1];
            // Same direction in both loops: one of the two faces must be reversed.
            neighbours[filled[e0.pos]++] = {e1.pos, e0.forward == e1.forward};
            neighbours[filled[e1.pos]++] = {e0.pos, e0.forward == e1.forward};
            k = end;
        }
        std::vector<int> flip(cell.size(), -1);
        flip[0] = 0;
        std::vector<std::size_t> queue{0};
        queue.reserve(cell.size());
        for (std::size_t head = 0; head < queue.size(); ++head) {
            const std::size_t pos = queue[head];
            for (std::size_t k = first[pos]; k < first[pos + 1]; ++k) {
                const auto [other, differ] = neighbours[k];
                const int wanted = flip[pos] ^ (differ ? 1 : 0);
                if (flip[other] < 0) {
                    flip[other] = wanted;
                    queue.push_back(other);
                } else if (flip[other] != wanted) {
                    cellFailure(c, QT_TRANSLATE_NOOP("fourveo::mesh",
                                                     "cell %1 is not orientable (its faces cannot "
                                                     "be wound consistently)"));
                }
            }
        }
        if (queue.size() != cell.size())
            cellFailure(c, QT_TRANSLATE_NOOP("fourveo::mesh",
                                             "cell %1 is not one connected surface: its faces fall "
                                             "apart in pieces"));
        return std::vector<bool>(flip.begin(), flip.end());
    }

    // det[a − p, b − p, c − p, n]: six times the signed 3-volume of the cone from p in the cell's
    // 3-space, positive when the triangle faces away from p.
    static double cone(const Vec4 &p, const Vec4 &a, const Vec4 &b, const Vec4 &c,
                       const Vec4 &normal) {
        return cross4(a - p, b - p, c - p).dot(normal);
    }

    static double longestEdge(const Vec4 &p, const Vec4 &a, const Vec4 &b, const Vec4 &c) {
        // One square root: it rises with its argument, so this is the longest of the norms.
        return std::sqrt(
            std::max({(a - p).squaredNorm(), (b - p).squaredNorm(), (c - p).squaredNorm(),
                      (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()}));
    }

    // True when every cone from p to a triangle not containing `skip` has positive 3-volume.
    bool starShapedFrom(const Vec4 &p, std::optional<Index> skip,
                        const std::vector<Triangle> &triangles, const Vec4 &normal) const {
        for (const Triangle &t : triangles) {
            if (skip && (t[0] == *skip || t[1] == *skip || t[2] == *skip))
                continue;
            const Vec4 &a = m_mesh.positions[t[0]], &b = m_mesh.positions[t[1]],
                       &c = m_mesh.positions[t[2]];
            const double edge = longestEdge(p, a, b, c);
            if (cone(p, a, b, c, normal) <= 6.0 * kConeTolerance * edge * edge * edge)
                return false;
        }
        return true;
    }

    void planCell(std::size_t c) {
        const std::vector<Index> &cell = m_p.cells[c];
        const std::vector<bool> flip = orientCellFaces(c);

        std::vector<Index> vertices;
        for (Index f : cell)
            vertices.insert(vertices.end(), m_p.faces[f].begin(), m_p.faces[f].end());
        std::sort(vertices.begin(), vertices.end());
        vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
        Vec4 centre = Vec4::Zero();
        for (Index v : vertices)
            centre += m_p.vertices[v];
        centre /= static_cast<double>(vertices.size());

        // The cell's hyperplane: Gram–Schmidt on the most spread directions, then its normal.
        std::array<Vec4, 3> frame;
        double radius = 0.0;
        for (std::size_t k = 0; k < 3; ++k) {
            Vec4 best = Vec4::Zero();
            for (Index v : vertices) {
                Vec4 d = m_p.vertices[v] - centre;
                for (std::size_t j = 0; j < k; ++j)
                    d -= d.dot(frame[j]) * frame[j];
                if (d.squaredNorm() > best.squaredNorm())
                    best = d;
            }
            if (k == 0)
                radius = best.norm();
            if (best.norm() <= kFlatTolerance * radius || radius == 0.0)
                cellFailure(c, k < 2 ? QT_TRANSLATE_NOOP("fourveo::mesh",
                                                         "cell %1 is degenerate: its vertices lie "
                                                         "on one line")
                                     : QT_TRANSLATE_NOOP("fourveo::mesh",
                                                         "cell %1 is degenerate: its vertices lie "
                                                         "in one plane"));
            frame[k] = best.normalized();
        }
        const Vec4 normal = cross4(frame[0], frame[1], frame[2]).normalized();
        for (Index v : vertices) {
            const double off = std::abs((m_p.vertices[v] - centre).dot(normal));
            if (off > kFlatTolerance * radius)
                cellFailure(c,
                            QT_TRANSLATE_NOOP("fourveo::mesh",
                                              "cell %1 is not flat: vertex %2 lies %3 off the "
                                              "hyperplane of the others"),
                            {std::to_string(v), std::to_string(off)});
        }

        // The cell's triangles wound consistently, then outward in its 3-space (positive volume).
        std::vector<Triangle> triangles;
        for (std::size_t pos = 0; pos < cell.size(); ++pos) {
            for (Triangle t : m_faceTriangles[cell[pos]]) {
                if (flip[pos])
                    std::swap(t[1], t[2]);
                triangles.push_back(t);
            }
        }
        double volume = 0.0; // six times the 3-volume
        Vec4 moment = Vec4::Zero();
        for (const Triangle &t : triangles) {
            const Vec4 &a = m_mesh.positions[t[0]], &b = m_mesh.positions[t[1]],
                       &d = m_mesh.positions[t[2]];
            const double cone6 = cone(centre, a, b, d, normal);
            volume += cone6;
            moment += cone6 * (centre + a + b + d) / 4.0;
        }
        if (std::abs(volume) <= 6.0 * kConeTolerance * radius * radius * radius)
            cellFailure(c, QT_TRANSLATE_NOOP("fourveo::mesh", "cell %1 encloses no 3-volume"));
        if (volume < 0.0) {
            for (Triangle &t : triangles)
                std::swap(t[1], t[2]);
            volume = -volume;
            moment = -moment;
        }
        const Vec4 centroid = moment / volume;

        // Pulling from the lowest vertex needs the faces through it fanned from it, so that the
        // cones' sides in those faces are those faces' own triangles.
        const Index lowest = vertices.front();
        bool pull = true;
        for (Index f : cell) {
            const std::vector<Index> &loop = m_p.faces[f];
            if (!m_fanned[f] && std::find(loop.begin(), loop.end(), lowest) != loop.end())
                pull = false;
        }
        CellPlan &plan = m_plans[c];
        plan.pull = pull && starShapedFrom(m_p.vertices[lowest], lowest, triangles, normal);
        plan.triangles = std::move(triangles);
        plan.normal = normal;
        plan.centroid = centroid;
        plan.centre = centre;
        plan.lowest = lowest;
    }

    static Triangle sorted(Triangle t) {
        std::sort(t.begin(), t.end());
        return t;
    }

    // A cell pulled from a vertex has inner triangles through that vertex. In a star polytope
    // (the icosahedral 120-cell, say) cells pass through each other, and two cells pulled from
    // one vertex can make the very same inner triangle, or one that is another cell's face:
    // the boundary would then have a triangle shared by four tetrahedra. Such cells are coned
    // from a point of their own instead, whose inner triangles no other cell can have.
    void keepPulledSidesApart() {
        // A cell's lowest vertex is the lowest of each of its inner triangles (an added face
        // centre is numbered after every vertex), so only face triangles that start with it can
        // be one, and only cells pulled from the same vertex can share one: a duoprism or a
        // 120-cell then looks at a few triangles per cell instead of sorting all of them.
        const std::size_t n = m_p.vertices.size();
        std::vector<std::uint32_t> pulledFrom(n, 0);
        for (const CellPlan &plan : m_plans)
            pulledFrom[plan.lowest] += plan.pull ? 1 : 0;
        // The face triangles from vertex v, sorted, each with its face.
        std::vector<std::size_t> start(n + 1, 0);
        for (const std::vector<Triangle> &triangles : m_faceTriangles)
            for (const Triangle &t : triangles)
                if (const Index low = sorted(t)[0]; pulledFrom[low] > 0)
                    ++start[low + 1];
        for (std::size_t v = 1; v <= n; ++v)
            start[v] += start[v - 1];
        std::vector<std::pair<Triangle, Index>> faceTriangles(start[n]);
        {
            std::vector<std::size_t> next(start.begin(), start.end() - 1);
            for (std::size_t f = 0; f < m_faceTriangles.size(); ++f)
                for (const Triangle &t : m_faceTriangles[f])
                    if (const Triangle key = sorted(t); pulledFrom[key[0]] > 0)
                        faceTriangles[next[key[0]]++] = {key, static_cast<Index>(f)};
        }
        for (std::size_t v = 0; v < n; ++v)
            std::sort(faceTriangles.begin() + static_cast<std::ptrdiff_t>(start[v]),
                      faceTriangles.begin() + static_cast<std::ptrdiff_t>(start[v + 1]));
        // (inner triangle, cell) for every pulled cell that shares its vertex with another; each
        // cell lists each of its once.
        std::vector<std::pair<Triangle, std::size_t>> inner;
        std::vector<std::size_t> faceCell(m_p.faces.size(), m_plans.size()); // marks own faces
        // Marks the vertices of the face triangles from the cell's vertex: a side with another
        // vertex is none of them, which settles most sides without a search.
        std::vector<std::size_t> onFaceTriangle(m_mesh.positions.size(), m_plans.size());
        std::vector<Triangle> own;
        for (std::size_t c = 0; c < m_plans.size(); ++c) {
            const CellPlan &plan = m_plans[c];
            if (!plan.pull)
                continue;
            const auto first =
                faceTriangles.begin() + static_cast<std::ptrdiff_t>(start[plan.lowest]);
            const auto last =
                faceTriangles.begin() + static_cast<std::ptrdiff_t>(start[plan.lowest + 1]);
            for (Index f : m_p.cells[c])
                faceCell[f] = c;
            for (auto e = first; e != last; ++e)
                for (const Index v : e->first)
                    onFaceTriangle[v] = c;
            own.clear();
            const bool shared = pulledFrom[plan.lowest] > 1;
            for (const Triangle &t : plan.triangles) {
                if (t[0] == plan.lowest || t[1] == plan.lowest || t[2] == plan.lowest)
                    continue;
                for (std::size_t k = 0; k < 3; ++k) {
                    const Triangle side = sorted({plan.lowest, t[k], t[(k + 1) % 3]});
                    if (onFaceTriangle[t[k]] != c || onFaceTriangle[t[(k + 1) % 3]] != c) {
                        if (shared)
                            own.push_back(side);
                        continue;
                    }
                    const auto [match, matchEnd] = std::equal_range(
                        first, last, std::pair<Triangle, Index>{side, 0},
                        [](const auto &x, const auto &y) { return x.first < y.first; });
                    if (match == matchEnd) {
                        if (shared)
                            own.push_back(side);
                    } else if (std::none_of(match, matchEnd, [&](const auto &e) {
                                   return faceCell[e.second] == c;
                               })) {
                        m_plans[c].pull = false; // another cell's face runs through it
                    }
                }
            }
            std::sort(own.begin(), own.end());
            own.erase(std::unique(own.begin(), own.end()), own.end());
            for (const Triangle &t : own)
                inner.emplace_back(t, c);
        }
        std::sort(inner.begin(), inner.end());
        for (std::size_t i = 1; i < inner.size(); ++i) {
            if (inner[i].first == inner[i - 1].first) {
                m_plans[inner[i].second].pull = false;
                m_plans[inner[i - 1].second].pull = false;
            }
        }
    }

    void coneCell(std::size_t c) {
        CellPlan &plan = m_plans[c];
        std::optional<Index> apex;
        if (plan.pull) {
            apex = plan.lowest;
        } else {
            for (const Vec4 &candidate : {plan.centroid, plan.centre}) {
                if (starShapedFrom(candidate, std::nullopt, plan.triangles, plan.normal)) {
                    apex = static_cast<Index>(m_mesh.positions.size());
                    m_mesh.positions.push_back(candidate);
                    break;
                }
            }
        }
        if (!apex)
            cellFailure(c, QT_TRANSLATE_NOOP("fourveo::mesh",
                                             "cell %1 is not star-shaped from its lowest vertex, "
                                             "its centroid or the mean of its vertices, so it "
                                             "cannot be coned into tetrahedra without inverting "
                                             "some; split it into star-shaped cells"));

        std::vector<Index> cellTets;
        for (const Triangle &t : plan.triangles) {
            if (t[0] == *apex || t[1] == *apex || t[2] == *apex)
                continue;
            cellTets.push_back(static_cast<Index>(m_mesh.tets.size()));
            m_mesh.tets.push_back({*apex, t[0], t[1], t[2]});
            m_tetCell.push_back(static_cast<std::uint32_t>(c));
        }
        m_mesh.addCell(cellTets);
        plan.triangles = {};
    }

    // A tetrahedron's side, sorted (a < b < c), and the orientation the tetrahedron induces on
    // it: the boundary of (v0 v1 v2 v3) is +(v1 v2 v3) − (v0 v2 v3) + (v0 v1 v3) − (v0 v1 v2),
    // and sorting folds the permutation's sign in.
    struct SortedSide {
        std::array<Index, 3> v;
        bool negative;
    };
    static SortedSide side(const Tet &tet, std::size_t omit) {
        std::array<Index, 3> v{};
        std::size_t k = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            if (i != omit)
                v[k++] = tet[i];
        }
        bool negative = omit % 2 != 0;
        for (int pass = 0; pass < 2; ++pass) { // bubble sort of three, counting swaps
            for (std::size_t i = 0; i + 1 < 3; ++i) {
                if (v[i] > v[i + 1]) {
                    std::swap(v[i], v[i + 1]);
                    negative = !negative;
                }
            }
        }
        return {v, negative};
    }

    // A side in the bucket of its lowest vertex a.
    struct Side {
        Index b, c;
        std::uint32_t tetAndSign; // tetrahedron << 1 | induces the negative orientation
        bool operator<(const Side &o) const {
            return std::tie(b, c, tetAndSign) < std::tie(o.b, o.c, o.tetAndSign);
        }
        bool sameTriangle(const Side &o) const { return b == o.b && c == o.c; }
        std::uint32_t tet() const { return tetAndSign >> 1; }
    };

    void orientByPropagation() {
        const std::size_t count = m_mesh.tets.size();
        if (count >= (std::size_t(1) << 30))
            failWhole(QT_TRANSLATE_NOOP("fourveo::mesh", "too many tetrahedra"));
        // Each tetrahedron's four neighbours as (neighbour << 1 | whether it must be flipped
        // relative to this one, when both induce the same orientation on the shared triangle).
        std::vector<std::array<std::uint32_t, 4>> neighbours(count);
        {
            // The sides in (a, b, c, tet) order: the sides (tet << 2 | omitted corner) counted
            // into buckets by a, then each bucket's sides made and sorted on their own. Several
            // times faster than one sort of them all, and a third of the memory.
            std::vector<std::size_t> bucket(m_mesh.positions.size() + 1, 0);
            for (const Tet &tet : m_mesh.tets)
                for (std::size_t omit = 0; omit < 4; ++omit)
                    ++bucket[side(tet, omit).v[0] + 1];
            for (std::size_t v = 1; v < bucket.size(); ++v)
                bucket[v] += bucket[v - 1];
            std::vector<std::uint32_t> entries(4 * count);
            {
                std::vector<std::size_t> next(bucket.begin(), bucket.end() - 1);
                for (std::size_t t = 0; t < count; ++t)
                    for (std::size_t omit = 0; omit < 4; ++omit)
                        entries[next[side(m_mesh.tets[t], omit).v[0]]++] =
                            static_cast<std::uint32_t>(t << 2 | omit);
            }
            std::vector<std::uint8_t> filled(count, 0);
            std::vector<Side> sides;
            for (std::size_t a = 0; a + 1 < bucket.size(); ++a) {
                sides.clear();
                for (std::size_t e = bucket[a]; e < bucket[a + 1]; ++e) {
                    const std::uint32_t t = entries[e] >> 2;
                    const SortedSide s = side(m_mesh.tets[t], entries[e] & 3);
                    sides.push_back({s.v[1], s.v[2], t << 1 | (s.negative ? 1u : 0u)});
                }
                std::sort(sides.begin(), sides.end());
                const auto last = sides.cend();
                for (auto s = sides.cbegin(); s != last; s += 2) {
                    if (s + 1 == last || !s[1].sameTriangle(*s) ||
                        (s + 2 != last && s[2].sameTriangle(*s)))
                        failWhole(QT_TRANSLATE_NOOP("fourveo::mesh",
                                                    "the boundary is not closed: the triangle %1 "
                                                    "%2 %3 (in cell %4) is not shared by exactly "
                                                    "two tetrahedra"),
                                  {std::to_string(a), std::to_string(s->b), std::to_string(s->c),
                                   std::to_string(m_tetCell[s->tet()])});
                    const std::uint32_t t = s->tet(), o = s[1].tet();
                    const std::uint32_t differ = (s->tetAndSign & 1) == (s[1].tetAndSign & 1);
                    neighbours[t][filled[t]++] = o << 1 | differ;
                    neighbours[o][filled[o]++] = t << 1 | differ;
                }
            }
        }
        std::vector<std::int8_t> flip(count, -1);
        std::vector<std::uint32_t> component(count, 0);
        std::vector<double> componentVolume;
        std::vector<std::uint32_t> queue;
        queue.reserve(count);
        for (std::size_t seed = 0; seed < count; ++seed) {
            if (flip[seed] >= 0)
                continue;
            const auto id = static_cast<std::uint32_t>(componentVolume.size());
            componentVolume.push_back(0.0);
            flip[seed] = 0;
            component[seed] = id;
            queue.clear();
            queue.push_back(static_cast<std::uint32_t>(seed));
            for (std::size_t head = 0; head < queue.size(); ++head) {
                const std::uint32_t t = queue[head];
                for (const std::uint32_t link : neighbours[t]) {
                    const std::uint32_t other = link >> 1;
                    const auto wanted = static_cast<std::int8_t>(flip[t] ^ (link & 1));
                    if (flip[other] < 0) {
                        flip[other] = wanted;
                        component[other] = id;
                        queue.push_back(other);
                    } else if (flip[other] != wanted) {
                        failWhole(QT_TRANSLATE_NOOP("fourveo::mesh",
                                                    "the boundary cannot be oriented consistently "
                                                    "(it is not orientable): cells %1 and %2 "
                                                    "disagree across a shared triangle"),
                                  {std::to_string(m_tetCell[t]), std::to_string(m_tetCell[other])});
                    }
                }
            }
        }
        for (std::size_t t = 0; t < count; ++t) {
            if (flip[t])
                std::swap(m_mesh.tets[t][2], m_mesh.tets[t][3]);
            componentVolume[component[t]] += m_mesh.signedVolumeTerm(t);
        }
        // The size of the whole polytope, for "no volume" (cells folded onto each other).
        Vec4 low = m_p.vertices.front(), high = low;
        for (const Vec4 &p : m_p.vertices) {
            low = low.cwiseMin(p);
            high = high.cwiseMax(p);
        }
        const double size = (high - low).norm();
        for (std::size_t c = 0; c < componentVolume.size(); ++c) {
            if (std::abs(componentVolume[c]) <= 1e-12 * size * size * size * size)
                failWhole(QT_TRANSLATE_NOOP("fourveo::mesh",
                                            "the boundary encloses no 4-volume: its cells fold "
                                            "onto each other (a flat or doubled-up polytope)"));
        }
        for (std::size_t t = 0; t < count; ++t) {
            if (componentVolume[component[t]] < 0.0)
                std::swap(m_mesh.tets[t][2], m_mesh.tets[t][3]);
        }
    }

    void addFeatureEdges() {
        // Each edge (a < b) as a << 32 | b, which sorts as the pairs do.
        std::vector<std::uint64_t> edges;
        for (const std::vector<Index> &loop : m_p.faces) {
            for (std::size_t k = 0; k < loop.size(); ++k) {
                const Index a = loop[k], b = loop[(k + 1) % loop.size()];
                edges.push_back(std::uint64_t(std::min(a, b)) << 32 | std::max(a, b));
            }
        }
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
        // Two-vertex polylines, as addEdge() makes them, without a vector for each.
        if (edges.empty())
            return;
        m_mesh.polylineOffsets.reserve(edges.size() + 1);
        m_mesh.polylineVertices.reserve(2 * edges.size());
        if (m_mesh.polylineOffsets.empty())
            m_mesh.polylineOffsets.push_back(0);
        for (const std::uint64_t edge : edges) {
            m_mesh.polylineVertices.push_back(static_cast<Index>(edge >> 32));
            m_mesh.polylineVertices.push_back(static_cast<Index>(edge));
            m_mesh.polylineOffsets.push_back(static_cast<Index>(m_mesh.polylineVertices.size()));
        }
    }
};

} // namespace

bool tetrahedralisePolytope(const Polytope4 &polytope, const std::string &name, TetMesh4 &out,
                            std::string *error) {
    try {
        TetMesh4 mesh = Builder(polytope, name).build();
        out = std::move(mesh);
        return true;
    } catch (const Failure &failure) {
        if (error)
            *error = failure.message;
        return false;
    }
}

} // namespace fourveo
