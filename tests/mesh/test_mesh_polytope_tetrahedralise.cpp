// The one tetrahedraliser of 4-polytopes given by vertices, faces and cells (the 4OFF importer's
// and the polytope generators'): analytic 4-volumes and boundary 3-volumes of the tesseract, the
// 4-simplex and the 24-cell, a watertight outward boundary whatever way the loops run, no vertex
// added for a convex polytope, and located refusals.
#include "solid_check.h"

#include <fourveo/math/vector4.h>
#include <fourveo/mesh/polytope_tetrahedralise.h>

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace fourveo;

namespace {

// The unit tesseract [0, 1]⁴: vertex i has coordinate k = 1 where bit k of i is set. Its 24
// squares, each once, and 8 cubes; every other square's loop is reversed, since a file may run
// them either way.
Polytope4 unitTesseract() {
    Polytope4 p;
    for (Index i = 0; i < 16; ++i)
        p.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1, (i >> 3) & 1);
    std::map<std::vector<Index>, Index> faceIndex;
    for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
            for (Index rest = 0; rest < 16; ++rest) {
                if (rest & ((1u << a) | (1u << b)))
                    continue;
                std::vector<Index> loop{rest, rest | (1u << a), rest | (1u << a) | (1u << b),
                                        rest | (1u << b)};
                if (p.faces.size() % 2)
                    std::reverse(loop.begin(), loop.end());
                std::vector<Index> key = loop;
                std::sort(key.begin(), key.end());
                faceIndex[key] = static_cast<Index>(p.faces.size());
                p.faces.push_back(loop);
            }
    for (int axis = 0; axis < 4; ++axis)
        for (Index side : {0u, 1u}) {
            std::vector<Index> cell;
            for (const auto &[key, f] : faceIndex) {
                const bool inCell = std::all_of(
                    key.begin(), key.end(), [&](Index v) { return ((v >> axis) & 1u) == side; });
                if (inCell)
                    cell.push_back(f);
            }
            p.cells.push_back(cell);
        }
    return p;
}

// The corner 4-simplex 0, e1, e2, e3, e4: 10 triangles, 5 tetrahedral cells.
Polytope4 cornerSimplex() {
    Polytope4 p;
    p.vertices = {Vec4::Zero(), Vec4::Unit(0), Vec4::Unit(1), Vec4::Unit(2), Vec4::Unit(3)};
    std::map<std::vector<Index>, Index> faceIndex;
    for (Index a = 0; a < 5; ++a)
        for (Index b = a + 1; b < 5; ++b)
            for (Index c = b + 1; c < 5; ++c) {
                faceIndex[{a, b, c}] = static_cast<Index>(p.faces.size());
                p.faces.push_back({a, b, c});
            }
    for (Index omitted = 0; omitted < 5; ++omitted) {
        std::vector<Index> cell;
        for (const auto &[key, f] : faceIndex)
            if (std::find(key.begin(), key.end(), omitted) == key.end())
                cell.push_back(f);
        p.cells.push_back(cell);
    }
    return p;
}

// The 24-cell with the 24 vertices (±1, ±1, 0, 0) in every order (edge √2): its 24 octahedral
// cells lie on the hyperplanes n·x = 1 for n = ±e_i and (±½, ±½, ±½, ±½), and an octahedron's
// faces are its edge-length triangles.
Polytope4 icositetrachoron() {
    Polytope4 p;
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            for (double si : {-1.0, 1.0})
                for (double sj : {-1.0, 1.0}) {
                    Vec4 v = Vec4::Zero();
                    v[i] = si;
                    v[j] = sj;
                    p.vertices.push_back(v);
                }
    std::vector<Vec4> normals;
    for (int i = 0; i < 4; ++i)
        for (double s : {-1.0, 1.0})
            normals.push_back(s * Vec4::Unit(i));
    for (int signs = 0; signs < 16; ++signs)
        normals.emplace_back(signs & 1 ? 0.5 : -0.5, signs & 2 ? 0.5 : -0.5, signs & 4 ? 0.5 : -0.5,
                             signs & 8 ? 0.5 : -0.5);
    std::map<std::vector<Index>, Index> faceIndex;
    for (const Vec4 &n : normals) {
        std::vector<Index> members;
        for (Index v = 0; v < p.vertices.size(); ++v)
            if (std::abs(n.dot(p.vertices[v]) - 1.0) < 1e-12)
                members.push_back(v);
        std::vector<Index> cell;
        for (std::size_t a = 0; a < members.size(); ++a)
            for (std::size_t b = a + 1; b < members.size(); ++b)
                for (std::size_t c = b + 1; c < members.size(); ++c) {
                    const Vec4 &pa = p.vertices[members[a]], &pb = p.vertices[members[b]],
                               &pc = p.vertices[members[c]];
                    const auto edge = [](const Vec4 &x, const Vec4 &y) {
                        return std::abs((x - y).squaredNorm() - 2.0) < 1e-12;
                    };
                    if (!edge(pa, pb) || !edge(pb, pc) || !edge(pa, pc))
                        continue;
                    const std::vector<Index> key{members[a], members[b], members[c]};
                    const auto [it, added] =
                        faceIndex.emplace(key, static_cast<Index>(p.faces.size()));
                    if (added)
                        p.faces.push_back(key);
                    cell.push_back(it->second);
                }
        p.cells.push_back(cell);
    }
    return p;
}

TetMesh4 tetrahedralise(const Polytope4 &polytope) {
    TetMesh4 mesh;
    std::string error;
    const bool ok = tetrahedralisePolytope(polytope, "test.4off", mesh, &error);
    if (!ok)
        qWarning("%s", error.c_str());
    return mesh;
}

// The boundary's 3-volume: the sum of the tetrahedra's.
double boundaryVolume(const TetMesh4 &mesh) {
    double total = 0.0;
    for (const Tet &t : mesh.tets) {
        const Vec4 &p = mesh.positions[t[0]];
        total +=
            cross4(mesh.positions[t[1]] - p, mesh.positions[t[2]] - p, mesh.positions[t[3]] - p)
                .norm() /
            6.0;
    }
    return total;
}

// Every tetrahedron of each mesh cell starts at that cell's lowest vertex: the cells were pulled.
bool everyCellIsConedFromItsLowestVertex(const TetMesh4 &mesh) {
    for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
        Index lowest = ~Index(0);
        for (Index i = mesh.cellOffsets[c]; i < mesh.cellOffsets[c + 1]; ++i)
            for (Index v : mesh.tets[mesh.cellTets[i]])
                lowest = std::min(lowest, v);
        for (Index i = mesh.cellOffsets[c]; i < mesh.cellOffsets[c + 1]; ++i)
            if (mesh.tets[mesh.cellTets[i]][0] != lowest)
                return false;
    }
    return true;
}

std::set<std::pair<Index, Index>> faceEdges(const Polytope4 &polytope) {
    std::set<std::pair<Index, Index>> edges;
    for (const std::vector<Index> &loop : polytope.faces)
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const Index a = loop[k], b = loop[(k + 1) % loop.size()];
            edges.insert({std::min(a, b), std::max(a, b)});
        }
    return edges;
}

} // namespace

class TestMeshPolytopeTetrahedralise : public QObject {
    Q_OBJECT
private slots:
    void unitTesseractIsAWatertightOutwardSolidOfVolume1() {
        const Polytope4 polytope = unitTesseract();
        QCOMPARE(polytope.faces.size(), std::size_t(24));
        const TetMesh4 mesh = tetrahedralise(polytope);
        FOURVEO_VERIFY_SOLID(mesh, 1.0);
        // Eight unit cubes bound it, each pulled from a corner into 6 tetrahedra.
        QVERIFY(std::abs(boundaryVolume(mesh) - 8.0) < 1e-12);
        QCOMPARE(mesh.tetCount(), std::size_t(48));
        QCOMPARE(mesh.cellCount(), std::size_t(8));
        for (std::size_t c = 0; c < 8; ++c)
            QCOMPARE(mesh.cellOffsets[c + 1] - mesh.cellOffsets[c], Index(6));
    }

    void convexPolytopesKeepTheirVerticesAndArePulled() {
        for (const Polytope4 &polytope : {unitTesseract(), cornerSimplex(), icositetrachoron()}) {
            const TetMesh4 mesh = tetrahedralise(polytope);
            QCOMPARE(mesh.positions, polytope.vertices); // no centre added
            QVERIFY(everyCellIsConedFromItsLowestVertex(mesh));
            QCOMPARE(mesh.cellCount(), polytope.cells.size());
        }
    }

    void featureEdgesAreTheFaceEdgesEachOnceInOrder() {
        const Polytope4 polytope = unitTesseract();
        const TetMesh4 mesh = tetrahedralise(polytope);
        const std::set<std::pair<Index, Index>> edges = faceEdges(polytope);
        QCOMPARE(edges.size(), std::size_t(32));
        QCOMPARE(mesh.polylineCount(), edges.size());
        std::size_t l = 0;
        for (const auto &[a, b] : edges) {
            QCOMPARE(mesh.polylineVertices[mesh.polylineOffsets[l]], a);
            QCOMPARE(mesh.polylineVertices[mesh.polylineOffsets[l] + 1], b);
            ++l;
        }
    }

    void cornerSimplexHasVolumeOneTwentyFourth() {
        const TetMesh4 mesh = tetrahedralise(cornerSimplex());
        FOURVEO_VERIFY_SOLID(mesh, 1.0 / 24.0);
        QCOMPARE(mesh.tetCount(), std::size_t(5)); // each cell is one tetrahedron
        // Four right tetrahedra of 1/6 and the regular one of edge √2, 1/3.
        QVERIFY(std::abs(boundaryVolume(mesh) - 1.0) < 1e-12);
    }

    void icositetrachoronHasVolume8AndBoundary32() {
        const Polytope4 polytope = icositetrachoron();
        QCOMPARE(polytope.faces.size(), std::size_t(96));
        const TetMesh4 mesh = tetrahedralise(polytope);
        // 2a⁴ for edge a = √2; 24 regular octahedra of (√2/3)a³ = 4/3.
        FOURVEO_VERIFY_SOLID(mesh, 8.0);
        QVERIFY(std::abs(boundaryVolume(mesh) - 32.0) < 1e-12);
    }

    void theOrientationDoesNotDependOnTheInputsOrderOrLoopDirections() {
        Polytope4 polytope = icositetrachoron();
        std::reverse(polytope.cells.begin(), polytope.cells.end());
        for (std::size_t f = 0; f < polytope.faces.size(); f += 3)
            std::reverse(polytope.faces[f].begin(), polytope.faces[f].end());
        for (std::vector<Index> &cell : polytope.cells)
            std::rotate(cell.begin(), cell.begin() + 1, cell.end());
        FOURVEO_VERIFY_SOLID(tetrahedralise(polytope), 8.0);
    }

    void aScaledAndMovedPolytopeScalesItsVolume() {
        Polytope4 polytope = unitTesseract();
        for (Vec4 &v : polytope.vertices)
            v = 3.0 * v + Vec4(-10, 4, 0.5, 1e3);
        FOURVEO_VERIFY_SOLID(tetrahedralise(polytope), 81.0, 1e-9);
    }

    void anOpenPolytopeIsRefusedAtTheFacesLineAndTheOutputKept() {
        Polytope4 polytope = cornerSimplex();
        polytope.cells.pop_back();
        polytope.faceLines.resize(polytope.faces.size());
        for (std::size_t f = 0; f < polytope.faceLines.size(); ++f)
            polytope.faceLines[f] = 20 + f;
        TetMesh4 mesh;
        mesh.positions.push_back(Vec4(7, 7, 7, 7));
        std::string error;
        QVERIFY(!tetrahedralisePolytope(polytope, "open.4off", mesh, &error));
        QVERIFY2(QString::fromStdString(error).startsWith("open.4off:20: face 0 belongs to one "
                                                          "cell only"),
                 error.c_str());
        QCOMPARE(mesh.positions.size(), std::size_t(1));
    }

    void aBentFaceIsRefusedWithoutALineWhenNoneIsKnown() {
        Polytope4 polytope = unitTesseract();
        polytope.vertices[15] += Vec4(0, 0, 0, 0.1);
        TetMesh4 mesh;
        std::string error;
        QVERIFY(!tetrahedralisePolytope(polytope, "bent", mesh, &error));
        QVERIFY2(QString::fromStdString(error).contains(
                     QRegularExpression("^bent: face [0-9]+ is not planar: vertex [0-9]+ lies")),
                 error.c_str());
    }
};

QTEST_APPLESS_MAIN(TestMeshPolytopeTetrahedralise)
#include "test_mesh_polytope_tetrahedralise.moc"
