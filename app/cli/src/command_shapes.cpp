// fourveo-cli shapes: the shape generators and their parameters.
#include "command.h"
#include "exit_codes.h"

#include <fourveo/sdk/plugin_registry.h>

#include <charconv>
#include <iostream>

namespace fourveo::cli {

std::string describeParameter(const sdk::ParameterSpec &p)
{
    switch (p.type) {
    case sdk::ParameterType::Int:
        return "integer, default " + formatNumber(p.defaultValue) + ", " + formatNumber(p.minimum) + ".." +
               formatNumber(p.maximum);
    case sdk::ParameterType::Double:
        return "number, default " + formatNumber(p.defaultValue) + ", " + formatNumber(p.minimum) + ".." +
               formatNumber(p.maximum);
    case sdk::ParameterType::Bool:
        return std::string("0 or 1, default ") + (p.defaultValue != 0 ? "1" : "0");
    case sdk::ParameterType::String:
        return "text, default '" + p.defaultText + "'";
    case sdk::ParameterType::Choice: {
        std::string list;
        for (const auto &c : p.choices)
            list += (list.empty() ? "" : "|") + c;
        return "one of " + list + ", default " + p.defaultText;
    }
    }
    return {};
}

namespace {

int run(Context &context, const Arguments &)
{
    const auto generators = context.registry().shapeGenerators();
    if (generators.empty())
        return fail(ExitFailure, "no shape generator plugin is loaded (see 'fourveo-cli plugins')");
    for (const auto *g : generators) {
        std::cout << g->id() << "  " << g->label() << ": " << g->description() << "\n";
        for (const auto &p : g->parameters())
            std::cout << "    " << p.id << "=  " << p.label << " (" << describeParameter(p) << ")\n";
    }
    return ExitOk;
}

} // namespace

Command shapesCommand()
{
    return {"shapes",
            "list the shape generators and their parameters",
            "shapes",
            "Each line names a generator, then its parameters as NAME= with type, default and\n"
            "range. Use them with 'fourveo-cli generate SHAPE NAME=VALUE ...'.",
            {},
            &run,
            0,
            0};
}

} // namespace fourveo::cli
