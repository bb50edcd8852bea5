// The readers' shared scanner: lines and their numbers, the byte-order mark, CRLF, comments,
// tokens, strict numbers and the "file:line: what" message every reader gives.
#include <fourveo/mesh/text_scanner.h>

#include <QtTest>

#include <charconv>
#include <clocale>
#include <cmath>
#include <limits>

using namespace fourveo;

namespace {

std::vector<std::string_view> tokensOf(TextScanner &scanner) {
    std::vector<std::string_view> tokens;
    scanner.remainingTokens(tokens);
    return tokens;
}

// Every line's number and tokens, blank lines included.
std::vector<std::pair<std::size_t, std::vector<std::string_view>>> scanAll(std::string_view text) {
    TextScanner scanner(text, "t.txt");
    std::vector<std::pair<std::size_t, std::vector<std::string_view>>> lines;
    while (scanner.nextLine())
        lines.emplace_back(scanner.lineNumber(), tokensOf(scanner));
    return lines;
}

using Tokens = std::vector<std::string_view>;

NumberStatus statusOf(std::string_view token) {
    double value = 0.0;
    return parseDouble(token, value);
}

double valueOf(std::string_view token) {
    double value = std::numeric_limits<double>::quiet_NaN();
    return parseDouble(token, value) == NumberStatus::Ok ? value : std::nan("");
}

} // namespace

class TestMeshTextScanner : public QObject {
    Q_OBJECT
private slots:
    void linesAreNumberedFromOneBlankAndCommentLinesIncluded() {
        const auto lines = scanAll("a\n\n# note\nb c\n");
        QCOMPARE(lines.size(), std::size_t(4));
        QCOMPARE(lines[0].first, std::size_t(1));
        QVERIFY((lines[0].second == Tokens{"a"}));
        QVERIFY(lines[1].second.empty());
        QVERIFY(lines[2].second.empty());
        QCOMPARE(lines[3].first, std::size_t(4));
        QVERIFY((lines[3].second == Tokens{"b", "c"}));
    }

    void aFinalLineBreakStartsNoLineAndAMissingOneLosesNothing() {
        QCOMPARE(scanAll("a\nb\n").size(), std::size_t(2));
        const auto unterminated = scanAll("a\nb");
        QCOMPARE(unterminated.size(), std::size_t(2));
        QVERIFY((unterminated[1].second == Tokens{"b"}));
        QCOMPARE(scanAll("").size(), std::size_t(0));
        QCOMPARE(scanAll("\n").size(), std::size_t(1));
    }

    void crlfLineEndsGiveTheSameLinesAsLf() {
        const auto lf = scanAll("v 1 2\n\nt 3\n");
        const auto crlf = scanAll("v 1 2\r\n\r\nt 3\r\n");
        QVERIFY(lf == crlf);
        TextScanner scanner("v 1\r\n", "t.txt");
        QVERIFY(scanner.nextLine());
        QCOMPARE(scanner.line(), std::string_view("v 1")); // no \r left at the end
    }

    void aUtf8ByteOrderMarkIsSkippedAndBelongsToNoToken() {
        TextScanner scanner("\xEF\xBB\xBFv 1\nw\n", "t.txt");
        QVERIFY(scanner.nextLine());
        QCOMPARE(scanner.lineNumber(), std::size_t(1));
        std::string_view token;
        QVERIFY(scanner.nextToken(token));
        QCOMPARE(token, std::string_view("v"));
        QCOMPARE(scanner.column(token), std::size_t(1));
        QCOMPARE(scanner.textSize(), std::size_t(6));
        // Only at the very start: further on the same bytes are text.
        const auto later = scanAll("v\n\xEF\xBB\xBFw\n");
        QVERIFY((later[1].second == Tokens{"\xEF\xBB\xBFw"}));
    }

    void aByteOrderMarkAloneIsAnEmptyText() {
        TextScanner scanner("\xEF\xBB\xBF", "t.txt");
        QVERIFY(!scanner.nextLine());
        QCOMPARE(scanner.lineNumber(), std::size_t(1));
    }

    void tokensSplitOnSpacesTabsFormFeedsAndStrayCarriageReturns() {
        const auto lines = scanAll("  a\tb \f c\vd\re  \n");
        QVERIFY((lines[0].second == Tokens{"a", "b", "c", "d", "e"}));
    }

    void theCommentPrefixCutsTheLineWhereverItStands() {
        TextScanner scanner("v 1 2# three\n# all\n", "t.txt");
        QVERIFY(scanner.nextLine());
        QCOMPARE(scanner.line(), std::string_view("v 1 2"));
        QCOMPARE(scanner.wholeLine(), std::string_view("v 1 2# three"));
        QVERIFY((tokensOf(scanner) == Tokens{"v", "1", "2"}));
        QVERIFY(scanner.nextLine());
        QVERIFY(tokensOf(scanner).empty());
    }

    void theCallerChoosesTheCommentPrefix() {
        TextScanner slashes("a // b # c\n", "t.txt", "//");
        QVERIFY(slashes.nextLine());
        QVERIFY((tokensOf(slashes) == Tokens{"a"}));
        TextScanner none("a # b\n", "t.txt", "");
        QVERIFY(none.nextLine());
        QVERIFY((tokensOf(none) == Tokens{"a", "#", "b"}));
    }

    void nextContentLineSkipsBlankAndCommentOnlyLines() {
        TextScanner scanner("\n  \n# c\r\n\t# d\nx y\n\n", "t.txt");
        QVERIFY(scanner.nextContentLine());
        QCOMPARE(scanner.lineNumber(), std::size_t(5));
        QVERIFY((tokensOf(scanner) == Tokens{"x", "y"}));
        QVERIFY(!scanner.nextContentLine());
        QCOMPARE(scanner.lineNumber(), std::size_t(6)); // the last line, for end-of-file errors
        std::string_view token;
        QVERIFY(!scanner.nextToken(token));
    }

    void countingTheRemainingTokensConsumesNone() {
        TextScanner scanner("p 1 2 3\n", "t.txt");
        QVERIFY(scanner.nextLine());
        std::string_view token;
        QVERIFY(scanner.nextToken(token));
        QCOMPARE(scanner.countRemainingTokens(), std::size_t(3));
        QVERIFY((tokensOf(scanner) == Tokens{"1", "2", "3"}));
        QCOMPARE(scanner.countRemainingTokens(), std::size_t(0));
    }

    void restOfLineKeepsInnerSpacesAndUsesTheLineUp() {
        TextScanner scanner("usemtl  red glass \t# note\n", "t.txt");
        QVERIFY(scanner.nextLine());
        std::string_view token;
        QVERIFY(scanner.nextToken(token));
        QCOMPARE(scanner.restOfLine(), std::string_view("red glass"));
        QVERIFY(!scanner.nextToken(token));
    }

    void columnsAreOneBasedBytesOfTheLine() {
        TextScanner scanner("a\n  bc\tdé f\n", "t.txt");
        QVERIFY(scanner.nextLine());
        QVERIFY(scanner.nextLine());
        const Tokens tokens = tokensOf(scanner);
        QCOMPARE(scanner.column(tokens[0]), std::size_t(3));
        QCOMPARE(scanner.column(tokens[1]), std::size_t(6));
        QCOMPARE(scanner.column(tokens[2]), std::size_t(10)); // é is two bytes
    }

    void doublesInEveryCSpellingReadExactly() {
        QCOMPARE(valueOf("-1.25"), -1.25);
        QCOMPARE(valueOf("+3"), 3.0);
        QCOMPARE(valueOf("1e-3"), 0.001);
        QCOMPARE(valueOf("2.5E+2"), 250.0);
        QCOMPARE(valueOf(".5"), 0.5);
        QCOMPARE(valueOf("5."), 5.0);
        QCOMPARE(valueOf("-0"), 0.0);
        QVERIFY(std::signbit(valueOf("-0")));
        // Correctly rounded: the shortest text of a double reads back as that double, bit for bit.
        for (const double d : {0.1, 1.0 / 3.0, std::numeric_limits<double>::denorm_min(),
                               std::numeric_limits<double>::max(), 123456789.123456789}) {
            char buffer[64];
            const auto end = std::to_chars(buffer, buffer + sizeof buffer, d).ptr;
            QCOMPARE(valueOf(std::string_view(buffer, static_cast<std::size_t>(end - buffer))), d);
        }
    }

    void malformedDoublesAreRejected() {
        for (const char *token : {"", "+", "-", "++1", "+-1", "1x", "4x", " 1", "1 ", "0x10", "1,5",
                                  "1e", "e5", "--1", "1.2.3", "zero"})
            QVERIFY2(statusOf(token) == NumberStatus::NotANumber, token);
        QVERIFY(statusOf("1e999") == NumberStatus::OutOfRange);
        QVERIFY(statusOf("-1e999") == NumberStatus::OutOfRange);
        for (const char *token : {"nan", "NaN", "inf", "-inf", "+inf", "infinity"})
            QVERIFY2(statusOf(token) == NumberStatus::NotFinite, token);
    }

    void doublesIgnoreTheProcessLocale() {
        const std::string before = std::setlocale(LC_NUMERIC, nullptr);
        const char *comma = nullptr;
        for (const char *name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"})
            if (!comma && std::setlocale(LC_NUMERIC, name))
                comma = name;
        const double point = valueOf("1.5");
        const NumberStatus decimalComma = statusOf("1,5");
        std::setlocale(LC_NUMERIC, before.c_str());
        if (!comma)
            QSKIP("no locale with a decimal comma is installed");
        QCOMPARE(point, 1.5);
        QVERIFY(decimalComma == NumberStatus::NotANumber);
    }

    void integersAreDigitsOnlyWithinTheirRange() {
        std::uint64_t u = 0;
        QVERIFY(parseUInt64("18446744073709551615", u) == NumberStatus::Ok);
        QCOMPARE(u, std::numeric_limits<std::uint64_t>::max());
        QVERIFY(parseUInt64("18446744073709551616", u) == NumberStatus::OutOfRange);
        for (const char *token : {"", "-1", "+1", "1.0", "1e3", " 1", "0x1f"})
            QVERIFY2(parseUInt64(token, u) == NumberStatus::NotANumber, token);
        QVERIFY(parseUInt64("00FF0080", u, 16) == NumberStatus::Ok);
        QCOMPARE(u, std::uint64_t(0x00FF0080));
        QVERIFY(parseUInt64("FFG", u, 16) == NumberStatus::NotANumber);

        std::int64_t i = 0;
        QVERIFY(parseInt64("-9223372036854775808", i) == NumberStatus::Ok);
        QCOMPARE(i, std::numeric_limits<std::int64_t>::min());
        QVERIFY(parseInt64("9223372036854775808", i) == NumberStatus::OutOfRange);
        for (const char *token : {"", "-", "+1", "--1", "1/2", "four"})
            QVERIFY2(parseInt64(token, i) == NumberStatus::NotANumber, token);
    }

    void numberProblemsUseTheReadersWords() {
        QCOMPARE(numberProblem(NumberStatus::NotANumber, "v coordinate", "4x"),
                 std::string("v coordinate '4x' is not a number"));
        QCOMPARE(numberProblem(NumberStatus::OutOfRange, "v coordinate", "1e999"),
                 std::string("v coordinate '1e999' is out of range"));
        QCOMPARE(numberProblem(NumberStatus::NotFinite, "vn component", "inf"),
                 std::string("vn component 'inf' is not finite (NaN and infinity are invalid)"));
        QCOMPARE(numberProblem(NumberStatus::NotANumber, "", "x"),
                 std::string("'x' is not a number"));
        QVERIFY(numberProblem(NumberStatus::Ok, "v", "1").empty());
    }

    void aBadNumberIsReportedAsFileLineWhat() {
        TextScanner scanner("\xEF\xBB\xBF# header\r\nv 1 2\r\nv 1 4x\r\n", "dir/mesh.txt");
        std::string error;
        double sum = 0.0;
        const bool ok = scanner.run(
            [&] {
                while (scanner.nextContentLine()) {
                    std::string_view token;
                    scanner.nextToken(token);
                    while (scanner.nextToken(token))
                        sum += scanner.number(token, "v coordinate");
                }
            },
            &error);
        QVERIFY(!ok);
        QCOMPARE(error, std::string("dir/mesh.txt:3: v coordinate '4x' is not a number"));
        QCOMPARE(sum, 4.0); // what was read before the error
    }

    void aTextErrorThrownByAHelperGetsTheCurrentLine() {
        TextScanner scanner("a\nb\nc\n", "f.4off");
        std::string error;
        QVERIFY(!scanner.run(
            [&] {
                while (scanner.nextLine())
                    if (scanner.line() == "b")
                        throw TextError{"b is wrong"};
            },
            &error));
        QCOMPARE(error, std::string("f.4off:2: b is wrong"));
    }

    void anErrorAfterTheLastLineNamesTheLastLineAndAnEmptyTextLineOne() {
        std::string error;
        TextScanner scanner("a\n\n", "f.obj4");
        QVERIFY(!scanner.run(
            [&] {
                while (scanner.nextLine()) {
                }
                TextScanner::fail("end of file and no tetrahedra");
            },
            &error));
        QCOMPARE(error, std::string("f.obj4:2: end of file and no tetrahedra"));

        TextScanner empty("", "e.obj4");
        QVERIFY(!empty.run([] { TextScanner::fail("the file is empty"); }, &error));
        QCOMPARE(error, std::string("e.obj4:1: the file is empty"));
    }

    void runningOutOfMemoryIsALocatedErrorToo() {
        TextScanner scanner("a\nb\n", "big.4do");
        std::string error;
        QVERIFY(!scanner.run(
            [&] {
                scanner.nextLine();
                scanner.nextLine();
                throw std::bad_alloc();
            },
            &error));
        QCOMPARE(error, std::string("big.4do:2: out of memory"));
    }

    void aFinishedRunLeavesTheErrorAloneAndANullErrorIsAllowed() {
        TextScanner scanner("a\n", "ok.txt");
        std::string error = "untouched";
        QVERIFY(scanner.run([&] { scanner.nextLine(); }, &error));
        QCOMPARE(error, std::string("untouched"));
        TextScanner failing("a\n", "bad.txt");
        QVERIFY(!failing.run([] { TextScanner::fail("no"); }, nullptr));
    }

    void locatedPrefixesTheSourceNameAndLine() {
        TextScanner scanner("x\ny\n", "a b.4do");
        scanner.nextLine();
        scanner.nextLine();
        QCOMPARE(scanner.located("what is wrong"), std::string("a b.4do:2: what is wrong"));
    }
};

QTEST_APPLESS_MAIN(TestMeshTextScanner)
#include "test_mesh_text_scanner.moc"
