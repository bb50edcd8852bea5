// fourveo-cli: the batch tool. Links no Widgets and no Qt3D (it runs on render farms).
#include "command.h"
#include "exit_codes.h"

#include <fourveo/mesh/allocator_tuning.h>
#include <fourveo/build_info.h>
#include <fourveo/sdk/plugin_registry.h>

#include <QCoreApplication>

#include <iostream>

namespace fourveo::cli {

sdk::PluginRegistry &Context::registry()
{
    if (!m_registry) {
        m_registry = new sdk::PluginRegistry;
        m_registry->loadDefault();
    }
    return *m_registry;
}

Context::~Context() { delete m_registry; }

const std::vector<Command> &commands()
{
    static const std::vector<Command> list{shapesCommand(),  generateCommand(), infoCommand(),
                                           sliceCommand(),   projectCommand(),  convertCommand(),
                                           pluginsCommand(), exportCommand(), evalCommand(),
                                           from3dCommand(),  poseCommand()};
    return list;
}

int fail(int code, const std::string &message)
{
    std::cerr << "fourveo-cli: " << message << "\n";
    return code;
}

namespace {

void printMainHelp()
{
    std::cout << "Usage: fourveo-cli COMMAND [ARGS...]\n"
                 "       fourveo-cli COMMAND --help\n\n"
                 "Fourveo's batch tool: makes, checks, slices, projects and converts 4D meshes.\n\n"
                 "Commands:\n";
    for (const auto &c : commands())
        std::cout << "  " << c.name << std::string(10 - c.name.size(), ' ') << c.summary << "\n";
    std::cout << "\nExit codes: 0 done, 1 runtime failure, 2 usage error, 3 unreadable input.\n"
                 "Options take '--opt value' or '--opt=value'; negative numbers work in both.\n";
}

void printCommandHelp(const Command &c)
{
    std::cout << "Usage: fourveo-cli " << c.usage << "\n\n" << c.summary << ".\n\n" << c.details
              << "\n\nOptions:\n"
              << formatOptions(c.options) << "  -h, --help" << std::string(4, ' ')
              << "show this help\n";
}

int runCommand(const Command &command, const std::vector<std::string> &words)
{
    for (const auto &w : words) {
        if (w == "--help" || w == "-h") {
            printCommandHelp(command);
            return ExitOk;
        }
        if (w == "--")
            break;
    }
    Arguments args;
    std::string error;
    if (!parseArguments(words, command.options, args, &error))
        return fail(ExitUsage, command.name + ": " + error + " (see 'fourveo-cli " + command.name +
                                   " --help')");
    const std::size_t n = args.positionals.size();
    if (n < command.minPositionals || n > command.maxPositionals)
        return fail(ExitUsage, command.name + ": usage: fourveo-cli " + command.usage);
    Context context;
    return command.run(context, args);
}

} // namespace
} // namespace fourveo::cli

int main(int argc, char **argv)
{
    using namespace fourveo::cli;
    fourveo::keepFreedMemoryForReuse(); // one mesh read, worked on, written: allocator_tuning.h
    // QCoreApplication gives the plugin loader the program's folder; nothing here needs an event loop.
    QCoreApplication app(argc, argv);
    std::vector<std::string> words(argv + 1, argv + argc);
    if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
        if (words.size() >= 2) {
            for (const auto &c : commands()) {
                if (c.name == words[1]) {
                    printCommandHelp(c);
                    return ExitOk;
                }
            }
        }
        printMainHelp();
        return words.empty() ? ExitUsage : ExitOk;
    }
    if (words[0] == "--version") {
        std::cout << "fourveo-cli " << fourveo::buildVersionLine() << "\n";
        return ExitOk;
    }
    for (const auto &c : commands()) {
        if (c.name == words[0])
            return runCommand(c, std::vector<std::string>(words.begin() + 1, words.end()));
    }
    return fail(ExitUsage, "unknown command '" + words[0] + "' (see 'fourveo-cli --help')");
}
