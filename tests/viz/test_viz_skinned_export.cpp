// A skinned shape through the path of an export: evaluate() deforms it, the slicer cuts the
// deformed mesh (in world space, the shape's world matrix not applied twice) and the OBJ frame
// of a bent pose differs from the rest pose while its slice stays a closed, outward mesh; the
// USD layer samples the same deformed slice at each frame.
#include "../support/joint_builders.h"
#include "trimesh_measure.h"

#include <fourveo/viz/frame_geometry.h>
#include <fourveo/viz/obj_frame.h>
#include <fourveo/viz/usd_export.h>

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/evaluate.h>
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/document/value_commands.h>

#include <fourveo/shapes/shapes.h>

#include <QtTest>

#include <cstdio>

using namespace fourveo;
using namespace fourveo::viz;
using fourveo::test::measureTriMesh;
using fourveo::test::TriMeshMeasure;

namespace {

doc::NodeId addJoint(doc::Scene &scene, const std::string &name, doc::NodeId parent, double ty) {
    return fourveo::test_support::addJointAt(scene, name, parent, Vec4(0.0, ty, 0.0, 0.0));
}

struct Exported {
    doc::EvaluatedScene evaluated;
    FrameGeometry geometry;
    std::string text;
};

Exported exportFrame(const doc::Scene &scene, double frame) {
    Exported e;
    e.evaluated = doc::evaluate(scene, frame);
    FrameGeometryOptions options;
    options.mode = GeometryMode::Slice;
    e.geometry = computeFrameGeometry(e.evaluated, options);
    const ObjNames names(scene);
    MaterialLibrary materials;
    materials.add(e.evaluated, names);
    ObjFrameSettings settings;
    settings.program = "Fourveo test";
    settings.source = "skin.fourveo";
    settings.view = "slice at view w = 0";
    if (!appendObjFrame(e.text, scene, e.evaluated, e.geometry, names, materials, settings))
        qFatal("obj frame");
    return e;
}

// The extent a .usda layer gives its first mesh at `frame`: min then max, or empty.
std::vector<double> usdExtentAt(const std::string &usda, int frame) {
    const std::size_t samples = usda.find("extent.timeSamples");
    if (samples == std::string::npos)
        return {};
    const std::string key = "\n            " + std::to_string(frame) + ": [(";
    const std::size_t at = usda.find(key, samples);
    if (at == std::string::npos)
        return {};
    std::vector<double> v(6);
    if (std::sscanf(usda.c_str() + at + key.size(), "%lf, %lf, %lf), (%lf, %lf, %lf", &v[0], &v[1],
                    &v[2], &v[3], &v[4], &v[5]) != 6)
        return {};
    return v;
}

} // namespace

class TestVizSkinnedExport : public QObject {
    Q_OBJECT

private slots:
    void aBentSkinnedShapeExportsDeformedAndClosed() {
        doc::Scene scene;
        auto *import = new doc::ImportMeshCommand(scene, shapes::makeHypercube(2.0), "leg");
        const doc::NodeId leg = import->nodeId();
        QVERIFY(scene.push(import));
        // Moved and turned before the bind: the deformed mesh carries that placement itself.
        QVERIFY(scene.push(new doc::SetAttributeCommand(scene, leg, doc::Channel::Tx, 0.5)));
        QVERIFY(scene.push(new doc::SetAttributeCommand(scene, leg, doc::Channel::Rxz, 20.0)));
        const doc::NodeId hip = addJoint(scene, "hip", doc::kNoNode, -1.0);
        const doc::NodeId knee = addJoint(scene, "knee", hip, 1.0);
        const doc::NodeId ankle = addJoint(scene, "ankle", knee, 1.0);
        const Exported unbound = exportFrame(scene, 1.0);

        doc::SkinPtr skin;
        std::string note, error;
        QVERIFY2(doc::prepareBindSkin(scene, leg, {hip, knee, ankle}, doc::SkinMethod::Rotor, 4,
                                      skin, &note, &error),
                 error.c_str());
        QVERIFY(scene.push(new doc::BindSkinCommand(scene, leg, skin)));
        QVERIFY(scene.push(new doc::SetKeysCommand(
            scene, {{knee, doc::Channel::Rxy, 1.0, 0.0}, {knee, doc::Channel::Rxy, 10.0, 60.0}})));

        // At the bind pose the export is the unbound shape's, to the last digit written.
        const Exported rest = exportFrame(scene, 1.0);
        QCOMPARE(rest.geometry.objects.size(), std::size_t(1));
        QVERIFY(rest.evaluated.shapes[0].skinned);
        const TriMeshMeasure restMeasure = measureTriMesh(rest.geometry.objects[0].mesh);
        const TriMeshMeasure unboundMeasure = measureTriMesh(unbound.geometry.objects[0].mesh);
        QVERIFY(restMeasure.outward());
        QVERIFY(std::abs(restMeasure.volume - unboundMeasure.volume) <= 1e-9);

        const Exported bent = exportFrame(scene, 10.0);
        QVERIFY(bent.text != rest.text);
        const TriMesh3 &slice = bent.geometry.objects[0].mesh;
        QVERIFY(!slice.triangles.empty());
        const TriMeshMeasure measure = measureTriMesh(slice);
        QVERIFY2(measure.watertight, "the bent slice has open edges");
        QVERIFY(measure.outward());
        QVERIFY(std::abs(measure.volume - restMeasure.volume) > 1e-6);
        // The vertex lines themselves moved.
        QVERIFY(bent.text.find("\nv ") != std::string::npos);
        QVERIFY(bent.text.substr(bent.text.find("\nv ")) !=
                rest.text.substr(rest.text.find("\nv ")));
    }
    // USD samples the deformed slice at each frame: the extent written at the bent frame is the
    // bounds of that frame's slice (to float precision), and differs from the rest pose's.
    void aSkinnedShapesUsdSamplesFollowTheDeformation() {
        doc::Scene scene;
        auto *import = new doc::ImportMeshCommand(scene, shapes::makeHypercube(2.0), "leg");
        const doc::NodeId leg = import->nodeId();
        QVERIFY(scene.push(import));
        const doc::NodeId hip = addJoint(scene, "hip", doc::kNoNode, -1.0);
        const doc::NodeId knee = addJoint(scene, "knee", hip, 1.0);
        doc::SkinPtr skin;
        std::string note, error;
        QVERIFY2(doc::prepareBindSkin(scene, leg, {hip, knee}, doc::SkinMethod::Linear, 4, skin,
                                      &note, &error),
                 error.c_str());
        QVERIFY(scene.push(new doc::BindSkinCommand(scene, leg, skin)));
        QVERIFY(scene.push(new doc::SetKeysCommand(
            scene, {{knee, doc::Channel::Rxy, 1.0, 0.0}, {knee, doc::Channel::Rxy, 10.0, 50.0}})));

        UsdExportSettings settings;
        settings.frames = {1.0, 10.0};
        settings.geometry.mode = GeometryMode::Slice;
        settings.program = "Fourveo test";
        const std::string usda = formatUsda(scene, settings, nullptr, &error);
        QVERIFY2(!usda.empty(), error.c_str());
        const std::vector<double> rest = usdExtentAt(usda, 1), bent = usdExtentAt(usda, 10);
        QCOMPARE(rest.size(), std::size_t(6));
        QCOMPARE(bent.size(), std::size_t(6));
        QVERIFY(rest != bent);

        const Exported frame10 = exportFrame(scene, 10.0);
        QCOMPARE(frame10.geometry.objects.size(), std::size_t(1));
        const TriMesh3 &slice = frame10.geometry.objects[0].mesh;
        QVERIFY(!slice.positions.empty());
        Vec3 lo = slice.positions[0], hi = lo;
        for (const Vec3 &p : slice.positions) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
        for (int a = 0; a < 3; ++a) {
            QVERIFY2(std::abs(bent[a] - lo[a]) <= 1e-5, qPrintable(QString::number(bent[a])));
            QVERIFY2(std::abs(bent[3 + a] - hi[a]) <= 1e-5,
                     qPrintable(QString::number(bent[3 + a])));
        }
    }
};

QTEST_GUILESS_MAIN(TestVizSkinnedExport)
#include "test_viz_skinned_export.moc"
