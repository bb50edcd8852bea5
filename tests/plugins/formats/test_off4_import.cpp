// The 4OFF importer through the formats plugin: every polychoron of the shared data folder comes
// back closed, consistently outward, with its cells and edges and the right 4-volume (closed forms
// for the regular ones; for every file the cone volume from the centre and the integral of the
// slices' 3-volumes); nonconvex polytopes (prisms over an L-shaped and a star-shaped prism, a U
// of five tesseracts that is not star-shaped from its centroid) are oriented by propagation and
// have their volumes; a non-orientable ring, other 4OFF flavours and malformed files give their
// messages (file:line where a line is at fault) and leave the output as it was.
#include "../../support/address_space_limit.h"

#include <fourveo/mesh/slice.h>
#include <fourveo/mesh/validate.h>
#include <fourveo/sdk/plugin_registry.h>

#include <Eigen/Geometry>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace fourveo;
using namespace fourveo::sdk;

namespace {

#define FOURVEO_POLYCHORA_DIR FOURVEO_SHARED_DATA_DIR "/polychora"

void writeText(const std::string &path, const std::string &text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string readText(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// A mesh the importer must leave untouched on failure.
TetMesh4 sentinel() {
    TetMesh4 mesh;
    mesh.positions = {Vec4(7, 7, 7, 7)};
    return mesh;
}

// The counts line of a 4OFF file, read here without the importer: the first line after the
// header that is neither blank nor a comment.
std::vector<long> headerCounts(const std::string &text) {
    std::istringstream in(text);
    std::string line;
    bool header = false;
    while (std::getline(in, line)) {
        line = line.substr(0, line.find('#'));
        std::istringstream fields(line);
        std::vector<std::string> words;
        for (std::string w; fields >> w;)
            words.push_back(w);
        if (words.empty())
            continue;
        if (!header) {
            header = true;
            continue;
        }
        std::vector<long> counts;
        for (const std::string &w : words)
            counts.push_back(std::stol(w));
        return counts;
    }
    return {};
}

double shortestDistance(const std::vector<Vec4> &points) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (std::size_t j = i + 1; j < points.size(); ++j)
            best = std::min(best, (points[i] - points[j]).norm());
    }
    return best;
}

// Σ over tetrahedra of (1/4)·(3-volume)·(distance of the centre from its hyperplane), unsigned:
// the 4-volume of a polytope that is star-shaped from `centre` (every convex one, from its vertex
// centroid) when the tetrahedra cover its boundary once, whatever their winding.
double coneVolume(const TetMesh4 &mesh, const Vec4 &centre) {
    double volume = 0.0;
    for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
        const Vec4 n = mesh.tetNormal(t); // |n| = 6 · 3-volume
        volume += std::abs(n.dot(mesh.positions[mesh.tets[t][0]] - centre)) / 24.0;
    }
    return volume;
}

double surfaceVolume(const TriMesh3 &surface) {
    double volume = 0.0;
    for (const auto &t : surface.triangles)
        volume +=
            surface.positions[t[0]].dot(surface.positions[t[1]].cross(surface.positions[t[2]])) /
            6.0;
    return volume;
}

// Every directed edge of the slice appears once and its reverse once: closed and consistently
// wound.
bool closedSurface(const TriMesh3 &surface) {
    std::map<std::pair<Index, Index>, int> directed;
    for (const auto &t : surface.triangles) {
        for (int k = 0; k < 3; ++k)
            ++directed[{t[k], t[(k + 1) % 3]}];
    }
    for (const auto &[edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1)
            return false;
    }
    return !surface.triangles.empty();
}

// ∫ V3(slice at w) dw: the slice volume is a cubic in w between consecutive vertex heights, so
// 3-point Gauss–Legendre on each such interval is exact.
double sliceIntegral(const TetMesh4 &mesh) {
    std::vector<double> heights;
    for (const Vec4 &p : mesh.positions)
        heights.push_back(p.w());
    std::sort(heights.begin(), heights.end());
    heights.erase(std::unique(heights.begin(), heights.end(),
                              [](double a, double b) { return std::abs(a - b) < 1e-9; }),
                  heights.end());
    const PreparedMesh prepared(mesh);
    SliceOptions options;
    options.normals = false;
    const double node = std::sqrt(0.6);
    const double weights[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    const double nodes[3] = {-node, 0.0, node};
    double volume = 0.0;
    for (std::size_t i = 0; i + 1 < heights.size(); ++i) {
        const double mid = 0.5 * (heights[i] + heights[i + 1]);
        const double half = 0.5 * (heights[i + 1] - heights[i]);
        for (int k = 0; k < 3; ++k) {
            options.w = mid + half * nodes[k];
            volume += half * weights[k] * surfaceVolume(slice(prepared, Mat5::Identity(), options));
        }
    }
    return volume;
}

// A 4OFF prism over a 3D polyhedron (vertices, faces as loops) from w = 0 to w = height: the
// polyhedron at both ends, a prism cell over each of its faces.
struct Prism {
    std::string text;
    std::size_t firstCellLine = 0;
};

Prism prismText(const std::vector<Vec3> &points, const std::vector<std::vector<int>> &faces,
                double height) {
    const int n = static_cast<int>(points.size());
    std::map<std::pair<int, int>, int> edgeIndex;
    std::vector<std::pair<int, int>> edges;
    for (const auto &loop : faces) {
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const int a = loop[k], b = loop[(k + 1) % loop.size()];
            const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
            if (edgeIndex.emplace(key, static_cast<int>(edges.size())).second)
                edges.push_back(key);
        }
    }
    const int nf = static_cast<int>(faces.size()), ne = static_cast<int>(edges.size());
    std::ostringstream out;
    out.precision(17);
    std::size_t line = 0;
    auto put = [&](const std::string &s) {
        out << s << "\n";
        ++line;
    };
    put("4OFF");
    put(std::to_string(2 * n) + " " + std::to_string(2 * nf + ne) + " " +
        std::to_string(2 * ne + n) + " " + std::to_string(2 + nf));
    put("# Vertices");
    for (double w : {0.0, height}) {
        for (const Vec3 &p : points) {
            std::ostringstream v;
            v.precision(17);
            v << p.x() << " " << p.y() << " " << p.z() << " " << w;
            put(v.str());
        }
    }
    put("# Faces");
    // Faces 0..nf-1 at w = 0, nf..2nf-1 at w = height, then one quad per edge.
    for (int end = 0; end < 2; ++end) {
        for (const auto &loop : faces) {
            std::string s = std::to_string(loop.size());
            for (int v : loop)
                s += " " + std::to_string(v + end * n);
            put(s);
        }
    }
    for (const auto &[a, b] : edges)
        put("4 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(b + n) + " " +
            std::to_string(a + n));
    put("# Cells");
    Prism prism;
    prism.firstCellLine = line + 1;
    for (int end = 0; end < 2; ++end) {
        std::string s = std::to_string(nf);
        for (int f = 0; f < nf; ++f)
            s += " " + std::to_string(f + end * nf);
        put(s);
    }
    for (int f = 0; f < nf; ++f) {
        const auto &loop = faces[f];
        std::string s = std::to_string(loop.size() + 2) + " " + std::to_string(f) + " " +
                        std::to_string(f + nf);
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const int a = loop[k], b = loop[(k + 1) % loop.size()];
            s += " " + std::to_string(2 * nf + edgeIndex.at({std::min(a, b), std::max(a, b)}));
        }
        put(s);
    }
    prism.text = out.str();
    return prism;
}

// The 3D prism of height 1 over a simple polygon in z = 0: bottom, top and side quads.
void polygonPrism(const std::vector<Eigen::Vector2d> &polygon, std::vector<Vec3> &points,
                  std::vector<std::vector<int>> &faces) {
    const int n = static_cast<int>(polygon.size());
    for (double z : {0.0, 1.0}) {
        for (const Eigen::Vector2d &p : polygon)
            points.emplace_back(p.x(), p.y(), z);
    }
    std::vector<int> bottom, top;
    for (int i = 0; i < n; ++i) {
        bottom.push_back(n - 1 - i);
        top.push_back(n + i);
    }
    faces.push_back(bottom);
    faces.push_back(top);
    for (int i = 0; i < n; ++i) {
        const int j = (i + 1) % n;
        faces.push_back({i, j, j + n, i + n});
    }
}

double polygonArea(const std::vector<Eigen::Vector2d> &polygon) {
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const auto &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
        twice += a.x() * b.y() - a.y() * b.x();
    }
    return 0.5 * twice;
}

// The reflex corner (1, 1) first: the L cells' lowest vertex then sees the whole L prism, and the
// L faces are fanned from it.
const std::vector<Eigen::Vector2d> kLShape = {{1, 1}, {1, 2}, {0, 2}, {0, 0}, {2, 0}, {2, 1}};
// No point sees the far ends of both arms.
const std::vector<Eigen::Vector2d> kUShape = {{0, 0}, {3, 0}, {3, 3}, {2, 3},
                                              {2, 1}, {1, 1}, {1, 3}, {0, 3}};

std::vector<Eigen::Vector2d> starShape() {
    std::vector<Eigen::Vector2d> star;
    for (int i = 0; i < 10; ++i) {
        const double r = i % 2 == 0 ? 2.0 : 0.8;
        const double a = std::numbers::pi * i / 5.0;
        star.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return star;
}

// The union of unit tesseracts at the integer cells `blocks` of the xy plane (z, w in [0, 1]) as
// 4OFF: its boundary cubes are the cells (coplanar neighbours stay separate cells), their squares
// the faces.
std::string tesseractUnionText(const std::vector<std::array<int, 2>> &blocks) {
    const auto occupied = [&](std::array<int, 4> at) {
        return at[2] == 0 && at[3] == 0 &&
               std::find(blocks.begin(), blocks.end(), std::array<int, 2>{at[0], at[1]}) !=
                   blocks.end();
    };
    std::map<std::array<int, 4>, int> vertexIndex;
    std::vector<std::array<int, 4>> vertices;
    const auto vertex = [&](const std::array<int, 4> &p) {
        const auto [it, added] = vertexIndex.emplace(p, static_cast<int>(vertices.size()));
        if (added)
            vertices.push_back(p);
        return it->second;
    };
    std::map<std::vector<int>, int> faceIndex;
    std::vector<std::vector<int>> faces;
    std::vector<std::vector<int>> cells;
    for (const auto &block : blocks) {
        const std::array<int, 4> origin{block[0], block[1], 0, 0};
        for (int axis = 0; axis < 4; ++axis) {
            for (int side = 0; side < 2; ++side) {
                std::array<int, 4> neighbour = origin;
                neighbour[axis] += side == 0 ? -1 : 1;
                if (occupied(neighbour))
                    continue;
                // The boundary cube at origin[axis] + side; its six squares.
                std::vector<int> others;
                for (int a = 0; a < 4; ++a) {
                    if (a != axis)
                        others.push_back(a);
                }
                std::vector<int> cell;
                for (int fixed = 0; fixed < 3; ++fixed) {
                    for (int offset = 0; offset < 2; ++offset) {
                        const int p = others[(fixed + 1) % 3], q = others[(fixed + 2) % 3];
                        std::vector<int> loop;
                        for (const auto &[dp, dq] :
                             {std::pair{0, 0}, std::pair{1, 0}, std::pair{1, 1}, std::pair{0, 1}}) {
                            std::array<int, 4> at = origin;
                            at[axis] += side;
                            at[others[fixed]] += offset;
                            at[p] += dp;
                            at[q] += dq;
                            loop.push_back(vertex(at));
                        }
                        std::vector<int> key = loop;
                        std::sort(key.begin(), key.end());
                        const auto [it, added] =
                            faceIndex.emplace(key, static_cast<int>(faces.size()));
                        if (added)
                            faces.push_back(loop);
                        cell.push_back(it->second);
                    }
                }
                cells.push_back(cell);
            }
        }
    }
    std::set<std::pair<int, int>> edges;
    for (const auto &loop : faces) {
        for (std::size_t k = 0; k < 4; ++k)
            edges.insert(std::minmax(loop[k], loop[(k + 1) % 4]));
    }
    std::string text = "4OFF\n" + std::to_string(vertices.size()) + " " +
                       std::to_string(faces.size()) + " " + std::to_string(edges.size()) + " " +
                       std::to_string(cells.size()) + "\n# Vertices\n";
    for (const auto &v : vertices)
        text += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) +
                " " + std::to_string(v[3]) + "\n";
    text += "# Faces\n";
    for (const auto &loop : faces) {
        text += "4";
        for (int v : loop)
            text += " " + std::to_string(v);
        text += "\n";
    }
    text += "# Cells\n";
    for (const auto &cell : cells) {
        text += "6";
        for (int f : cell)
            text += " " + std::to_string(f);
        text += "\n";
    }
    return text;
}

// A non-orientable closed 3-manifold as 4OFF with tetrahedral cells: the ring of prisms over the
// boundary of a tetrahedron (S² × [0, 1]) in three stages, closed with vertices 0 and 1 swapped
// (the non-orientable S² bundle over the circle). Each prism is cut into three tetrahedra by the
// order of its labels, so neighbouring prisms cut their shared quad the same way. Orientability
// is combinatorial, so the vertices may go anywhere that keeps the tetrahedra from being flat:
// fixed pseudo-random points. Untwisted, the same ring is orientable (S² × S¹).
std::string ringText(bool twisted) {
    const int stages = 3;
    const auto vertex = [&](int stage, int label) {
        if (stage == stages) // the closing stage is stage 0, twisted: labels 0 and 1 swapped
            return twisted && label < 2 ? 1 - label : label;
        return stage * 4 + label;
    };
    std::vector<std::array<int, 4>> tets;
    for (int stage = 0; stage < stages; ++stage) {
        for (const std::array<int, 3> &t :
             {std::array{0, 1, 2}, std::array{0, 1, 3}, std::array{0, 2, 3}, std::array{1, 2, 3}}) {
            const int a = t[0], b = t[1], c = t[2];
            const int a0 = vertex(stage, a), b0 = vertex(stage, b), c0 = vertex(stage, c);
            const int a1 = vertex(stage + 1, a), b1 = vertex(stage + 1, b),
                      c1 = vertex(stage + 1, c);
            tets.push_back({a0, b0, c0, a1});
            tets.push_back({b0, c0, a1, b1});
            tets.push_back({c0, a1, b1, c1});
        }
    }
    std::map<std::array<int, 3>, int> faceIndex;
    std::vector<std::array<int, 3>> faces;
    std::vector<std::array<int, 4>> cells;
    for (const auto &tet : tets) {
        std::array<int, 4> cell{};
        for (int omit = 0; omit < 4; ++omit) {
            std::array<int, 3> face{};
            for (int i = 0, k = 0; i < 4; ++i) {
                if (i != omit)
                    face[k++] = tet[i];
            }
            std::sort(face.begin(), face.end());
            const auto [it, added] = faceIndex.emplace(face, static_cast<int>(faces.size()));
            if (added)
                faces.push_back(face);
            cell[omit] = it->second;
        }
        cells.push_back(cell);
    }
    std::uint32_t state = 2024;
    const auto coordinate = [&state] {
        state = state * 1664525u + 1013904223u;
        return static_cast<double>(state >> 8) / double(1u << 24);
    };
    std::string text = "4OFF\n" + std::to_string(4 * stages) + " " + std::to_string(faces.size()) +
                       " 0 " + std::to_string(cells.size()) + "\n";
    for (int v = 0; v < 4 * stages; ++v) {
        for (int k = 0; k < 4; ++k)
            text += std::to_string(coordinate()) + (k < 3 ? " " : "\n");
    }
    for (const auto &f : faces)
        text += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " +
                std::to_string(f[2]) + "\n";
    for (const auto &c : cells)
        text += "4 " + std::to_string(c[0]) + " " + std::to_string(c[1]) + " " +
                std::to_string(c[2]) + " " + std::to_string(c[3]) + "\n";
    return text;
}

// The simplex 0, e1, e2, e3, e4 in 4OFF, with the lines the malformed cases change:
// line 1 header, 3 counts, 6-10 vertices, 12-21 faces, 23-27 cells.
std::vector<std::string> simplexLines() {
    return {"4OFF",       "# the corner simplex",
            "5 10 10 5",  "",
            "# Vertices", "0 0 0 0",
            "1 0 0 0",    "0 1 0 0",
            "0 0 1 0",    "0 0 0 1   # trailing comment",
            "# Faces",    "3 0 1 2",
            "3 0 1 3",    "3 0 1 4",
            "3 0 2 3",    "3 0 2 4",
            "3 0 3 4",    "3 1 2 3",
            "3 1 2 4",    "3 1 3 4",
            "3 2 3 4",    "# Cells",
            "4 0 1 3 6",  "4 0 2 4 7",
            "4 1 2 5 8",  "4 3 4 5 9",
            "4 6 7 8 9"};
}

std::string joined(const std::vector<std::string> &lines, const char *end = "\n") {
    std::string text;
    for (const std::string &line : lines)
        text += line + end;
    return text;
}

} // namespace

class TestOff4Import : public QObject {
    Q_OBJECT

    PluginRegistry m_registry;
    QTemporaryDir m_dir;
    const MeshImporter *m_importer = nullptr;

    std::string path(const char *name) const { return m_dir.filePath(name).toStdString(); }

    bool import(const char *name, const std::string &text, MeshData &out, std::string &error) {
        const std::string file = path(name);
        writeText(file, text);
        return m_importer->read(file, {}, out, {}, &error);
    }

    // Imports text that must fail; returns the message after the path.
    QString failure(const std::string &text) {
        MeshData data = sentinel();
        std::string error;
        if (import("bad.off", text, data, error))
            return "imported";
        if (std::get<TetMesh4>(data).positions != sentinel().positions)
            return "output changed";
        const std::string prefix = path("bad.off");
        if (error.rfind(prefix, 0) != 0)
            return QString::fromStdString("no path in: " + error);
        return QString::fromStdString(error.substr(prefix.size()));
    }

    // Imports a prism over the 3D prism of `polygon` and checks it is valid with volume area·1·1.
    void checkPolygonPrismPrism(const std::vector<Eigen::Vector2d> &polygon, bool addsCentres) {
        std::vector<Vec3> points;
        std::vector<std::vector<int>> faces;
        polygonPrism(polygon, points, faces);
        const Prism prism = prismText(points, faces, 1.0);
        MeshData data;
        std::string error;
        QVERIFY2(import("prism.4off", prism.text, data, error), error.c_str());
        const TetMesh4 &mesh = std::get<TetMesh4>(data);
        const MeshReport report = validateMesh(mesh);
        QVERIFY(report.closed);
        QVERIFY(report.oriented);
        QVERIFY(report.valid());
        const double area = polygonArea(polygon);
        QVERIFY2(std::abs(report.volume - area) < 1e-12 * area,
                 std::to_string(report.volume).c_str());
        QVERIFY(std::abs(sliceIntegral(mesh) - area) < 1e-9 * area);
        QCOMPARE(mesh.cellCount(), faces.size() + 2);
        const std::size_t n = polygon.size();
        QCOMPARE(mesh.polylineCount(), 2 * (3 * n) + 2 * n); // 2·E3 + V3 edges
        QCOMPARE(mesh.positions.size() > 4 * n, addsCentres);
        // The slice through the middle is the 3D prism itself, closed and outward.
        SliceOptions options;
        options.w = 0.5;
        options.normals = false;
        const TriMesh3 middle = slice(mesh, Mat5::Identity(), options);
        QVERIFY(closedSurface(middle));
        QVERIFY(std::abs(surfaceVolume(middle) - area) < 1e-12 * area);
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_registry.loadFrom({FOURVEO_FORMATS_PLUGIN_DIR});
        for (const auto &error : m_registry.errors())
            qWarning("%s", error.c_str());
        m_importer = m_registry.importer("4off");
        QVERIFY(m_importer);
        QCOMPARE(m_importer->format().kind, MeshKind::Tet4);
    }

    void offAnd4offFilesGoToThe4offImporter() {
        QCOMPARE(m_registry.importerForPath("/x/Tesseract.off"), m_importer);
        QCOMPARE(m_registry.importerForPath("/x/Tesseract.4OFF"), m_importer);
    }

    void polychoraAreClosedOutwardWithTheirCellsEdgesAndVolume_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<double>("volumeOverEdge4"); // 0: no closed form here
        const QDir dir(FOURVEO_POLYCHORA_DIR);
        if (!dir.exists())
            QSKIP("the shared polychora folder is missing (" FOURVEO_POLYCHORA_DIR ")");
        const double s5 = std::sqrt(5.0);
        const std::map<QString, double> closedForms = {
            {"Pentachoron.off", s5 / 96.0},
            {"Tesseract.off", 1.0},
            {"Hexadecachoron.off", 1.0 / 6.0},
            {"Icositetrachoron.off", 2.0},
            {"Hecatonicosachoron.off", 15.0 / 4.0 * (105.0 + 47.0 * s5)},
            {"Hexacosichoron.off", 25.0 / 4.0 * (2.0 + s5)},
            // [−1, 1]⁴ less its 16 corner simplices (edge √2): 16 − 16/24 = 23/6 · (√2)⁴.
            {"Rectified_tesseract.off", 23.0 / 6.0},
            // The 5-cell of edge 3a less 5 corner 5-cells of edge a: (81 − 5)·√5/96.
            {"Truncated_pentachoron.off", 19.0 * s5 / 24.0},
        };
        const QStringList files = dir.entryList({"*.off"}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 10);
        for (const QString &file : files) {
            const auto known = closedForms.find(file);
            QTest::newRow(qPrintable(file))
                << dir.filePath(file) << (known == closedForms.end() ? 0.0 : known->second);
        }
    }

    void polychoraAreClosedOutwardWithTheirCellsEdgesAndVolume() {
        QFETCH(QString, file);
        QFETCH(double, volumeOverEdge4);
        const std::string filePath = file.toStdString();
        const std::vector<long> counts = headerCounts(readText(filePath));
        QCOMPARE(counts.size(), std::size_t(4));
        MeshData data;
        std::string error;
        QVERIFY2(m_importer->read(filePath, {}, data, {}, &error), error.c_str());
        const TetMesh4 &mesh = std::get<TetMesh4>(data);

        const MeshReport report = validateMesh(mesh);
        QVERIFY(report.closed);
        QVERIFY(report.oriented);
        QVERIFY(report.outward);
        QVERIFY(report.valid());
        QCOMPARE(long(mesh.cellCount()), counts[3]);
        QCOMPARE(long(mesh.polylineCount()), counts[2]);
        for (std::size_t p = 0; p < mesh.polylineCount(); ++p)
            QCOMPARE(mesh.polylineOffsets[p + 1] - mesh.polylineOffsets[p], Index(2));
        // Convex cells are pulled from one of their vertices: nothing is added.
        QCOMPARE(long(mesh.vertexCount()), counts[0]);
        std::size_t cellTets = 0;
        for (std::size_t c = 0; c < mesh.cellCount(); ++c)
            cellTets += mesh.cellOffsets[c + 1] - mesh.cellOffsets[c];
        QCOMPARE(cellTets, mesh.tetCount());

        // Independent volumes: unsigned cones from the vertex centroid (the polytopes are
        // convex), and the integral of the slices' 3-volumes.
        Vec4 centre = Vec4::Zero();
        for (const Vec4 &p : mesh.positions)
            centre += p;
        centre /= double(mesh.vertexCount());
        const double cones = coneVolume(mesh, centre);
        QVERIFY(report.volume > 0.0);
        QVERIFY2(std::abs(report.volume - cones) < 1e-9 * cones,
                 (std::to_string(report.volume) + " vs " + std::to_string(cones)).c_str());
        const double slices = sliceIntegral(mesh);
        QVERIFY2(std::abs(report.volume - slices) < 1e-8 * cones,
                 (std::to_string(report.volume) + " vs " + std::to_string(slices)).c_str());
        if (volumeOverEdge4 > 0.0) {
            const double edge = shortestDistance(mesh.positions);
            const double expected = volumeOverEdge4 * std::pow(edge, 4);
            QVERIFY2(std::abs(report.volume - expected) < 1e-9 * expected,
                     (std::to_string(report.volume) + " vs " + std::to_string(expected)).c_str());
        }

        // A slice through the middle (off every vertex's height) is a closed, outward surface.
        SliceOptions options;
        options.w = 0.5 * (report.boundsMin.w() + report.boundsMax.w()) + 1e-3;
        options.normals = false;
        const TriMesh3 middle = slice(mesh, Mat5::Identity(), options);
        QVERIFY(closedSurface(middle));
        QVERIFY(surfaceVolume(middle) > 0.0);
    }

    void simplexWithCommentsCrlfAndByteOrderMarkIsTheCornerSimplex() {
        for (const char *end : {"\n", "\r\n"}) {
            MeshData data;
            std::string error;
            const std::string bom = end[0] == '\r' ? "\xEF\xBB\xBF" : "";
            QVERIFY2(import("simplex.off", bom + joined(simplexLines(), end), data, error),
                     error.c_str());
            const TetMesh4 &mesh = std::get<TetMesh4>(data);
            QCOMPARE(mesh.vertexCount(), std::size_t(5));
            QCOMPARE(mesh.positions[4], Vec4(0, 0, 0, 1));
            QCOMPARE(mesh.tetCount(), std::size_t(5)); // each cell pulled to its one far face
            QCOMPARE(mesh.cellCount(), std::size_t(5));
            QCOMPARE(mesh.polylineCount(), std::size_t(10));
            const MeshReport report = validateMesh(mesh);
            QVERIFY(report.valid());
            QVERIFY(std::abs(report.volume - 1.0 / 24.0) < 1e-15);
        }
    }

    void faceColoursAndCountsOnTheHeaderLineAreAccepted() {
        std::vector<std::string> lines = simplexLines();
        lines[0] = "4OFF 5 10 10 5";
        lines[2] = "# counts on the header line";
        lines[11] = "3 0 1 2 255 0 0";
        lines[12] = "3 0 1 3 7"; // a colour-map index
        lines[22] = "4 0 1 3 6 0.5 0.5 0.5 1";
        MeshData data;
        std::string error;
        QVERIFY2(import("colours.off", joined(lines), data, error), error.c_str());
        QVERIFY(validateMesh(std::get<TetMesh4>(data)).valid());
    }

    void wrongEdgeCountInTheHeaderKeepsTheFacesEdges() {
        std::vector<std::string> lines = simplexLines();
        lines[2] = "5 10 99 5";
        MeshData data;
        std::string error;
        QVERIFY2(import("edges.off", joined(lines), data, error), error.c_str());
        QCOMPARE(std::get<TetMesh4>(data).polylineCount(), std::size_t(10));
    }

    void lShapedPrismPrismIsOrientedByPropagationWithVolume3() {
        // Nonconvex faces (the L hexagons) and nonconvex cells (the L prisms at w = 0 and 1).
        checkPolygonPrismPrism(kLShape, false);
    }

    void cornersInAStraightLineAreTriangulatedWithoutFlatTriangles() {
        // The L with an extra corner (0, 1) halfway along its x = 0 side.
        checkPolygonPrismPrism({{1, 1}, {1, 2}, {0, 2}, {0, 1}, {0, 0}, {2, 0}, {2, 1}}, false);
    }

    void starPrismPrismIsConedFromItsCentresWithTheStarsArea() {
        // The star's lowest vertex is a tip, which does not see the whole star prism: the star
        // cells are coned from their centroids instead.
        checkPolygonPrismPrism(starShape(), true);
    }

    void icosahedral120CellStarPolytopeIsClosedWithItsDensityWeightedVolume() {
        // The regular star polytope {3,5,5/2}: the 600-cell's vertices, triangles and edges, and
        // for each vertex the icosahedron of its 12 neighbours as a cell. The cells pass through
        // each other, so two cells pulled from one vertex would share inner triangles: cells
        // whose pulled triangles collide are coned from their centroids instead. Each cone from
        // the centre over a cell counts once, so the 4-volume (the integral of the winding
        // number) is 120 · d · V_ico / 4 with d = φ²a/2 the cells' distance from the centre and
        // V_ico = 5(3 + √5)/12 · a³: (25/4)·φ²·(3 + √5)·a⁴ for edge a.
        const std::string file = FOURVEO_POLYCHORA_DIR "/Hexacosichoron.off";
        if (!QFileInfo::exists(QString::fromStdString(file)))
            QSKIP("the shared polychora folder is missing (" FOURVEO_POLYCHORA_DIR ")");
        MeshData data;
        std::string error;
        QVERIFY2(m_importer->read(file, {}, data, {}, &error), error.c_str());
        const TetMesh4 &cell600 = std::get<TetMesh4>(data);
        QCOMPARE(cell600.positions.size(), std::size_t(120)); // tetrahedral cells: no vertex added
        std::set<std::array<Index, 3>> triangles;
        std::set<std::pair<Index, Index>> edges;
        for (const Tet &t : cell600.tets)
            for (int omit = 0; omit < 4; ++omit) {
                std::array<Index, 3> tri{};
                int k = 0;
                for (int i = 0; i < 4; ++i)
                    if (i != omit)
                        tri[k++] = t[i];
                std::sort(tri.begin(), tri.end());
                triangles.insert(tri);
                edges.insert({tri[0], tri[1]});
                edges.insert({tri[1], tri[2]});
                edges.insert({tri[0], tri[2]});
            }
        QCOMPARE(triangles.size(), std::size_t(1200));
        QCOMPARE(edges.size(), std::size_t(720));
        auto adjacent = [&](Index a, Index b) {
            return edges.count({std::min(a, b), std::max(a, b)}) != 0;
        };
        const std::vector<std::array<Index, 3>> faces(triangles.begin(), triangles.end());
        std::ostringstream text;
        text.precision(17);
        text << "4OFF\n120 1200 720 120\n# Vertices\n";
        for (const Vec4 &p : cell600.positions)
            text << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << p.w() << '\n';
        text << "# Faces\n";
        for (const auto &f : faces)
            text << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
        text << "# Cells\n";
        for (Index v = 0; v < 120; ++v) {
            std::vector<std::size_t> cell;
            for (std::size_t f = 0; f < faces.size(); ++f) {
                const auto &t = faces[f];
                if (t[0] != v && t[1] != v && t[2] != v && adjacent(v, t[0]) && adjacent(v, t[1]) &&
                    adjacent(v, t[2]))
                    cell.push_back(f);
            }
            QCOMPARE(cell.size(), std::size_t(20));
            text << 20;
            for (std::size_t f : cell)
                text << ' ' << f;
            text << '\n';
        }

        MeshData starData;
        QVERIFY2(import("icosahedral-120-cell.off", text.str(), starData, error), error.c_str());
        const TetMesh4 &star = std::get<TetMesh4>(starData);
        const MeshReport report = validateMesh(star);
        QVERIFY(report.closed);
        QVERIFY(report.oriented);
        QVERIFY(report.valid());
        QCOMPARE(star.cellCount(), std::size_t(120));
        QCOMPARE(star.polylineCount(), std::size_t(720));
        const Tet &t0 = cell600.tets.front();
        const double a = (cell600.positions[t0[0]] - cell600.positions[t0[1]]).norm();
        const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
        const double expected = 25.0 / 4.0 * phi * phi * (3.0 + std::sqrt(5.0)) * std::pow(a, 4);
        QVERIFY2(std::abs(report.volume - expected) < 1e-9 * expected,
                 (std::to_string(report.volume) + " vs " + std::to_string(expected)).c_str());
    }

    void pentagrammicPrismPrismIsAStarPolytopeWithItsWindingWeightedVolume() {
        // {5/2} x segment x segment: pentagram faces (a loop that winds twice around the
        // centre) are fanned into overlapping triangles wound alike, so the boundary counts the
        // inner pentagon twice, as the shoelace area of the star loop does.
        std::vector<Eigen::Vector2d> pentagram;
        for (int i = 0; i < 5; ++i) {
            const double a = std::numbers::pi / 2 + 4.0 * std::numbers::pi * i / 5.0;
            pentagram.emplace_back(std::cos(a), std::sin(a));
        }
        checkPolygonPrismPrism(pentagram, true);
    }

    void uShapeOfFiveTesseractsIsOutwardWhereTheCentroidWouldTurnCellsInward() {
        // Five unit tesseracts in a U (the xy squares (0,0) (1,0) (2,0) (0,1) (2,1)): 40 facets
        // less 2 per glued pair (4 pairs) are the 32 cubic cells; the 4-volume is 5.
        const std::string text = tesseractUnionText({{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}});
        MeshData data;
        std::string error;
        QVERIFY2(import("u.off", text, data, error), error.c_str());
        const TetMesh4 &mesh = std::get<TetMesh4>(data);
        const MeshReport report = validateMesh(mesh);
        QVERIFY(report.valid());
        QVERIFY(std::abs(report.volume - 5.0) < 1e-12);
        QVERIFY(std::abs(sliceIntegral(mesh) - 5.0) < 1e-9);
        QCOMPARE(mesh.cellCount(), std::size_t(32));
        QCOMPARE(long(mesh.polylineCount()), headerCounts(text)[2]);
        // The polytope is not star-shaped from its centroid: the inner walls of the U face
        // towards it, so orienting "away from the centroid" would turn them inward.
        Vec4 centroid = Vec4::Zero();
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            Vec4 centre = Vec4::Zero();
            for (Index v : mesh.tets[t])
                centre += mesh.positions[v] / 4.0;
            // Simplex (0, v0, v1, v2, v3): its signed volume times its centroid.
            centroid += mesh.signedVolumeTerm(t) * centre * 4.0 / 5.0;
        }
        centroid /= report.volume;
        std::size_t facingTheCentroid = 0;
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            if (mesh.tetNormal(t).dot(mesh.positions[mesh.tets[t][0]] - centroid) < -1e-9)
                ++facingTheCentroid;
        }
        QVERIFY(facingTheCentroid > 0);
    }

    void twistedRingIsNotOrientableWhereTheUntwistedOneImports() {
        MeshData data;
        std::string error;
        QVERIFY2(import("ring.off", ringText(false), data, error), error.c_str());
        QVERIFY(validateMesh(std::get<TetMesh4>(data)).valid());
        const QString message = failure(ringText(true));
        QVERIFY2(message.startsWith(": the boundary cannot be oriented consistently (it is not "
                                    "orientable): cells "),
                 qPrintable(message));
        QVERIFY(message.endsWith(" disagree across a shared triangle"));
    }

    void doubledUpCellsWithoutVolumeAreAnError() {
        // One tetrahedron listed as both cells: closed and orientable, but flat in 4D.
        QCOMPARE(failure("4OFF\n4 4 6 2\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n3 0 1 2\n"
                         "3 0 1 3\n3 0 2 3\n3 1 2 3\n4 0 1 2 3\n4 0 1 2 3\n"),
                 QString(": the boundary encloses no 4-volume: its cells fold onto each other (a "
                         "flat or doubled-up polytope)"));
    }

    void selfIntersectingFaceIsAnErrorNamingIt() {
        // The first square of the U's faces listed as a bow tie: a b d c.
        std::vector<std::string> lines;
        std::istringstream in(tesseractUnionText({{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}}));
        for (std::string line; std::getline(in, line);)
            lines.push_back(line);
        const auto faces = std::find(lines.begin(), lines.end(), "# Faces");
        QVERIFY(faces != lines.end());
        std::istringstream square(*(faces + 1));
        int n = 0, a = 0, b = 0, c = 0, d = 0;
        square >> n >> a >> b >> c >> d;
        *(faces + 1) = "4 " + std::to_string(a) + " " + std::to_string(b) + " " +
                       std::to_string(d) + " " + std::to_string(c);
        const long line = (faces - lines.begin()) + 2;
        QCOMPARE(failure(joined(lines)),
                 ":" + QString::number(line) +
                     ": face 0 cannot be split into triangles: it is self-intersecting, or has "
                     "corners in a straight line where no corner sees the whole face");
    }

    void cellStarShapedFromNoPointTriedIsAnErrorNamingIt() {
        std::vector<Vec3> points;
        std::vector<std::vector<int>> faces;
        polygonPrism(kUShape, points, faces);
        const Prism prism = prismText(points, faces, 1.0);
        QCOMPARE(failure(prism.text),
                 ":" + QString::number(prism.firstCellLine) +
                     ": cell 0 is not star-shaped from its lowest vertex, its centroid or the "
                     "mean of its vertices, so it cannot be coned into tetrahedra without "
                     "inverting some; split it into star-shaped cells");
    }

    void geomviewAndCelllessFilesSayWhatTheyAre() {
        const QString geomview = failure("4OFF\n4 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n");
        QVERIFY2(geomview.startsWith(":2: the counts line has 3 numbers (V F E): this is "
                                     "geomview's 4OFF, whose 4 numbers per vertex are homogeneous "
                                     "3D coordinates"),
                 qPrintable(geomview));
        QVERIFY(geomview.contains("cannot become a 4D solid"));
        const QString cellless = failure("4OFF\n# no cells\n4 4 6 0\n0 0 0 0\n1 0 0 0\n0 1 0 0\n"
                                         "0 0 1 0\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n");
        QCOMPARE(cellless, QString(":3: the counts say C = 0: this file lists 4 polygons but no "
                                   "cells, a surface without the 3D cells that bound a 4D solid, "
                                   "so it cannot become a solid"));
        QVERIFY(failure("OFF\n4 4 6\n")
                    .startsWith(
                        ":1: expected the header 4OFF, found 'OFF' (a 3D OFF polyhedron header"));
    }

    void malformedFilesGiveFileLineMessages_data() {
        QTest::addColumn<int>("line"); // 1-based line to replace, 0: none
        QTest::addColumn<QString>("replacement");
        QTest::addColumn<int>("keep"); // keep only this many lines, 0: all
        QTest::addColumn<QString>("append");
        QTest::addColumn<QString>("expected");
        const auto row = [](const char *name, int line, const char *replacement, int keep,
                            const char *append, const char *expected) {
            QTest::newRow(name) << line << QString(replacement) << keep << QString(append)
                                << QString(expected);
        };
        row("wrong header", 1, "4DO 1", 0, "", ":1: expected the header 4OFF, found '4DO'");
        row("five counts", 3, "5 10 10 5 1", 0, "",
            ":3: the counts line has 5 numbers, 4OFF needs 4: V F E C (vertices, faces, edges, "
            "cells)");
        row("count not a number", 3, "5 ten 10 5", 0, "",
            ":3: the counts V F E C must be non-negative integers, found 'ten'");
        row("negative count", 3, "5 10 10 -5", 0, "",
            ":3: the counts V F E C must be non-negative integers, found '-5'");
        row("coordinate not a number", 8, "0 x 0 0", 0, "",
            ":8: vertex 2: coordinate 'x' is not a number");
        row("coordinate nan", 8, "0 nan 0 0", 0, "",
            ":8: vertex 2: coordinate 'nan' is not finite (NaN and infinity are invalid)");
        row("three coordinates", 9, "0 0 1", 0, "",
            ":9: vertex 3 has 3 numbers, a 4OFF vertex has 4 (x y z w)");
        row("face of two vertices", 12, "2 0 1", 0, "",
            ":12: face 0 has 2 vertices, a face needs at least 3");
        row("face shorter than its count", 13, "3 0 1", 0, "",
            ":13: face 1 says 3 vertices but the line has 2 numbers after the count (only a "
            "colour of 1, 3 or 4 numbers may follow the indices)");
        row("face longer than its count", 13, "3 0 1 3 4 2", 0, "",
            ":13: face 1 says 3 vertices but the line has 5 numbers after the count (only a "
            "colour of 1, 3 or 4 numbers may follow the indices)");
        row("face count not a number", 14, "three 0 1 4", 0, "",
            ":14: face 2: the vertex count 'three' is not a non-negative integer");
        row("face index out of range", 15, "3 0 2 5", 0, "",
            ":15: face 3: vertex index 5 is out of range (the file has 5 vertices, numbered from "
            "0)");
        row("face index negative", 15, "3 0 -2 3", 0, "",
            ":15: face 3: vertex index '-2' is not a non-negative integer");
        row("face repeats a vertex", 16, "3 0 2 2", 0, "", ":16: face 4 repeats vertex 2");
        row("cell face out of range", 23, "4 0 1 3 10", 0, "",
            ":23: cell 0: face index 10 is out of range (the file has 10 faces, numbered from 0)");
        row("cell repeats a face", 24, "4 0 2 4 4", 0, "", ":24: cell 1 repeats face 4");
        row("cell of three faces", 25, "3 1 2 5", 0, "",
            ":25: cell 2 has 3 faces, a cell needs at least 4");
        row("face used by one cell", 3, "5 10 10 4", 26, "",
            ":18: face 6 belongs to one cell only (cell 0); in a closed polytope every face is "
            "shared by exactly two cells");
        row("face used by three cells", 27, "4 6 7 8 1", 0, "",
            ":13: face 1 belongs to 3 cells (cells 0, 2, 4); in a closed polytope every face is "
            "shared by exactly two cells");
        row("truncated in the vertices", 0, "", 7, "",
            ":7: end of file after 2 of the 5 vertices the counts announce");
        row("truncated in the cells", 0, "", 26, "",
            ":26: end of file after 4 of the 5 cells the counts announce");
        row("truncated after the header", 0, "", 2, "",
            ":2: end of file after the header, expected the counts V F E C");
        row("content after the cells", 0, "", 0, "3 0 1 2",
            ":28: unexpected content after the last of the 5 cells the counts announce");
        row("empty file", 0, "", 0, "", "");
        // Counts are checked before anything is reserved for them, and a reservation never
        // exceeds what the text can hold (a header claiming 10^12 vertices in 100 bytes).
        row("count of 10^12", 3, "1000000000000 10 10 5", 0, "",
            ":3: the count 1000000000000 is too large");
        row("no vertices", 3, "0 10 10 5", 0, "",
            ":3: the counts say V = 0 and F = 10: cells need faces and faces need vertices");
        row("face not planar", 12, "4 0 1 2 3", 0, "", "");
        row("flat cell", 9, "1 1 0 0", 0, "",
            ":23: cell 0 is degenerate: its vertices lie in one plane");
    }

    void countsTheFileCannotHoldReserveNothingLarge() {
        // Just under the limit of 2^31: 2^31 − 1 vertices of 32 bytes would be 64 GB. With
        // 64 MB of address space to spare the reader must stop at the end of the little file.
        const std::string text = "4OFF\n2147483647 2147483647 0 2147483647\n0 0 0 0\n";
        const test_support::ChildOutcome outcome = test_support::runWithAddressSpaceHeadroom(
            64u << 20, [&]() -> std::string { return failure(text).toStdString(); });
        QVERIFY(outcome.exitedNormally);
        QCOMPARE(QString::fromStdString(outcome.output),
                 QString(":3: end of file after 1 of the 2147483647 vertices the counts announce"));
    }

    void malformedFilesGiveFileLineMessages() {
        QFETCH(int, line);
        QFETCH(QString, replacement);
        QFETCH(int, keep);
        QFETCH(QString, append);
        QFETCH(QString, expected);
        std::vector<std::string> lines = simplexLines();
        if (line > 0)
            lines[line - 1] = replacement.toStdString();
        if (keep > 0)
            lines.resize(keep);
        if (!append.isEmpty())
            lines.push_back(append.toStdString());
        std::string text = joined(lines);
        if (QByteArray(QTest::currentDataTag()) == "empty file") {
            text.clear();
            expected = ":1: the file is empty, expected the header 4OFF";
        }
        if (QByteArray(QTest::currentDataTag()) == "face not planar") {
            // A quad 0 1 2 3 with vertex 3 off the plane of 0, 1, 2 (four vertices of the simplex
            // are never coplanar); the counts stay right, so only the geometry is wrong.
            expected = ":12: face 0 is not planar: vertex";
            QVERIFY(failure(text).startsWith(expected));
            return;
        }
        QCOMPARE(failure(text), expected);
    }

    void everyTruncationAndByteChangeFailsWithAMessageOrGivesAValidMesh() {
        // The L prism prism: nonconvex faces and cells, so every stage of the importer is hit.
        std::vector<Vec3> points;
        std::vector<std::vector<int>> faces;
        polygonPrism(kLShape, points, faces);
        const std::string text = prismText(points, faces, 1.0).text;
        const std::string file = path("fuzz.off");
        std::size_t failures = 0;
        const auto check = [&](const std::string &variant) {
            writeText(file, variant);
            MeshData data = sentinel();
            std::string error;
            if (m_importer->read(file, {}, data, {}, &error)) {
                QVERIFY(validateMesh(std::get<TetMesh4>(data)).valid());
            } else {
                ++failures;
                QVERIFY2(error.rfind(file + ":", 0) == 0, error.c_str());
                QCOMPARE(std::get<TetMesh4>(data).positions, sentinel().positions);
            }
        };
        for (std::size_t size = 0; size < text.size(); size += 3)
            check(text.substr(0, size));
        std::uint32_t state = 12345; // a fixed linear congruential sequence: reproducible
        const auto next = [&state] {
            state = state * 1664525u + 1013904223u;
            return state >> 8;
        };
        const std::string replacements = " 0123456789.-+#\nxe";
        for (int k = 0; k < 400; ++k) {
            std::string variant = text;
            variant[next() % variant.size()] = replacements[next() % replacements.size()];
            check(variant);
        }
        QVERIFY(failures > 400); // nearly every variant is malformed
    }

    void cancelLeavesTheOutputUnchanged() {
        const std::string file = path("cancel.off");
        writeText(file, joined(simplexLines()));
        MeshData data = sentinel();
        std::string error;
        int calls = 0;
        const auto stopLate = [&calls](double fraction) {
            ++calls;
            return fraction < 0.5;
        };
        QVERIFY(!m_importer->read(file, {}, data, stopLate, &error));
        QCOMPARE(QString::fromStdString(error), QString::fromStdString(file + ": cancelled"));
        QVERIFY(calls >= 2);
        QCOMPARE(std::get<TetMesh4>(data).positions, sentinel().positions);
    }

    void missingFileIsAnErrorNamingTheFile() {
        MeshData data = sentinel();
        std::string error;
        const std::string file = path("missing.off");
        QVERIFY(!m_importer->read(file, {}, data, {}, &error));
        QVERIFY2(error.rfind(file + ":", 0) == 0, error.c_str());
        QCOMPARE(std::get<TetMesh4>(data).positions, sentinel().positions);
    }
};

QTEST_GUILESS_MAIN(TestOff4Import)
#include "test_off4_import.moc"
