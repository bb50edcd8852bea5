// fourveo-cli plugins: what was found, what it provides, and why anything was refused.
#include "command.h"
#include "exit_codes.h"

#include <fourveo/sdk/plugin_registry.h>

#include <iostream>

namespace fourveo::cli {

namespace {

std::string extensions(const sdk::FileFormat &format)
{
    std::string list;
    for (const auto &ext : format.extensions)
        list += (list.empty() ? "." : ", .") + ext;
    return list;
}

int run(Context &context, const Arguments &)
{
    const auto &registry = context.registry();
    std::cout << "Search paths:\n";
    for (const auto &path : sdk::PluginRegistry::defaultSearchPaths())
        std::cout << "  " << path << "\n";
    std::cout << "Plugins:\n";
    for (const auto &p : registry.plugins()) {
        std::cout << "  " << (p.id.empty() ? "?" : p.id) << " " << p.version << "  "
                  << (p.loaded ? "loaded" : "NOT LOADED") << "  " << p.path << "\n";
        if (!p.error.empty())
            std::cout << "      error: " << p.error << "\n";
    }
    std::cout << "Shape generators:";
    for (const auto *g : registry.shapeGenerators())
        std::cout << " " << g->id();
    std::cout << "\nImporters:\n";
    for (const auto *i : registry.importers())
        std::cout << "  " << i->format().name << " (" << extensions(i->format()) << ")\n";
    std::cout << "Exporters:\n";
    for (const auto *e : registry.exporters())
        std::cout << "  " << e->format().name << " (" << extensions(e->format()) << ")\n";
    const auto errors = registry.errors();
    if (!errors.empty()) {
        std::cout << "Load errors:\n";
        for (const auto &e : errors)
            std::cout << "  " << e << "\n";
    }
    return ExitOk;
}

} // namespace

Command pluginsCommand()
{
    return {"plugins",
            "list plugins, their versions and load errors",
            "plugins",
            "Plugins are searched in FOURVEO_PLUGIN_PATH (':'-separated), the build tree and\n"
            "<prefix>/lib/fourveo/plugins. A plugin whose metadata is broken or whose API version\n"
            "does not fit is listed with the reason and not loaded.",
            {},
            &run,
            0,
            0};
}

} // namespace fourveo::cli
