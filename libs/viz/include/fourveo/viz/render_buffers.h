#pragma once
// What the GPU gets per ObjectGeometry: interleaved float vertex arrays and 32-bit index
// arrays, ready for Qt3D QBuffer/QAttribute (or glBufferData), and the ground grid.
//
// - solid: lit, opaque triangles (a slice, the cross-section of a "both" view (its
//   ObjectGeometry::section), a 3D object).
//   Vertex = position xyz, normal xyz, colour rgba (kSolidStride floats; the object's colour,
//   or its per-position ObjectGeometry::colors / sectionColors when it has them). Per-corner
//   normals from TriMesh3::normals/triangleNormals; a (position, normal) pair used by several
//   corners is one vertex; flat face normals (one vertex per corner) when the mesh has none.
// - projection: the vertices of a projection, position xyz and colour rgba (kLineStride
//   floats), shared by `lineIndices` (feature edges, pairs) and `faceIndices` (translucent cell
//   faces, triples). The colour is the object's colour shifted with the vertex's view w (the
//   depth cue): towards red above the 3D world (w > 0), towards blue below, unchanged at w = 0,
//   so it reads like the projected markers. Per-position ObjectGeometry::colors (the heat of
//   Paint Skin Weights) replace the cued colour. The vertex alpha is the object's; the material of
//   the translucent faces scales it by kProjectionFaceAlpha (lines and faces share vertices).
//   Faces are unlit and ignore the mesh's normals, so a viewport in projection mode computes its
//   frame geometry with FrameGeometryOptions::normals off (no per-face normals to make).
//
// Buffers are reused: building into the same ObjectBuffers again allocates only when a frame
// needs more room than any before.
#include <fourveo/viz/frame_geometry.h>

#include <array>
#include <cstdint>
#include <vector>

namespace fourveo::viz {

constexpr int kSolidStride = 10; ///< floats per solid vertex: px py pz nx ny nz r g b a
constexpr int kLineStride = 7;   ///< floats per projection / grid vertex: px py pz r g b a
/// What the translucent projection faces' material multiplies the vertex alpha by.
constexpr float kProjectionFaceAlpha = 0.25f;

struct RenderBufferOptions {
    bool depthCue = true;
    /// |view w| at which the depth cue reaches full strength (it is linear up to there).
    double depthCueRange = 1.0;
    /// How far the colour moves towards the cue colour at full strength, in [0, 1].
    double depthCueStrength = 0.65;
    doc::Color4 aboveColor{1.0, 0.15, 0.1, 1.0}; ///< cue colour for view w > 0
    doc::Color4 belowColor{0.1, 0.3, 1.0, 1.0};  ///< cue colour for view w < 0
};

struct ObjectBuffers {
    doc::NodeId id = doc::kNoNode;
    std::vector<float> solidVertices;
    std::vector<std::uint32_t> solidIndices; ///< triangles, counter-clockwise seen from outside
    std::vector<float> projectionVertices;
    std::vector<std::uint32_t> lineIndices; ///< segments, two per line
    std::vector<std::uint32_t> faceIndices; ///< translucent triangles, three per face
    /// The TriMesh3::topologyKey whose lists lineIndices and faceIndices are (0: none). While it
    /// stays the same from one build to the next the index lists are unchanged: they were not
    /// copied again, and a GPU upload can skip them too.
    std::uint64_t indexKey = 0;
    std::uint32_t indexEnd = 0; ///< with indexKey: 1 + the highest index in the lists

    std::size_t solidVertexCount() const { return solidVertices.size() / kSolidStride; }
    std::size_t projectionVertexCount() const { return projectionVertices.size() / kLineStride; }
    bool empty() const {
        return solidIndices.empty() && lineIndices.empty() && faceIndices.empty();
    }

    /// Working storage of the build, kept so that later frames do not allocate.
    struct Scratch {
        std::vector<std::uint32_t> normalOwner, normalVertex;
        std::vector<std::array<std::uint32_t, 2>> corners; ///< (position, normal) per vertex
    } scratch;
};

struct FrameBuffers {
    std::vector<ObjectBuffers> objects; ///< one per FrameGeometry object, same order
};

/// The depth-cued colour of a projection vertex at view w.
doc::Color4 depthCueColor(const doc::Color4 &base, double viewW, const RenderBufferOptions &o);

/// Builds one object's buffers. Slice (and 3D objects): every triangle solid. Projection:
/// triangles translucent, segments lines. Both: the projection so, and the section solid. A
/// projection mesh without TriMesh3::w (view w per position) gets no depth cue.
void buildObjectBuffers(const ObjectGeometry &object, const RenderBufferOptions &options,
                        ObjectBuffers &out, int threads = 1);
/// Every object of a frame; `threads` ≤ 0: all cores (whole objects are split between threads,
/// or one large object's loops). The buffers never depend on the thread count.
void buildRenderBuffers(const FrameGeometry &geometry, const RenderBufferOptions &options,
                        FrameBuffers &out, int threads = 1);

struct GroundGridOptions {
    double halfExtent = 10.0; ///< the grid covers [−halfExtent, halfExtent]² of the plane y = 0
    double spacing = 1.0;
    int majorEvery = 5;                          ///< every n-th line is a major line
    doc::Color4 minorColor{0.35, 0.35, 0.35, 1}; ///< Maya's grey grid
    doc::Color4 majorColor{0.5, 0.5, 0.5, 1};
    doc::Color4 xAxisColor{0.8, 0.2, 0.2, 1}; ///< the line z = 0 (along x)
    doc::Color4 zAxisColor{0.2, 0.3, 0.9, 1}; ///< the line x = 0 (along z)
};

/// The ground grid in the plane y = 0 of the 3D world as line vertices (kLineStride floats per
/// vertex, two per line, drawn as GL lines without indices). Reuses `out`. Bad options (non-
/// finite, spacing ≤ 0, more than 10 001 lines per direction) give an empty grid.
void buildGroundGrid(const GroundGridOptions &options, std::vector<float> &out);

} // namespace fourveo::viz
