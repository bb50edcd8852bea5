// fourveo-make-demo-scenes OUT_DIR: writes the demo scenes of resources/scenes/ in the document's
// canonical form. The scenes are described here as JSON, read with the document's own reader
// (which checks them) and written with its writer, so save → load → save gives the same bytes.
// The demo_scenes test runs this and compares with the committed files; to change a scene, edit
// it here and run `fourveo-make-demo-scenes resources/scenes`.
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/skin_commands.h>
#include <fourveo/sdk/plugin_registry.h>
#include <fourveo/session/registry_shape_source.h>

#include <QCoreApplication>

#include <cstdio>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace {

std::string num(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}

/// A two-key linear curve, constant outside its keys.
std::string linear(double t0, double v0, double t1, double v1) {
    const std::string tangent = R"({"type": "linear", "x": 1, "y": 0})";
    return R"({"value": )" + num(v0) +
           R"(, "curve": {"weighted": false, "preInfinity": "constant", "postInfinity": "constant", "keys": [)" +
           R"({"time": )" + num(t0) + R"(, "value": )" + num(v0) + R"(, "in": )" + tangent +
           R"(, "out": )" + tangent + "}, " + R"({"time": )" + num(t1) + R"(, "value": )" +
           num(v1) + R"(, "in": )" + tangent + R"(, "out": )" + tangent + "}]}}";
}

std::string node(int id, const std::string &name, const std::string &type, int parent,
                 const std::string &attributes, const std::string &extra) {
    return R"({"id": )" + std::to_string(id) + R"(, "name": ")" + name + R"(", "type": ")" + type +
           R"(", "parent": )" + (parent ? std::to_string(parent) : "null") +
           (attributes.empty() ? "" : R"(, "attributes": {)" + attributes + "}") + extra + "}";
}

/// `current`: the frame the scene opens at (the start when negative); `camera`: the id of the
/// active 4D camera, 0 for none.
std::string scene(double start, double end, const std::string &nodes, double current = -1,
                  int camera = 0) {
    return R"({"format": "fourveo-scene", "version": 1, "time": {"start": )" + num(start) +
           R"(, "end": )" + num(end) + R"(, "fps": 24, "current": )" +
           num(current < 0 ? start : current) + R"(}, "activeCamera": )" +
           (camera ? std::to_string(camera) : std::string("null")) + R"(, "nodes": [)" + nodes +
           "]}";
}

/// A closed slab: an n×n grid of quads on top (y = 0) and bottom (y = −thickness) over
/// [−half, half]², joined by side strips, so the ground is a manifold mesh Blender can check.
std::string groundSlab(int n, double half, double thickness) {
    std::string positions, triangles;
    const int row = n + 1;
    auto vertex = [&](double x, double y, double z) {
        positions += (positions.empty() ? "" : ", ") + num(x) + ", " + num(y) + ", " + num(z);
    };
    for (int layer = 0; layer < 2; ++layer)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i)
                vertex(-half + 2 * half * i / n, layer == 0 ? 0.0 : -thickness,
                       -half + 2 * half * j / n);
    auto index = [&](int layer, int i, int j) { return layer * row * row + j * row + i; };
    auto triangle = [&](int a, int b, int c) {
        triangles += (triangles.empty() ? "" : ", ") + std::to_string(a) + ", " +
                     std::to_string(b) + ", " + std::to_string(c);
    };
    // Counter-clockwise seen from outside: the top faces +y, the bottom −y.
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = index(0, i, j), b = index(0, i + 1, j), c = index(0, i + 1, j + 1),
                      d = index(0, i, j + 1);
            triangle(a, c, b);
            triangle(a, d, c);
            const int e = index(1, i, j), f = index(1, i + 1, j), g = index(1, i + 1, j + 1),
                      h = index(1, i, j + 1);
            triangle(e, f, g);
            triangle(e, g, h);
        }
    // The four sides, each a strip of n quads between the top and bottom rims.
    auto side = [&](auto rim, bool flip) {
        for (int k = 0; k < n; ++k) {
            const int t0 = rim(0, k), t1 = rim(0, k + 1), b0 = rim(1, k), b1 = rim(1, k + 1);
            if (flip) {
                triangle(t0, b1, t1);
                triangle(t0, b0, b1);
            } else {
                triangle(t0, t1, b1);
                triangle(t0, b1, b0);
            }
        }
    };
    side([&](int layer, int k) { return index(layer, k, 0); }, false); // z = −half
    side([&](int layer, int k) { return index(layer, k, n); }, true);  // z = +half
    side([&](int layer, int k) { return index(layer, 0, k); }, true);  // x = −half
    side([&](int layer, int k) { return index(layer, n, k); }, false); // x = +half
    return R"(, "mesh3": {"positions": [)" + positions + R"(], "triangles": [)" + triangles + "]}";
}

/// A hypercube rotating in xw as it travels along w through the 3D world, a hypersphere rising
/// through it, and a 3D ground slab: 120 frames. It opens at frame 78, where the hypercube cuts
/// the hyperplane w = 0 and the hypersphere rises out of its top: both are seen at once (at frame
/// 1 the hypercube is still off the hyperplane and the sphere under the ground; at 60 the sphere
/// is inside the cube).
std::string passingThrough() {
    std::string nodes;
    nodes += node(1, "hypercube", "shape4", 0,
                  R"("tw": )" + linear(1, -2.5, 120, 2.5) + R"(, "rxw": )" +
                      linear(1, 0, 120, 360) + R"(, "colorR": 1, "colorG": 0.45, "colorB": 0.1)",
                  R"(, "shape": {"generator": "hypercube", "parameters": {"size": 2}})");
    nodes +=
        ", " +
        node(
            2, "hypersphere", "shape4", 0,
            R"("ty": )" + linear(1, -2.5, 120, 2.5) +
                R"(, "colorR": 0.2, "colorG": 0.5, "colorB": 1)",
            R"(, "shape": {"generator": "hypersphere", "parameters": {"radius": 0.75, "segments": 8}})");
    nodes += ", " + node(3, "ground", "object3", 0,
                         R"("ty": -1.5, "colorR": 0.55, "colorG": 0.55, "colorB": 0.5)",
                         groundSlab(8, 5, 0.1));
    return scene(1, 120, nodes, 78);
}

/// After the original Fourveo prototype's hypergrid sequence: a 3×3×3 grid of hypercubes in a
/// group turning in xy, yw and zw over 240 frames (keys at 1 and 241, so it loops).
std::string hypergrid() {
    std::string nodes = node(1, "hypergrid", "group", 0,
                             R"("rxy": )" + linear(1, 0, 241, 360) + R"(, "ryw": )" +
                                 linear(1, 0, 241, 360) + R"(, "rzw": )" + linear(1, 0, 241, 720),
                             "");
    int id = 2;
    for (int k = -1; k <= 1; ++k)
        for (int j = -1; j <= 1; ++j)
            for (int i = -1; i <= 1; ++i) {
                const std::string name =
                    "cube_" + std::to_string(i + 1) + std::to_string(j + 1) + std::to_string(k + 1);
                nodes +=
                    ", " +
                    node(id++, name, "shape4", 1,
                         R"("tx": )" + num(2.0 * i) + R"(, "ty": )" + num(2.0 * j) + R"(, "tz": )" +
                             num(2.0 * k) + R"(, "colorR": )" + num(0.3 + 0.3 * (i + 1)) +
                             R"(, "colorG": )" + num(0.3 + 0.3 * (j + 1)) + R"(, "colorB": )" +
                             num(0.3 + 0.3 * (k + 1)),
                         R"(, "shape": {"generator": "hypercube", "parameters": {"size": 1}})");
            }
    return scene(1, 240, nodes);
}

/// Every shape the built-in plugin makes, four to a row in the 3D world, each turning once in xw
/// over 120 frames so its cross-sections change as it plays (Create menu order).
std::string shapeGallery() {
    struct Entry {
        const char *generator;
        const char *parameters;
    };
    const Entry entries[] = {
        {"hypercube", R"("size": 1.6)"},
        {"hypersphere", R"("radius": 1, "segments": 6)"},
        {"hypercrystal", R"("edge": 0.8, "height": 1.2)"},
        {"5-cell", R"("circumradius": 1.2)"},
        {"16-cell", R"("circumradius": 1.1)"},
        {"24-cell", R"("scale": 0.8)"},
        {"duoprism", R"("p": 5, "q": 7, "radius_p": 1, "radius_q": 0.8)"},
        {"120-cell", R"("circumradius": 1.1)"},
        {"600-cell", R"("circumradius": 1.1)"},
        {"hypercube-grid", R"("nx": 2, "ny": 2, "nz": 2, "nw": 1, "size": 0.6, "spacing": 0.9)"},
        {"duocylinder", R"("radius1": 0.9, "radius2": 0.7)"},
        {"spherinder", R"("radius": 0.9, "height": 1.4)"},
        {"cubinder", R"("radius": 0.8, "side": 1.4)"},
        {"tiger", R"("radius1": 0.8, "radius2": 0.8, "tubeRadius": 0.3)"},
        {"spheritorus", R"("radius": 0.8, "tubeRadius": 0.35)"},
        {"torisphere", R"("radius": 0.8, "tubeRadius": 0.35)"},
    };
    std::string nodes;
    int id = 1;
    for (const Entry &e : entries) {
        const int column = (id - 1) % 4, row = (id - 1) / 4;
        std::string name = e.generator;
        for (char &c : name)
            if (c == '-')
                c = '_';
        const double hue = double(id - 1) / 16.0;
        nodes += std::string(nodes.empty() ? "" : ", ") +
                 node(id, name, "shape4", 0,
                      R"("tx": )" + num(3.5 * (column - 1.5)) + R"(, "tz": )" +
                          num(3.5 * (row - 1.5)) + R"(, "rxw": )" + linear(1, 0, 121, 360) +
                          R"(, "colorR": )" + num(0.35 + 0.6 * hue) + R"(, "colorG": )" +
                          num(0.85 - 0.5 * hue) + R"(, "colorB": )" + num(0.95 - 0.7 * hue),
                      R"(, "shape": {"generator": ")" + std::string(e.generator) +
                          R"(", "parameters": {)" + e.parameters + "}}");
        ++id;
    }
    // The projection views put the eye at view w = eyeDistance: at the default 2, a shape far
    // off the centre stretches across its neighbours as it turns through w. Seen from 10, each
    // projection stays in its own square of the grid (scenes_test.cpp checks they never meet).
    nodes += ", " + node(id, "gallery_camera", "camera4", 0, R"("eyeDistance": 10)", "");
    return scene(1, 120, nodes, -1, id);
}

} // namespace

/// A curve through (time, value) keys with Maya's clamped auto tangents (recomputed on load),
/// constant outside them.
std::string smooth(const std::vector<std::pair<double, double>> &keys) {
    const std::string tangent = R"({"type": "auto", "x": 1, "y": 0})";
    std::string text = R"({"value": )" + num(keys.front().second) +
                       R"(, "curve": {"weighted": false, "preInfinity": "constant", )"
                       R"("postInfinity": "constant", "keys": [)";
    for (std::size_t i = 0; i < keys.size(); ++i)
        text += (i ? ", " : "") + std::string(R"({"time": )") + num(keys[i].first) +
                R"(, "value": )" + num(keys[i].second) + R"(, "in": )" + tangent + R"(, "out": )" +
                tangent + "}";
    return text + "]}}";
}

/// The rigging demo (issue 18): a 4D tentacle, a spherinder (a ball in xyz times a segment in w)
/// stretched along y, on a chain of six joints up its length. Each joint swings through the yw
/// plane (the tentacle leans out of the 3D world, so its cross-section thins and slides) and the
/// xw plane (the cross-section turns between x and w and changes shape), a quarter period later
/// at each joint so the bend travels up the tentacle like a wave; the skin is rotor blend with
/// automatic weights, made in main() with the document's Bind Skin at frame 1, the rest pose.
/// An IK handle on the last two bones (joint4 → joint5 → joint6) has its goal beside the tip's
/// path, bending them in the xy plane (pole along x): its ikBlend goes 0 → 1 → 0, so the tip
/// swings with the wave, reaches for the goal (frames 85 to 95) and lets go again, while the
/// joints below keep swinging through xw and yw.
std::string hyperTentacle() {
    std::string nodes = node(1, "tentacle", "shape4", 0,
                             R"("ty": 2, "sy": 5, "colorR": 0.85, "colorG": 0.3, "colorB": 0.55)",
                             R"(, "shape": {"generator": "spherinder", "parameters": )"
                             R"({"radius": 0.4, "height": 0.6, "segments": 32}})");
    constexpr int kJoints = 6;
    for (int j = 0; j < kJoints; ++j) {
        const double swing = j == 0 ? 0.0 : 12.0 + 3.0 * j; // degrees, more towards the tip
        const double phase = 10.0 * j;                      // frames
        auto wave = [&](double amplitude, double shift) {
            std::vector<std::pair<double, double>> keys{{1, 0}};
            for (int k = 1; k <= 4; ++k)
                keys.emplace_back(1 + phase + shift + 30.0 * k - 15.0,
                                  amplitude * (k % 2 ? 1.0 : -1.0));
            keys.emplace_back(180, 0);
            return smooth(keys);
        };
        std::string attributes = R"("ty": )" + num(j == 0 ? 0.0 : 0.8);
        if (swing > 0)
            attributes += R"(, "ryw": )" + wave(swing, 0) + R"(, "rxw": )" + wave(swing, 15) +
                          R"(, "rxy": )" + wave(0.5 * swing, 7);
        nodes +=
            ", " + node(2 + j, "joint" + std::to_string(j + 1), "joint4", j == 0 ? 0 : 1 + j,
                        attributes, R"(, "joint": {"orient": [0, 0, 0, 0, 0, 0], "radius": 0.2})");
    }
    nodes += ", " + node(2 + kJoints, "tentacleIk", "ikHandle4", 0,
                         R"("tx": 0.35, "ty": 3.68, "tz": 0.2, "tw": 0.58, "poleVectorX": 1, )"
                         R"("poleVectorY": 0, "ikBlend": )" +
                             smooth({{1, 0}, {55, 0}, {85, 1}, {95, 1}, {125, 0}}),
                         R"(, "ik": {"root": 5, "end": 7})");
    std::string text = scene(1, 180, nodes);
    // Joints and IK handles need version 2 of the format.
    text.replace(text.find(R"("version": 1)"), 12, R"("version": 2)");
    return text;
}

/// Bind Skin on the tentacle, as the studio's Skin menu does it: every joint, rotor blend, at
/// most 4 influences, automatic weights at the current frame (1, the rest pose).
bool bindTentacle(fourveo::doc::Scene &scene, std::string *error) {
    using namespace fourveo::doc;
    NodeId shape = kNoNode;
    std::vector<NodeId> joints;
    for (const Node *node : scene.nodes()) {
        if (node->name() == "tentacle")
            shape = node->id();
        else if (node->type() == NodeType::Joint4)
            joints.push_back(node->id());
    }
    SkinPtr skin;
    std::string note;
    if (!prepareBindSkin(scene, shape, joints, SkinMethod::Rotor, 4, skin, &note, error))
        return false;
    if (!note.empty()) {
        *error = "bone heat fell back to closest distance: " + note;
        return false; // the demo shows bone heat; a fallback here is a regression
    }
    return scene.push(new BindSkinCommand(scene, shape, skin), error);
}

int main(int argc, char **argv) {
    QCoreApplication app(argc, argv);
    if (argc != 2) {
        std::cerr << "usage: fourveo-make-demo-scenes OUT_DIR\n";
        return 2;
    }
    fourveo::sdk::PluginRegistry registry;
    registry.loadDefault();
    const fourveo::session::RegistryShapeSource source(registry);
    const std::string out = argv[1];
    for (const auto &[name, text] :
         {std::pair<std::string, std::string>{"passing-through.fourveo", passingThrough()},
          {"hypergrid.fourveo", hypergrid()},
          {"shape-gallery.fourveo", shapeGallery()},
          {"hyper-tentacle.fourveo", hyperTentacle()}}) {
        fourveo::doc::Scene scene;
        scene.setShapeSource(&source);
        std::string error;
        std::vector<std::string> warnings;
        if (!fourveo::doc::parseScene(text, name, scene, &error, &warnings)) {
            std::cerr << error << "\n";
            return 1;
        }
        for (const auto &w : warnings) {
            std::cerr << name << ": " << w << "\n";
            return 1; // a demo scene must load without a missing generator
        }
        if (name == "hyper-tentacle.fourveo" && !bindTentacle(scene, &error)) {
            std::cerr << name << ": " << error << "\n";
            return 1;
        }
        if (!fourveo::doc::saveScene(scene, out + "/" + name, &error)) {
            std::cerr << error << "\n";
            return 1;
        }
        std::cout << "wrote " << out << "/" << name << "\n";
    }
    return 0;
}
