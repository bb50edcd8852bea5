// libFuzzer target: fourveo-cli's option parser with the transform flags of slice and project
// (app/cli parseArguments, parseTransformOptions). The input is the command line, one argument a
// line. Accepted: finite, non-zero scales and a description. Refused: a message naming a flag.
#include "fuzz_check.h"

#include "arguments.h"
#include "transform_options.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

using namespace fourveo;

namespace {

bool finite(const Vec4 &v) {
    return v.allFinite();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    std::vector<std::string> words;
    for (std::size_t start = 0; start <= text.size();) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        words.emplace_back(text.substr(start, end - start));
        start = end + 1;
    }
    std::string error;
    cli::Arguments args;
    if (!cli::parseArguments(words, cli::transformOptionSpecs(), args, &error)) {
        fuzz::check(!error.empty(), "arguments refused without a message");
        return 0;
    }
    TransformComponents c;
    if (!cli::parseTransformOptions(args, c, &error)) {
        fuzz::check(error.rfind("--", 0) == 0, "a transform message that names no flag", error);
        return 0;
    }
    fuzz::check(finite(c.translate) && finite(c.scale), "a non-finite translate or scale");
    for (int i = 0; i < kPlaneCount; ++i)
        fuzz::check(std::isfinite(c.rotate[i]) && std::isfinite(c.shear[i]),
                    "a non-finite rotation or shear");
    for (int i = 0; i < 4; ++i)
        fuzz::check(c.scale[i] != 0.0, "a zero scale accepted");
    fuzz::check(!cli::describeTransform(c).empty(), "no description");
    return 0;
}
