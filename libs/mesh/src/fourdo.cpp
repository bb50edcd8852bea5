// 4DO v1 writer (the reader is fourdo_parser.cpp).
#include <fourveo/mesh/file_io.h>
#include <fourveo/mesh/float_range.h>
#include <fourveo/mesh/fourdo.h>
#include <fourveo/mesh/message_text.h>

#include "number_format.h"

#include <unordered_map>

namespace fourveo {

namespace {

using detail::writeDouble;
using detail::writeUInt;

// Appends through a raw cursor, growing in large steps: one bounds check per line.
class Writer {
public:
    explicit Writer(std::string &out)
        : out_(out) {}
    ~Writer() { out_.resize(used_); }
    char *line(std::size_t maxChars) {
        if (out_.size() - used_ < maxChars)
            out_.resize(std::max(out_.size() * 2, used_ + maxChars + 4096));
        return out_.data() + used_;
    }
    void commit(const char *end) { used_ = static_cast<std::size_t>(end - out_.data()); }
    void text(std::string_view s) {
        char *p = line(s.size());
        std::memcpy(p, s.data(), s.size());
        commit(p + s.size());
    }

private:
    std::string &out_;
    std::size_t used_ = 0;
};

template <int N, typename V>
void writeVector(Writer &w, const char *keyword, std::size_t keywordLength, const V &v) {
    char *p = w.line(keywordLength + N * (detail::kMaxDoubleChars + 1) + 1);
    std::memcpy(p, keyword, keywordLength);
    p += keywordLength;
    for (int i = 0; i < N; ++i) {
        *p++ = ' ';
        // +0.0 for −0.0 would change the value's sign bit; write what is stored.
        p = writeDouble(p, v[i]);
    }
    *p++ = '\n';
    w.commit(p);
}

void writeColor(Writer &w, const Rgba8 &c) {
    char *p = w.line(20);
    std::memcpy(p, "co ", 3);
    p += 3;
    p = writeUInt(p, c.r);
    *p++ = ' ';
    p = writeUInt(p, c.g);
    *p++ = ' ';
    p = writeUInt(p, c.b);
    if (c.a != 255) {
        *p++ = ' ';
        p = writeUInt(p, c.a);
    }
    *p++ = '\n';
    w.commit(p);
}

// A name on a line of its own: quoted when it contains spaces (4DO mtllib rule). What the reader
// would not take back (a control character, a comment sign, a quote) becomes '_'.
void writeName(Writer &w, const char *keyword, std::string_view name) {
    std::string line = keyword;
    line += ' ';
    const bool quote = name.find_first_of(" \t") != std::string_view::npos;
    if (quote)
        line += '"';
    for (char c : name)
        line += (static_cast<unsigned char>(c) < 0x20 || c == '#' || c == '"') ? '_' : c;
    if (quote)
        line += '"';
    line += '\n';
    w.text(line);
}

} // namespace

std::string format4do(const TetMesh4 &mesh, std::string_view headerComment, std::string *error) {
    if (const auto bad = findNonFinite(mesh)) {
        if (error)
            *error = meshText(
                QT_TRANSLATE_NOOP("fourveo::mesh", "4DO: %1, which is not a finite number"),
                {describeOutOfRange(*bad)});
        return {};
    }
    std::string out;
    const std::size_t nv = mesh.positions.size();
    const std::size_t nt = mesh.tets.size();
    {
        // A close estimate up front (doubles average about 20 characters), so the buffer is
        // allocated once; the writer still grows it if the estimate falls short.
        const std::size_t fieldCount = 1 + (mesh.normals.size() == nv && nv) +
                                       (mesh.texcoords.size() == nv && nv) +
                                       (mesh.colors.size() == nv && nv);
        const std::size_t indexChars = static_cast<std::size_t>(detail::decimalDigits(nv)) + 1;
        std::size_t estimate = 4096 + headerComment.size() + nv * 2 + 4 * 21 * nv;
        if (mesh.normals.size() == nv)
            estimate += nv * (3 + 4 * 21);
        if (mesh.texcoords.size() == nv)
            estimate += nv * (3 + 3 * 21);
        if (mesh.colors.size() == nv)
            estimate += nv * 16;
        estimate +=
            nt * (3 + (mesh.tetColors.size() == nt ? indexChars : 0) + 4 * fieldCount * indexChars);
        estimate += mesh.cellTets.size() * indexChars + mesh.cellCount() * 3;
        estimate += mesh.polylineVertices.size() * fieldCount * indexChars;
        detail::reserveLargeBuffer(out, estimate);
        out.resize(estimate);
    }
    {
        Writer w(out);
        w.text("4DO 1\n");
        // The header comment, one `#` line per line.
        std::size_t start = 0;
        while (start < headerComment.size()) {
            std::size_t end = headerComment.find('\n', start);
            if (end == std::string_view::npos)
                end = headerComment.size();
            std::string_view line = headerComment.substr(start, end - start);
            if (!line.empty() && line.back() == '\r')
                line.remove_suffix(1);
            w.text(line.empty() ? std::string("#\n") : "# " + std::string(line) + "\n");
            start = end + 1;
        }
        for (const std::string &lib : mesh.materialLibraries)
            writeName(w, "mtllib", lib);

        const bool withNormals = !mesh.normals.empty() && mesh.normals.size() == nv;
        const bool withTex = !mesh.texcoords.empty() && mesh.texcoords.size() == nv;
        const bool withColors = !mesh.colors.empty() && mesh.colors.size() == nv;
        const bool withTetColors = !mesh.tetColors.empty() && mesh.tetColors.size() == nt;
        const bool withMaterials = !mesh.tetMaterial.empty() && mesh.tetMaterial.size() == nt;

        for (const Vec4 &p : mesh.positions)
            writeVector<4>(w, "v", 1, p);
        if (withNormals)
            for (const Vec4 &n : mesh.normals)
                writeVector<4>(w, "vn", 2, n);
        if (withTex)
            for (const Vec3 &t : mesh.texcoords)
                writeVector<3>(w, "vt", 2, t);
        if (withColors)
            for (const Rgba8 &c : mesh.colors)
                writeColor(w, c);

        // Tetrahedron colours follow the vertex colours in the co list, each distinct one once.
        std::vector<std::uint32_t> tetColorIndex;
        if (withTetColors) {
            std::unordered_map<std::uint32_t, std::uint32_t> index;
            std::uint32_t next = withColors ? static_cast<std::uint32_t>(nv) : 0;
            tetColorIndex.resize(nt);
            for (std::size_t t = 0; t < nt; ++t) {
                const Rgba8 &c = mesh.tetColors[t];
                const std::uint32_t key = (std::uint32_t(c.r) << 24) | (std::uint32_t(c.g) << 16) |
                                          (std::uint32_t(c.b) << 8) | c.a;
                const auto [it, inserted] = index.emplace(key, next);
                if (inserted) {
                    writeColor(w, c);
                    ++next;
                }
                tetColorIndex[t] = it->second;
            }
        }

        // One vertex format for tetrahedra and polylines: every attribute has its position's index.
        std::string perVertex = "v";
        if (withNormals)
            perVertex += "/vn";
        if (withTex)
            perVertex += "/vt";
        if (withColors)
            perVertex += "/co";
        const int fields = 1 + withNormals + withTex + withColors;
        if (nt > 0 && (withTetColors || fields > 1))
            w.text(std::string("tformat ") + (withTetColors ? "co " : "") + perVertex + "\n");
        if (mesh.polylineCount() > 0 && fields > 1)
            w.text("pformat " + perVertex + "\n");

        auto writeCorner = [&](char *p, Index v) {
            p = writeUInt(p, v);
            for (int i = 1; i < fields; ++i) {
                *p++ = '/';
                p = writeUInt(p, v);
            }
            return p;
        };
        const std::size_t cornerChars = static_cast<std::size_t>(fields) * 11;
        std::int32_t material = -1;
        for (std::size_t t = 0; t < nt; ++t) {
            if (withMaterials && mesh.tetMaterial[t] != material) {
                material = mesh.tetMaterial[t];
                const bool named =
                    material >= 0 && static_cast<std::size_t>(material) < mesh.materials.size();
                if (named)
                    writeName(w, "usemtl", mesh.materials[static_cast<std::size_t>(material)]);
                else
                    w.text("usemtl\n"); // no material again (Fourveo extension)
                if (!named)
                    material = -1;
            }
            char *p = w.line(2 + 11 + 4 * (cornerChars + 1) + 1);
            *p++ = 't';
            if (withTetColors) {
                *p++ = ' ';
                p = writeUInt(p, tetColorIndex[t]);
            }
            for (int i = 0; i < 4; ++i) {
                *p++ = ' ';
                p = writeCorner(p, mesh.tets[t][i]);
            }
            *p++ = '\n';
            w.commit(p);
        }
        for (std::size_t c = 0; c < mesh.cellCount(); ++c) {
            if (mesh.cellOffsets[c + 1] == mesh.cellOffsets[c])
                continue; // 4DO cells have at least one tetrahedron
            for (Index i = mesh.cellOffsets[c]; i < mesh.cellOffsets[c + 1]; ++i) {
                char *p = w.line(13);
                if (i == mesh.cellOffsets[c])
                    *p++ = 'c';
                *p++ = ' ';
                p = writeUInt(p, mesh.cellTets[i]);
                w.commit(p);
            }
            w.text("\n");
        }
        for (std::size_t l = 0; l < mesh.polylineCount(); ++l) {
            if (mesh.polylineOffsets[l + 1] - mesh.polylineOffsets[l] < 2)
                continue; // a 4DO polyline has at least two vertices
            for (Index i = mesh.polylineOffsets[l]; i < mesh.polylineOffsets[l + 1]; ++i) {
                char *p = w.line(cornerChars + 3);
                if (i == mesh.polylineOffsets[l])
                    *p++ = 'p';
                *p++ = ' ';
                p = writeCorner(p, mesh.polylineVertices[i]);
                w.commit(p);
            }
            w.text("\n");
        }
    }
    return out;
}

bool write4do(const std::string &path, const TetMesh4 &mesh, std::string *error,
              std::string_view headerComment) {
    std::string refusal;
    const std::string text = format4do(mesh, headerComment, &refusal);
    if (!refusal.empty()) {
        if (error)
            *error = path + ": " + refusal;
        return false;
    }
    return writeFileAtomically(path, text, error);
}

} // namespace fourveo
