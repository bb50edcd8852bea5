// The engine's message hook (message_text.h) without Qt's translation machinery: placeholders
// filled after translation, English without a translator, and a translator that reorders the
// placeholders seen through the real readers, with the "file:line: " left as it is.
#include <fourveo/mesh/fourdo.h>
#include <fourveo/mesh/message_text.h>
#include <fourveo/mesh/text_scanner.h>

#include <QtTest>

#include <cstring>

using namespace fourveo;

namespace {

// A stand-in catalogue: two of the engine's texts in a "language" that puts the number first.
std::string reordering(const char *context, const char *english) {
    if (std::strcmp(context, kMeshTextContext) != 0)
        return english;
    if (std::strcmp(english, "%1 '%2' is not a number") == 0)
        return "<%2> is no number for the %1";
    if (std::strcmp(english, "v coordinate") == 0)
        return "position";
    if (std::strcmp(english, "unknown command '%1'") == 0)
        return "'%1': no such command";
    return english;
}

std::string seenContext;
std::string recording(const char *context, const char *english) {
    seenContext = context;
    return english;
}

// Installs a translator for one test and puts back what was there.
struct Installed {
    explicit Installed(TextTranslator t)
        : previous(setTextTranslator(t)) {}
    ~Installed() { setTextTranslator(previous); }
    TextTranslator previous;
};

} // namespace

class TestMeshMessageText : public QObject {
    Q_OBJECT
private slots:
    void placeholdersAreFilledInOnePassInAnyOrder() {
        QCOMPARE(substitutePlaceholders("%1 refers to %2", {"t", "vertex 7"}),
                 std::string("t refers to vertex 7"));
        QCOMPARE(substitutePlaceholders("%2 <- %1", {"a", "b"}), std::string("b <- a"));
        // A value holding a placeholder is not substituted again.
        QCOMPARE(substitutePlaceholders("%1 and %2", {"50%2", "x"}), std::string("50%2 and x"));
        // The same placeholder twice.
        QCOMPARE(substitutePlaceholders("%1 needs '%1 v'", {"tformat"}),
                 std::string("tformat needs 'tformat v'"));
        // A placeholder without an argument, a lone '%' and "%0" stay.
        QCOMPARE(substitutePlaceholders("%1 %3 100% %0 %", {"a"}), std::string("a %3 100% %0 %"));
        QCOMPARE(substitutePlaceholders("", {"a"}), std::string());
    }

    void withoutATranslatorTheTextIsTheEnglish() {
        const Installed none(nullptr);
        QCOMPARE(meshText("%1 lists '%2' twice", {"tformat", "vn"}),
                 std::string("tformat lists 'vn' twice"));
        QCOMPARE(numberProblem(NumberStatus::NotANumber, "v coordinate", "4x"),
                 std::string("v coordinate '4x' is not a number"));
    }

    void theTranslatorGetsTheEnginesContextAndReplacesTheOneBefore() {
        const Installed first(&recording);
        {
            const Installed second(&reordering);
            QVERIFY(setTextTranslator(&reordering) == &reordering);
            meshText("cannot open"); // through `reordering`, not `recording`
            QVERIFY(seenContext.empty());
        }
        meshText("cannot open");
        QCOMPARE(seenContext, std::string(kMeshTextContext));
        QCOMPARE(translatedText("fourveo::formats", "x %1", std::vector<std::string_view>{"y"}),
                 std::string("x y"));
        QCOMPARE(seenContext, std::string("fourveo::formats"));
    }

    void aReaderMessageIsTranslatedAfterItsUntranslatedLocation() {
        const Installed translated(&reordering);
        TetMesh4 mesh;
        std::string error;
        QVERIFY(!parse4do("4DO 1\nv 0 0 0 0\nv 1 4x 0 0\n", "dir/bad.4do", mesh, &error));
        // The translated sentence puts the token first; the named part was translated too.
        QCOMPARE(error, std::string("dir/bad.4do:3: <4x> is no number for the position"));
        QVERIFY(!parse4do("4DO 1\nfrob 1\n", "x.4do", mesh, &error));
        QCOMPARE(error, std::string("x.4do:2: 'frob': no such command"));
        // A text the translator does not know stays English.
        QVERIFY(!parse4do("v 0 0 0\n", "y.4do", mesh, &error));
        QCOMPARE(error, std::string("y.4do:1: v takes 4 coordinates (x y z w), found 3"));
    }

    void aLongArgumentIsCutAtACharacterWithAnEllipsis() {
        const std::string longWord(300, 'a');
        const std::string cut = substitutePlaceholders("'%1'", {longWord});
        QCOMPARE(cut, "'" + std::string(kMaxArgumentBytes, 'a') + "\xE2\x80\xA6'");
        // A two-byte character across the limit is left out whole, never halved.
        const std::string umlauts = std::string(kMaxArgumentBytes - 1, 'a') + "\xC3\xA4" + "bbb";
        QCOMPARE(substitutePlaceholders("%1", {umlauts}),
                 std::string(kMaxArgumentBytes - 1, 'a') + "\xE2\x80\xA6");
        // Short ones stay whole.
        QCOMPARE(substitutePlaceholders("%1", {"4x"}), std::string("4x"));
    }

    void aTenMegabyteTokenGivesAMessageOfOneLine() {
        TetMesh4 mesh;
        std::string error;
        const std::string text = "4DO 1\nv 0 0 0 " + std::string(10'000'000, '7') + "x\n";
        QVERIFY(!parse4do(text, "big.4do", mesh, &error));
        QVERIFY2(error.size() < 400, std::to_string(error.size()).c_str());
        QVERIFY2(error.rfind("big.4do:2: v coordinate '7777", 0) == 0, error.substr(0, 80).c_str());
    }
};

QTEST_APPLESS_MAIN(TestMeshMessageText)
#include "test_mesh_message_text.moc"
