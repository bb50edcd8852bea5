#pragma once
// One frame of an OBJ sequence: the Fourveo header comment (program and version, frame, camera,
// each object's transform, as the original Fourveo prototype wrote it), `mtllib`, then one `o`
// group with `usemtl` per visible object that has geometry at this frame. And the shared .mtl
// with the objects' colours.
#include <fourveo/document/evaluate.h>
#include <fourveo/mesh/obj.h>

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace fourveo::doc {
class Scene;
}

namespace fourveo::viz {

struct FrameGeometry;
struct FrameGeometryOptions;

/// The names objects get in OBJ files: the node's name with whitespace and control characters
/// turned into '_' (importers split `o` and `usemtl` lines at spaces), made unique over the
/// scene: a later node with a name already taken gets "_<id>" appended. Fixed for a whole
/// export, so an object keeps its name in every frame.
class ObjNames {
public:
    explicit ObjNames(const doc::Scene &scene);
    /// "node<id>" for an id the scene did not have.
    std::string name(doc::NodeId id) const;

private:
    std::unordered_map<doc::NodeId, std::string> m_names;
};

/// The materials of an export: one per object and colour it shows, named like the object
/// ("cube"); an object whose colour is animated gets "cube_2", "cube_3", ... for its later
/// colours. Filled from every frame before any is written, so all frames share one .mtl.
class MaterialLibrary {
public:
    /// Adds the colours of the shapes and objects visible in `frame`.
    void add(const doc::EvaluatedScene &frame, const ObjNames &names);
    /// The material for an object's colour, or null when add() never saw it.
    const std::string *material(doc::NodeId id, const doc::Color4 &color) const;
    /// The .mtl text: a comment line, then per material `newmtl`, `Kd r g b`, `d alpha`, in the
    /// order the materials were first seen.
    std::string format(const std::string &comment) const;
    std::size_t size() const { return m_order.size(); }

private:
    struct Entry {
        std::string name;
        doc::Color4 color;
    };
    std::map<std::pair<doc::NodeId, doc::Color4>, std::size_t> m_index;
    std::unordered_map<doc::NodeId, int> m_countPerNode;
    std::vector<Entry> m_order;
};

struct ObjFrameSettings {
    std::string program;         ///< first header line, e.g. "Fourveo 0.1.0 (fourveo-cli export)"
    std::string source;          ///< the scene file's name
    std::string view;            ///< how shapes were drawn, e.g. "slice at view w = 0"
    std::string materialLibrary; ///< the `mtllib` file name; empty for none (no usemtl either)
    ObjWriteOptions write;
};

/// How the geometry was drawn, for the header's "view" line (ObjFrameSettings::view), e.g.
/// "display modes from the scene; slices at view w = 0; parallel projection".
std::string describeView(const FrameGeometryOptions &options, double eyeDistance);

/// The header comment of a frame (without the leading '#'s, one line per entry).
std::string objFrameHeader(const doc::Scene &scene, const doc::EvaluatedScene &frame,
                           const FrameGeometry &geometry, const ObjNames &names,
                           const ObjFrameSettings &settings);

/// Appends a whole frame file to `out`. Depends only on its arguments, so any thread computing
/// the same frame writes the same bytes. A number no float holds is never written: false, with
/// `error` (when given) naming the object and the number, and `out` is then incomplete.
bool appendObjFrame(std::string &out, const doc::Scene &scene, const doc::EvaluatedScene &frame,
                    const FrameGeometry &geometry, const ObjNames &names,
                    const MaterialLibrary &materials, const ObjFrameSettings &settings,
                    std::string *error = nullptr);

} // namespace fourveo::viz
