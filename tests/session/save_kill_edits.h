#pragma once
// The scene and the edits of the kill -9 tests, shared by the test and the child process it
// kills (save_kill_child.cpp), so both know exactly what the old and the new file hold.
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/value_commands.h>
#include <fourveo/shapes/shapes.h>

namespace fourveo::session::test {

/// An imported hypersphere of 48·10³ = 48,000 tetrahedra: about 3.8 MB of 4DO text in the scene
/// file, so that writing it takes long enough for a kill to land in the middle.
inline bool addBigMesh(doc::Scene &scene) {
    return scene.push(
        new doc::ImportMeshCommand(scene, shapes::makeHypersphere(1.0, 10), "bigSphere"));
}

/// The unsaved change a run makes before it saves (step 1) and, for the autosave runs, the one
/// it makes before the second autosave (step 2). Each is one undo step.
inline bool editStep(doc::Scene &scene, int step) {
    const doc::NodeId node = scene.nodes().front()->id();
    return scene.push(new doc::SetAttributeCommand(scene, node, doc::Channel::Tw, 0.25 * step));
}

} // namespace fourveo::session::test
