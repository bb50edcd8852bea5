#pragma once
// The base of every document command, and ChangeValue, the template for "set this value on
// these targets" edits (after Tiled's ChangeValue<>).
//
// Drags: an editor pushes one command per mouse move, each with
// `setMergeable(std::exchange(m_mergeUndo, true))`, and clears m_mergeUndo when the drag ends.
// The first push of a drag is not mergeable and starts a step; the following ones merge into it
// (same kind of command, same targets), so the whole drag is one undo step. A drag that ends
// where it started makes the step obsolete and it disappears.
#include <QString>
#include <QUndoCommand>

#include <string>
#include <vector>

namespace fourveo::doc {

class Scene;

/// Merge ids (QUndoCommand::id()): one per kind of mergeable edit.
enum class CommandId : int {
    SetAttribute = 4000,
    RenameNode,
    SetRotationMode,
    ChangeShape,
    SetKeys,
    MoveKeys,
    SetTangents,
    SetInfinity,
    SetCurveWeighted,
    SetRotorKey,
    CameraLookAt,
    SetTimeSettings,
    SetActiveCamera,
    SetShownValues,
    SetJointAttributes,
};

class SceneCommand : public QUndoCommand {
public:
    Scene &scene() const { return *m_scene; }
    /// False when the arguments were wrong (unknown node, value out of range, ...): the command
    /// is then obsolete and error() says why. Scene::push refuses it.
    bool isValid() const { return m_error.empty(); }
    const std::string &error() const { return m_error; }

    /// See the header comment: set on every push of a drag but the first.
    void setMergeable(bool mergeable) { m_mergeable = mergeable; }
    bool isMergeable() const { return m_mergeable; }

protected:
    SceneCommand(Scene &scene, const QString &text);
    /// Marks the command invalid (and obsolete, so a stack never runs it).
    void fail(std::string message);

private:
    Scene *m_scene;
    std::string m_error;
    bool m_mergeable = false;
};

template <typename Target, typename Value>
class ChangeValue : public SceneCommand {
public:
    void undo() override { apply(m_oldValues); }
    void redo() override { apply(m_newValues); }
    bool mergeWith(const QUndoCommand *other) override {
        // The stack only offers commands with the same id(), that is of the same class.
        const auto *o = static_cast<const ChangeValue *>(other);
        if (!o->isMergeable() || &o->scene() != &scene() || o->m_targets != m_targets)
            return false;
        m_newValues = o->m_newValues;
        setObsolete(m_newValues == m_oldValues);
        return true;
    }
    const std::vector<Target> &targets() const { return m_targets; }

protected:
    using SceneCommand::SceneCommand;
    /// Called by the derived constructor once the (checked) targets and new values are known:
    /// records the current values, and makes the command obsolete when nothing would change.
    void setChange(std::vector<Target> targets, std::vector<Value> newValues) {
        m_targets = std::move(targets);
        m_newValues = std::move(newValues);
        m_oldValues.clear();
        m_oldValues.reserve(m_targets.size());
        for (const Target &target : m_targets)
            m_oldValues.push_back(getValue(target));
        setObsolete(m_newValues == m_oldValues);
    }
    virtual Value getValue(const Target &target) const = 0;
    virtual void setValue(const Target &target, const Value &value) = 0;

private:
    void apply(const std::vector<Value> &values) {
        for (std::size_t i = 0; i < m_targets.size(); ++i)
            setValue(m_targets[i], values[i]);
    }

    std::vector<Target> m_targets;
    std::vector<Value> m_oldValues;
    std::vector<Value> m_newValues;
};

} // namespace fourveo::doc
