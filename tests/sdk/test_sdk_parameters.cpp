// resolveParameters: defaults, parsing, ranges, choices, and that a failure names the parameter
// and leaves the output untouched.
#include <fourveo/parameters/parameters.h>

#include <QtTest>

using namespace fourveo::sdk;

namespace {

ParameterSpec number(const std::string &id, ParameterType type, double def, double min,
                     double max) {
    ParameterSpec spec;
    spec.id = id;
    spec.label = id;
    spec.type = type;
    spec.defaultValue = def;
    spec.minimum = min;
    spec.maximum = max;
    return spec;
}

ParameterSpec choice(const std::string &id, std::vector<std::string> choices,
                     const std::string &def = {}) {
    ParameterSpec spec;
    spec.id = id;
    spec.type = ParameterType::Choice;
    spec.choices = std::move(choices);
    spec.defaultText = def;
    return spec;
}

std::vector<ParameterSpec> sampleSpecs() {
    ParameterSpec name;
    name.id = "name";
    name.type = ParameterType::String;
    name.defaultText = "cube";
    return {number("size", ParameterType::Double, 2.0, 0.0, 10.0),
            number("segments", ParameterType::Int, 8, 3, 64),
            number("smooth", ParameterType::Bool, 1, 0, 0), name,
            choice("axis", {"x", "y", "z", "w"}, "w")};
}

// Resolves and expects failure; returns the message.
QString refusal(const std::vector<ParameterSpec> &specs, const ParameterValues &values) {
    ResolvedParameters out;
    std::string error;
    if (resolveParameters(specs, values, out, &error))
        return QStringLiteral("<accepted>");
    return QString::fromStdString(error);
}

} // namespace

class TestSdkParameters : public QObject {
    Q_OBJECT
private slots:
    void defaultsFillEveryMissingValue() {
        ResolvedParameters out;
        std::string error;
        QVERIFY(resolveParameters(sampleSpecs(), {}, out, &error));
        QCOMPARE(out.number("size"), 2.0);
        QCOMPARE(out.integer("segments"), 8);
        QCOMPARE(out.flag("smooth"), true);
        QCOMPARE(out.text("name"), std::string("cube"));
        QCOMPARE(out.text("axis"), std::string("w"));
        QCOMPARE(out.integer("axis"), 3); // a Choice also stores its index
    }

    void givenValuesReplaceDefaults() {
        ResolvedParameters out;
        std::string error;
        QVERIFY(resolveParameters(sampleSpecs(),
                                  {{"size", "+0.5"},
                                   {"segments", "64"},
                                   {"smooth", "off"},
                                   {"name", "tesseract one"},
                                   {"axis", "y"}},
                                  out, &error));
        QCOMPARE(out.number("size"), 0.5);
        QCOMPARE(out.integer("segments"), 64);
        QCOMPARE(out.flag("smooth"), false);
        QCOMPARE(out.text("name"), std::string("tesseract one"));
        QCOMPARE(out.integer("axis"), 1);
    }

    void exponentNotationAndIntegralDoublesAreAcceptedForInt() {
        ResolvedParameters out;
        QVERIFY(resolveParameters(sampleSpecs(), {{"segments", "1.6e1"}, {"size", "1e-3"}}, out,
                                  nullptr));
        QCOMPARE(out.integer("segments"), 16);
        QCOMPARE(out.number("size"), 0.001);
    }

    void rangeBoundsAreInclusive() {
        ResolvedParameters out;
        QVERIFY(resolveParameters(sampleSpecs(), {{"size", "0"}, {"segments", "3"}}, out, nullptr));
        QCOMPARE(out.number("size"), 0.0);
        QVERIFY(resolveParameters(sampleSpecs(), {{"size", "10"}}, out, nullptr));
        QCOMPARE(out.number("size"), 10.0);
    }

    void unknownIdIsRefusedAndNamed() {
        const QString message = refusal(sampleSpecs(), {{"sise", "1"}});
        QVERIFY2(message.contains("unknown parameter 'sise'"), qPrintable(message));
        QVERIFY2(message.contains("size, segments"), qPrintable(message)); // lists the known ones
        QVERIFY(refusal({}, {{"x", "1"}}).contains("takes no parameters"));
    }

    void unparsableNumbersAreRefused_data() {
        QTest::addColumn<QString>("text");
        QTest::newRow("word") << "abc";
        QTest::newRow("trailing garbage") << "1.5x";
        QTest::newRow("empty") << "";
        QTest::newRow("comma decimal") << "1,5";
        QTest::newRow("nan") << "nan";
        QTest::newRow("infinity") << "inf";
        QTest::newRow("leading space") << " 1";
    }
    void unparsableNumbersAreRefused() {
        QFETCH(QString, text);
        const QString message = refusal(sampleSpecs(), {{"size", text.toStdString()}});
        QVERIFY2(message.contains("parameter 'size'") && message.contains("is not a number"),
                 qPrintable(message));
    }

    void valuesOutsideTheRangeAreRefused() {
        QString message = refusal(sampleSpecs(), {{"size", "10.5"}});
        QVERIFY2(message.contains("parameter 'size'") && message.contains("out of range [0, 10]"),
                 qPrintable(message));
        message = refusal(sampleSpecs(), {{"segments", "2"}});
        QVERIFY2(message.contains("parameter 'segments'") && message.contains("[3, 64]"),
                 qPrintable(message));
    }

    void nonIntegerForIntIsRefused() {
        const QString message = refusal(sampleSpecs(), {{"segments", "4.5"}});
        QVERIFY2(message.contains("parameter 'segments': 4.5 is not an integer"),
                 qPrintable(message));
    }

    void unknownChoiceIsRefusedListingTheChoices() {
        const QString message = refusal(sampleSpecs(), {{"axis", "v"}});
        QVERIFY2(message.contains("parameter 'axis': 'v' is not one of: x, y, z, w"),
                 qPrintable(message));
    }

    void unparsableBoolIsRefused() {
        const QString message = refusal(sampleSpecs(), {{"smooth", "maybe"}});
        QVERIFY2(message.contains("parameter 'smooth'") && message.contains("not a boolean"),
                 qPrintable(message));
    }

    void choiceWithoutDefaultTakesTheFirst() {
        ResolvedParameters out;
        QVERIFY(resolveParameters({choice("mode", {"slice", "project"})}, {}, out, nullptr));
        QCOMPARE(out.text("mode"), std::string("slice"));
        QCOMPARE(out.integer("mode"), 0);
    }

    void rangeIsIgnoredWhenMinimumIsNotBelowMaximum() {
        ResolvedParameters out;
        QVERIFY(resolveParameters({number("offset", ParameterType::Double, 0, 0, 0)},
                                  {{"offset", "-1e6"}}, out, nullptr));
        QCOMPARE(out.number("offset"), -1e6);
    }

    void failureLeavesTheOutputUnchanged() {
        ResolvedParameters out;
        out.numbers["keep"] = 7.0;
        std::string error;
        QVERIFY(!resolveParameters(sampleSpecs(), {{"size", "1"}, {"segments", "x"}}, out, &error));
        QCOMPARE(out.numbers.size(), std::size_t(1));
        QCOMPARE(out.number("keep"), 7.0);
        QVERIFY(!error.empty());
    }

    void undeclaredIdsReadAsZeroAndEmpty() {
        ResolvedParameters out;
        QCOMPARE(out.number("nothing"), 0.0);
        QCOMPARE(out.text("nothing"), std::string());
    }
};

QTEST_GUILESS_MAIN(TestSdkParameters)
#include "test_sdk_parameters.moc"
