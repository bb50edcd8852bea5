// The metadata check the registry runs before loading a library: the API range rule
// compatApiVersion <= host <= apiVersion, and every missing or garbled field.
#include "plugin_metadata.h"

#include <fourveo/sdk/plugin.h>

#include <QJsonArray>
#include <QJsonObject>
#include <QtTest>

using namespace fourveo::sdk;

namespace {

QJsonObject goodMeta() {
    return QJsonObject{{"id", "demo"},           {"name", "Demo"},  {"version", "1.2.0"},
                       {"compatVersion", "1.0"}, {"apiVersion", 3}, {"compatApiVersion", 1},
                       {"description", "A demo"}};
}

QJsonObject wrap(const QJsonValue &meta, const QString &iid = QStringLiteral(FOURVEO_PLUGIN_IID)) {
    QJsonObject qt{{"IID", iid}, {"className", "Demo"}};
    if (!meta.isUndefined())
        qt.insert("MetaData", meta);
    return qt;
}

// Checks and returns the error ("" when accepted).
QString check(const QJsonObject &qt, int host, PluginInfo *infoOut = nullptr) {
    PluginInfo info;
    std::string error;
    const bool ok = detail::readPluginMetadata(qt, host, info, &error);
    if (infoOut)
        *infoOut = info;
    if (ok && !error.empty())
        return QStringLiteral("<accepted with an error message>");
    return ok ? QString() : QString::fromStdString(error);
}

} // namespace

class TestSdkMetadata : public QObject {
    Q_OBJECT
private slots:
    void hostInsideTheApiRangeIsAccepted_data() {
        QTest::addColumn<int>("host");
        QTest::newRow("at compatApiVersion") << 1;
        QTest::newRow("inside") << 2;
        QTest::newRow("at apiVersion") << 3;
    }
    void hostInsideTheApiRangeIsAccepted() {
        QFETCH(int, host);
        PluginInfo info;
        QCOMPARE(check(wrap(goodMeta()), host, &info), QString());
        QCOMPARE(info.id, std::string("demo"));
        QCOMPARE(info.name, std::string("Demo"));
        QCOMPARE(info.version, std::string("1.2.0"));
        QCOMPARE(info.compatVersion, std::string("1.0"));
        QCOMPARE(info.description, std::string("A demo"));
        QCOMPARE(info.apiVersion, 3);
        QCOMPARE(info.compatApiVersion, 1);
    }

    void hostBelowCompatApiVersionMeansPluginTooNew() {
        QJsonObject meta = goodMeta();
        meta["compatApiVersion"] = 2;
        const QString message = check(wrap(meta), 1);
        QVERIFY2(message.contains("too new") && message.contains("plugin API 2 to 3") &&
                     message.contains("provides plugin API 1"),
                 qPrintable(message));
    }

    void hostAboveApiVersionMeansPluginTooOld() {
        const QString message = check(wrap(goodMeta()), 4);
        QVERIFY2(message.contains("too old") && message.contains("plugin API 1 to 3") &&
                     message.contains("provides plugin API 4"),
                 qPrintable(message));
    }

    void compatApiVersionAboveApiVersionIsRefused() {
        QJsonObject meta = goodMeta();
        meta["compatApiVersion"] = 4;
        const QString message = check(wrap(meta), 3);
        QVERIFY2(message.contains("\"compatApiVersion\" 4 is greater than \"apiVersion\" 3"),
                 qPrintable(message));
    }

    void missingFieldsAreRefused_data() {
        QTest::addColumn<QString>("field");
        for (const char *field :
             {"id", "name", "version", "compatVersion", "apiVersion", "compatApiVersion"})
            QTest::newRow(field) << QString::fromLatin1(field);
    }
    void missingFieldsAreRefused() {
        QFETCH(QString, field);
        QJsonObject meta = goodMeta();
        meta.remove(field);
        const QString message = check(wrap(meta), 2);
        QVERIFY2(message == QString("metadata has no \"%1\"").arg(field), qPrintable(message));
    }

    void fieldsOfTheWrongTypeAreRefused_data() {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("expected");
        QTest::newRow("id number")
            << "id" << QJsonValue(5) << "\"id\" must be a string, not a number";
        QTest::newRow("name array")
            << "name" << QJsonValue(QJsonArray{1}) << "\"name\" must be a string, not an array";
        QTest::newRow("version number")
            << "version" << QJsonValue(1.0) << "\"version\" must be a string";
        QTest::newRow("description bool") << "description" << QJsonValue(true)
                                          << "\"description\" must be a string, not a boolean";
        QTest::newRow("apiVersion string")
            << "apiVersion" << QJsonValue("1")
            << "\"apiVersion\" must be a non-negative integer, not a string";
        QTest::newRow("apiVersion fraction")
            << "apiVersion" << QJsonValue(1.5)
            << "\"apiVersion\" must be a non-negative integer, not 1.5";
        QTest::newRow("compatApiVersion negative")
            << "compatApiVersion" << QJsonValue(-1)
            << "\"compatApiVersion\" must be a non-negative integer";
        QTest::newRow("compatApiVersion null")
            << "compatApiVersion" << QJsonValue(QJsonValue::Null) << "not null";
    }
    void fieldsOfTheWrongTypeAreRefused() {
        QFETCH(QString, field);
        QFETCH(QJsonValue, value);
        QFETCH(QString, expected);
        QJsonObject meta = goodMeta();
        meta[field] = value;
        const QString message = check(wrap(meta), 2);
        QVERIFY2(message.contains(expected), qPrintable(message));
    }

    void garbledValuesAreRefused_data() {
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("value");
        QTest::addColumn<QString>("expected");
        QTest::newRow("empty id") << "id"
                                  << ""
                                  << "\"id\" is empty";
        QTest::newRow("id with space") << "id"
                                       << "my plugin"
                                       << "may hold only letters";
        QTest::newRow("version letters") << "version"
                                         << "1.x"
                                         << "\"version\" '1.x' is not like 1.2.3";
        QTest::newRow("compatVersion blank") << "compatVersion"
                                             << ""
                                             << "\"compatVersion\" is empty";
        QTest::newRow("compatVersion newer")
            << "compatVersion"
            << "1.10"
            << "\"compatVersion\" 1.10 is newer than \"version\" 1.2.0";
    }
    void garbledValuesAreRefused() {
        QFETCH(QString, field);
        QFETCH(QString, value);
        QFETCH(QString, expected);
        QJsonObject meta = goodMeta();
        meta[field] = value;
        const QString message = check(wrap(meta), 2);
        QVERIFY2(message.contains(expected), qPrintable(message));
    }

    void wrongInterfaceIdIsRefused() {
        const QString message = check(wrap(goodMeta(), "org.example.Other/1"), 2);
        QVERIFY2(message.contains("interface id 'org.example.Other/1'") &&
                     message.contains(FOURVEO_PLUGIN_IID),
                 qPrintable(message));
    }

    void metadataThatIsNotAnObjectIsRefused() {
        QString message = check(wrap(QJsonArray{1, 2}), 2);
        QVERIFY2(message.contains("plugin metadata is an array"), qPrintable(message));
        message = check(wrap(QJsonValue(QJsonValue::Undefined)), 2);
        QVERIFY2(message.contains("plugin metadata is missing"), qPrintable(message));
    }

    void versionsCompareNumericallyPartByPart() {
        QCOMPARE(detail::compareVersions("1.2", "1.10"), -1);
        QCOMPARE(detail::compareVersions("1.10", "1.2"), 1);
        QCOMPARE(detail::compareVersions("1.0", "1"), 0);
        QCOMPARE(detail::compareVersions("0.1.0", "0.1.0"), 0);
        QCOMPARE(detail::compareVersions("2", "1.9.9"), 1);
    }
};

QTEST_GUILESS_MAIN(TestSdkMetadata)
#include "test_sdk_metadata.moc"
