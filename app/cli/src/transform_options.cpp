#include "transform_options.h"

#include <cstdio>

namespace fourveo::cli {

std::vector<OptionSpec> transformOptionSpecs()
{
    return {
        {"translate", 0, "x,y,z,w", "translate the mesh (applied last)"},
        {"rotate", 0, "xy=DEG,...", "rotate in the planes xy xz xw yz yw zw, in degrees"},
        {"scale", 0, "s|sx,sy,sz,sw", "uniform or per-axis scale (applied first)"},
        {"shear", 0, "xy=H,...", "shear hxy hxz hxw hyz hyw hzw (x' = x + hxy·y + ...)"},
    };
}

namespace {

bool parseVector4(const std::string &flag, const std::string &text, Vec4 &out, std::string *error)
{
    const auto parts = splitList(text);
    if (parts.size() != 4) {
        *error = "--" + flag + ": expected four comma-separated numbers x,y,z,w, got '" + text + "'";
        return false;
    }
    for (int i = 0; i < 4; ++i) {
        if (!parseNumber(parts[i], out[i])) {
            *error = "--" + flag + ": '" + parts[i] + "' is not a number";
            return false;
        }
    }
    return true;
}

/// "xy=30,zw=-10" into six plane values; each plane at most once.
bool parsePlaneList(const std::string &flag, const std::string &text, std::array<double, 6> &out,
                    std::string *error)
{
    std::array<bool, 6> given{};
    for (const auto &part : splitList(text)) {
        const auto eq = part.find('=');
        if (eq == std::string::npos) {
            *error = "--" + flag + ": expected PLANE=VALUE, got '" + part + "'";
            return false;
        }
        const std::string name = part.substr(0, eq);
        Plane plane;
        if (!planeFromName(name.c_str(), plane)) {
            *error = "--" + flag + ": unknown plane '" + name + "' (planes: xy xz xw yz yw zw)";
            return false;
        }
        const int index = static_cast<int>(plane);
        if (given[index]) {
            *error = "--" + flag + ": plane '" + name + "' is given twice";
            return false;
        }
        if (!parseNumber(part.substr(eq + 1), out[index])) {
            *error = "--" + flag + ": '" + part.substr(eq + 1) + "' is not a number";
            return false;
        }
        given[index] = true;
    }
    return true;
}

} // namespace

bool parseTransformOptions(const Arguments &args, TransformComponents &out, std::string *error)
{
    TransformComponents c;
    if (const auto t = args.value("translate"); t && !parseVector4("translate", *t, c.translate, error))
        return false;
    if (const auto r = args.value("rotate")) {
        std::array<double, 6> degrees{};
        if (!parsePlaneList("rotate", *r, degrees, error))
            return false;
        for (int i = 0; i < kPlaneCount; ++i)
            c.rotate[i] = degToRad(degrees[i]);
    }
    if (const auto s = args.value("scale")) {
        double uniform = 0;
        if (s->find(',') == std::string::npos) {
            if (!parseNumber(*s, uniform)) {
                *error = "--scale: '" + *s + "' is not a number";
                return false;
            }
            c.scale = Vec4::Constant(uniform);
        } else if (!parseVector4("scale", *s, c.scale, error)) {
            return false;
        }
        for (int i = 0; i < 4; ++i) {
            if (c.scale[i] == 0.0) {
                *error = "--scale: a zero scale flattens the mesh; use a non-zero value";
                return false;
            }
        }
    }
    if (const auto h = args.value("shear"); h && !parsePlaneList("shear", *h, c.shear, error))
        return false;
    out = c;
    return true;
}

namespace {
/// Degrees went through radians and back; 12 significant digits hide the rounding (30, not
/// 29.999999999999996) while keeping every digit a user could have typed.
std::string degrees(double radians)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.12g", radToDeg(radians));
    return buffer;
}
} // namespace

std::string describeTransform(const TransformComponents &c)
{
    std::string text = "translate " + formatNumber(c.translate.x()) + "," + formatNumber(c.translate.y()) +
                       "," + formatNumber(c.translate.z()) + "," + formatNumber(c.translate.w());
    text += " rotate";
    for (int i = 0; i < kPlaneCount; ++i)
        text += std::string(i ? "," : " ") + planeName(static_cast<Plane>(i)) + "=" +
                degrees(c.rotate[i]);
    text += " scale " + formatNumber(c.scale.x()) + "," + formatNumber(c.scale.y()) + "," +
            formatNumber(c.scale.z()) + "," + formatNumber(c.scale.w());
    text += " shear";
    for (int i = 0; i < kPlaneCount; ++i)
        text += std::string(i ? "," : " ") + planeName(static_cast<Plane>(i)) + "=" +
                formatNumber(c.shear[i]);
    return text;
}

} // namespace fourveo::cli
