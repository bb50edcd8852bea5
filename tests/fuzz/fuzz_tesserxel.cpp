// libFuzzer target: tesserxel's 4D OBJ (plugins/formats parseTesserxel, with the weld, orient and
// validate steps the importer runs). Accepted: indices in range and at least one tetrahedron.
// Refused: "name:line: what" or "name: what".
#include "fuzz_check.h"

#include "tesserxel_format.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

using namespace fourveo;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const std::string name = "fuzz.obj4";
    TetMesh4 mesh;
    std::string error;
    if (!formats::parseTesserxel(text, name, mesh, &error)) {
        fuzz::checkMessage(error, name);
        fuzz::check(mesh.positions.empty() && mesh.tets.empty(), "refused but changed the mesh");
        return 0;
    }
    fuzz::checkTetMesh(mesh);
    fuzz::check(!mesh.tets.empty(), "accepted without a tetrahedron");
    return 0;
}
