#pragma once
// Measuring a TriMesh3 (a slice or a projection) for tests: is it watertight and outward, what is
// its volume and area.
//
// Shared test helper: other tests may use it too (the shapes tests do, for slices of the 16-cell,
// 24-cell, hypersphere and hypercrystal): add ${PROJECT_SOURCE_DIR}/tests/mesh/trimesh_measure.cpp
// to the test's SOURCES and `#include "trimesh_measure.h"` (with tests/mesh on the include path,
// e.g. target_include_directories(test_x PRIVATE ${PROJECT_SOURCE_DIR}/tests/mesh)). It only
// needs fourveo_mesh.
#include <fourveo/mesh/tetmesh4.h>

#include <cstddef>
#include <string>

namespace fourveo::test {

struct TriMeshMeasure {
    std::size_t triangles = 0;
    std::size_t invalidIndices = 0;         ///< triangles referring past the position array
    std::size_t repeatedIndexTriangles = 0; ///< a corner index used twice
    std::size_t zeroAreaTriangles = 0;      ///< (p1 − p0) × (p2 − p0) is exactly zero
    std::size_t boundaryEdges = 0;          ///< undirected edges used by one triangle
    std::size_t nonManifoldEdges = 0;       ///< used by three or more
    std::size_t misorientedEdges = 0;       ///< used twice, but both times in the same direction
    std::size_t unusedVertices = 0;
    /// Every undirected edge is used by exactly two triangles, in opposite directions.
    bool watertight = false;
    /// Signed volume by the divergence theorem, (1/6)·Σ p0 · (p1 × p2): positive when the
    /// triangles are counter-clockwise seen from outside.
    double volume = 0.0;
    double area = 0.0;
    Vec3 boundsMin = Vec3::Zero(), boundsMax = Vec3::Zero(); ///< of the used vertices

    /// Watertight with a positive volume.
    bool outward() const { return watertight && volume > 0; }
    /// One line for test failure messages.
    std::string summary() const;
};

TriMeshMeasure measureTriMesh(const TriMesh3 &mesh);

} // namespace fourveo::test
