#pragma once
// The channel box's lower part: the generator parameters of a generated 4D shape, one spin box
// (or check box, or combo box) each. An edit pushes ChangeShapeCommand, which regenerates the
// mesh; a refused value is reported and the field shows the shape's value again. A shape whose
// generator no loaded plug-in provides says so and shows its stored parameters, not editable.
#include <fourveo/document/types.h>
#include <fourveo/parameters/parameters.h>

#include <QGroupBox>

#include <string>
#include <vector>

namespace fourveo::doc {
class Scene;
}
namespace fourveo::sdk {
class PluginRegistry;
}

namespace fourveo::ui {

class ShapeParameterEditor : public QGroupBox {
    Q_OBJECT
public:
    ShapeParameterEditor(doc::Scene &scene, QWidget *parent = nullptr);
    ~ShapeParameterEditor() override;

    void setPluginRegistry(const sdk::PluginRegistry *registry);
    /// Shows `node`'s parameters; hidden for anything but a generated 4D shape.
    void setNode(doc::NodeId node);
    /// The shape changed (an undo, another panel): rebuilds when the generator or its set of
    /// parameters changed, else only shows the new values.
    void shapeChanged();

signals:
    void editRefused(const QString &message);
    void edited();

private:
    void rebuild();
    void showValues();
    /// The generator's declared parameters, or (without a registry or a declaration) the
    /// stored ones as unbounded numbers.
    std::vector<sdk::ParameterSpec> parameters() const;
    void apply(const sdk::ParameterSpec &spec, double value);

    doc::Scene &m_scene;
    const sdk::PluginRegistry *m_registry = nullptr;
    doc::NodeId m_node = doc::kNoNode;
    QWidget *m_fields = nullptr; ///< replaced whole on rebuild
    std::string m_generator;
    std::vector<sdk::ParameterSpec> m_specs; ///< one per field, in order
    std::vector<QWidget *> m_widgets;
};

} // namespace fourveo::ui
