// libFuzzer target: the frame-set grammar (libs/viz parseFrameSet) and its sub-frame superset
// (parseFrameSamples). Accepted: at most the limit of frames, none twice, sub-frames in
// thousandths, and every set the whole-frame grammar takes gives the same frames in both.
// Refused: a message and the frames untouched. The limit is lower than
// the programs' kMaxFrameSetSize: the same checks, but no input spends seconds making millions
// of frames (under ASan "1-10000000" takes 8 s of CPU).
#include "fuzz_check.h"

#include <fourveo/viz/frame_set.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

using namespace fourveo;

namespace {
constexpr long long kFuzzMaxFrames = 10'000;
}

namespace {

// The sub-frame grammar on the same spec; `whole` are the frames parseFrameSet gave, or null when
// it refused the spec.
void checkSamples(std::string_view spec, const std::vector<int> *whole) {
    std::vector<double> samples{42.5};
    std::string error;
    if (!viz::parseFrameSamples(spec, samples, &error, kFuzzMaxFrames)) {
        fuzz::check(!error.empty(), "sub-frames refused without a message");
        fuzz::check(samples.size() == 1 && samples[0] == 42.5,
                    "sub-frames refused but changed the frames");
        fuzz::check(whole == nullptr, "a whole-frame set refused by the sub-frame grammar");
        return;
    }
    fuzz::check(!samples.empty() && samples.size() <= std::size_t(kFuzzMaxFrames),
                "no sub-frames, or more than allowed");
    // A sub-frame is a whole number of thousandths divided by 1000, the double nearest to it:
    // f · 1000 is off by up to 1000 ulps of f, more than any fixed tolerance at large frames
    // (136480042.3 · 1000 is 1.5e-5 off), so the check divides back instead.
    for (const double f : samples)
        fuzz::check(std::round(f * 1000.0) / 1000.0 == f, "a sub-frame finer than a thousandth");
    std::vector<double> sorted = samples;
    std::sort(sorted.begin(), sorted.end());
    fuzz::check(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end(),
                "a sub-frame appears twice");
    if (whole)
        fuzz::check(samples == std::vector<double>(whole->begin(), whole->end()),
                    "a whole-frame set means other frames in the sub-frame grammar");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const std::string_view spec(reinterpret_cast<const char *>(data), size);
    std::vector<int> frames{42};
    std::string error;
    if (!viz::parseFrameSet(spec, frames, &error, kFuzzMaxFrames)) {
        fuzz::check(!error.empty(), "refused without a message");
        fuzz::check(frames.size() == 1 && frames[0] == 42, "refused but changed the frames");
        checkSamples(spec, nullptr);
        return 0;
    }
    fuzz::check(!frames.empty() && frames.size() <= std::size_t(kFuzzMaxFrames),
                "no frames, or more than allowed");
    std::vector<int> sorted = frames;
    std::sort(sorted.begin(), sorted.end());
    fuzz::check(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end(),
                "a frame appears twice");
    checkSamples(spec, &frames);
    return 0;
}
