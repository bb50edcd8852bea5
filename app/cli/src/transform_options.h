#pragma once
// The transform flags of `slice` and `project`: --translate, --rotate, --scale, --shear.
#include "arguments.h"

#include <fourveo/math/transform.h>

#include <string>
#include <vector>

namespace fourveo::cli {

/// The option specs, in the order --help lists them.
std::vector<OptionSpec> transformOptionSpecs();

/// Reads the transform flags into channels (rotation in radians). Returns false with a message
/// naming the flag and the bad part, e.g. "--rotate: unknown plane 'xq' (planes: xy xz xw yz yw zw)".
bool parseTransformOptions(const Arguments &args, TransformComponents &out, std::string *error);

/// "translate 0,0,0,0.5 rotate xw=30 scale 1,1,1,1 shear -": for the OBJ header comment.
std::string describeTransform(const TransformComponents &c);

} // namespace fourveo::cli
