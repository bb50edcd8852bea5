#pragma once
// ChangeValue commands: static attribute values, rotation mode, shape parameters, time settings
// and the active camera.
#include <fourveo/document/channels.h>
#include <fourveo/document/node.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/scene_command.h>

#include <vector>

namespace fourveo::doc {

/// Sets static values. On an animated channel the curve still decides the evaluated value (an
/// editor keys such channels with SetKeysCommand instead). Refused for channels the node does
/// not have and for invalid values (isValidValue).
class SetAttributeCommand : public ChangeValue<ChannelRef, double> {
public:
    SetAttributeCommand(Scene &scene, NodeId node, Channel channel, double value);
    /// One value per target.
    SetAttributeCommand(Scene &scene, std::vector<ChannelRef> targets, std::vector<double> values);
    int id() const override { return int(CommandId::SetAttribute); }

protected:
    double getValue(const ChannelRef &target) const override;
    void setValue(const ChannelRef &target, const double &value) override;

private:
    void init(std::vector<ChannelRef> targets, std::vector<double> values);
};

class SetRotationModeCommand : public ChangeValue<NodeId, RotationMode> {
public:
    /// Switching keeps the Euler channels and the rotor track; only the source changes.
    SetRotationModeCommand(Scene &scene, NodeId node, RotationMode mode);
    int id() const override { return int(CommandId::SetRotationMode); }

protected:
    RotationMode getValue(const NodeId &node) const override;
    void setValue(const NodeId &node, const RotationMode &mode) override;
};

/// A 4D shape's generator and mesh. Two states are the same edit when the specs are equal.
struct ShapeState {
    ShapeSpec spec;
    Mesh4Ptr mesh;
    friend bool operator==(const ShapeState &a, const ShapeState &b) { return a.spec == b.spec; }
};

/// Changes a generated shape's generator and/or parameters: the mesh is regenerated now through
/// the scene's ShapeSource (refused when that fails), so undo and redo only swap meshes.
class ChangeShapeCommand : public ChangeValue<NodeId, ShapeState> {
public:
    ChangeShapeCommand(Scene &scene, NodeId node, const ShapeSpec &spec);
    int id() const override { return int(CommandId::ChangeShape); }

protected:
    ShapeState getValue(const NodeId &node) const override;
    void setValue(const NodeId &node, const ShapeState &state) override;
};

/// Frame range and fps: start ≤ end, fps > 0, all finite.
class SetTimeSettingsCommand : public ChangeValue<int, TimeSettings> {
public:
    SetTimeSettingsCommand(Scene &scene, const TimeSettings &settings);
    int id() const override { return int(CommandId::SetTimeSettings); }

protected:
    TimeSettings getValue(const int &) const override;
    void setValue(const int &, const TimeSettings &settings) override;
};

/// A camera of the scene, or kNoNode for none (the view is then the identity).
class SetActiveCameraCommand : public ChangeValue<int, NodeId> {
public:
    SetActiveCameraCommand(Scene &scene, NodeId camera);
    int id() const override { return int(CommandId::SetActiveCamera); }

protected:
    NodeId getValue(const int &) const override;
    void setValue(const int &, const NodeId &camera) override;
};

} // namespace fourveo::doc
