// libFuzzer target: the plugin metadata check (libs/sdk readPluginMetadata) on the JSON object
// QPluginLoader would hand it. Accepted: no message, an id, and versions that compare equal to
// themselves. Refused: a message.
#include "fuzz_check.h"

#include "plugin_metadata.h"

#include <fourveo/sdk/plugin.h>

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstddef>
#include <cstdint>
#include <string>

using namespace fourveo;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const QJsonDocument document = QJsonDocument::fromJson(
        QByteArray::fromRawData(reinterpret_cast<const char *>(data), qsizetype(size)));
    if (!document.isObject())
        return 0;
    sdk::PluginInfo info;
    std::string error;
    if (!sdk::detail::readPluginMetadata(document.object(), sdk::kApiVersion, info, &error)) {
        fuzz::check(!error.empty(), "refused without a message");
        return 0;
    }
    fuzz::check(error.empty(), "accepted with a message", error);
    fuzz::check(!info.id.empty(), "accepted without an id");
    fuzz::check(info.compatApiVersion <= sdk::kApiVersion && sdk::kApiVersion <= info.apiVersion,
                "accepted outside the API range");
    fuzz::check(sdk::detail::compareVersions(info.version, info.version) == 0,
                "a version differs from itself", info.version);
    const int forward = sdk::detail::compareVersions(info.version, info.compatVersion);
    const int backward = sdk::detail::compareVersions(info.compatVersion, info.version);
    fuzz::check((forward > 0) == (backward < 0) && (forward == 0) == (backward == 0),
                "version comparison is not antisymmetric", info.version + " " + info.compatVersion);
    return 0;
}
