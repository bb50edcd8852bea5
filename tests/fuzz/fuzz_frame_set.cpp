// libFuzzer target: the frame-set grammar (libs/viz parseFrameSet). Accepted: at most the limit
// of frames, none twice. Refused: a message and the frames untouched. The limit is lower than
// the programs' kMaxFrameSetSize: the same checks, but no input spends seconds making millions
// of frames (under ASan "1-10000000" takes 8 s of CPU).
#include "fuzz_check.h"

#include <fourveo/viz/frame_set.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

using namespace fourveo;

namespace {
constexpr long long kFuzzMaxFrames = 10'000;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string_view spec(reinterpret_cast<const char *>(data), size);
    std::vector<int> frames{42};
    std::string error;
    if (!viz::parseFrameSet(spec, frames, &error, kFuzzMaxFrames)) {
        fuzz::check(!error.empty(), "refused without a message");
        fuzz::check(frames.size() == 1 && frames[0] == 42, "refused but changed the frames");
        return 0;
    }
    fuzz::check(!frames.empty() && frames.size() <= std::size_t(kFuzzMaxFrames),
                "no frames, or more than allowed");
    std::vector<int> sorted = frames;
    std::sort(sorted.begin(), sorted.end());
    fuzz::check(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end(),
                "a frame appears twice");
    return 0;
}
