// 4DO v1 reader. One pass over the text, line by line (text_scanner.h), and no streams.
//
// TetMesh4 keeps normals, texture coordinates and colours per vertex, while 4DO may index them
// separately from positions (`tformat v/vn/vt`) or give them per tetrahedron (`tformat vt v`) or
// per polyline (`pformat co v`). Every tetrahedron and polyline corner is therefore resolved to a
// vertex after parsing: a position keeps its own index for the first attribute combination it is
// used with, and each further, different combination gets a copy of the position appended to the
// vertex array, so no information is lost. A vertex that no corner references takes the attribute
// with its own index when the file lists exactly as many of that attribute as positions (what
// format4do writes). Per-tetrahedron colours (`tformat co ...`) go to tetColors.
#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/fourdo.h>
#include <fourveo/mesh/message_text.h>
#include <fourveo/mesh/reserve.h>
#include <fourveo/mesh/text_scanner.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace fourveo {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

enum Attr : int { kPos = 0, kNormal = 1, kTex = 2, kColor = 3, kAttrCount = 4 };
constexpr const char *kAttrName[kAttrCount] = {"v", "vn", "vt", "co"};

// A tformat or pformat: attributes given once per element, then per vertex (in file order).
struct ElementFormat {
    std::vector<Attr> perElement;
    std::vector<Attr> perVertex = {kPos};
    bool explicitlySet = false;
    int line = 0; ///< where it was set
    std::string text = "v";
    bool operator==(const ElementFormat &o) const {
        return perElement == o.perElement && perVertex == o.perVertex;
    }
};

// Attribute indices of one corner (a tetrahedron or polyline vertex); kNone when absent.
struct Corner {
    std::uint32_t normal = kNone, tex = kNone, color = kNone;
    bool plain() const { return normal == kNone && tex == kNone && color == kNone; }
};

class Parser {
public:
    Parser(std::string_view text, const std::string &name)
        : scanner_(text, name) {}
    Parser(InputFile &file, const std::string &name)
        : scanner_(file, name) {}

    bool run(TetMesh4 &out, std::string *error);
    /// Reserves the arrays of a large file at once, from the counts of its v, vn, vt, co, t and
    /// c lines (countLines).
    void reserve(const std::vector<std::size_t> &counts, std::uint64_t textBytes);
    static std::vector<std::size_t> countLines(InputFile &file) {
        return countLineKeywords(file, {"v", "vn", "vt", "co", "t", "c"});
    }
    static std::vector<std::size_t> countLines(std::string_view text) {
        return countLineKeywords(text, {"v", "vn", "vt", "co", "t", "c"});
    }

private:
    bool nextToken(std::string_view &token) { return scanner_.nextToken(token); }
    std::size_t countRemainingTokens() const { return scanner_.countRemainingTokens(); }
    [[noreturn]] static void fail(std::string what) { TextScanner::fail(std::move(what)); }
    /// fail() with `english` (marked for "fourveo::mesh") in the user's language.
    [[noreturn]] static void fail(const char *english,
                                  std::initializer_list<std::string_view> args) {
        TextScanner::fail(meshText(english, args));
    }
    [[noreturn]] static void fail(const char *english) { fail(english, {}); }

    static bool iequals(std::string_view a, std::string_view b) {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const char c = (a[i] >= 'A' && a[i] <= 'Z') ? static_cast<char>(a[i] + 32) : a[i];
            if (c != b[i])
                return false;
        }
        return true;
    }

    // `what` is marked for "fourveo::mesh" and translated only for a bad number.
    double parseNumber(std::string_view token, const char *what) const {
        double value = 0.0;
        const NumberStatus status = parseDouble(token, value);
        if (status != NumberStatus::Ok)
            fail(numberProblem(status, meshText(what), token));
        return value;
    }

    // What an index refers to, in the words of a message: "vertex 7", "1 vertex is",
    // "3 vertices are" (each language has its own plural and word order).
    struct IndexKind {
        const char *one;    ///< "vertex %1"
        const char *single; ///< "1 vertex is"
        const char *many;   ///< "%1 vertices are"
    };
    static constexpr IndexKind kVertexIndex = {
        QT_TRANSLATE_NOOP("fourveo::mesh", "vertex %1"),
        QT_TRANSLATE_NOOP("fourveo::mesh", "1 vertex is"),
        QT_TRANSLATE_NOOP("fourveo::mesh", "%1 vertices are")};
    static constexpr IndexKind kNormalIndex = {
        QT_TRANSLATE_NOOP("fourveo::mesh", "normal %1"),
        QT_TRANSLATE_NOOP("fourveo::mesh", "1 normal is"),
        QT_TRANSLATE_NOOP("fourveo::mesh", "%1 normals are")};
    static constexpr IndexKind kTexIndex = {
        QT_TRANSLATE_NOOP("fourveo::mesh", "texture coordinate %1"),
        QT_TRANSLATE_NOOP("fourveo::mesh", "1 texture coordinate is"),
        QT_TRANSLATE_NOOP("fourveo::mesh", "%1 texture coordinates are")};
    static constexpr IndexKind kColorIndex = {QT_TRANSLATE_NOOP("fourveo::mesh", "colour %1"),
                                              QT_TRANSLATE_NOOP("fourveo::mesh", "1 colour is"),
                                              QT_TRANSLATE_NOOP("fourveo::mesh", "%1 colours are")};
    static constexpr IndexKind kTetIndex = {
        QT_TRANSLATE_NOOP("fourveo::mesh", "tetrahedron %1"),
        QT_TRANSLATE_NOOP("fourveo::mesh", "1 tetrahedron is"),
        QT_TRANSLATE_NOOP("fourveo::mesh", "%1 tetrahedra are")};

    // A 0-based index into a list of `count` items of kind `what` defined so far.
    std::uint32_t parseIndex(std::string_view token, std::size_t count, const char *command,
                             const IndexKind &what) {
        if (!token.empty() && token[0] == '-')
            fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                                   "%1 has negative index %2 (indices are 0-based and "
                                   "non-negative; relative indices are not supported)"),
                 {command, token});
        std::uint64_t value = 0;
        const NumberStatus status = parseUInt64(token, value);
        if (status == NumberStatus::OutOfRange)
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "%1 index %2 is too large"), {command, token});
        if (status != NumberStatus::Ok)
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "%1 has a bad index '%2'"), {command, token});
        if (value >= count) {
            const std::string counted = std::to_string(count);
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "%1 refers to %2 but only %3 defined so far"),
                 {command, meshText(what.one, {std::to_string(value)}),
                  count == 1 ? meshText(what.single) : meshText(what.many, {counted})});
        }
        return static_cast<std::uint32_t>(value);
    }

    // `english` says what the command takes, with %1 for the count found.
    /// The line's remaining `count` tokens into `out` when it has exactly that many, else
    /// fail(english, {how many it has}): one pass over the line where it is right.
    void takeTokens(std::string_view *out, std::size_t count, const char *english) {
        std::size_t n = 0;
        while (n < count && nextToken(out[n]))
            ++n;
        std::string_view extra;
        if (n == count && nextToken(extra))
            n += 1 + countRemainingTokens();
        if (n != count)
            fail(english, {std::to_string(n)});
    }

    void expectArity(std::size_t count, const char *english) {
        const std::size_t n = countRemainingTokens();
        if (n != count)
            fail(english, {std::to_string(n)});
    }

    void noteData(const char *command) {
        if (!firstData_)
            firstData_ = command;
    }

    // --- commands ---
    void header();
    void orient();
    void vertex();
    void normal();
    void texcoord();
    void color();
    void format(ElementFormat &format, const char *command, bool used);
    void tet();
    void polyline();
    void cell();
    void mtllib();
    void usemtl();

    std::uint32_t corner(std::string_view token, const ElementFormat &format, Corner &corner,
                         const char *command, std::size_t which);
    void elementAttrs(const ElementFormat &format, const char *command, Corner &shared,
                      std::uint32_t *elementColor);
    void resolve(TetMesh4 &mesh);
    bool takeListsWhole(TetMesh4 &mesh);

    /// The corner of position p when every per-vertex attribute of the tformat has p's index.
    Corner identityCorner(std::uint32_t p) const {
        Corner c;
        if (tformatVertexHas_[kNormal])
            c.normal = p;
        if (tformatVertexHas_[kTex])
            c.tex = p;
        if (tformatVertexHas_[kColor])
            c.color = p;
        return c;
    }

    void command(std::string_view keyword);
    int line() const { return static_cast<int>(scanner_.lineNumber()); }

    TextScanner scanner_;
    bool sawCommand_ = false;
    const char *firstData_ = nullptr;

    bool orientSet_ = false;
    std::array<int, 4> orientAxis_ = {0, 1, 2, 3}; ///< file axis giving Fourveo axis i
    std::array<double, 4> orientSign_ = {1, 1, 1, 1};

    TetMesh4 mesh_;
    std::vector<Vec4> normals_;
    std::vector<Vec3> texcoords_;
    std::vector<Rgba8> colors_;

    ElementFormat tformat_, pformat_;
    bool tetSeen_ = false, polylineSeen_ = false;
    int firstTetLine_ = 0, firstPolylineLine_ = 0;
    std::vector<Index> cellMembers_;      ///< the tetrahedra of the c line being read
    std::vector<Corner> tetCorners_;      ///< 4 per tetrahedron, only when any is not plain
    std::vector<Corner> polylineCorners_; ///< one per polyline vertex, likewise
    bool tetCornersUsed_ = false, polylineCornersUsed_ = false;
    bool tformatVertexHas_[kAttrCount] = {true, false, false, false};
    std::int32_t currentMaterial_ = -1;
    bool materialSeen_ = false;
};

void Parser::header() {
    if (sawCommand_)
        fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                               "the 4DO header must be the first command of the file"));
    std::string_view version;
    if (!nextToken(version))
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "the 4DO header needs a version: '4DO 1'"));
    std::string_view extra;
    if (version != "1")
        fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                               "unsupported 4DO version '%1' (only '4DO 1' is known)"),
             {version});
    if (nextToken(extra))
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "unexpected '%1' after '4DO 1'"), {extra});
}

void Parser::orient() {
    if (orientSet_)
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "orient may be given only once"));
    if (firstData_)
        fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                               "orient must come before any vertex data, but '%1' came first"),
             {firstData_});
    expectArity(4, QT_TRANSLATE_NOOP("fourveo::mesh",
                                     "orient takes 4 signed axes (for example 'orient X Y Z W'), "
                                     "found %1"));
    bool used[4] = {false, false, false, false};
    for (int i = 0; i < 4; ++i) {
        std::string_view token;
        nextToken(token);
        double sign = 1.0;
        std::string_view axis = token;
        if (!axis.empty() && (axis[0] == '-' || axis[0] == '+')) {
            sign = axis[0] == '-' ? -1.0 : 1.0;
            axis.remove_prefix(1);
        }
        int index = -1;
        if (axis.size() == 1) {
            const char c = static_cast<char>(axis[0] | 0x20);
            index = c == 'x' ? 0 : c == 'y' ? 1 : c == 'z' ? 2 : c == 'w' ? 3 : -1;
        }
        if (index < 0)
            fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                                   "orient axis '%1' is not one of X Y Z W (optionally signed)"),
                 {token});
        if (used[index])
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "orient names axis %1 twice"),
                 {std::string_view(&"XYZW"[index], 1)});
        used[index] = true;
        orientAxis_[i] = index;
        orientSign_[i] = sign;
    }
    orientSet_ = true;
}

void Parser::vertex() {
    noteData("v");
    std::string_view t[4];
    takeTokens(t, 4,
               QT_TRANSLATE_NOOP("fourveo::mesh", "v takes 4 coordinates (x y z w), found %1"));
    Vec4 p;
    for (int i = 0; i < 4; ++i)
        p[i] = parseNumber(t[i], QT_TRANSLATE_NOOP("fourveo::mesh", "v coordinate"));
    if (orientSet_) {
        Vec4 q;
        for (int i = 0; i < 4; ++i)
            q[i] = orientSign_[i] * p[orientAxis_[i]];
        p = q;
    }
    if (mesh_.positions.size() >= kNone)
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "too many vertices"));
    mesh_.positions.push_back(p);
}

void Parser::normal() {
    noteData("vn");
    std::string_view t[4];
    takeTokens(t, 4,
               QT_TRANSLATE_NOOP("fourveo::mesh", "vn takes 4 components (x y z w), found %1"));
    Vec4 n;
    for (int i = 0; i < 4; ++i)
        n[i] = parseNumber(t[i], QT_TRANSLATE_NOOP("fourveo::mesh", "vn component"));
    if (orientSet_) {
        Vec4 q;
        for (int i = 0; i < 4; ++i)
            q[i] = orientSign_[i] * n[orientAxis_[i]];
        n = q;
    }
    normals_.push_back(n);
}

void Parser::texcoord() {
    noteData("vt");
    std::string_view t[3];
    takeTokens(
        t, 3,
        QT_TRANSLATE_NOOP("fourveo::mesh", "vt takes 3 texture coordinates (u v w), found %1"));
    Vec3 uvw;
    for (int i = 0; i < 3; ++i)
        uvw[i] = parseNumber(t[i], QT_TRANSLATE_NOOP("fourveo::mesh", "vt coordinate"));
    texcoords_.push_back(uvw);
}

void Parser::color() {
    noteData("co");
    const std::size_t n = countRemainingTokens();
    std::string_view t;
    Rgba8 c;
    if (n == 1) {
        nextToken(t);
        if (t.size() < 2 || t[0] != '0' || (t[1] != 'x' && t[1] != 'X'))
            fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                                   "co takes 3 or 4 components (r g b [a], 0..255) "
                                   "or one 0xRRGGBB[AA] value, found '%1'"),
                 {t});
        const std::string_view hex = t.substr(2);
        if (hex.size() != 6 && hex.size() != 8)
            fail(
                QT_TRANSLATE_NOOP("fourveo::mesh",
                                  "co value '%1' needs 6 or 8 hex digits (0xRRGGBB or 0xRRGGBBAA)"),
                {t});
        std::uint64_t value = 0;
        if (parseUInt64(hex, value, 16) != NumberStatus::Ok)
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "co value '%1' is not hexadecimal"), {t});
        if (hex.size() == 6)
            value = (value << 8) | 0xffu;
        c = Rgba8{static_cast<std::uint8_t>(value >> 24), static_cast<std::uint8_t>(value >> 16),
                  static_cast<std::uint8_t>(value >> 8), static_cast<std::uint8_t>(value)};
    } else if (n == 3 || n == 4) {
        std::uint8_t v[4] = {255, 255, 255, 255};
        for (std::size_t i = 0; i < n; ++i) {
            nextToken(t);
            std::uint64_t value = 0;
            const NumberStatus status = parseUInt64(t, value);
            if (status == NumberStatus::OutOfRange || (status == NumberStatus::Ok && value > 255))
                fail(QT_TRANSLATE_NOOP("fourveo::mesh", "co component %1 is out of range 0..255"),
                     {t});
            if (status != NumberStatus::Ok)
                fail(QT_TRANSLATE_NOOP("fourveo::mesh", "co component '%1' is not an integer "
                                                        "0..255 (or use one 0xRRGGBB[AA] value)"),
                     {t});
            v[i] = static_cast<std::uint8_t>(value);
        }
        c = Rgba8{v[0], v[1], v[2], v[3]};
    } else {
        fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                               "co takes 3 or 4 components (r g b [a]) or one 0xRRGGBB[AA] value, "
                               "found %1"),
             {std::to_string(n)});
    }
    colors_.push_back(c);
}

void Parser::format(ElementFormat &format, const char *command, bool used) {
    const char *element = command[0] == 't' ? "t" : "p";
    ElementFormat f;
    f.explicitlySet = true;
    f.line = line();
    f.perVertex.clear();
    std::vector<std::string_view> tokens;
    std::string_view token;
    while (nextToken(token))
        tokens.push_back(token);
    if (tokens.empty())
        fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                               "%1 needs at least the per-vertex list (for example '%1 v')"),
             {command});
    auto attrOf = [&](std::string_view name) {
        for (int a = 0; a < kAttrCount; ++a)
            if (iequals(name, kAttrName[a]))
                return static_cast<Attr>(a);
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "%1 keyword '%2' is not one of v vn vt co"),
             {command, name});
    };
    bool seenElement[kAttrCount] = {false, false, false, false};
    bool seen[kAttrCount] = {false, false, false, false};
    for (std::size_t i = 0; i + 1 < tokens.size(); ++i) {
        if (tokens[i].find('/') != std::string_view::npos)
            fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                                   "%1: the slash-separated per-vertex list must come last"),
                 {command});
        const Attr a = attrOf(tokens[i]);
        if (a == kPos)
            fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                                   "%1: 'v' belongs to the per-vertex list (the last item)"),
                 {command});
        if (seenElement[a])
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "%1 lists '%2' twice"),
                 {command, kAttrName[a]});
        seenElement[a] = true;
        f.perElement.push_back(a);
    }
    std::string_view list = tokens.back();
    while (true) {
        const std::size_t slash = list.find('/');
        const Attr a = attrOf(list.substr(0, slash));
        if (seen[a])
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "%1 lists '%2' twice"),
                 {command, kAttrName[a]});
        // Per-element data that Fourveo keeps per vertex would clash with per-vertex data; only a
        // tetrahedron colour has a place of its own.
        const bool ownPlace = command[0] == 't' && a == kColor;
        if (seenElement[a] && !ownPlace)
            fail(command[0] == 't'
                     ? QT_TRANSLATE_NOOP("fourveo::mesh",
                                         "%1 gives '%2' both per tetrahedron and per vertex")
                     : QT_TRANSLATE_NOOP("fourveo::mesh",
                                         "%1 gives '%2' both per polyline and per vertex"),
                 {command, kAttrName[a]});
        seen[a] = true;
        f.perVertex.push_back(a);
        if (slash == std::string_view::npos)
            break;
        list.remove_prefix(slash + 1);
    }
    if (!seen[kPos])
        fail(
            QT_TRANSLATE_NOOP("fourveo::mesh",
                              "%1: every vertex needs a position, the per-vertex list must include "
                              "'v'"),
            {command});
    f.text.clear();
    for (const std::string_view t : tokens) {
        if (!f.text.empty())
            f.text += ' ';
        for (char c : t)
            f.text += static_cast<char>((c >= 'A' && c <= 'Z') ? c + 32 : c);
    }
    if (format.explicitlySet) {
        if (f == format)
            return; // repeating the same format changes nothing
        fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                               "%1 cannot change within a file: '%2' was set at line %3, now '%4'"),
             {command, format.text, std::to_string(format.line), f.text});
    }
    if (used && !(f == format))
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "%1 '%2' comes after the first %3 (line %4), "
                                                "which used the default format 'v'"),
             {command, f.text, element,
              std::to_string(command[0] == 't' ? firstTetLine_ : firstPolylineLine_)});
    format = std::move(f);
    if (&format == &tformat_) {
        for (int a = 0; a < kAttrCount; ++a)
            tformatVertexHas_[a] = false;
        for (const Attr a : tformat_.perVertex)
            tformatVertexHas_[a] = true;
    }
}

// One corner token such as "3/1/0" against the per-vertex list; returns the position index.
std::uint32_t Parser::corner(std::string_view token, const ElementFormat &format, Corner &c,
                             const char *command, std::size_t which) {
    // "a/a" in the format v/vn, as format4do writes every corner of a mesh with per-vertex
    // normals: the number is read once for both fields (each still checked against its list).
    if (format.perVertex.size() == 2 && format.perVertex[0] == kPos &&
        format.perVertex[1] == kNormal && token.size() % 2 == 1 && token.size() > 1) {
        const std::size_t half = token.size() / 2;
        const std::string_view first = token.substr(0, half);
        if (token[half] == '/' && first == token.substr(half + 1)) {
            const std::uint32_t position =
                parseIndex(first, mesh_.positions.size(), command, kVertexIndex);
            if (position >= normals_.size())
                parseIndex(first, normals_.size(), command, kNormalIndex); // says what is wrong
            c.normal = position;
            return position;
        }
    }
    std::uint32_t position = kNone;
    std::string_view rest = token;
    const std::size_t fields = format.perVertex.size();
    for (std::size_t i = 0; i < fields; ++i) {
        // A field is a few digits: this loop finds the slash sooner than a call to memchr.
        std::size_t slash = 0;
        while (slash < rest.size() && rest[slash] != '/')
            ++slash;
        if (slash == rest.size())
            slash = std::string_view::npos;
        if ((slash == std::string_view::npos) != (i + 1 == fields)) {
            const std::size_t found =
                static_cast<std::size_t>(std::count(token.begin(), token.end(), '/')) + 1;
            fail(found == 1 ? QT_TRANSLATE_NOOP("fourveo::mesh",
                                                "%1 vertex %2 '%3' has 1 field but the format '%5' "
                                                "needs %6 (all vertices use the same format)")
                            : QT_TRANSLATE_NOOP("fourveo::mesh",
                                                "%1 vertex %2 '%3' has %4 fields but the format "
                                                "'%5' needs %6 (all vertices use the same format)"),
                 {command, std::to_string(which + 1), token, std::to_string(found), format.text,
                  std::to_string(fields)});
        }
        const std::string_view field = rest.substr(0, slash);
        if (field.empty())
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "%1 vertex %2 '%3' has an empty field"),
                 {command, std::to_string(which + 1), token});
        switch (format.perVertex[i]) {
        case kPos:
            position = parseIndex(field, mesh_.positions.size(), command, kVertexIndex);
            break;
        case kNormal:
            c.normal = parseIndex(field, normals_.size(), command, kNormalIndex);
            break;
        case kTex:
            c.tex = parseIndex(field, texcoords_.size(), command, kTexIndex);
            break;
        case kColor:
            c.color = parseIndex(field, colors_.size(), command, kColorIndex);
            break;
        default:
            break;
        }
        if (slash != std::string_view::npos)
            rest.remove_prefix(slash + 1);
    }
    return position;
}

// The per-element items at the start of a t or p command.
void Parser::elementAttrs(const ElementFormat &format, const char *command, Corner &shared,
                          std::uint32_t *elementColor) {
    std::string_view token;
    for (const Attr a : format.perElement) {
        nextToken(token);
        switch (a) {
        case kNormal:
            shared.normal = parseIndex(token, normals_.size(), command, kNormalIndex);
            break;
        case kTex:
            shared.tex = parseIndex(token, texcoords_.size(), command, kTexIndex);
            break;
        case kColor: {
            const std::uint32_t c = parseIndex(token, colors_.size(), command, kColorIndex);
            if (elementColor)
                *elementColor = c;
            else
                shared.color = c; // a polyline colour applies to its vertices
            break;
        }
        default:
            break;
        }
    }
}

void Parser::tet() {
    noteData("t");
    if (!tetSeen_) {
        tetSeen_ = true;
        firstTetLine_ = line();
    }
    const ElementFormat &f = tformat_;
    // One pass over the tokens (at most 3 per-tetrahedron items and 4 vertices).
    const std::size_t expected = f.perElement.size() + 4;
    std::string_view tokens[8];
    std::size_t n = 0;
    while (n < expected && nextToken(tokens[n]))
        ++n;
    std::string_view extra;
    if (n != expected || nextToken(extra)) {
        if (n == expected)
            n += 1 + countRemainingTokens();
        fail(f.perElement.empty()
                 ? QT_TRANSLATE_NOOP("fourveo::mesh",
                                     "t takes %1 items with the format '%2' (4 vertices), found %3")
                 : QT_TRANSLATE_NOOP("fourveo::mesh",
                                     "t takes %1 items with the format '%2' (per-tetrahedron data, "
                                     "then 4 vertices), found %3"),
             {std::to_string(expected), f.text, std::to_string(n)});
    }
    Corner shared;
    std::uint32_t tetColor = kNone;
    for (std::size_t i = 0; i < f.perElement.size(); ++i) {
        switch (f.perElement[i]) {
        case kNormal:
            shared.normal = parseIndex(tokens[i], normals_.size(), "t", kNormalIndex);
            break;
        case kTex:
            shared.tex = parseIndex(tokens[i], texcoords_.size(), "t", kTexIndex);
            break;
        case kColor:
            tetColor = parseIndex(tokens[i], colors_.size(), "t", kColorIndex);
            break;
        default:
            break;
        }
    }
    Tet tet{};
    Corner corners[4];
    const std::string_view *vertexTokens = tokens + f.perElement.size();
    for (std::size_t i = 0; i < 4; ++i) {
        corners[i] = shared;
        if (f.perVertex.size() == 1)
            tet[i] = parseIndex(vertexTokens[i], mesh_.positions.size(), "t", kVertexIndex);
        else
            tet[i] = corner(vertexTokens[i], f, corners[i], "t", i);
    }
    const std::size_t t = mesh_.tets.size();
    if (t >= (std::size_t(1) << 31))
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "too many tetrahedra"));
    mesh_.tets.push_back(tet);
    // Corners are stored only once one differs from what identityCorner() rebuilds from the
    // position (the common `v/vn` with equal indices, as format4do writes, stores nothing).
    if (!tetCornersUsed_) {
        for (std::size_t i = 0; i < 4; ++i) {
            const Corner same = identityCorner(tet[i]);
            if (corners[i].normal != same.normal || corners[i].tex != same.tex ||
                corners[i].color != same.color) {
                tetCornersUsed_ = true;
                tetCorners_.reserve(4 * (t + 1));
                for (std::size_t u = 0; u < t; ++u)
                    for (int k = 0; k < 4; ++k)
                        tetCorners_.push_back(identityCorner(mesh_.tets[u][k]));
                break;
            }
        }
    }
    if (tetCornersUsed_)
        tetCorners_.insert(tetCorners_.end(), corners, corners + 4);
    // The format is fixed from the first t on, so either every tetrahedron has a colour or none.
    if (tetColor != kNone)
        mesh_.tetColors.push_back(colors_[tetColor]);
    if (materialSeen_) {
        mesh_.tetMaterial.resize(t, -1);
        mesh_.tetMaterial.push_back(currentMaterial_);
    }
}

void Parser::polyline() {
    noteData("p");
    if (!polylineSeen_) {
        polylineSeen_ = true;
        firstPolylineLine_ = line();
    }
    const ElementFormat &f = pformat_;
    const std::size_t n = countRemainingTokens();
    if (n < f.perElement.size() + 2)
        fail(f.perElement.empty()
                 ? (n == 1 ? QT_TRANSLATE_NOOP("fourveo::mesh", "p needs at least 2 vertices with "
                                                                "the format '%1', found 1 item")
                           : QT_TRANSLATE_NOOP("fourveo::mesh", "p needs at least 2 vertices with "
                                                                "the format '%1', found %2 items"))
                 : (n == 1 ? QT_TRANSLATE_NOOP("fourveo::mesh",
                                               "p needs its per-polyline data and at least 2 "
                                               "vertices with the format '%1', found 1 item")
                           : QT_TRANSLATE_NOOP("fourveo::mesh",
                                               "p needs its per-polyline data and at least 2 "
                                               "vertices with the format '%1', found %2 items")),
             {f.text, std::to_string(n)});
    Corner shared;
    elementAttrs(f, "p", shared, nullptr);
    std::string_view token;
    std::vector<Index> vertices;
    const std::size_t before = mesh_.polylineVertices.size();
    std::size_t which = 0;
    while (nextToken(token)) {
        Corner c = shared;
        const std::uint32_t v = f.perVertex.size() == 1
                                    ? parseIndex(token, mesh_.positions.size(), "p", kVertexIndex)
                                    : corner(token, f, c, "p", which);
        vertices.push_back(v);
        if (!c.plain() && !polylineCornersUsed_) {
            polylineCornersUsed_ = true;
            polylineCorners_.resize(before + vertices.size() - 1);
        }
        if (polylineCornersUsed_)
            polylineCorners_.push_back(c);
        ++which;
    }
    mesh_.addPolyline(vertices);
}

void Parser::cell() {
    noteData("c");
    std::string_view token;
    cellMembers_.clear(); // one list for every c line, not an allocation each
    while (nextToken(token))
        cellMembers_.push_back(parseIndex(token, mesh_.tets.size(), "c", kTetIndex));
    if (cellMembers_.empty())
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "c needs at least one tetrahedron index"));
    mesh_.addCell(cellMembers_);
}

void Parser::mtllib() {
    std::string_view name = scanner_.restOfLine(); // may hold spaces
    if (name.empty())
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "mtllib needs a file name"));
    if (name.front() == '"') {
        if (name.size() < 2 || name.back() != '"')
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "mtllib name %1 has an unmatched quote"),
                 {name});
        name = name.substr(1, name.size() - 2);
        // `mtllib ""` names no file, and format4do would write it back as a bare `mtllib`.
        if (name.empty())
            fail(QT_TRANSLATE_NOOP("fourveo::mesh", "mtllib needs a file name"));
    } else if (name.find_first_of(" \t") != std::string_view::npos) {
        fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                               "mtllib name '%1' contains spaces and must be quoted"),
             {name});
    }
    // A quote inside a name could not be written back unchanged: the quotes only enclose it.
    if (name.find('"') != std::string_view::npos)
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "mtllib name '%1' must not contain a quote"),
             {name});
    if (name.find('/') != std::string_view::npos || name.find('\\') != std::string_view::npos)
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "mtllib name '%1' must not contain directories"),
             {name});
    mesh_.materialLibraries.emplace_back(name);
}

void Parser::usemtl() {
    std::string_view name = scanner_.restOfLine(); // may hold spaces
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
        name = name.substr(1, name.size() - 2);
    if (name.find('"') != std::string_view::npos)
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "usemtl name '%1' must not contain a quote"),
             {name});
    materialSeen_ = true;
    if (name.empty()) {
        // Fourveo extension written by format4do: back to no material.
        currentMaterial_ = -1;
        return;
    }
    const auto it = std::find(mesh_.materials.begin(), mesh_.materials.end(), name);
    if (it != mesh_.materials.end()) {
        currentMaterial_ = static_cast<std::int32_t>(it - mesh_.materials.begin());
    } else {
        currentMaterial_ = static_cast<std::int32_t>(mesh_.materials.size());
        mesh_.materials.emplace_back(name);
    }
}

// The case format4do writes: every tetrahedron and polyline corner takes each attribute of the
// tformat with its position's index, and each of those lists is exactly as long as the positions
// (and no other list is). The general resolution below then gives every vertex the attribute with
// its own index and splits nothing, so the lists are moved into the mesh as they are: no pass
// over the corners and no second copy of the lists in memory.
bool Parser::takeListsWhole(TetMesh4 &mesh) {
    const std::size_t nv = mesh.positions.size();
    if (tetCornersUsed_ || mesh.tets.empty())
        return false;
    const std::size_t sizes[kAttrCount] = {nv, normals_.size(), texcoords_.size(), colors_.size()};
    bool anyAttribute = false;
    for (int a = kNormal; a < kAttrCount; ++a) {
        if (tformatVertexHas_[a] != (sizes[a] == nv))
            return false;
        anyAttribute = anyAttribute || tformatVertexHas_[a];
    }
    if (!anyAttribute)
        return false; // nothing to take; the general path has nothing to do either
    if (polylineCornersUsed_) {
        for (std::size_t i = 0; i < polylineCorners_.size(); ++i) {
            const Corner &c = polylineCorners_[i];
            const Corner same = identityCorner(mesh.polylineVertices[i]);
            if (c.normal != same.normal || c.tex != same.tex || c.color != same.color)
                return false;
        }
    } else if (!mesh.polylineVertices.empty()) {
        return false; // plain polyline corners next to tetrahedra with attributes: splits
    }
    if (tformatVertexHas_[kNormal])
        mesh.normals = std::move(normals_);
    if (tformatVertexHas_[kTex])
        mesh.texcoords = std::move(texcoords_);
    if (tformatVertexHas_[kColor])
        mesh.colors = std::move(colors_);
    return true;
}

void Parser::resolve(TetMesh4 &mesh) {
    const std::size_t nv = mesh.positions.size();
    const std::size_t nt = mesh.tets.size();
    if (!mesh.tetMaterial.empty())
        mesh.tetMaterial.resize(nt, currentMaterial_ < 0 ? -1 : mesh.tetMaterial.back());
    if (polylineCornersUsed_)
        polylineCorners_.resize(mesh.polylineVertices.size());
    if (takeListsWhole(mesh))
        return;

    // Which attribute arrays the mesh gets.
    bool referenced[kAttrCount] = {false, false, false, false};
    for (const std::vector<Corner> *list : {&tetCorners_, &polylineCorners_}) {
        for (const Corner &c : *list) {
            referenced[kNormal] |= c.normal != kNone;
            referenced[kTex] |= c.tex != kNone;
            referenced[kColor] |= c.color != kNone;
        }
    }
    if (!tetCornersUsed_ && nt > 0)
        for (int a = kNormal; a < kAttrCount; ++a)
            referenced[a] |= tformatVertexHas_[a];
    const bool withNormals = referenced[kNormal] || (nv > 0 && normals_.size() == nv);
    const bool withTex = referenced[kTex] || (nv > 0 && texcoords_.size() == nv);
    const bool withColors = referenced[kColor] || (nv > 0 && colors_.size() == nv);
    if (!withNormals && !withTex && !withColors)
        return;
    if (withNormals)
        mesh.normals.assign(nv, Vec4::Zero());
    if (withTex)
        mesh.texcoords.assign(nv, Vec3::Zero());
    if (withColors)
        mesh.colors.assign(nv, Rgba8{});

    // Values of the first corner at each position; later different corners split the vertex.
    std::vector<std::uint8_t> assigned(nv, 0);
    struct Key {
        std::uint32_t position;
        Corner corner;
    };
    auto hashKey = [](const Key &k) {
        std::uint64_t h = k.position;
        h = h * 0x9e3779b97f4a7c15ull ^ k.corner.normal;
        h = h * 0x9e3779b97f4a7c15ull ^ k.corner.tex;
        h = h * 0x9e3779b97f4a7c15ull ^ k.corner.color;
        return static_cast<std::size_t>(h ^ (h >> 29));
    };
    auto equalKey = [](const Key &a, const Key &b) {
        return a.position == b.position && a.corner.normal == b.corner.normal &&
               a.corner.tex == b.corner.tex && a.corner.color == b.corner.color;
    };
    std::unordered_map<Key, Index, decltype(hashKey), decltype(equalKey)> splits(16, hashKey,
                                                                                 equalKey);
    auto valuesMatch = [&](Index v, const Corner &c) {
        if (withNormals &&
            mesh.normals[v] != (c.normal != kNone ? normals_[c.normal] : Vec4::Zero()))
            return false;
        if (withTex && mesh.texcoords[v] != (c.tex != kNone ? texcoords_[c.tex] : Vec3::Zero()))
            return false;
        if (withColors && !(mesh.colors[v] == (c.color != kNone ? colors_[c.color] : Rgba8{})))
            return false;
        return true;
    };
    auto setValues = [&](Index v, const Corner &c) {
        if (withNormals)
            mesh.normals[v] = c.normal != kNone ? normals_[c.normal] : Vec4::Zero();
        if (withTex)
            mesh.texcoords[v] = c.tex != kNone ? texcoords_[c.tex] : Vec3::Zero();
        if (withColors)
            mesh.colors[v] = c.color != kNone ? colors_[c.color] : Rgba8{};
    };
    auto resolveCorner = [&](Index position, const Corner &c) -> Index {
        if (!assigned[position]) {
            assigned[position] = 1;
            setValues(position, c);
            return position;
        }
        if (valuesMatch(position, c))
            return position;
        const Key key{position, c};
        const auto it = splits.find(key);
        if (it != splits.end())
            return it->second;
        const Index copy = static_cast<Index>(mesh.positions.size());
        mesh.positions.push_back(mesh.positions[position]);
        if (withNormals)
            mesh.normals.emplace_back();
        if (withTex)
            mesh.texcoords.emplace_back();
        if (withColors)
            mesh.colors.emplace_back();
        setValues(copy, c);
        splits.emplace(key, copy);
        return copy;
    };
    const Corner none;
    for (std::size_t t = 0; t < nt; ++t)
        for (int i = 0; i < 4; ++i)
            mesh.tets[t][i] =
                resolveCorner(mesh.tets[t][i], tetCornersUsed_ ? tetCorners_[4 * t + i]
                                                               : identityCorner(mesh.tets[t][i]));
    for (std::size_t i = 0; i < mesh.polylineVertices.size(); ++i)
        mesh.polylineVertices[i] = resolveCorner(mesh.polylineVertices[i],
                                                 polylineCornersUsed_ ? polylineCorners_[i] : none);

    // Vertices no corner uses: the attribute with the same index when the counts match.
    for (std::size_t v = 0; v < nv; ++v) {
        if (assigned[v])
            continue;
        if (withNormals && normals_.size() == nv)
            mesh.normals[v] = normals_[v];
        if (withTex && texcoords_.size() == nv)
            mesh.texcoords[v] = texcoords_[v];
        if (withColors && colors_.size() == nv)
            mesh.colors[v] = colors_[v];
    }
}

void Parser::command(std::string_view keyword) {
    // The hot commands first.
    const char k0 = static_cast<char>(keyword[0] | 0x20);
    if (keyword.size() == 1 && k0 == 'v')
        vertex();
    else if (keyword.size() == 1 && k0 == 't')
        tet();
    else if (iequals(keyword, "vn"))
        normal();
    else if (iequals(keyword, "vt"))
        texcoord();
    else if (iequals(keyword, "co"))
        color();
    else if (keyword.size() == 1 && k0 == 'p')
        polyline();
    else if (keyword.size() == 1 && k0 == 'c')
        cell();
    else if (iequals(keyword, "4do"))
        header();
    else if (iequals(keyword, "tformat"))
        format(tformat_, "tformat", tetSeen_);
    else if (iequals(keyword, "pformat"))
        format(pformat_, "pformat", polylineSeen_);
    else if (iequals(keyword, "orient"))
        orient();
    else if (iequals(keyword, "mtllib"))
        mtllib();
    else if (iequals(keyword, "usemtl"))
        usemtl();
    else {
        std::string shown(keyword.substr(0, 40));
        for (char &c : shown)
            if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
                c = '?';
        fail(QT_TRANSLATE_NOOP("fourveo::mesh", "unknown command '%1'"), {shown});
    }
}

bool Parser::run(TetMesh4 &out, std::string *error) {
    const bool parsed = scanner_.run(
        [&] {
            while (scanner_.nextLine()) {
                std::string_view keyword;
                if (!nextToken(keyword))
                    continue;
                command(keyword);
                sawCommand_ = true;
            }
            // An empty file (or one of comments) is no mesh, as any other file without the
            // header is refused: a truncated or wrong file must not read as an empty shape.
            if (!sawCommand_)
                fail(QT_TRANSLATE_NOOP("fourveo::mesh",
                                       "the file has no 4DO header: it is empty or only comments "
                                       "(a 4DO file starts with '4DO 1')"));
            resolve(mesh_);
        },
        error);
    if (!parsed)
        return false;
    out = std::move(mesh_);
    return true;
}

} // namespace

void Parser::reserve(const std::vector<std::size_t> &counts, std::uint64_t textBytes) {
    // The shortest line of each: "v a b c d", "vn a b c d", "vt a b c", "co r g b", "t a b c d",
    // "c a", with its line break.
    auto count = [&](std::size_t i, std::size_t shortest) {
        return plausibleCount(counts[i], textBytes, shortest);
    };
    reserveForFilling(mesh_.positions, count(0, 10));
    reserveForFilling(normals_, count(1, 11));
    reserveForFilling(texcoords_, count(2, 9));
    reserveForFilling(colors_, count(3, 9));
    reserveForFilling(mesh_.tets, count(4, 10));
    // Cells group the tetrahedra, usually each in one cell (polytopes, the generators).
    if (counts[5] > 0) {
        reserveForFilling(mesh_.cellOffsets, count(5, 4) + 1);
        reserveForFilling(mesh_.cellTets, count(4, 10));
    }
}

bool parse4do(std::string_view text, const std::string &sourceName, TetMesh4 &out,
              std::string *error) {
    Parser parser(text, sourceName);
    if (text.size() >= kCountLinesFrom)
        parser.reserve(Parser::countLines(text), text.size());
    return parser.run(out, error);
}

bool read4do(const std::string &path, TetMesh4 &out, std::string *error) {
    // Read in pieces as it is parsed: the memory is the mesh, not the mesh and the whole text.
    InputFile file;
    if (!file.open(path, error))
        return false;
    Parser parser(file, path);
    if (file.size() >= kCountLinesFrom)
        parser.reserve(Parser::countLines(file), file.size());
    return parser.run(out, error);
}

} // namespace fourveo
