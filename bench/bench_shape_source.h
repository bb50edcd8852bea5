#pragma once
// The shape generators the benchmarks' scenes use, straight from fourveo_shapes_core (no plugin
// loading in a benchmark): "hypercube" (size) and "hypersphere" (radius, segments), with the
// shapes plugin's defaults.
#include <fourveo/document/shape_source.h>
#include <fourveo/shapes/shapes.h>

#include <string>

namespace fourveo::bench {

class BenchShapeSource : public doc::ShapeSource {
public:
    bool generate(const std::string &id, const doc::ShapeParameters &params, TetMesh4 &out,
                  std::string *error) const override {
        auto get = [&](const char *name, double fallback) {
            const auto it = params.find(name);
            return it == params.end() ? fallback : it->second;
        };
        if (id == "hypercube") {
            out = shapes::makeHypercube(get("size", 2.0));
            return true;
        }
        if (id == "hypersphere") {
            out = shapes::makeHypersphere(get("radius", 1.0), int(get("segments", 8)));
            return true;
        }
        *error = "the benchmarks have no generator '" + id + "'";
        return false;
    }
};

/// One source for every benchmark scene (scenes keep a pointer to it).
inline const BenchShapeSource &benchShapeSource() {
    static const BenchShapeSource source;
    return source;
}

} // namespace fourveo::bench
