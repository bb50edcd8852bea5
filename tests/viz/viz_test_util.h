#pragma once
// Shared by the viz tests: scenes written as JSON and read with the document's own reader, with
// shapes from fourveo_shapes_core.
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/shape_source.h>

#include <fourveo/shapes/shapes.h>

#include <QtTest>

#include <memory>
#include <stdexcept>
#include <string>

namespace fourveo::viz::test {

/// "hypercube" (size) and "hypersphere" (radius, segments), as the shapes plugin offers them.
class CoreShapeSource : public doc::ShapeSource {
public:
    bool generate(const std::string &generatorId, const doc::ShapeParameters &params, TetMesh4 &out,
                  std::string *error) const override {
        auto get = [&](const char *id, double fallback) {
            const auto it = params.find(id);
            return it == params.end() ? fallback : it->second;
        };
        try {
            if (generatorId == "hypercube") {
                out = shapes::makeHypercube(get("size", 2.0));
                return true;
            }
            if (generatorId == "hypersphere") {
                out = shapes::makeHypersphere(get("radius", 1.0), int(get("segments", 8)));
                return true;
            }
        } catch (const std::invalid_argument &e) {
            *error = e.what();
            return false;
        }
        *error = "unknown generator";
        return false;
    }
};

inline const CoreShapeSource &shapeSource() {
    static const CoreShapeSource source;
    return source;
}

/// A scene from the JSON of its node list (frames 1..10).
inline std::unique_ptr<doc::Scene> sceneFromNodes(const std::string &nodes,
                                                  const std::string &activeCamera = "null") {
    auto scene = std::make_unique<doc::Scene>();
    scene->setShapeSource(&shapeSource());
    const std::string text = R"({"format": "fourveo-scene", "version": 1,
        "time": {"start": 1, "end": 10, "fps": 24}, "activeCamera": )" +
                             activeCamera + R"(, "nodes": [)" + nodes + "]}";
    std::string error;
    std::vector<std::string> warnings;
    if (!doc::parseScene(text, "test.fourveo", *scene, &error, &warnings) || !warnings.empty())
        qFatal("test scene does not load: %s", error.c_str());
    return scene;
}

/// A hypercube node of edge 2 with extra attributes ("tw": 0.5, ...).
inline std::string hypercube(int id, const std::string &name, const std::string &attributes = {},
                             int parent = 0) {
    return R"({"id": )" + std::to_string(id) + R"(, "name": ")" + name +
           R"(", "type": "shape4", "parent": )" + (parent ? std::to_string(parent) : "null") +
           (attributes.empty() ? "" : R"(, "attributes": {)" + attributes + "}") +
           R"(, "shape": {"generator": "hypercube", "parameters": {"size": 2}}})";
}

/// The unit cube [0,1]³ as a closed, outward 3D object with per-face normals.
inline std::string unitCube(int id, const std::string &name, const std::string &attributes = {}) {
    return R"({"id": )" + std::to_string(id) + R"(, "name": ")" + name +
           R"(", "type": "object3", "parent": null)" +
           (attributes.empty() ? "" : R"(, "attributes": {)" + attributes + "}") +
           R"(, "mesh3": {"positions": [0,0,0, 1,0,0, 1,1,0, 0,1,0, 0,0,1, 1,0,1, 1,1,1, 0,1,1],
              "triangles": [0,2,1, 0,3,2, 4,5,6, 4,6,7, 0,1,5, 0,5,4, 2,3,7, 2,7,6, 1,2,6, 1,6,5, 0,4,7, 0,7,3],
              "normals": [0,0,-1, 0,0,1, 0,-1,0, 0,1,0, 1,0,0, -1,0,0],
              "triangleNormals": [0,0,0, 0,0,0, 1,1,1, 1,1,1, 2,2,2, 2,2,2, 3,3,3, 3,3,3, 4,4,4, 4,4,4, 5,5,5, 5,5,5]}})";
}

} // namespace fourveo::viz::test
