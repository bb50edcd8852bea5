// fourveo-cli slice / project: a 4D mesh to a 3D OBJ, as a cross-section or a projection.
#include "command.h"
#include "exit_codes.h"
#include "mesh_files.h"
#include "transform_options.h"

#include <fourveo/build_info.h>
#include <fourveo/math/view.h>
#include <fourveo/mesh/float_range.h>
#include <fourveo/mesh/prepared_mesh.h>
#include <fourveo/mesh/projection.h>
#include <fourveo/mesh/slice.h>
#include <fourveo/sdk/plugin_registry.h>

#include <cmath>
#include <filesystem>
#include <iostream>

namespace fourveo::cli {

namespace {

std::string vec(const Vec4 &v)
{
    return formatNumber(v.x()) + "," + formatNumber(v.y()) + "," + formatNumber(v.z()) + "," +
           formatNumber(v.w());
}

/// The header every exported OBJ carries, after the original Fourveo prototype: program and
/// version, frame, camera, and each object's transform.
std::string headerComment(const std::string &command, const std::string &source,
                          const TransformComponents &transform, const std::string &view)
{
    const Camera4 camera;
    return std::string("Fourveo ") + buildVersion() + " (fourveo-cli " + command + ")\n" +
           "source: " + std::filesystem::path(source).filename().string() + "\n" +
           "frame: 0\n" + "camera: from " + vec(camera.from) + " to " + vec(camera.to) + " up " +
           vec(camera.up) + " over " + vec(camera.over) + "\n" + view + "\n" + "object " +
           std::filesystem::path(source).stem().string() + ": " + describeTransform(transform);
}

bool readOptionalNumber(const Arguments &args, const std::string &name, double &value,
                        std::string *error)
{
    const auto text = args.value(name);
    if (!text)
        return true;
    if (!parseNumber(*text, value)) {
        *error = "--" + name + ": '" + *text + "' is not a number";
        return false;
    }
    return true;
}

struct CommonInputs {
    TetMesh4 mesh;
    TransformComponents transform;
    SliceOptions slice;
    std::string output;
};

int readCommon(Context &context, const Arguments &args, const std::string &command,
               CommonInputs &in)
{
    std::string error;
    const auto output = args.value("output");
    if (!output)
        return fail(ExitUsage, command + ": missing -o OUT.obj");
    in.output = *output;
    if (!parseTransformOptions(args, in.transform, &error) ||
        !readOptionalNumber(args, "w", in.slice.w, &error))
        return fail(ExitUsage, command + ": " + error);
    if (const auto threads = args.value("threads")) {
        double n = 0;
        // Range first: converting a double beyond int's range is undefined.
        if (!parseNumber(*threads, n) || n < 0 || n > 4096 || n != std::floor(n))
            return fail(ExitUsage, command + ": --threads takes a whole number from 0 to 4096");
        in.slice.threads = static_cast<int>(n);
    }
    in.slice.normals = !args.has("no-normals");
    return loadTetMesh(context.registry(), args.positionals[0], in.mesh);
}

/// A transform that overflows the floats OBJ holds is refused here, where the geometry is made,
/// with the vertex and its value named, and nothing is written.
int checkRange(const std::string &command, const std::string &source, const Mat5 &transform,
               const TriMesh3 &result)
{
    const std::string object = std::filesystem::path(source).filename().string();
    if (!transform.allFinite())
        return fail(ExitFailure, command + ": '" + object +
                                     "': the transform overflows double precision; nothing written");
    if (const auto bad = findFloatOutOfRange(result))
        return fail(ExitFailure, command + ": '" + object + "': " + describeOutOfRange(*bad) +
                                     " under the transform, which single precision cannot hold "
                                     "(OBJ stores floats, at most ±3.4e+38); nothing written");
    return ExitOk;
}

int write(Context &context, const CommonInputs &in, TriMesh3 &&result, const std::string &comment)
{
    std::string summary = std::to_string(result.positions.size()) + " vertices, " +
                          std::to_string(result.triangles.size()) + " triangles";
    if (!result.segments.empty())
        summary += ", " + std::to_string(result.segments.size()) + " segments";
    // Moved into the exporter's MeshData: a projection of a big mesh is hundreds of megabytes.
    if (const int code = saveMesh(context.registry(), in.output, sdk::MeshData(std::move(result)),
                                  comment);
        code != ExitOk)
        return code;
    std::cout << "wrote " << in.output << ": " << summary << "\n";
    return ExitOk;
}

int runSlice(Context &context, const Arguments &args)
{
    CommonInputs in;
    if (const int code = readCommon(context, args, "slice", in); code != ExitOk)
        return code;
    const PreparedMesh prepared(std::move(in.mesh));
    const Mat5 transform = composeTransform(in.transform);
    TriMesh3 result = slice(prepared, transform, in.slice);
    if (const int code = checkRange("slice", args.positionals[0], transform, result); code != ExitOk)
        return code;
    const std::string comment = headerComment("slice", args.positionals[0], in.transform,
                                              "slice: hyperplane w = " + formatNumber(in.slice.w));
    return write(context, in, std::move(result), comment);
}

int runProject(Context &context, const Arguments &args)
{
    const bool parallel = args.has("parallel");
    const auto perspective = args.value("perspective");
    if (parallel == perspective.has_value())
        return fail(ExitUsage, "project: give exactly one of --parallel or --perspective D");
    ProjectionOptions options;
    std::string view = "projection: parallel";
    if (perspective) {
        options.kind = ProjectionKind::Perspective;
        if (!parseNumber(*perspective, options.eyeDistance) || options.eyeDistance <= 0)
            return fail(ExitUsage, "project: --perspective takes a positive eye distance D, got '" +
                                       *perspective + "'");
        view = "projection: perspective, eye at w = " + formatNumber(options.eyeDistance);
    }
    CommonInputs in;
    if (const int code = readCommon(context, args, "project", in); code != ExitOk)
        return code;
    options.withSlice = args.has("with-slice");
    options.slice = in.slice;
    if (options.withSlice)
        view += ", with the cross-section at w = " + formatNumber(in.slice.w);
    const PreparedMesh prepared(std::move(in.mesh));
    const Mat5 transform = composeTransform(in.transform);
    TriMesh3 result = project(prepared, transform, options);
    if (const int code = checkRange("project", args.positionals[0], transform, result);
        code != ExitOk)
        return code;
    return write(context, in, std::move(result),
                 headerComment("project", args.positionals[0], in.transform, view));
}

std::vector<OptionSpec> commonOptions()
{
    auto options = transformOptionSpecs();
    options.push_back({"output", 'o', "FILE", "where to write the result (.obj)"});
    options.push_back({"threads", 0, "N", "worker threads, 0 = all cores (the output is the same)"});
    options.push_back({"no-normals", 0, "", "write no vertex normals"});
    return options;
}

} // namespace

Command sliceCommand()
{
    auto options = commonOptions();
    options.insert(options.begin() + 4, {"w", 0, "W", "the slicing hyperplane, view w = W (default 0)"});
    return {"slice",
            "cut a 4D mesh with a hyperplane and write the 3D cross-section",
            "slice MESH [--translate x,y,z,w] [--rotate xy=DEG,...] [--scale s|sx,sy,sz,sw]\n"
            "      [--shear xy=H,...] [--w W] -o OUT.obj",
            "Applies M = T·R·H·S (scale, then shear, rotate, translate; rotations in the order\n"
            "xy xz xw yz yw zw), then cuts at view w = W. The result is welded, watertight for a\n"
            "closed mesh and counter-clockwise seen from outside. A vertex exactly on the\n"
            "hyperplane counts as above it.",
            options,
            &runSlice,
            1,
            1};
}

Command projectCommand()
{
    auto options = commonOptions();
    options.insert(options.begin() + 4,
                   {{"parallel", 0, "", "parallel projection: drop view w"},
                    {"perspective", 0, "D", "perspective from the eye at view w = D: p' = xyz·D/(D − w)"},
                    {"with-slice", 0, "", "put the cross-section inside the projection"},
                    {"w", 0, "W", "hyperplane of --with-slice (default 0)"}});
    return {"project",
            "project a 4D mesh to 3D: feature edges and the faces between cells",
            "project MESH [transform flags] (--parallel | --perspective D) [--with-slice] -o OUT.obj",
            "Writes the mesh's feature edges as OBJ lines and the faces between different cells\n"
            "as triangles. Perspective clips whatever reaches w >= D. --with-slice adds the\n"
            "cross-section at w = W inside the projection (the paper's figure 12).",
            options,
            &runProject,
            1,
            1};
}

} // namespace fourveo::cli
