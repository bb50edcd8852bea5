// libFuzzer target: the 4DO reader (libs/mesh parse4do). A file it accepts gives a mesh whose
// indices are in range and that format4do writes and parse4do reads back to the same counts; a
// file it refuses gives "name:line: what".
#include "fuzz_check.h"

#include <fourveo/mesh/fourdo.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

using namespace fourveo;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const std::string name = "fuzz.4do";
    TetMesh4 mesh;
    std::string error;
    if (!parse4do(text, name, mesh, &error)) {
        fuzz::checkMessage(error, name);
        return 0;
    }
    fuzz::check(error.empty(), "accepted with a message", error);
    fuzz::checkTetMesh(mesh);
    const std::string written = format4do(mesh);
    TetMesh4 again;
    if (!parse4do(written, "written.4do", again, &error))
        fuzz::broken("format4do wrote what parse4do refuses", error);
    fuzz::check(
        again.positions.size() == mesh.positions.size() && again.tets.size() == mesh.tets.size() &&
            again.cellCount() == mesh.cellCount() && again.polylineCount() == mesh.polylineCount(),
        "the written mesh reads back with other counts");
    return 0;
}
