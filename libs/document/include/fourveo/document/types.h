#pragma once
// The small value types of the document: node ids, node types and the per-node enums, with the
// stable lower-case names the scene files and the CLI use.
#include <cstdint>
#include <optional>
#include <string_view>

namespace fourveo::doc {

/// A node's identity: stable for the node's life, across undo and redo and through save and
/// load. 0 (kNoNode) is the invisible root and means "no node".
using NodeId = std::uint64_t;
constexpr NodeId kNoNode = 0;

enum class NodeType : std::uint8_t {
    Group,   ///< a 4D transform with children
    Shape4,  ///< a 4D shape: a generated or imported TetMesh4
    Object3, ///< a 3D object (TriMesh3) in the 3D world, the view's hyperplane; 3D channels only
    Camera4, ///< a 4D camera: its world transform defines view space
    Joint4, ///< a joint of a skeleton: T·orient·R·S, no geometry (docs/architecture.md, Rigging)
    IkHandle4, ///< a two-bone IK handle: its world position is the goal of a joint chain (node.h)
};

/// How a 4D shape is drawn in the viewport and exported.
enum class DisplayMode : std::uint8_t { Slice, Projection, Both, Hidden };
constexpr int kDisplayModeCount = 4;

/// Where a node's rotation comes from: the six Euler channels, or a rotor track (orientation keys
/// interpolated by slerp). With an empty track a rotor-mode node uses its static Euler values.
enum class RotationMode : std::uint8_t { Euler, Rotor };

/// How a skin blends its joints' skinning matrices (fourveo/rig/skinning.h).
enum class SkinMethod : std::uint8_t { Linear, Rotor };

/// "group", "shape4", "object3", "camera4", "joint4", "ikHandle4".
std::string_view nodeTypeName(NodeType type);
std::optional<NodeType> nodeTypeFromName(std::string_view name);
/// "slice", "projection", "both", "hidden".
std::string_view displayModeName(DisplayMode mode);
std::optional<DisplayMode> displayModeFromName(std::string_view name);
/// "euler", "rotor".
std::string_view rotationModeName(RotationMode mode);
std::optional<RotationMode> rotationModeFromName(std::string_view name);
/// "linear", "rotor".
std::string_view skinMethodName(SkinMethod method);
std::optional<SkinMethod> skinMethodFromName(std::string_view name);

} // namespace fourveo::doc
