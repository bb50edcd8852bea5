// fourveo-cli pose SCENE --node NAME --frame F -o POSED.4do: a 4D shape's mesh as the scene
// poses it at one frame, in world space: a skinned shape deformed by its joints, any other
// shape its mesh under its world matrix.
#include "command.h"
#include "exit_codes.h"
#include "mesh_files.h"
#include "scene_files.h"

#include <fourveo/document/evaluate.h>
#include <fourveo/document/scene.h>

#include <cmath>
#include <iostream>

namespace fourveo::cli {

namespace {

int usage(const std::string &message) {
    return fail(ExitUsage, "pose: " + message + " (see 'fourveo-cli pose --help')");
}

int run(Context &context, const Arguments &args) {
    const auto nodeName = args.value("node");
    const auto frameText = args.value("frame");
    const auto output = args.value("output");
    if (!nodeName || !frameText || !output)
        return usage("give --node NAME, --frame F and -o FILE");
    double frame = 0.0;
    if (!parseNumber(*frameText, frame) || !std::isfinite(frame))
        return usage("--frame: expected a number, got '" + *frameText + "'");
    LoadedScene loaded;
    if (const int code = loadSceneFile(context, "pose", args.positionals[0], loaded);
        code != ExitOk)
        return code;
    const doc::Scene &scene = *loaded.scene;
    std::string error;
    const doc::Node *node = findSceneNode(scene, *nodeName, &error);
    if (!node)
        return usage(error);
    if (node->type() != doc::NodeType::Shape4)
        return usage(node->name() + " is a " + std::string(doc::nodeTypeName(node->type())) +
                     ", not a 4D shape (shape4)");
    if (!node->mesh4())
        return fail(ExitFailure, "pose: " + node->name() + " has no mesh (its generator '" +
                                     node->shape().generatorId + "' is not available)");
    const doc::EvaluatedScene evaluated = doc::evaluate(scene, frame);
    TetMesh4 mesh;
    bool skinned = false;
    if (!doc::shapeWorldMesh(scene, evaluated, node->id(), mesh, &skinned))
        return fail(ExitFailure, "pose: " + node->name() + ": no mesh to write");
    for (const Vec4 &p : mesh.positions)
        if (!p.allFinite())
            return fail(ExitFailure, "pose: " + node->name() + " at frame " + formatNumber(frame) +
                                         " has a vertex that is not finite; nothing written");
    const std::string how =
        skinned ? "skinned by " + std::to_string(node->skin()->data().joints.size()) + " joints"
                : std::string(node->skin() ? "skin not applied (a joint is missing)"
                                           : "no skin: its world matrix");
    const std::string summary = std::to_string(mesh.vertexCount()) + " vertices, " +
                                std::to_string(mesh.tetCount()) + " tetrahedra, " + how +
                                ", frame " + formatNumber(frame);
    if (const int code = saveMesh(context.registry(), *output, sdk::MeshData(std::move(mesh)),
                                  "fourveo-cli pose " + node->name() + " at frame " +
                                      formatNumber(frame) + ", world space");
        code != ExitOk)
        return code;
    std::cout << "wrote " << *output << ": " << summary << "\n";
    return ExitOk;
}

} // namespace

Command poseCommand() {
    return {"pose",
            "write a 4D shape as the scene poses it at a frame (skinning applied)",
            "pose SCENE.fourveo --node NAME --frame F -o POSED.4do",
            "Evaluates the scene at frame F (sub-frames allowed) and writes the shape's 4D\n"
            "mesh in world space: a shape bound to a skin deformed by its joints (the skin's\n"
            "method, linear or rotor blend; the skin ignores the shape's own transform after\n"
            "bind, as Maya's does), any other shape its mesh under its world matrix. The\n"
            "output format follows the extension (.4do; see 'fourveo-cli plugins'). Hidden\n"
            "shapes are written too.",
            {{"node", 'n', "NAME", "the 4D shape, by name (or #ID)"},
             {"frame", 'f', "F", "the frame to pose at"},
             {"output", 'o', "FILE", "where to write the posed mesh (.4do)"}},
            &run,
            1,
            1};
}

} // namespace fourveo::cli
