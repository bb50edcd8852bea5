// libFuzzer target: the OBJ first pass (plugins/formats scanObj). Accepted: the face and line
// statements' line numbers rise and lie inside the text, and the comment-free text keeps every
// line. Refused: "name:line: what".
#include "fuzz_check.h"

#include "obj_scan.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

using namespace fourveo;

namespace {

void checkLines(const std::vector<std::size_t> &lines, std::size_t lineCount, const char *what) {
    for (std::size_t i = 0; i < lines.size(); ++i) {
        fuzz::check(lines[i] >= 1 && lines[i] <= lineCount, what);
        fuzz::check(i == 0 || lines[i - 1] < lines[i], what);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const std::string name = "fuzz.obj";
    formats::ObjScan scan;
    std::string error;
    if (!formats::scanObj(text, name, scan, &error)) {
        fuzz::checkMessage(error, name);
        return 0;
    }
    const std::size_t lineCount = std::size_t(std::count(text.begin(), text.end(), '\n')) + 1;
    checkLines(scan.faceLines, lineCount, "face line outside the text or out of order");
    checkLines(scan.lineLines, lineCount, "l line outside the text or out of order");
    fuzz::check(std::size_t(std::count(scan.text.begin(), scan.text.end(), '\n')) <= lineCount,
                "the comment-free text has more lines than the file");
    return 0;
}
