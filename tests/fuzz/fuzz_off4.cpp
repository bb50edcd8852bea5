// libFuzzer target: the 4OFF reader and its tetrahedraliser (plugins/formats importOff4). What it
// accepts is a mesh with indices in range; what it refuses has "name:line: what" or "name: what".
#include "fuzz_check.h"

#include "off4_reader.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

using namespace fourveo;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const std::string name = "fuzz.off";
    TetMesh4 mesh;
    std::string error;
    if (!formats::importOff4(text, name, mesh, &error)) {
        fuzz::checkMessage(error, name);
        fuzz::check(mesh.positions.empty() && mesh.tets.empty(), "refused but changed the mesh");
        return 0;
    }
    fuzz::checkTetMesh(mesh);
    fuzz::check(!mesh.tets.empty(), "accepted a 4OFF file as an empty mesh");
    return 0;
}
