// The frame pipeline of a skinned shape keeps the rest mesh's prepared topology: over the frames
// of a posed chain, the slice computeFrameGeometry makes of the deformed mesh (prepared as a pose
// of the rest mesh, PreparedMesh::withPositions) is the slice of the same deformed mesh prepared
// from scratch, triangle for triangle and bit for bit, and evaluating and slicing the same
// frames on two threads at once gives the same geometry.
#include "../support/joint_builders.h"
#include "slice_test_util.h"

#include <fourveo/viz/frame_geometry.h>

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/shapes/shapes.h>

#include <QtTest>

#include <thread>

using namespace fourveo;
using namespace fourveo::viz;

namespace {

doc::NodeId addJoint(doc::Scene &scene, const std::string &name, doc::NodeId parent, double ty) {
    return fourveo::test_support::addJointAt(scene, name, parent, Vec4(0.0, ty, 0.0, 0.0));
}

/// A hypersphere stretched along y (10 368 tetrahedra, 11 chunks) bound with bone heat to a
/// chain of five joints that bend in xy and yw, out of phase, over frames 1..12. The shape is
/// moved and turned before the bind, so the pose carries that placement too.
struct Chain {
    doc::Scene scene;
    doc::NodeId shape = doc::kNoNode;

    explicit Chain(doc::SkinMethod method) {
        TetMesh4 mesh = shapes::makeHypersphere(1.0, 6);
        for (Vec4 &p : mesh.positions)
            p.y() *= 2.0;
        auto *import = new doc::ImportMeshCommand(scene, std::move(mesh), "tentacle");
        shape = import->nodeId();
        if (!scene.push(import) ||
            !scene.push(new doc::SetAttributeCommand(scene, shape, doc::Channel::Tx, 0.25)) ||
            !scene.push(new doc::SetAttributeCommand(scene, shape, doc::Channel::Rxz, 15.0)))
            qFatal("shape");
        std::vector<doc::NodeId> joints;
        for (int j = 0; j < 5; ++j)
            joints.push_back(addJoint(scene, "j" + std::to_string(j),
                                      j ? joints.back() : doc::kNoNode, j ? 1.0 : -2.0));
        doc::SkinPtr skin;
        std::string note, error;
        if (!doc::prepareBindSkin(scene, shape, joints, method, 4, skin, &note, &error) ||
            !scene.push(new doc::BindSkinCommand(scene, shape, skin)))
            qFatal("bind: %s", error.c_str());
        std::vector<doc::KeySpec> keys;
        for (int j = 1; j < 5; ++j) {
            keys.push_back({joints[std::size_t(j)], doc::Channel::Rxy, 1.0, 0.0});
            keys.push_back({joints[std::size_t(j)], doc::Channel::Rxy, 12.0, 25.0 - 8.0 * j});
            keys.push_back({joints[std::size_t(j)], doc::Channel::Ryw, 1.0, 0.0});
            keys.push_back({joints[std::size_t(j)], doc::Channel::Ryw, 12.0, 10.0 * j});
        }
        if (!scene.push(new doc::SetKeysCommand(scene, keys)))
            qFatal("keys");
    }
};

FrameGeometryOptions sliceOptions(int threads) {
    FrameGeometryOptions options;
    options.mode = GeometryMode::Slice;
    options.threads = threads;
    return options;
}

} // namespace

class TestVizSkinnedFrame : public QObject {
    Q_OBJECT

private slots:
    void aSkinnedSliceIsTheSliceOfItsDeformedMeshPreparedFromScratch() {
        for (const doc::SkinMethod method : {doc::SkinMethod::Linear, doc::SkinMethod::Rotor}) {
            const Chain chain(method);
            const PreparedMesh &rest = chain.scene.node(chain.shape)->mesh4()->preparedMesh();
            double previousSum = -1;
            for (const double frame : {1.0, 3.0, 5.5, 8.0, 12.0}) {
                const doc::EvaluatedScene evaluated = doc::evaluate(chain.scene, frame);
                QCOMPARE(evaluated.shapes.size(), std::size_t(1));
                const doc::EvaluatedShape &shape = evaluated.shapes[0];
                QVERIFY(shape.skinned);
                const FrameGeometry geometry = computeFrameGeometry(evaluated, sliceOptions(2));
                const TriMesh3 &kept = geometry.objects[0].mesh;
                QVERIFY(!kept.triangles.empty());

                // The pose keeps the rest preparation's order (its topology), where a fresh
                // preparation orders the tetrahedra by the deformed positions.
                const PreparedMesh &pose = shape.mesh->preparedMesh();
                QVERIFY(pose.mesh().tets == rest.mesh().tets);
                QCOMPARE(pose.chunkCount(), rest.chunkCount());

                SliceOptions options;
                options.threads = 2;
                const PreparedMesh fresh(shape.mesh->mesh());
                const TriMesh3 scratch = slice(fresh, evaluated.view * shape.world, options);
                QCOMPARE(kept.positions.size(), scratch.positions.size());
                const double difference = test::canonicalDifference(
                    test::canonicalTriangles(kept), test::canonicalTriangles(scratch));
                QVERIFY2(difference == 0.0,
                         qPrintable(QString("frame %1 differs by %2").arg(frame).arg(difference)));
                // The chain does move from frame to frame (the comparison is not of one pose).
                double sum = 0;
                for (const Vec3 &p : kept.positions)
                    sum += p.x() + 2 * p.y();
                QVERIFY(sum != previousSum);
                previousSum = sum;
            }
        }
    }

    void twoThreadsEvaluatingAndSlicingTheSameFramesAgree() {
        // evaluate() and the pose's preparation run on any thread; the rest mesh's prepared
        // topology is built once for both (here on first use, by whichever thread comes first).
        const Chain chain(doc::SkinMethod::Rotor);
        const std::vector<double> frames{2.0, 4.0, 6.0, 9.0, 11.0};
        std::vector<TriMesh3> first(frames.size()), second(frames.size());
        auto run = [&](std::vector<TriMesh3> &out) {
            FrameGeometry geometry;
            doc::EvaluatedScene evaluated;
            for (std::size_t i = 0; i < frames.size(); ++i) {
                doc::evaluate(chain.scene, frames[i], evaluated);
                computeFrameGeometry(evaluated, sliceOptions(1), geometry);
                out[i] = geometry.objects[0].mesh;
            }
        };
        std::thread other(run, std::ref(second));
        run(first);
        other.join();
        for (std::size_t i = 0; i < frames.size(); ++i) {
            QVERIFY(!first[i].triangles.empty());
            QVERIFY(first[i].positions == second[i].positions);
            QVERIFY(first[i].triangles == second[i].triangles);
        }
    }
};

QTEST_GUILESS_MAIN(TestVizSkinnedFrame)
#include "test_viz_skinned_frame.moc"
