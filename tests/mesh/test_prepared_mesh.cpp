// PreparedMesh: the reordering keeps geometry and every attribute consistent, unique edges are
// numbered once, smoothness per edge, and the chunk tables (owned ranges, foreign lists, local
// indices, bounding boxes) describe the mesh exactly, and a pose (withPositions) shares the
// topology and slices as the posed mesh prepared from scratch.
#include "prepared_mesh_data.h"
#include "slice_test_util.h"

#include <fourveo/math/vector4.h>
#include <fourveo/mesh/prepared_bounds.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/mesh/validate.h>
#include <fourveo/shapes/shapes.h>

#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using namespace fourveo;

namespace {

/// A per-vertex value that identifies the vertex by its position.
Vec3 tagOf(const Vec4 &p) {
    return Vec3(p.x() + 2 * p.w(), p.y() - p.z(), p.sum());
}
Rgba8 colorOf(const Vec4 &p) {
    return {
        static_cast<std::uint8_t>(100 + 10 * p.x()), static_cast<std::uint8_t>(100 + 10 * p.y()),
        static_cast<std::uint8_t>(100 + 10 * p.z()), static_cast<std::uint8_t>(100 + 10 * p.w())};
}
Vec4 centroid(const TetMesh4 &m, std::size_t t) {
    Vec4 c = Vec4::Zero();
    for (Index v : m.tets[t])
        c += m.positions[v];
    return c / 4;
}
std::int32_t materialOf(const Vec4 &c) {
    return static_cast<std::int32_t>(std::lround(100 * (c.sum() + 8)));
}

/// A smooth bend of the hypersphere, stronger with `amount`: y curls the xy plane and the yw
/// plane, as a skinned tentacle does, and x stretches (no rigid motion, which would keep the
/// shape of every box).
Vec4 bent(const Vec4 &p, double amount) {
    const double a = amount * p.y(), b = 0.6 * amount * p.y() * p.y();
    Vec4 q(std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y(),
           p.z(), p.w());
    const double y = q.y();
    q.y() = std::cos(b) * y - std::sin(b) * q.w();
    q.w() = std::sin(b) * y + std::cos(b) * q.w();
    q.x() *= 1.0 + 0.3 * amount;
    return q;
}

} // namespace

class PreparedMeshTest : public QObject {
    Q_OBJECT
private slots:
    void reorderingKeepsGeometryAndAttributesTogether() {
        TetMesh4 mesh = shapes::makeHypersphere(1.0, 5);
        for (const Vec4 &p : mesh.positions) {
            mesh.texcoords.push_back(tagOf(p));
            mesh.colors.push_back(colorOf(p));
        }
        for (std::size_t t = 0; t < mesh.tetCount(); ++t) {
            mesh.tetMaterial.push_back(materialOf(centroid(mesh, t)));
            mesh.tetColors.push_back(colorOf(centroid(mesh, t)));
        }
        const MeshReport before = validateMesh(mesh);
        const std::size_t cells = mesh.cellCount(), polylines = mesh.polylineCount();
        const PreparedMesh prepared(mesh);
        const TetMesh4 &m = prepared.mesh();

        QCOMPARE(m.vertexCount(), mesh.vertexCount());
        QCOMPARE(m.tetCount(), mesh.tetCount());
        QVERIFY(m.tets != mesh.tets); // actually reordered
        const MeshReport after = validateMesh(m);
        QVERIFY(after.valid());
        QVERIFY(std::abs(after.volume - before.volume) < 1e-12 * before.volume);
        for (std::size_t v = 0; v < m.vertexCount(); ++v) {
            QVERIFY((m.texcoords[v] - tagOf(m.positions[v])).norm() == 0);
            QVERIFY(m.colors[v] == colorOf(m.positions[v]));
            QVERIFY((m.normals[v] - m.positions[v].normalized()).norm() < 1e-12); // radial
        }
        for (std::size_t t = 0; t < m.tetCount(); ++t) {
            QCOMPARE(m.tetMaterial[t], materialOf(centroid(m, t)));
            QVERIFY(m.tetColors[t] == colorOf(centroid(m, t)));
        }
        // Cells: same count, and each still groups tetrahedra of one sub-cube (one 3-flat up to
        // the radial push: all normals within a small angle of each other).
        QCOMPARE(m.cellCount(), cells);
        QCOMPARE(m.cellTets.size(), mesh.cellTets.size());
        for (std::size_t c = 0; c < m.cellCount(); ++c) {
            const Vec4 n0 = m.tetNormal(m.cellTets[m.cellOffsets[c]]).normalized();
            for (Index i = m.cellOffsets[c]; i < m.cellOffsets[c + 1]; ++i)
                QVERIFY(m.tetNormal(m.cellTets[i]).normalized().dot(n0) > 0.9);
        }
        // Polylines: same vertices by position.
        QCOMPARE(m.polylineCount(), polylines);
        for (std::size_t i = 0; i < m.polylineVertices.size(); ++i)
            QVERIFY((m.positions[m.polylineVertices[i]] - mesh.positions[mesh.polylineVertices[i]])
                        .norm() == 0);
    }

    void tesseractHas64UniqueEdgesWithCreasesOnCellBoundaries() {
        const PreparedMesh prepared(shapes::makeHypercube(2.0));
        const PreparedMeshData &d = prepared.data();
        // 32 edges of the tesseract, 24 square-face diagonals, 8 cube diagonals.
        QCOMPARE(prepared.edgeCount(), std::size_t(64));
        int crease = 0, smooth = 0;
        for (std::size_t e = 0; e < d.edges.size(); ++e) {
            const Vec4 dir = d.mesh.positions[d.edges[e][1]] - d.mesh.positions[d.edges[e][0]];
            const int axes = static_cast<int>((dir.array().abs() > 0).count());
            // Edges on the tesseract's 2-faces (1 or 2 axes) lie between cells: normals 90° apart.
            if (axes <= 2) {
                QVERIFY(std::abs(d.edgeMinCos[e]) < 1e-6f);
                ++crease;
            } else { // cube diagonals run inside one cell
                QCOMPARE(d.edgeMinCos[e], 1.0f);
                ++smooth;
            }
        }
        QCOMPARE(crease, 56);
        QCOMPARE(smooth, 8);
    }

    void chunkTablesDescribeTheMeshExactly() {
        const PreparedMesh prepared(shapes::makeHypercubeGrid(4, 4, 4, 4, 1.0, 1.5));
        const PreparedMeshData &d = prepared.data();
        const TetMesh4 &m = d.mesh;
        QVERIFY(d.chunks.size() > 10);
        QCOMPARE(prepared.chunkCount(), d.chunks.size());
        // Edge endpoints and per-tetrahedron edge ids agree.
        std::set<std::pair<Index, Index>> unique;
        Index nextVertex = 0, nextEdge = 0;
        for (std::size_t c = 0; c < d.chunks.size(); ++c) {
            const MeshChunk &ch = d.chunks[c];
            QCOMPARE(ch.vertexBegin, nextVertex);
            QCOMPARE(ch.edgeBegin, nextEdge);
            nextVertex = ch.vertexEnd;
            nextEdge = ch.edgeEnd;
            for (Index t = ch.tetBegin; t < ch.tetEnd; ++t) {
                for (int j = 0; j < 4; ++j) {
                    const Index g = d.globalVertex(ch, d.localTetVertices[t][j]);
                    QCOMPARE(g, m.tets[t][j]);
                    // Foreign vertices were first used by an earlier chunk.
                    if (d.localTetVertices[t][j] >= ch.ownedVertexCount())
                        QVERIFY(g < ch.vertexBegin);
                    const Vec4 &p = m.positions[g];
                    for (int a = 0; a < 4; ++a)
                        QVERIFY(p[a] >= ch.box.lo[a] && p[a] <= ch.box.hi[a]);
                }
                for (int s = 0; s < 6; ++s) {
                    const Index e = d.globalEdge(ch, d.localTetEdges[t][s]);
                    const Index a = m.tets[t][kEdgeSlot[s][0]], b = m.tets[t][kEdgeSlot[s][1]];
                    QCOMPARE(d.edges[e][0], std::min(a, b));
                    QCOMPARE(d.edges[e][1], std::max(a, b));
                    unique.insert({std::min(a, b), std::max(a, b)});
                }
            }
            for (Index f = ch.foreignEdgeBegin; f < ch.foreignEdgeEnd; ++f) {
                const MeshChunk &owner = d.chunks[d.foreignEdgeOwner[f]];
                QVERIFY(d.foreignEdgeOwner[f] < c);
                QVERIFY(d.foreignEdges[f] >= owner.edgeBegin && d.foreignEdges[f] < owner.edgeEnd);
            }
        }
        QCOMPARE(nextVertex, Index(m.vertexCount()));
        QCOMPARE(std::size_t(nextEdge), d.edges.size());
        QCOMPARE(unique.size(), d.edges.size());
        QCOMPARE(d.edges.size(), std::size_t(256 * 64));
    }

    void spatialOrderMakesBlocksAndChunksCompact() {
        // 4⁴ tesseracts (edge 1, spacing 1.5; the grid spans half extent 2.75) in a random
        // order. After preparation a block of 32 tetrahedra lies within one or two neighbouring
        // tesseracts (half extent 0.5 or 1.25 per axis), and a chunk of 1024 (21 tesseracts) within
        // a few per axis, never the whole grid.
        TetMesh4 mesh = shapes::makeHypercubeGrid(4, 4, 4, 4, 1.0, 1.5);
        std::mt19937 rng(1);
        std::shuffle(mesh.tets.begin(), mesh.tets.end(), rng);
        mesh.cellOffsets.clear();
        mesh.cellTets.clear();
        const PreparedMesh prepared(std::move(mesh));
        auto meanHalfExtent = [](const std::vector<Box4> &boxes) {
            double sum = 0;
            for (const Box4 &b : boxes)
                for (int a = 0; a < 4; ++a)
                    sum += 0.5 * (b.hi[a] - b.lo[a]);
            return sum / boxes.size() / 4;
        };
        std::vector<Box4> chunkBoxes;
        for (const MeshChunk &ch : prepared.data().chunks)
            chunkBoxes.push_back(ch.box);
        const double block = meanHalfExtent(prepared.data().blocks);
        const double chunk = meanHalfExtent(chunkBoxes);
        QVERIFY2(block < 0.9, qPrintable(QString("mean block half extent %1").arg(block)));
        QVERIFY2(chunk < 2.0, qPrintable(QString("mean chunk half extent %1").arg(chunk)));
    }

    void badIndicesAndInconsistentArraysAreDroppedNotFatal() {
        TetMesh4 mesh = shapes::makeHypercube(2.0);
        mesh.tets.push_back({0, 1, 2, 99}); // past the vertex array
        mesh.positions.push_back(Vec4(0, std::nan(""), 0, 0));
        mesh.tets.push_back({0, 1, 2, 16}); // a vertex that is no point
        mesh.normals.resize(3);             // wrong length: ignored
        mesh.tetColors.resize(5);
        mesh.addCell({0, 48, 1000});
        mesh.addPolyline({0, 77});
        const PreparedMesh prepared(std::move(mesh));
        const TetMesh4 &m = prepared.mesh();
        QCOMPARE(m.tetCount(), std::size_t(48));
        QCOMPARE(prepared.droppedTetCount(), std::size_t(2));
        QVERIFY(m.normals.empty());
        QVERIFY(m.tetColors.empty());
        QCOMPARE(m.cellCount(), std::size_t(9));
        QCOMPARE(m.cellOffsets.back() - m.cellOffsets[8], Index(1)); // only tetrahedron 0 is left
        QCOMPARE(m.polylineCount(), std::size_t(32));
        const MeshReport report = validateMesh(m);
        QVERIFY(report.closed && report.oriented && report.invalidIndices == 0);
        QVERIFY(slice(prepared, Mat5::Identity()).triangles.size() > 0);
    }

    void aPoseSharesTheTopologyAndSlicesAsThePosedMeshPreparedAfresh() {
        TetMesh4 rest = shapes::makeHypersphere(1.0, 6);
        for (const Vec4 &p : rest.positions)
            rest.texcoords.push_back(tagOf(p));
        const PreparedMesh prepared(rest);
        std::mt19937 rng(4);
        for (const double amount : {0.0, 0.4, 1.1, 2.5}) {
            TetMesh4 posed = rest;
            for (Vec4 &p : posed.positions)
                p = bent(p, amount);
            posed.normals.clear();
            const PreparedMesh pose = prepared.withPositions(posed.positions);
            const PreparedMeshData &d = pose.data(), &r = prepared.data();
            // The topology is the rest preparation's own tables, not a copy.
            QCOMPARE(d.localTetVertices.data(), r.localTetVertices.data());
            QCOMPARE(d.localTetEdges.data(), r.localTetEdges.data());
            QCOMPARE(d.foreignVertices.data(), r.foreignVertices.data());
            QCOMPARE(d.edges.data(), r.edges.data());
            QVERIFY(d.mesh.tets == r.mesh.tets);
            QVERIFY(d.mesh.texcoords == r.mesh.texcoords);
            QVERIFY(d.mesh.normals.empty());
            // Positions in the prepared order, and each chunk's box exactly its vertices' box.
            for (std::size_t v = 0; v < d.mesh.vertexCount(); ++v)
                QVERIFY(d.mesh.positions[v] == posed.positions[r.sourceVertex[v]]);
            for (const MeshChunk &ch : d.chunks) {
                Vec4 lo = Vec4::Constant(INFINITY), hi = Vec4::Constant(-INFINITY);
                for (Index t = ch.tetBegin; t < ch.tetEnd; ++t)
                    for (Index v : d.mesh.tets[t]) {
                        lo = lo.cwiseMin(d.mesh.positions[v]);
                        hi = hi.cwiseMax(d.mesh.positions[v]);
                    }
                for (int a = 0; a < 4; ++a) {
                    QCOMPARE(ch.box.lo[a], lo[a]);
                    QCOMPARE(ch.box.hi[a], hi[a]);
                }
            }
            const PreparedMesh fresh(posed);
            Vec4 lo, hi, freshLo, freshHi;
            preparedBounds(pose, lo, hi);
            preparedBounds(fresh, freshLo, freshHi);
            QVERIFY(lo == freshLo && hi == freshHi);
            // Slices under turned views, with and without normals and texcoords, at several
            // hyperplanes: the same triangles, bit for bit, in another order.
            for (int k = 0; k < 4; ++k) {
                Mat5 view = Mat5::Identity();
                view.topLeftCorner<4, 4>() = test::randomRotation(rng);
                view(3, 4) = 0.1 * k;
                SliceOptions options;
                options.w = 0.15 * (k - 1);
                options.normals = k % 2 == 0;
                options.threads = k % 3;
                const TriMesh3 a = slice(pose, view, options), b = slice(fresh, view, options);
                QVERIFY(!a.triangles.empty());
                QCOMPARE(a.positions.size(), b.positions.size());
                QCOMPARE(a.triangles.size(), b.triangles.size());
                const auto ca = test::canonicalTriangles(a), cb = test::canonicalTriangles(b);
                const double difference = test::canonicalDifference(ca, cb);
                QVERIFY2(difference == 0.0, qPrintable(QString("bend %1 view %2: differs by %3")
                                                           .arg(amount)
                                                           .arg(k)
                                                           .arg(difference)));
            }
        }
    }

    void aPoseOfAnotherVertexCountIsEmptyAndOneWithNaNDropsItsTetrahedra() {
        const TetMesh4 rest = shapes::makeHypercube(2.0);
        const PreparedMesh prepared(rest);
        std::vector<Vec4> fewer(rest.positions.begin(), rest.positions.end() - 1);
        QCOMPARE(prepared.withPositions(fewer).mesh().tetCount(), std::size_t(0));
        std::vector<Vec4> broken = rest.positions;
        broken[3] = Vec4(0, std::nan(""), 0, 0);
        TetMesh4 posed = rest;
        posed.positions = broken;
        const PreparedMesh pose = prepared.withPositions(broken), fresh(posed);
        QVERIFY(pose.droppedTetCount() > 0);
        QCOMPARE(pose.mesh().tetCount(), fresh.mesh().tetCount());
        QVERIFY(test::canonicalTriangles(slice(pose, Mat5::Identity())) ==
                test::canonicalTriangles(slice(fresh, Mat5::Identity())));
        // Its vertex order is still told against the rest mesh: a later pose of it fits.
        const PreparedMesh again = pose.withPositions(rest.positions);
        QCOMPARE(again.mesh().vertexCount(), rest.vertexCount());
    }

    void emptyMeshPreparesToNothing() {
        const PreparedMesh empty{TetMesh4{}};
        QCOMPARE(empty.chunkCount(), std::size_t(0));
        QCOMPARE(empty.edgeCount(), std::size_t(0));
        const PreparedMesh byDefault;
        QCOMPARE(byDefault.mesh().tetCount(), std::size_t(0));
    }
};

QTEST_APPLESS_MAIN(PreparedMeshTest)
#include "test_prepared_mesh.moc"
