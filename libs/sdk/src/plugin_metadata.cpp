#include "plugin_metadata.h"

#include <fourveo/sdk/plugin.h>

#include <QJsonObject>
#include <QJsonValue>
#include <QRegularExpression>
#include <QStringList>

#include <cmath>

namespace fourveo::sdk::detail {

namespace {

bool fail(std::string *error, const std::string &message) {
    if (error)
        *error = message;
    return false;
}

const char *typeName(const QJsonValue &value) {
    switch (value.type()) {
    case QJsonValue::Null:
        return "null";
    case QJsonValue::Bool:
        return "a boolean";
    case QJsonValue::Double:
        return "a number";
    case QJsonValue::String:
        return "a string";
    case QJsonValue::Array:
        return "an array";
    case QJsonValue::Object:
        return "an object";
    case QJsonValue::Undefined:
        break;
    }
    return "missing";
}

bool readString(const QJsonObject &meta, const char *key, bool required, std::string &out,
                std::string *error) {
    const QJsonValue value = meta.value(QLatin1String(key));
    if (value.isUndefined() && !required)
        return true;
    if (value.isUndefined())
        return fail(error, std::string("metadata has no \"") + key + "\"");
    if (!value.isString())
        return fail(error, std::string("metadata \"") + key + "\" must be a string, not " +
                               typeName(value));
    out = value.toString().toStdString();
    if (required && out.empty())
        return fail(error, std::string("metadata \"") + key + "\" is empty");
    return true;
}

bool readInt(const QJsonObject &meta, const char *key, int &out, std::string *error) {
    const QJsonValue value = meta.value(QLatin1String(key));
    if (value.isUndefined())
        return fail(error, std::string("metadata has no \"") + key + "\"");
    const double number = value.toDouble(-1.0);
    if (!value.isDouble() || number != std::floor(number) || number < 0 || number > 1e6)
        return fail(error, std::string("metadata \"") + key +
                               "\" must be a non-negative integer, not " +
                               (value.isDouble() ? value.toVariant().toString().toStdString()
                                                 : std::string(typeName(value))));
    out = static_cast<int>(number);
    return true;
}

bool isVersion(const std::string &text) {
    static const QRegularExpression pattern(QStringLiteral("^[0-9]+(\\.[0-9]+){0,3}$"));
    return pattern.match(QString::fromStdString(text)).hasMatch();
}

bool isId(const std::string &text) {
    static const QRegularExpression pattern(QStringLiteral("^[A-Za-z0-9][A-Za-z0-9_.-]*$"));
    return pattern.match(QString::fromStdString(text)).hasMatch();
}

} // namespace

int compareVersions(const std::string &a, const std::string &b) {
    const QStringList pa = QString::fromStdString(a).split(QLatin1Char('.'));
    const QStringList pb = QString::fromStdString(b).split(QLatin1Char('.'));
    for (qsizetype i = 0; i < std::max(pa.size(), pb.size()); ++i) {
        const qlonglong x = i < pa.size() ? pa[i].toLongLong() : 0;
        const qlonglong y = i < pb.size() ? pb[i].toLongLong() : 0;
        if (x != y)
            return x < y ? -1 : 1;
    }
    return 0;
}

bool readPluginMetadata(const QJsonObject &qtMetaData, int hostApiVersion, PluginInfo &info,
                        std::string *error) {
    const QString iid = qtMetaData.value(QLatin1String("IID")).toString();
    if (iid != QLatin1String(FOURVEO_PLUGIN_IID))
        return fail(error, "not a Fourveo plugin: interface id '" + iid.toStdString() +
                               "', expected '" FOURVEO_PLUGIN_IID "'");
    const QJsonValue metaValue = qtMetaData.value(QLatin1String("MetaData"));
    if (!metaValue.isObject())
        return fail(error, std::string("plugin metadata is ") + typeName(metaValue) +
                               ", expected a JSON object with id, name, version, ...");
    const QJsonObject meta = metaValue.toObject();

    PluginInfo read;
    read.path = info.path;
    if (!readString(meta, "id", true, read.id, error) ||
        !readString(meta, "name", true, read.name, error) ||
        !readString(meta, "version", true, read.version, error) ||
        !readString(meta, "compatVersion", true, read.compatVersion, error) ||
        !readString(meta, "description", false, read.description, error) ||
        !readInt(meta, "apiVersion", read.apiVersion, error) ||
        !readInt(meta, "compatApiVersion", read.compatApiVersion, error))
        return false;
    if (!isId(read.id))
        return fail(error, "metadata \"id\" '" + read.id +
                               "' may hold only letters, digits, '.', '_' and '-'");
    if (!isVersion(read.version))
        return fail(error, "metadata \"version\" '" + read.version + "' is not like 1.2.3");
    if (!isVersion(read.compatVersion))
        return fail(error,
                    "metadata \"compatVersion\" '" + read.compatVersion + "' is not like 1.2.3");
    if (compareVersions(read.compatVersion, read.version) > 0)
        return fail(error, "metadata \"compatVersion\" " + read.compatVersion +
                               " is newer than \"version\" " + read.version);
    if (read.compatApiVersion > read.apiVersion)
        return fail(error,
                    "metadata \"compatApiVersion\" " + std::to_string(read.compatApiVersion) +
                        " is greater than \"apiVersion\" " + std::to_string(read.apiVersion));
    const std::string range = "plugin API " + std::to_string(read.compatApiVersion) + " to " +
                              std::to_string(read.apiVersion);
    const std::string host = "this program provides plugin API " + std::to_string(hostApiVersion);
    // Qt Creator's rule: compatVersion <= required <= version.
    if (hostApiVersion < read.compatApiVersion) {
        info = read;
        return fail(error, "plugin '" + read.id + "' is too new: it needs " + range + "; " + host);
    }
    if (hostApiVersion > read.apiVersion) {
        info = read;
        return fail(error, "plugin '" + read.id + "' is too old: it was built for " + range + "; " +
                               host + ", rebuild it against this SDK");
    }
    info = read;
    return true;
}

} // namespace fourveo::sdk::detail
