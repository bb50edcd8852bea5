// fourveo-cli convert IN OUT: between the mesh formats the plugins provide.
#include "command.h"
#include "exit_codes.h"
#include "mesh_files.h"

#include <iostream>

namespace fourveo::cli {

namespace {

int run(Context &context, const Arguments &args)
{
    const std::string &in = args.positionals[0];
    const std::string &out = args.positionals[1];
    sdk::MeshData data;
    if (const int code = loadMesh(context.registry(), in, data); code != ExitOk)
        return code;
    if (const int code = saveMesh(context.registry(), out, data, "Converted by fourveo-cli from " + in);
        code != ExitOk)
        return code;
    std::cout << "wrote " << out << "\n";
    return ExitOk;
}

} // namespace

Command convertCommand()
{
    return {"convert",
            "convert a mesh between the formats the plugins read and write",
            "convert IN OUT",
            "The formats follow the file extensions ('fourveo-cli plugins' lists them). A 4D mesh\n"
            "converts to 4D formats and a 3D mesh to 3D formats; to turn a 4D mesh into 3D\n"
            "geometry use 'slice' or 'project'.",
            {},
            &run,
            2,
            2};
}

} // namespace fourveo::cli
