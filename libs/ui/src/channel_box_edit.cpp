#include "channel_box_edit.h"

#include <fourveo/document/animation_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/value_commands.h>

#include <QCoreApplication>
#include <QUndoStack>

#include <memory>

namespace fourveo::ui {

namespace {

/// Merge id of ChannelEditCommand: after the document's CommandId range, which stays below it.
constexpr int kChannelEditId = 4900;

/// Static values and keys in one step, for a selection where some nodes animate the channel
/// and others do not. Merges like its two parts: same targets, mergeable.
class ChannelEditCommand : public doc::SceneCommand {
public:
    ChannelEditCommand(doc::Scene &scene, std::vector<doc::ChannelRef> statics,
                       const std::vector<double> &values, std::vector<doc::KeySpec> keys,
                       bool mergeable)
        : SceneCommand(scene,
                       QCoreApplication::translate("fourveo::ui::ChannelBox", "Set Channels"))
        , m_statics(std::move(statics)) {
        for (const doc::KeySpec &k : keys)
            m_keyed.push_back({k.node, k.channel});
        m_attributes = std::make_unique<doc::SetAttributeCommand>(scene, m_statics, values);
        m_keys = std::make_unique<doc::SetKeysCommand>(scene, keys);
        for (const doc::SceneCommand *part : {static_cast<doc::SceneCommand *>(m_attributes.get()),
                                              static_cast<doc::SceneCommand *>(m_keys.get())})
            if (!part->isValid()) {
                fail(part->error());
                return;
            }
        m_attributes->setMergeable(mergeable);
        m_keys->setMergeable(mergeable);
        setMergeable(mergeable);
        updateObsolete();
    }
    int id() const override { return kChannelEditId; }
    void redo() override {
        m_attributes->redo();
        m_keys->redo();
    }
    void undo() override {
        m_keys->undo();
        m_attributes->undo();
    }
    bool mergeWith(const QUndoCommand *other) override {
        const auto *o = dynamic_cast<const ChannelEditCommand *>(other);
        // Same targets in both parts, so both parts accept the merge.
        if (!o || !o->isMergeable() || &o->scene() != &scene() || o->m_statics != m_statics ||
            o->m_keyed != m_keyed)
            return false;
        m_attributes->mergeWith(o->m_attributes.get());
        m_keys->mergeWith(o->m_keys.get());
        updateObsolete();
        return true;
    }

private:
    void updateObsolete() { setObsolete(m_attributes->isObsolete() && m_keys->isObsolete()); }

    std::vector<doc::ChannelRef> m_statics;
    std::vector<doc::ChannelRef> m_keyed;
    std::unique_ptr<doc::SetAttributeCommand> m_attributes;
    std::unique_ptr<doc::SetKeysCommand> m_keys;
};

} // namespace

doc::SceneCommand *makeChannelEdit(doc::Scene &scene, const std::vector<ChannelValue> &values,
                                   bool mergeable) {
    std::vector<doc::ChannelRef> statics;
    std::vector<double> staticValues;
    std::vector<doc::KeySpec> keys;
    for (const ChannelValue &v : values) {
        const doc::Node *node = scene.node(v.target.node);
        if (node && node->curve(v.target.channel)) {
            keys.push_back({v.target.node, v.target.channel, scene.currentFrame(), v.value});
        } else {
            statics.push_back(v.target);
            staticValues.push_back(v.value);
        }
    }
    doc::SceneCommand *command = nullptr;
    if (!statics.empty() && !keys.empty())
        return new ChannelEditCommand(scene, std::move(statics), staticValues, std::move(keys),
                                      mergeable);
    if (!statics.empty())
        command = new doc::SetAttributeCommand(scene, std::move(statics), std::move(staticValues));
    else if (!keys.empty())
        command = new doc::SetKeysCommand(scene, keys);
    if (command)
        command->setMergeable(mergeable);
    return command;
}

bool DragStep::push(doc::Scene &scene, const std::vector<ChannelValue> &values,
                    std::string *error) {
    QUndoStack *stack = scene.undoStack();
    // Merge only while this drag's step is still the top of the stack.
    const int before = stack->index();
    const bool merge = m_step && before == m_index && before == stack->count() &&
                       stack->command(before - 1) == m_step;
    doc::SceneCommand *command = makeChannelEdit(scene, values, merge);
    if (!command)
        return true;
    if (!scene.push(command, error))
        return false;
    const int after = stack->index();
    if (after == before + 1) {
        // A new step (the first push, or the stack refused to merge): later pushes merge into it.
        m_step = stack->command(after - 1);
        m_index = after;
    } else if (after != before) {
        // The merged step became a no-op (the drag is back where it started) and went away.
        reset();
    }
    return true;
}

void DragStep::reset() {
    m_step = nullptr;
    m_index = -1;
}

} // namespace fourveo::ui
