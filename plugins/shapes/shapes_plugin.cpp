// The shapes plugin: the generators of fourveo_shapes_core behind the SDK's ShapeGenerator
// interface, each with typed, ranged parameters. The families live in *_generators.cpp.
#include "generator.h"

#include <fourveo/sdk/plugin.h>

#include <QObject>

namespace fourveo::shapes {

class ShapesPlugin : public QObject, public sdk::Plugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FOURVEO_PLUGIN_IID FILE "shapes.json")
    Q_INTERFACES(fourveo::sdk::Plugin)

public:
    std::vector<std::unique_ptr<sdk::ShapeGenerator>> shapeGenerators() override {
        GeneratorList out;
        addBasicGenerators(out);
        addPolytopeGenerators(out);
        addCurvedGenerators(out);
        return out;
    }
};

} // namespace fourveo::shapes

#include "shapes_plugin.moc"
