// An example shape generator plugin: the cubic pyramid, a cube of edge `size` in the hyperplane
// w = 0 coned to the apex (0, 0, 0, height). Its boundary has seven cells: the cube itself and
// one square pyramid over each of the cube's six faces. 4-volume = size³ · height / 4.
// Its texts are English, translated when the host asks for them: the German in
// example_shape_de.ts is built into the module (docs/plugin-sdk.md, section 8).
#include <fourveo/sdk/plugin.h>

#include <QCoreApplication>
#include <QObject>

#include <array>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace {

using fourveo::Index;
using fourveo::TetMesh4;
using fourveo::Vec4;
namespace sdk = fourveo::sdk;

/// An English text of this plugin (marked QT_TRANSLATE_NOOP("example.cubic-pyramid", ...)) in
/// the user's language.
std::string translated(const char *text) {
    return QCoreApplication::translate("example.cubic-pyramid", text).toStdString();
}

sdk::ParameterSpec lengthParameter(const char *id, const char *label, const char *description) {
    sdk::ParameterSpec spec;
    spec.id = id;
    spec.label = translated(label);
    spec.description = translated(description);
    spec.type = sdk::ParameterType::Double;
    spec.defaultValue = 1.0;
    // The registry refuses values outside [minimum, maximum] before generate() runs, so the
    // generator never sees a flat (zero-size) shape.
    spec.minimum = 0.001;
    spec.maximum = 1000.0;
    return spec;
}

// Cube corner i has x, y, z = ±size/2 by its bits 1, 2 and 4; the apex is vertex 8.
constexpr Index kApex = 8;

void build(double size, double height, TetMesh4 &mesh) {
    const double a = size / 2;
    for (Index i = 0; i < 8; ++i)
        mesh.positions.emplace_back(i & 1 ? a : -a, i & 2 ? a : -a, i & 4 ? a : -a, 0.0);
    mesh.positions.emplace_back(0.0, 0.0, 0.0, height);

    // The cube cell: the six tetrahedra 0, p, p + q, 7 around its diagonal from corner 0 to
    // corner 7, one for each order p, q, r of the three axis bits.
    const std::array<std::array<Index, 3>, 6> orders{
        {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}}};
    std::vector<Index> cube;
    for (const auto &o : orders) {
        cube.push_back(static_cast<Index>(mesh.tets.size()));
        mesh.tets.push_back({0, o[0], static_cast<Index>(o[0] + o[1]), 7});
    }
    mesh.addCell(cube);

    // A square pyramid over each cube face. Those six tetrahedra cut each face along the diagonal
    // from its lowest-numbered corner to its highest, so each pyramid is cut along that diagonal
    // too: a face shared by two cells is split the same way on both sides (a conforming mesh).
    for (Index bit : {1u, 2u, 4u}) {
        for (Index side : {0u, bit}) {
            std::vector<Index> corners; // in increasing order
            for (Index i = 0; i < 8; ++i)
                if ((i & bit) == side)
                    corners.push_back(i);
            const Index low = corners[0], high = corners[3];
            const Index t = static_cast<Index>(mesh.tets.size());
            mesh.tets.push_back({kApex, low, high, corners[1]});
            mesh.tets.push_back({kApex, low, high, corners[2]});
            mesh.addCell({t, t + 1});
        }
    }

    // Winding (tetmesh4.h): the outward normal of tet v0 v1 v2 v3 is
    // cross4(v1 − v0, v2 − v0, v3 − v0). The solid is convex, so a boundary tetrahedron faces
    // outward exactly when its normal points away from an interior point; swapping two base
    // vertices flips one that does not.
    const Vec4 inside(0.0, 0.0, 0.0, height / 5); // the solid's centroid
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
        const auto &tet = mesh.tets[t];
        const Vec4 centre = (mesh.positions[tet[0]] + mesh.positions[tet[1]] +
                             mesh.positions[tet[2]] + mesh.positions[tet[3]]) /
                            4;
        if (mesh.tetNormal(t).dot(centre - inside) < 0)
            std::swap(mesh.tets[t][2], mesh.tets[t][3]);
    }

    // Feature edges: the cube's twelve edges and the eight from its corners to the apex.
    for (Index i = 0; i < 8; ++i) {
        for (Index bit : {1u, 2u, 4u})
            if (!(i & bit))
                mesh.addEdge(i, i | bit);
        mesh.addEdge(i, kApex);
    }
}

class CubicPyramid final : public sdk::ShapeGenerator {
public:
    std::string id() const override { return "example.cubic-pyramid"; }
    std::string label() const override {
        return translated(QT_TRANSLATE_NOOP("example.cubic-pyramid", "Cubic pyramid"));
    }
    std::string description() const override {
        return translated(
            QT_TRANSLATE_NOOP("example.cubic-pyramid",
                              "a cube in w = 0 coned to an apex at w = height (example plugin)"));
    }
    std::vector<sdk::ParameterSpec> parameters() const override {
        return {lengthParameter(
                    "size", QT_TRANSLATE_NOOP("example.cubic-pyramid", "Size"),
                    QT_TRANSLATE_NOOP("example.cubic-pyramid", "edge length of the base cube")),
                lengthParameter(
                    "height", QT_TRANSLATE_NOOP("example.cubic-pyramid", "Height"),
                    QT_TRANSLATE_NOOP("example.cubic-pyramid", "w of the apex above the cube"))};
    }
    bool generate(const sdk::ResolvedParameters &parameters, TetMesh4 &out,
                  std::string *error) const override {
        // No exception may leave a plugin: the host is built separately and cannot catch it.
        try {
            TetMesh4 mesh;
            build(parameters.number("size"), parameters.number("height"), mesh);
            out = std::move(mesh);
            return true;
        } catch (const std::exception &e) {
            if (error)
                *error = std::string("cubic pyramid: ") + e.what();
            return false;
        }
    }
};

} // namespace

class ExampleShapePlugin : public QObject, public sdk::Plugin {
    Q_OBJECT
    // example_shape.json is generated by fourveo_add_plugin() from example_shape.json.in.
    Q_PLUGIN_METADATA(IID FOURVEO_PLUGIN_IID FILE "example_shape.json")
    Q_INTERFACES(fourveo::sdk::Plugin)

public:
    std::vector<std::unique_ptr<sdk::ShapeGenerator>> shapeGenerators() override {
        std::vector<std::unique_ptr<sdk::ShapeGenerator>> list;
        list.push_back(std::make_unique<CubicPyramid>());
        return list;
    }
};

#include "cubic_pyramid_plugin.moc"
