// The shapes plugin: the generators of fourveo_shapes_core behind the SDK's ShapeGenerator
// interface, each with typed, ranged parameters.
#include <fourveo/sdk/plugin.h>
#include <fourveo/shapes/shapes.h>

#include <QObject>

#include <exception>
#include <functional>
#include <new>
#include <utility>

namespace fourveo::shapes {

namespace {

using Build = std::function<TetMesh4(const sdk::ResolvedParameters &)>;

// Sizes are bounded on both sides so a typo cannot ask for an empty or absurd shape; the core
// functions check again (and throw) for callers that bypass the ranges.
constexpr double kMinimumSize = 1e-3;
constexpr double kMaximumSize = 1e3;

sdk::ParameterSpec length(std::string id, std::string label, std::string description,
                          double defaultValue) {
    sdk::ParameterSpec spec;
    spec.id = std::move(id);
    spec.label = std::move(label);
    spec.description = std::move(description);
    spec.type = sdk::ParameterType::Double;
    spec.defaultValue = defaultValue;
    spec.minimum = kMinimumSize;
    spec.maximum = kMaximumSize;
    return spec;
}

class Generator final : public sdk::ShapeGenerator {
public:
    Generator(std::string id, std::string label, std::string description,
              std::vector<sdk::ParameterSpec> parameters, Build build)
        : m_id(std::move(id))
        , m_label(std::move(label))
        , m_description(std::move(description))
        , m_parameters(std::move(parameters))
        , m_build(std::move(build)) {}

    std::string id() const override { return m_id; }
    std::string label() const override { return m_label; }
    std::string description() const override { return m_description; }
    std::vector<sdk::ParameterSpec> parameters() const override { return m_parameters; }

    bool generate(const sdk::ResolvedParameters &parameters, TetMesh4 &out,
                  std::string *error) const override {
        // The core throws std::invalid_argument on bad values; a plugin must not let an
        // exception cross into the host.
        try {
            out = m_build(parameters);
            return true;
        } catch (const std::bad_alloc &) {
            if (error)
                *error = m_id + ": out of memory";
        } catch (const std::exception &e) {
            if (error)
                *error = e.what();
        }
        return false;
    }

private:
    std::string m_id, m_label, m_description;
    std::vector<sdk::ParameterSpec> m_parameters;
    Build m_build;
};

} // namespace

class ShapesPlugin : public QObject, public sdk::Plugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FOURVEO_PLUGIN_IID FILE "shapes.json")
    Q_INTERFACES(fourveo::sdk::Plugin)

public:
    std::vector<std::unique_ptr<sdk::ShapeGenerator>> shapeGenerators() override {
        std::vector<std::unique_ptr<sdk::ShapeGenerator>> out;
        auto add = [&out](std::string id, std::string label, std::string description,
                          std::vector<sdk::ParameterSpec> parameters, Build build) {
            out.push_back(std::make_unique<Generator>(std::move(id), std::move(label),
                                                      std::move(description), std::move(parameters),
                                                      std::move(build)));
        };

        add("hypercube", "Hypercube", "Tesseract [-size/2, size/2]^4: 8 cubic cells, 32 edges",
            {length("size", "Size", "Edge length", 2.0)},
            [](const sdk::ResolvedParameters &p) { return makeHypercube(p.number("size")); });

        sdk::ParameterSpec segments;
        segments.id = "segments";
        segments.label = "Segments";
        segments.description = "Subdivisions per edge of each cubic cell: 48*segments^3 tetrahedra";
        segments.type = sdk::ParameterType::Int;
        segments.defaultValue = 8;
        segments.minimum = 1;
        segments.maximum = kMaxHypersphereSegments;
        add("hypersphere", "Hypersphere",
            "Tessellated 3-sphere with all vertices on the given radius and radial vertex normals",
            {length("radius", "Radius", "Radius of the 3-sphere", 1.0), segments},
            [](const sdk::ResolvedParameters &p) {
                return makeHypersphere(p.number("radius"), p.integer("segments"));
            });

        add("hypercrystal", "Hypercrystal",
            "Prism over a regular dodecahedron, extruded along w (the paper's hypercrystal)",
            {length("edge", "Edge", "Edge length of the dodecahedron", 1.0),
             length("height", "Height", "Extent along w, centred on w = 0", 1.0)},
            [](const sdk::ResolvedParameters &p) {
                return makeHypercrystal(p.number("edge"), p.number("height"));
            });

        add("5-cell", "5-cell (pentachoron)", "Regular 4-simplex: 5 tetrahedral cells",
            {length("circumradius", "Circumradius", "Distance from the centre to each vertex",
                    1.0)},
            [](const sdk::ResolvedParameters &p) {
                return makePentachoron(p.number("circumradius"));
            });

        add("16-cell", "16-cell (hexadecachoron)",
            "Regular 16-cell with vertices +-circumradius*e_i: 16 tetrahedral cells",
            {length("circumradius", "Circumradius", "Distance from the centre to each vertex",
                    1.0)},
            [](const sdk::ResolvedParameters &p) {
                return makeHexadecachoron(p.number("circumradius"));
            });

        add("24-cell", "24-cell (icositetrachoron)",
            "Regular 24-cell with vertices the permutations of (+-1, +-1, 0, 0)*scale: 24 "
            "octahedral cells",
            {length("scale", "Scale", "Scale of the (+-1, +-1, 0, 0) vertices", 1.0)},
            [](const sdk::ResolvedParameters &p) {
                return makeIcositetrachoron(p.number("scale"));
            });
        return out;
    }
};

} // namespace fourveo::shapes

#include "shapes_plugin.moc"
