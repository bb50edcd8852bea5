// fourveo-cli from3d OPERATOR INPUT [NAME=VALUE ...] -o OUT.4do: a 4D solid from a closed 3D mesh
// (prism, pyramid, spin, product with a circle), with the operators of libs/modelling.
#include "command.h"
#include "exit_codes.h"
#include "mesh_files.h"

#include <fourveo/modelling/operators.h>
#include <fourveo/sdk/plugin_registry.h>

#include <iostream>

namespace fourveo::cli {

namespace {

// The operator list of --help, generated from the table.
std::string operatorList() {
    std::string text = "Operators and their parameters (NAME=VALUE):\n";
    for (const auto &op : modelling::operators()) {
        text += "  " + op.id + "  " + op.label + ": " + op.description + "\n";
        for (const auto &p : op.parameters)
            text += "      " + p.id + "=  " + p.label + ", " + p.description + " (" +
                    describeParameter(p) + ")\n";
    }
    return text;
}

std::string operatorIds() {
    std::string ids;
    for (const auto &op : modelling::operators())
        ids += " " + op.id;
    return ids;
}

int run(Context &context, const Arguments &args) {
    if (args.positionals.empty()) {
        std::cout << "Usage: fourveo-cli from3d OPERATOR INPUT [NAME=VALUE ...] -o OUT.4do\n\n"
                  << operatorList();
        return ExitUsage;
    }
    const std::string &opId = args.positionals[0];
    const modelling::Operator *op = modelling::findOperator(opId);
    if (!op)
        return fail(ExitUsage,
                    "from3d: unknown operator '" + opId + "' (operators:" + operatorIds() + ")");
    if (args.positionals.size() < 2)
        return fail(ExitUsage, "from3d " + opId +
                                   ": missing INPUT (a closed 3D mesh, for example "
                                   "cube.obj)");
    const auto output = args.value("output");
    if (!output)
        return fail(ExitUsage, "from3d: missing -o OUT (for example -o solid.4do)");

    sdk::ParameterValues values;
    for (std::size_t i = 2; i < args.positionals.size(); ++i) {
        const std::string &word = args.positionals[i];
        const auto eq = word.find('=');
        if (eq == std::string::npos || eq == 0)
            return fail(ExitUsage, "from3d: expected NAME=VALUE, got '" + word + "'");
        if (!values.emplace(word.substr(0, eq), word.substr(eq + 1)).second)
            return fail(ExitUsage, "from3d: parameter '" + word.substr(0, eq) + "' is given twice");
    }
    sdk::ResolvedParameters resolved;
    std::string error;
    if (!sdk::resolveParameters(op->parameters, values, resolved, &error))
        return fail(ExitUsage, "from3d " + opId + ": " + error);

    const std::string &input = args.positionals[1];
    sdk::MeshData data;
    if (const int code = loadMesh(context.registry(), input, data); code != ExitOk)
        return code;
    const TriMesh3 *surface = std::get_if<TriMesh3>(&data);
    if (!surface)
        return fail(ExitUsage,
                    "from3d: " + input + " is a 4D mesh; from3d takes a closed 3D mesh (" +
                        extensionsFor(context.registry(), sdk::MeshKind::Tri3, true) + ")");
    // An input that bounds no solid is a bad input; an operator that cannot use a good one
    // (not star-shaped, crossing the axis) is a failure, as for 'generate'.
    modelling::ClosedSurface closed;
    if (!modelling::closedSurface(*surface, closed, &error))
        return fail(ExitBadInput, "from3d " + opId + ": " + input + ": " + error);
    TetMesh4 mesh;
    if (!op->apply(*surface, resolved, mesh, &error)) {
        // A message that starts with a parameter's name ("radius: ...") is about its value.
        for (const auto &p : op->parameters)
            if (error.rfind(p.id + ": ", 0) == 0)
                return fail(ExitUsage, "from3d " + opId + ": " + input + ": " + error);
        return fail(ExitFailure, "from3d " + opId + ": " + input + ": " + error);
    }

    std::string comment = "Made by fourveo-cli from3d " + opId + " from " + input;
    for (const auto &[name, value] : resolved.texts)
        comment += " " + name + "=" + value;
    for (const auto &[name, value] : resolved.numbers)
        if (!resolved.texts.count(name)) // a Choice's index is not what the user typed
            comment += " " + name + "=" + formatNumber(value);
    if (const int code = saveMesh(context.registry(), *output, mesh, comment); code != ExitOk)
        return code;
    std::cout << "wrote " << *output << ": " << mesh.vertexCount() << " vertices, "
              << mesh.tetCount() << " tetrahedra, " << mesh.cellCount() << " cells\n";
    return ExitOk;
}

} // namespace

Command from3dCommand() {
    return {
        "from3d",
        "make a 4D solid from a closed 3D mesh: prism, pyramid, spin, product with a circle",
        "from3d OPERATOR INPUT [NAME=VALUE ...] -o OUT.4do",
        "Reads INPUT with the importer for its extension (a 3D mesh, for example .obj), checks\n"
        "that it bounds a solid (closed, every edge shared by two triangles wound opposite\n"
        "ways; duplicated positions are welded, either winding is fine) and builds the 4D\n"
        "solid. The 3D world is the hyperplane w = 0. Parameters not given take their\n"
        "defaults. Exit code 3 when INPUT cannot be read or bounds no solid, 2 for a bad\n"
        "parameter (also a radius inside the solid, or too many segments), 1 when the operator\n"
        "cannot use the solid (prism and pyramid need star-shaped pieces; spin needs it on one\n"
        "side of the plane).\n\n" +
            operatorList(),
        {{"output", 'o', "FILE", "where to write the solid (.4do)"}},
        &run,
        0,
        1000};
}

} // namespace fourveo::cli
