#pragma once
// Create > 4D Shape from 3D: Maya's option box for the operators of libs/modelling (prism,
// pyramid, spin, product with a circle). The source is a 3D object of the scene (its mesh as
// placed in the world at the current frame) or a 3D mesh file read through the importer
// plugins; the result is a new 4D shape holding the mesh (ImportMeshCommand: one undo step),
// selected. A refused source or parameter shows its message in the dialog, which stays open
// with the document unchanged.
#include <fourveo/document/types.h>
#include <fourveo/parameters/parameters.h>

#include <QDialog>

#include <vector>

class QComboBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;

namespace fourveo::doc {
class Scene;
class SelectionModel;
} // namespace fourveo::doc
namespace fourveo::sdk {
class PluginRegistry;
}

namespace fourveo::ui {

class Make4dDialog : public QDialog {
    Q_OBJECT
public:
    /// Starts on `source` when it is a 3D object, else on the first 3D object of the scene, else
    /// on a file. The registry gives the importers of 3D files; it must outlive the dialog.
    Make4dDialog(doc::Scene &scene, doc::SelectionModel &selection,
                 const sdk::PluginRegistry &plugins, doc::NodeId source, QWidget *parent = nullptr);
    ~Make4dDialog() override;

    QComboBox *operatorBox() const { return m_operator; }
    QRadioButton *objectSourceButton() const { return m_fromObject; }
    QComboBox *objectBox() const { return m_object; }
    QRadioButton *fileSourceButton() const { return m_fromFile; }
    QLineEdit *fileEdit() const { return m_file; }
    QLineEdit *nameEdit() const { return m_name; }
    QPushButton *createButton() const { return m_create; }
    /// The parameter field of `id` ("param_<id>"), or nullptr.
    QWidget *parameterField(const QString &id) const;
    /// The last refusal, empty after a success.
    QString errorText() const;

    /// Builds the shape from the fields and adds it. On failure shows the reason and returns
    /// false; the document is left as it was.
    bool create();
    /// The node the last create() added (kNoNode before).
    doc::NodeId createdNode() const { return m_created; }

private:
    void rebuildParameters();
    void updateSource();
    void suggestName();
    void browse();
    void showError(const QString &message);

    doc::Scene &m_scene;
    doc::SelectionModel &m_selection;
    const sdk::PluginRegistry &m_plugins;
    std::vector<doc::NodeId> m_objects; ///< the 3D objects offered, in m_object's order
    QComboBox *m_operator;
    QLabel *m_description;
    QRadioButton *m_fromObject;
    QComboBox *m_object;
    QRadioButton *m_fromFile;
    QLineEdit *m_file;
    QPushButton *m_browse;
    QWidget *m_parameters = nullptr; ///< replaced whole when the operator changes
    QFormLayout *m_parameterForm = nullptr;
    std::vector<sdk::ParameterSpec> m_specs; ///< one per field, in order
    std::vector<QWidget *> m_fields;
    QLineEdit *m_name;
    QLabel *m_error;
    QPushButton *m_create;
    bool m_nameEdited = false;
    doc::NodeId m_created = doc::kNoNode;
};

} // namespace fourveo::ui
