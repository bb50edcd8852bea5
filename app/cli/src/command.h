#pragma once
// One fourveo-cli command: its name, help text, options and the function that runs it.
#include "arguments.h"

#include <string>
#include <vector>

namespace fourveo::sdk {
class PluginRegistry;
struct ParameterSpec;
} // namespace fourveo::sdk

namespace fourveo::cli {

/// What every command gets: the loaded plugins and where to write.
class Context {
public:
    /// Plugins are loaded on first use, so `--help` stays instant.
    sdk::PluginRegistry &registry();
    ~Context();

private:
    sdk::PluginRegistry *m_registry = nullptr;
};

struct Command {
    std::string name;
    std::string summary; ///< one line for the command list
    std::string usage;   ///< e.g. "info MESH [--json]"
    std::string details; ///< paragraphs after the usage line
    std::vector<OptionSpec> options;
    int (*run)(Context &context, const Arguments &args);
    std::size_t minPositionals = 0;
    std::size_t maxPositionals = 0;
};

/// Every command, in the order `fourveo-cli --help` lists them.
const std::vector<Command> &commands();

/// Writes "fourveo-cli: <message>" to stderr and returns `code`.
int fail(int code, const std::string &message);

/// A declared parameter's type, default and range, for the help texts ("number, default 1, 0..2").
std::string describeParameter(const sdk::ParameterSpec &p);

// The commands, one file each.
Command shapesCommand();
Command generateCommand();
Command infoCommand();
Command sliceCommand();
Command projectCommand();
Command convertCommand();
Command pluginsCommand();
Command exportCommand();
Command evalCommand();
Command from3dCommand();
Command poseCommand();

} // namespace fourveo::cli
