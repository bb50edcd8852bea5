// libFuzzer target: the OBJ importer (plugins/formats parseObj: statements, faces,
// triangulation). Accepted: a triangle mesh with indices in range. Refused: "name:line: what" or
// "name: what", and the output untouched.
#include "fuzz_check.h"

#include "obj_import.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

using namespace fourveo;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const std::string name = "fuzz.obj";
    TriMesh3 mesh;
    std::string error;
    if (!formats::parseObj(text, name, mesh, &error)) {
        fuzz::checkMessage(error, name);
        fuzz::check(mesh.positions.empty() && mesh.triangles.empty(),
                    "refused but changed the mesh");
        return 0;
    }
    fuzz::checkTriMesh(mesh);
    return 0;
}
