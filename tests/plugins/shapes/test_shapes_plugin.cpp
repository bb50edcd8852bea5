// The shapes plugin as the host sees it: loaded by the registry, its generators with declared
// parameters whose defaults resolve, and output identical to the core functions.
#include <fourveo/mesh/validate.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/shapes/shapes.h>

#include <QtTest>

#include <algorithm>

using namespace fourveo;

namespace {

const std::vector<std::string> kIds{"hypercube", "hypersphere",    "hypercrystal", "5-cell",
                                    "16-cell",   "24-cell",        "duoprism",     "120-cell",
                                    "600-cell",  "hypercube-grid", "duocylinder",  "spherinder",
                                    "cubinder",  "tiger",          "spheritorus",  "torisphere"};

sdk::ResolvedParameters resolve(const sdk::ShapeGenerator &generator,
                                const sdk::ParameterValues &values = {}) {
    sdk::ResolvedParameters resolved;
    std::string error;
    if (!sdk::resolveParameters(generator.parameters(), values, resolved, &error))
        qWarning("%s", error.c_str());
    return resolved;
}

} // namespace

class TestShapesPlugin : public QObject {
    Q_OBJECT
    sdk::PluginRegistry m_registry;

private slots:
    void initTestCase() { m_registry.loadFrom({FOURVEO_SHAPES_PLUGIN_DIR}); }

    void registryLoadsThePluginWithItsGenerators() {
        const auto &plugins = m_registry.plugins();
        const auto it = std::find_if(plugins.begin(), plugins.end(),
                                     [](const sdk::PluginInfo &p) { return p.id == "shapes"; });
        QVERIFY(it != plugins.end());
        QVERIFY2(it->loaded, it->error.c_str());
        QCOMPARE(it->name, std::string("Shapes"));
        std::vector<std::string> ids = it->shapeGenerators;
        std::vector<std::string> expected = kIds;
        std::sort(ids.begin(), ids.end());
        std::sort(expected.begin(), expected.end());
        QVERIFY(std::includes(ids.begin(), ids.end(), expected.begin(), expected.end()));
    }
    void everyGeneratorDeclaresLabelledRangedParameters() {
        for (const std::string &id : kIds) {
            const sdk::ShapeGenerator *g = m_registry.shapeGenerator(id);
            QVERIFY2(g, id.c_str());
            QCOMPARE(g->id(), id);
            QVERIFY(!g->label().empty());
            QVERIFY(!g->description().empty());
            QVERIFY(!g->parameters().empty());
            for (const sdk::ParameterSpec &p : g->parameters()) {
                QVERIFY(!p.id.empty());
                QVERIFY(!p.label.empty());
                QVERIFY(!p.description.empty());
                QVERIFY(p.type == sdk::ParameterType::Double || p.type == sdk::ParameterType::Int);
                QVERIFY(p.minimum > 0.0);
                QVERIFY(p.minimum < p.maximum);
                QVERIFY(p.minimum <= p.defaultValue && p.defaultValue <= p.maximum);
            }
        }
    }
    void parameterIdsAreTheDocumentedOnes() {
        auto idsOf = [this](const std::string &generator) {
            std::vector<std::string> ids;
            for (const sdk::ParameterSpec &p : m_registry.shapeGenerator(generator)->parameters())
                ids.push_back(p.id);
            return ids;
        };
        QCOMPARE(idsOf("hypercube"), std::vector<std::string>{"size"});
        QCOMPARE(idsOf("hypersphere"), (std::vector<std::string>{"radius", "segments"}));
        QCOMPARE(idsOf("hypercrystal"), (std::vector<std::string>{"edge", "height"}));
        QCOMPARE(idsOf("5-cell"), std::vector<std::string>{"circumradius"});
        QCOMPARE(idsOf("16-cell"), std::vector<std::string>{"circumradius"});
        QCOMPARE(idsOf("24-cell"), std::vector<std::string>{"scale"});
    }
    void defaultsGiveValidShapesWithTheCoreVolumes() {
        const std::vector<std::pair<std::string, TetMesh4>> core{
            {"hypercube", shapes::makeHypercube()},
            {"hypersphere", shapes::makeHypersphere()},
            {"hypercrystal", shapes::makeHypercrystal()},
            {"5-cell", shapes::makePentachoron()},
            {"16-cell", shapes::makeHexadecachoron()},
            {"24-cell", shapes::makeIcositetrachoron()}};
        for (const auto &[id, expected] : core) {
            const sdk::ShapeGenerator *g = m_registry.shapeGenerator(id);
            QVERIFY(g);
            TetMesh4 mesh;
            std::string error;
            QVERIFY2(g->generate(resolve(*g), mesh, &error), error.c_str());
            const MeshReport r = validateMesh(mesh);
            QVERIFY2(r.valid(), id.c_str());
            QCOMPARE(mesh.positions, expected.positions);
            QCOMPARE(mesh.tets, expected.tets);
            QCOMPARE(mesh.cellCount(), expected.cellCount());
            QCOMPARE(mesh.polylineCount(), expected.polylineCount());
        }
    }
    void parametersReachTheGenerator() {
        const sdk::ShapeGenerator *g = m_registry.shapeGenerator("hypersphere");
        TetMesh4 mesh;
        QVERIFY(g->generate(resolve(*g, {{"radius", "2"}, {"segments", "3"}}), mesh, nullptr));
        QCOMPARE(mesh.tetCount(), std::size_t(48 * 27));
        QCOMPARE(mesh.positions[0].norm(), 2.0);

        const sdk::ShapeGenerator *cube = m_registry.shapeGenerator("hypercube");
        QVERIFY(cube->generate(resolve(*cube, {{"size", "3"}}), mesh, nullptr));
        QCOMPARE(validateMesh(mesh).volume, 81.0);
    }
    void outOfRangeValuesAreRefusedByTheDeclaration() {
        sdk::ResolvedParameters resolved;
        std::string error;
        const auto &sphere = m_registry.shapeGenerator("hypersphere")->parameters();
        QVERIFY(!sdk::resolveParameters(sphere, {{"segments", "0"}}, resolved, &error));
        QVERIFY(!sdk::resolveParameters(sphere, {{"segments", "2.5"}}, resolved, &error));
        const auto &cube = m_registry.shapeGenerator("hypercube")->parameters();
        QVERIFY(!sdk::resolveParameters(cube, {{"size", "-2"}}, resolved, &error));
        QVERIFY(!sdk::resolveParameters(cube, {{"size", "0"}}, resolved, &error));
    }
    void badValuesThatBypassTheRangesFailWithAMessage() {
        // A host that fills ResolvedParameters itself gets false and a message, not a crash.
        const sdk::ShapeGenerator *g = m_registry.shapeGenerator("hypersphere");
        sdk::ResolvedParameters bad;
        bad.numbers = {{"radius", 1.0}, {"segments", 0.0}};
        TetMesh4 mesh;
        std::string error;
        QVERIFY(!g->generate(bad, mesh, &error));
        QCOMPARE(QString::fromStdString(error),
                 QString("makeHypersphere: segments must be in [1, 64], got 0"));
        bad.numbers = {{"size", -1.0}};
        QVERIFY(!m_registry.shapeGenerator("hypercube")->generate(bad, mesh, &error));
        QVERIFY(QString::fromStdString(error).startsWith("makeHypercube: size"));
    }
};

QTEST_GUILESS_MAIN(TestShapesPlugin)
#include "test_shapes_plugin.moc"
