#pragma once
// Frame sets as render farms write them (OpenCue's grammar), shared by fourveo-cli and the
// studio's export dialog.
//
//   7            one frame            -3           negative frames too
//   1-10         a range (also 1..10) 10-1         a falling range
//   1-10x3       every 3rd: 1 4 7 10  1-10y3       the frames x3 skips: 2 3 5 6 8 9
//   10-1x-3      10 7 4 1             1-10:3       staggered: 1 4 7 10, then 2 3 5 6 8 9
//   1-5,20,30-32 comma lists, entries in the order given
//
// A range with a step runs from its start towards its end, so the step's sign must match the
// direction (1-10x-1 and 10-1x2 are errors); a step is never 0. A frame that appears twice is
// kept once, at its first place. Spaces around entries are ignored.
#include <string>
#include <string_view>
#include <vector>

namespace fourveo::viz {

/// The most frames one set may hold, so a typo like 1-1000000000 fails instead of filling memory.
constexpr long long kMaxFrameSetSize = 10'000'000;

/// Parses `spec` into frames, in order. On failure returns false, leaves `frames` alone and sets
/// `error` to a message that quotes the entry and says what is wrong, e.g.
/// "'1-10x0': the step must not be 0". More than `maxFrames` frames are refused before they are
/// made ("more than N frames"); the fuzz target passes a lower limit to stay fast.
bool parseFrameSet(std::string_view spec, std::vector<int> &frames, std::string *error,
                   long long maxFrames = kMaxFrameSetSize);

/// parseFrameSet's grammar with sub-frames, for motion-blur samples (fourveo-cli eval and
/// export): a frame or a range end may have up to three decimals, and an x step may be a
/// fraction: "1-2x0.25" is 1 1.25 1.5 1.75 2, "12.5" one sub-frame. A y or : step, and the ends of
/// its range, stay whole frames. Every OpenCue set gives the same frames as parseFrameSet.
bool parseFrameSamples(std::string_view spec, std::vector<double> &frames, std::string *error,
                       long long maxFrames = kMaxFrameSetSize);
/// A frame as messages and USD time codes write it: "12" for a whole frame, "12.25" else.
std::string frameText(double frame);

/// The frames from `start` to `end` (both included) every `step` (> 0); start > end gives none.
std::vector<int> frameRange(int start, int end, int step = 1);

} // namespace fourveo::viz
