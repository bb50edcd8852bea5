#pragma once
// Joints for the rigging tests of every layer (document, viz, viewport): the joint is one undo
// step and each non-zero translate channel one more, as a rigger's clicks and typing make them;
// the test stops at once when the document refuses, since everything after would be noise.
#include <fourveo/document/node_commands.h>
#include <fourveo/document/scene.h>
#include <fourveo/document/value_commands.h>

#include <QtGlobal>

#include <string>

namespace fourveo::test_support {

/// A joint4 `name` under `parent` (kNoNode: at the top) translated by `translate`.
inline doc::NodeId addJointAt(doc::Scene &scene, const std::string &name, doc::NodeId parent,
                              const Vec4 &translate) {
    auto *add = new doc::AddNodeCommand(scene, doc::NodeType::Joint4, name, parent);
    const doc::NodeId id = add->nodeId();
    std::string error;
    if (!scene.push(add, &error))
        qFatal("add joint %s: %s", name.c_str(), error.c_str());
    const doc::Channel channels[] = {doc::Channel::Tx, doc::Channel::Ty, doc::Channel::Tz,
                                     doc::Channel::Tw};
    for (int i = 0; i < 4; ++i)
        if (translate[i] != 0.0 &&
            !scene.push(new doc::SetAttributeCommand(scene, id, channels[i], translate[i]), &error))
            qFatal("translate joint %s: %s", name.c_str(), error.c_str());
    return id;
}

} // namespace fourveo::test_support
