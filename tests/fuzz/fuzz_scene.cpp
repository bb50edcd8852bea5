// libFuzzer target: .fourveo scenes (libs/document parseScene), embedded 4DO meshes included.
// Refused: "name:line: what". Accepted: the scene writes, reads back, and writes the same bytes
// again (what a reader takes, the writer keeps).
#include "fuzz_check.h"

#include <fourveo/document/scene.h>
#include <fourveo/document/scene_file.h>
#include <fourveo/document/shape_source.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

using namespace fourveo;

namespace {

// One small mesh for the generators the seeds name, whatever their parameters: the target reads
// scenes, it does not test the shape generators (a fuzzed "segments" would only make it slow).
class FuzzShapeSource : public doc::ShapeSource {
public:
    bool generate(const std::string &generatorId, const doc::ShapeParameters &, TetMesh4 &out,
                  std::string *error) const override {
        if (generatorId != "simplex" && generatorId != "hypercube" &&
            generatorId != "hypersphere") {
            if (error)
                *error = "unknown generator";
            return false;
        }
        TetMesh4 m;
        m.positions = {Vec4(0, 0, 0, 0), Vec4(1, 0, 0, 0), Vec4(0, 1, 0, 0), Vec4(0, 0, 1, 0),
                       Vec4(0, 0, 0, 1)};
        m.tets = {{1, 2, 3, 4}, {0, 2, 3, 4}, {0, 1, 3, 4}, {0, 1, 2, 4}, {0, 1, 2, 3}};
        out = m;
        return true;
    }
};

const FuzzShapeSource kSource;

// The first line where two texts differ, both versions.
std::string firstDifference(const std::string &a, const std::string &b) {
    std::size_t line = 1, start = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size() && a[i] == b[i]; ++i) {
        if (a[i] == '\n') {
            ++line;
            start = i + 1;
        }
    }
    auto lineAt = [start](const std::string &text) {
        return text.substr(start, text.find('\n', start) - start);
    };
    return "line " + std::to_string(line) + ":\n  first:  " + lineAt(a) +
           "\n  second: " + lineAt(b);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const std::string name = "fuzz.fourveo";
    doc::Scene scene;
    scene.setShapeSource(&kSource);
    std::string error;
    std::vector<std::string> warnings;
    if (!doc::parseScene(text, name, scene, &error, &warnings)) {
        fuzz::checkMessage(error, name);
        return 0;
    }
    const std::string written = doc::serializeScene(scene);
    doc::Scene again;
    again.setShapeSource(&kSource);
    if (!doc::parseScene(written, "written.fourveo", again, &error))
        fuzz::broken("serializeScene wrote what parseScene refuses", error + "\n" + written);
    fuzz::check(again.nodeCount() == scene.nodeCount(), "the written scene has other nodes");
    const std::string rewritten = doc::serializeScene(again);
    if (rewritten != written)
        fuzz::broken("writing the read-back scene differs", firstDifference(written, rewritten));
    return 0;
}
