#pragma once
// Checks a plugin's metadata, as QPluginLoader::metaData() returns it, before its library loads.
#include <fourveo/sdk/plugin_registry.h>

class QJsonObject;

namespace fourveo::sdk::detail {

/// Fills id, name, version, compatVersion, description, apiVersion and compatApiVersion of
/// `info` from the Qt metadata object ({"IID", "MetaData": {...}, ...}). Returns false with the
/// reason when the IID is not FOURVEO_PLUGIN_IID, a field is missing or of the wrong type, a
/// version is garbled, or the plugin API range does not hold `hostApiVersion`.
bool readPluginMetadata(const QJsonObject &qtMetaData, int hostApiVersion, PluginInfo &info,
                        std::string *error);

/// Compares dotted versions ("1.2" < "1.10"); missing parts count as 0.
int compareVersions(const std::string &a, const std::string &b);

} // namespace fourveo::sdk::detail
