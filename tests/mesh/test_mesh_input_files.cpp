// What the readers accept as an input file (issue 16, point 4): only a regular file, refused at
// once otherwise (a FIFO without a writer, /dev/zero, /dev/urandom, a socket, a directory); a
// NUL byte stops the reading at its line, so a huge file of zeros is refused without being held;
// a file read in pieces (TextScanner over an InputFile) gives the same lines as the text in
// memory, and memory while reading follows what the file holds, not its size.
#include "../support/address_space_limit.h"
#include "mesh_builders.h"

#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/fourdo.h>
#include <fourveo/mesh/text_scanner.h>

#include <QTemporaryDir>
#include <QtTest>

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <fstream>

// AddressSanitizer (GCC says so with a macro, Clang with __has_feature).
#if defined(__SANITIZE_ADDRESS__)
#define FOURVEO_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FOURVEO_UNDER_ASAN 1
#endif
#endif

using namespace fourveo;

namespace {

void writeText(const std::string &path, const std::string &text) {
    std::ofstream(path, std::ios::binary) << text;
}

// A file of `size` NUL bytes that takes no disk space (a hole), as `truncate -s` makes it.
bool makeSparseFile(const std::string &path, off_t size) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0)
        return false;
    const bool ok = ::ftruncate(fd, size) == 0;
    ::close(fd);
    return ok;
}

struct Line {
    std::size_t number;
    std::string whole;
    std::vector<std::string> tokens;
    bool operator==(const Line &o) const {
        return number == o.number && whole == o.whole && tokens == o.tokens;
    }
};

std::vector<Line> linesOf(TextScanner &scanner, std::string *error) {
    std::vector<Line> lines;
    scanner.run(
        [&] {
            while (scanner.nextLine()) {
                Line line{scanner.lineNumber(), std::string(scanner.wholeLine()), {}};
                std::string_view token;
                while (scanner.nextToken(token))
                    line.tokens.emplace_back(token);
                lines.push_back(std::move(line));
            }
        },
        error);
    return lines;
}

const char *kNul = "the file contains a NUL byte (not a text file?)";

} // namespace

class TestMeshInputFiles : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    std::string path(const char *name) const { return m_dir.filePath(name).toStdString(); }

    // Every reader of a whole file refuses `file` with "<file>: <reason>".
    void expectRefused(const std::string &file, const std::string &reason) {
        std::string text = "untouched", error;
        QVERIFY(!readFile(file, text, &error));
        QCOMPARE(error, file + ": " + reason);
        QCOMPARE(text, std::string("untouched"));
        QVERIFY(!readTextFile(file, text, &error));
        QCOMPARE(error, file + ": " + reason);
        TetMesh4 mesh;
        QVERIFY(!read4do(file, mesh, &error));
        QCOMPARE(error, file + ": " + reason);
        InputFile input;
        QVERIFY(!input.open(file, &error));
        QCOMPARE(error, file + ": " + reason);
    }

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void aFifoWithoutAWriterIsRefusedWithoutWaiting() {
        // Opening it for reading would wait for a writer forever; the test would time out.
        const std::string fifo = path("pipe.4do");
        QCOMPARE(::mkfifo(fifo.c_str(), 0644), 0);
        expectRefused(fifo, "is not a regular file");
    }

    void devicesThatNeverEndAreRefused() {
        for (const char *device : {"/dev/zero", "/dev/urandom", "/dev/null"})
            expectRefused(device, "is not a regular file");
    }

    void aSocketIsRefused() {
        const std::string name = path("socket.4do");
        const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
        QVERIFY(fd >= 0);
        sockaddr_un address{};
        address.sun_family = AF_UNIX;
        QVERIFY(name.size() < sizeof address.sun_path);
        std::copy(name.begin(), name.end(), address.sun_path);
        QCOMPARE(::bind(fd, reinterpret_cast<const sockaddr *>(&address), sizeof address), 0);
        expectRefused(name, "is not a regular file");
        ::close(fd);
    }

    void aDirectoryIsNamedAsOne() { expectRefused(m_dir.path().toStdString(), "is a directory"); }

    void aNulByteIsReportedAtItsLine() {
        const std::string file = path("nul.4do");
        writeText(file, std::string("4DO 1\n# fine\nv 0 0\0 0 0\nv 1 1 1 1\n", 31));
        std::string text, error;
        QVERIFY(!readTextFile(file, text, &error));
        QCOMPARE(error, file + ":3: " + kNul);
        TetMesh4 mesh;
        QVERIFY(!read4do(file, mesh, &error));
        QCOMPARE(error, file + ":3: " + kNul);
        // In a comment too: no text format holds one.
        writeText(file, std::string("4DO 1\n# a \0 b\n", 14));
        QVERIFY(!read4do(file, mesh, &error));
        QCOMPARE(error, file + ":2: " + kNul);
        QVERIFY(!parse4do(std::string("4DO 1\n# a \0 b\n", 14), "x.4do", mesh, &error));
        QCOMPARE(error, std::string("x.4do:2: ") + kNul);
        // readFile is for any content and reads it whole.
        QVERIFY2(readFile(file, text, &error), error.c_str());
        QCOMPARE(text.size(), std::size_t(14));
    }

    void aNulFarIntoTheFileNamesItsLineAcrossPieces() {
        // More than a piece of the scanner (1 MiB) before the NUL, and a line across the seam.
        std::string text = "4DO 1\n";
        std::size_t lines = 1;
        while (text.size() < 3'000'000) {
            text += "v 0.125 0.25 0.5 1\n";
            ++lines;
        }
        text += std::string("v 1 2 \0 4\n", 10);
        const std::string file = path("late-nul.4do");
        writeText(file, text);
        TetMesh4 mesh;
        std::string error;
        QVERIFY(!read4do(file, mesh, &error));
        QCOMPARE(error, file + ":" + std::to_string(lines + 1) + ": " + kNul);
        QVERIFY(!readTextFile(file, text, &error));
        QCOMPARE(error, file + ":" + std::to_string(lines + 1) + ": " + kNul);
    }

    void aHugeFileOfZerosIsRefusedAtOnceInLittleMemory() {
        // 400 MB of NUL bytes, read with 64 MB of address space to spare: reading it whole first
        // (as before) fails with std::bad_alloc and kills the child (exit 134); the message comes
        // from the first piece.
        const std::string file = path("zeros.4do");
        QVERIFY(makeSparseFile(file, 400'000'000));
        const test_support::ChildOutcome outcome =
            test_support::runWithAddressSpaceHeadroom(64u << 20, [&]() -> std::string {
                std::string error, text;
                TetMesh4 mesh;
                if (read4do(file, mesh, &error))
                    return "read4do read it";
                std::string result = error + "\n";
                if (readTextFile(file, text, &error))
                    return "readTextFile read it";
                return result + error;
            });
        QVERIFY(outcome.exitedNormally);
        QCOMPARE(outcome.output, file + ":1: " + kNul + "\n" + file + ":1: " + kNul);
        QFile::remove(QString::fromStdString(file));
    }

    void aSmallMeshInHugeCommentsReadsInLittleMemory() {
        // The 16-vertex tesseract after 96 MB of comments, read with 48 MB of address space to
        // spare: the memory is the mesh and a piece of the file, not the file.
        const TetMesh4 tesseract = test::makeTesseract();
        std::string text = format4do(tesseract);
        const std::string comment = "# " + std::string(98, 'x') + "\n";
        const std::string file = path("padded.4do");
        {
            std::ofstream out(file, std::ios::binary);
            out << text.substr(0, text.find('\n') + 1); // the header first
            for (int i = 0; i < 960'000; ++i)
                out << comment;
            out << text.substr(text.find('\n') + 1);
        }
        const test_support::ChildOutcome outcome =
            test_support::runWithAddressSpaceHeadroom(48u << 20, [&]() -> std::string {
                TetMesh4 mesh;
                std::string error;
                if (!read4do(file, mesh, &error))
                    return error;
                return std::to_string(mesh.vertexCount()) + " " + std::to_string(mesh.tetCount());
            });
        QVERIFY(outcome.exitedNormally);
        QCOMPARE(outcome.output, std::to_string(tesseract.vertexCount()) + " " +
                                     std::to_string(tesseract.tetCount()));
        QFile::remove(QString::fromStdString(file));
    }

    void aFileReadInPiecesGivesTheLinesOfTheTextInMemory() {
        // A byte-order mark, CRLF and LF, blank and comment lines, lines across the 1 MiB seams
        // (one with its \r before a seam and its \n after), a line of 2.5 MB (longer than a
        // piece) and no final line break.
        std::string text = "\xEF\xBB\xBF"
                           "first line\r\n\n";
        for (int i = 0; text.size() < 1'500'000; ++i)
            text += "v " + std::to_string(i) + " " + std::string(i % 97, 'a') +
                    (i % 3 ? " # note\n" : "\r\n");
        text += "long " + std::string(2'500'000, 'b') + " end\n";
        for (int i = 0; text.size() < 4'200'000; ++i)
            text += std::to_string(i) + (i % 5 ? "\r\n" : "\n");
        text += "last";
        const std::string file = path("pieces.txt");
        writeText(file, text);

        TextScanner inMemory(text, "pieces.txt");
        InputFile input;
        std::string error;
        QVERIFY2(input.open(file, &error), error.c_str());
        QCOMPARE(input.size(), std::uint64_t(text.size()));
        TextScanner inPieces(input, "pieces.txt");
        std::string memoryError, pieceError;
        const std::vector<Line> expected = linesOf(inMemory, &memoryError);
        const std::vector<Line> got = linesOf(inPieces, &pieceError);
        QVERIFY2(memoryError.empty() && pieceError.empty(), (memoryError + pieceError).c_str());
        QCOMPARE(got.size(), expected.size());
        QCOMPARE(got.front().whole, std::string("first line"));
        QCOMPARE(got.back().whole, std::string("last"));
        for (std::size_t i = 0; i < got.size(); ++i)
            QVERIFY2(got[i] == expected[i], ("line " + std::to_string(i + 1)).c_str());
    }

    // The first pass of a large file's reader (countLineKeywords): the same counts from the file
    // read in pieces as from the text, with keywords cut by a 1 MiB seam, blanks before them, any
    // case, CRLF, and lines that only look alike ("vx", "v#", comments) not counted.
    void theLineCountsOfAFileInPiecesAreThoseOfItsText() {
        std::string text = "4DO 1\n# v 1 2 3 4\n";
        std::size_t v = 0, vn = 0, t = 0;
        for (int i = 0; text.size() < 3'900'000; ++i) {
            switch (i % 6) {
            case 0:
                text += "v 1 2 3 4\n", ++v;
                break;
            case 1:
                text += "  VN 0 0 0 1\r\n", ++vn;
                break;
            case 2:
                text += "\tt 0 1 2 3\n", ++t;
                break;
            case 3:
                text += "vx 1\n";
                break;
            case 4:
                text += std::string(i % 113, ' ') + "v\n", ++v;
                break;
            default:
                text += "v#1\n# t\n";
                break;
            }
        }
        // The file is read in pieces of 1 MiB: a seam inside a long run of blanks before a
        // keyword, and one between the letters of "vn".
        auto padTo = [&](std::size_t size) {
            while (text.size() + 10 < size)
                text += "# filler\n";
            text += std::string(size - text.size() - 1, '#') + "\n";
        };
        padTo(std::size_t(4) << 20);
        padTo((std::size_t(5) << 20) - 60);
        text += std::string(120, ' ') + "t 0 1 2 3\n", ++t;
        padTo((std::size_t(6) << 20) - 1);
        text += "vn 0 0 0 1\n", ++vn;
        const std::string file = path("counts.4do");
        writeText(file, text + "t");
        ++t; // the last line, without a line break
        const std::vector<std::size_t> expected = {v, vn, t, 0};
        QCOMPARE(countLineKeywords(text + "t", {"v", "vn", "t", "co"}), expected);
        InputFile input;
        std::string error;
        QVERIFY2(input.open(file, &error), error.c_str());
        QCOMPARE(countLineKeywords(input, {"v", "vn", "t", "co"}), expected);
        // The pass leaves the reading position alone: the scanner still starts at line 1.
        TextScanner scanner(input, "counts.4do");
        QVERIFY(scanner.nextLine());
        QCOMPARE(scanner.wholeLine(), std::string_view("4DO 1"));
    }

    // The first pass counts keyword lines, and a file of bare "v" lines (which the reader then
    // refuses) must not reserve for vertices it cannot hold. 12 MB of them would have asked for
    // 192 MB; capped by what real "v a b c d" lines could hold it is 38 MB, within 64 MB of
    // address space to spare (under ASan, where a refused allocation aborts, this row fails
    // without the cap). At 24 MB even the capped reservation does not fit, and a refused one is
    // only a hint: the reader still says what is wrong at line 2.
    void bareKeywordLinesReserveNoMoreThanTheFileCanHold_data() {
        QTest::addColumn<int>("megabytes");
        QTest::newRow("capped reservation") << 12;
        QTest::newRow("refused reservation") << 24;
    }
    void bareKeywordLinesReserveNoMoreThanTheFileCanHold() {
        QFETCH(int, megabytes);
#if defined(FOURVEO_UNDER_ASAN)
        // AddressSanitizer reports a refused allocation as an error instead of throwing.
        if (megabytes > 12)
            QSKIP("a refused allocation aborts under AddressSanitizer");
#endif
        const std::string file = path("bare.4do");
        std::string text = "4DO 1\n";
        const std::size_t size = std::size_t(megabytes) * 1'000'000;
        text.reserve(size + 10);
        while (text.size() < size)
            text += "v\n";
        writeText(file, text);
        const test_support::ChildOutcome outcome =
            test_support::runWithAddressSpaceHeadroom(64u << 20, [&]() -> std::string {
                std::string error;
                TetMesh4 mesh;
                return read4do(file, mesh, &error) ? "read4do read it" : error;
            });
        QVERIFY(outcome.exitedNormally);
        QCOMPARE(outcome.output, file + ":2: v takes 4 coordinates (x y z w), found 0");
        QFile::remove(QString::fromStdString(file));
    }

    void theLineCountsStopAtANulByte() {
        std::string text = "v 1 2 3 4\nv 1 2 3 4\n";
        text += '\0';
        text += "v 1 2 3 4\n";
        const std::string file = path("counts-nul.4do");
        writeText(file, text);
        InputFile input;
        std::string error;
        QVERIFY2(input.open(file, &error), error.c_str());
        QCOMPARE(countLineKeywords(input, {"v"}), std::vector<std::size_t>{2});
        QCOMPARE(countLineKeywords(text, {"v"}), std::vector<std::size_t>{2});
    }

    void anEmptyFileGivesNoLine() {
        const std::string file = path("empty.txt");
        writeText(file, "");
        InputFile input;
        std::string error;
        QVERIFY2(input.open(file, &error), error.c_str());
        TextScanner scanner(input, "empty.txt");
        QVERIFY(linesOf(scanner, &error).empty());
        TetMesh4 mesh;
        QVERIFY(!read4do(file, mesh, &error));
        QVERIFY2(QString::fromStdString(error).startsWith(QString::fromStdString(file) +
                                                          ":1: the file has no 4DO header"),
                 error.c_str());
    }
};

QTEST_GUILESS_MAIN(TestMeshInputFiles)
#include "test_mesh_input_files.moc"
