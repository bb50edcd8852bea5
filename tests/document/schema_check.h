#pragma once
// A small JSON Schema checker for the tests: the keywords docs/scene-format.schema.json uses
// ($ref to #/$defs, const, enum, type, required, properties, additionalProperties, items,
// minItems, maxItems, minimum, maximum, exclusiveMinimum, minLength, anyOf). Annotations
// (title, description, $schema, $id) are ignored; any other keyword is reported, so the schema
// cannot silently outgrow the checker.
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <cmath>

namespace fourveo::doc::test {

class SchemaCheck {
public:
    explicit SchemaCheck(QJsonObject root)
        : m_root(std::move(root)) {}

    /// Empty when `value` matches; otherwise "pointer: what" of the first mismatch.
    QString check(const QJsonValue &value) const { return check(value, m_root, QString()); }

private:
    QString check(const QJsonValue &v, QJsonObject schema, const QString &at) const {
        if (schema.contains("$ref")) {
            const QString ref = schema.value("$ref").toString();
            if (!ref.startsWith("#/$defs/"))
                return at + ": unsupported $ref " + ref;
            schema = m_root.value("$defs").toObject().value(ref.mid(8)).toObject();
            if (schema.isEmpty())
                return at + ": unknown $ref " + ref;
        }
        static const QStringList known{"$schema",     "$id",        "title",
                                       "description", "$defs",      "$ref",
                                       "const",       "enum",       "type",
                                       "required",    "properties", "additionalProperties",
                                       "items",       "minItems",   "maxItems",
                                       "minimum",     "maximum",    "exclusiveMinimum",
                                       "minLength",   "anyOf"};
        for (const QString &key : schema.keys())
            if (!known.contains(key))
                return at + ": the checker does not know the keyword " + key;
        if (schema.contains("const") && v != schema.value("const"))
            return at + ": not the constant";
        if (schema.contains("enum") && !schema.value("enum").toArray().contains(v))
            return at + ": not one of the allowed values";
        if (schema.contains("type") && !hasType(v, schema.value("type").toString()))
            return at + ": expected " + schema.value("type").toString();
        if (schema.contains("anyOf")) {
            bool any = false;
            for (const QJsonValue &option : schema.value("anyOf").toArray())
                any = any || check(v, option.toObject(), at).isEmpty();
            if (!any)
                return at + ": matches none of anyOf";
        }
        if (v.isDouble()) {
            const double x = v.toDouble();
            if (schema.contains("minimum") && x < schema.value("minimum").toDouble())
                return at + ": below the minimum";
            if (schema.contains("maximum") && x > schema.value("maximum").toDouble())
                return at + ": above the maximum";
            if (schema.contains("exclusiveMinimum") &&
                x <= schema.value("exclusiveMinimum").toDouble())
                return at + ": not above the exclusive minimum";
        }
        if (v.isString() && schema.contains("minLength") &&
            v.toString().size() < schema.value("minLength").toInt())
            return at + ": too short";
        if (v.isObject()) {
            const QJsonObject object = v.toObject();
            for (const QJsonValue &key : schema.value("required").toArray())
                if (!object.contains(key.toString()))
                    return at + ": missing required " + key.toString();
            const QJsonObject properties = schema.value("properties").toObject();
            const QJsonValue additional = schema.value("additionalProperties");
            for (auto it = object.begin(); it != object.end(); ++it) {
                const QString here = at + "/" + it.key();
                if (properties.contains(it.key())) {
                    const QString e =
                        check(it.value(), properties.value(it.key()).toObject(), here);
                    if (!e.isEmpty())
                        return e;
                } else if (additional.isBool() && !additional.toBool()) {
                    return here + ": not allowed";
                } else if (additional.isObject()) {
                    const QString e = check(it.value(), additional.toObject(), here);
                    if (!e.isEmpty())
                        return e;
                }
            }
        }
        if (v.isArray()) {
            const QJsonArray array = v.toArray();
            if (schema.contains("minItems") && array.size() < schema.value("minItems").toInt())
                return at + ": too few items";
            if (schema.contains("maxItems") && array.size() > schema.value("maxItems").toInt())
                return at + ": too many items";
            if (schema.contains("items"))
                for (qsizetype i = 0; i < array.size(); ++i) {
                    const QString e = check(array.at(i), schema.value("items").toObject(),
                                            at + "/" + QString::number(i));
                    if (!e.isEmpty())
                        return e;
                }
        }
        return QString();
    }

    static bool hasType(const QJsonValue &v, const QString &type) {
        if (type == "object")
            return v.isObject();
        if (type == "array")
            return v.isArray();
        if (type == "string")
            return v.isString();
        if (type == "number")
            return v.isDouble();
        if (type == "integer")
            return v.isDouble() && v.toDouble() == std::floor(v.toDouble());
        if (type == "boolean")
            return v.isBool();
        if (type == "null")
            return v.isNull();
        return false;
    }

    QJsonObject m_root;
};

} // namespace fourveo::doc::test
