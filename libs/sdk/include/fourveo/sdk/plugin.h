#pragma once
// The entry point of a Fourveo plugin: a Qt plugin whose instance implements fourveo::sdk::Plugin.
//
//   class MyPlugin : public QObject, public fourveo::sdk::Plugin {
//       Q_OBJECT
//       Q_PLUGIN_METADATA(IID FOURVEO_PLUGIN_IID FILE "myplugin.json")
//       Q_INTERFACES(fourveo::sdk::Plugin)
//   public:
//       std::vector<std::unique_ptr<fourveo::sdk::ShapeGenerator>> shapeGenerators() override;
//   };
//
// The JSON metadata ({"id", "name", "version", "compatVersion", "apiVersion", ...}) is read
// before the library is loaded; see docs/plugin-sdk.md.
#include <fourveo/sdk/interfaces.h>

#include <QtPlugin>

#include <memory>
#include <vector>

namespace fourveo::sdk {

/// Bumped when an interface in this folder changes incompatibly.
constexpr int kApiVersion = 1;

class Plugin {
public:
    virtual ~Plugin() = default;
    virtual std::vector<std::unique_ptr<ShapeGenerator>> shapeGenerators() { return {}; }
    virtual std::vector<std::unique_ptr<MeshImporter>> importers() { return {}; }
    virtual std::vector<std::unique_ptr<MeshExporter>> exporters() { return {}; }
};

} // namespace fourveo::sdk

#define FOURVEO_PLUGIN_IID "org.fourveo.Plugin/1"
Q_DECLARE_INTERFACE(fourveo::sdk::Plugin, FOURVEO_PLUGIN_IID)
