// The "formats" plugin: 4DO (TetMesh4) and OBJ (TriMesh3) importers and exporters, and the
// tesserxel 4D OBJ and 4OFF (TetMesh4) importers.
#include "fourdo_format.h"
#include "messages.h"
#include "obj_format.h"
#include "off4_format.h"
#include "tesserxel_format.h"
#include "tet_text_export.h"

#include <fourveo/mesh/message_text.h>
#include <fourveo/sdk/plugin.h>

#include <QObject>

namespace fourveo::formats {

class FormatsPlugin : public QObject, public sdk::Plugin {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID FOURVEO_PLUGIN_IID FILE "formats.json")
    Q_INTERFACES(fourveo::sdk::Plugin)
public:
    // The importers pass on libs/mesh's reader messages: while the plugin is loaded they are
    // translated like its own (the host installs the catalogue).
    FormatsPlugin()
        : m_previousTranslator(setTextTranslator(&translateText)) {}
    ~FormatsPlugin() override { setTextTranslator(m_previousTranslator); }

    std::vector<std::unique_ptr<sdk::MeshImporter>> importers() override {
        std::vector<std::unique_ptr<sdk::MeshImporter>> out;
        out.push_back(std::make_unique<FourdoImporter>());
        out.push_back(std::make_unique<ObjImporter>());
        out.push_back(std::make_unique<TesserxelImporter>());
        out.push_back(std::make_unique<Off4Importer>());
        return out;
    }
    std::vector<std::unique_ptr<sdk::MeshExporter>> exporters() override {
        std::vector<std::unique_ptr<sdk::MeshExporter>> out;
        out.push_back(std::make_unique<FourdoExporter>());
        out.push_back(std::make_unique<ObjExporter>());
        out.push_back(std::make_unique<TesserxelExporter>());
        out.push_back(std::make_unique<Off4Exporter>());
        return out;
    }

private:
    TextTranslator m_previousTranslator;
};

} // namespace fourveo::formats

#include "formats_plugin.moc"
