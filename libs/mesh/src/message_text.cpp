#include <fourveo/mesh/message_text.h>

#include <atomic>

namespace fourveo {

namespace {

// Atomic: a host installs its translator once, while importers may already run on workers.
std::atomic<TextTranslator> g_translator{nullptr};

void appendArgument(std::string &out, std::string_view value) {
    if (value.size() <= kMaxArgumentBytes) {
        out += value;
        return;
    }
    std::size_t cut = kMaxArgumentBytes;
    while (cut > 0 && (static_cast<unsigned char>(value[cut]) & 0xC0) == 0x80)
        --cut;
    out += value.substr(0, cut);
    out += "\xE2\x80\xA6"; // …
}

} // namespace

std::string shortenedForMessage(std::string_view value) {
    std::string out;
    appendArgument(out, value);
    return out;
}

TextTranslator setTextTranslator(TextTranslator translator) {
    return g_translator.exchange(translator);
}

std::string substitutePlaceholders(std::string_view pattern,
                                   std::span<const std::string_view> args) {
    std::string out;
    out.reserve(pattern.size() + 32);
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        const char c = pattern[i];
        if (c == '%' && i + 1 < pattern.size() && pattern[i + 1] >= '1' && pattern[i + 1] <= '9') {
            const std::size_t n = std::size_t(pattern[i + 1] - '1');
            if (n < args.size()) {
                appendArgument(out, args[n]);
                ++i;
                continue;
            }
        }
        out += c;
    }
    return out;
}

std::string translatedText(const char *context, const char *english,
                           std::span<const std::string_view> args) {
    const TextTranslator translator = g_translator.load();
    if (!translator)
        return substitutePlaceholders(english, args);
    return substitutePlaceholders(translator(context, english), args);
}

std::string meshText(const char *english, std::span<const std::string_view> args) {
    return translatedText(kMeshTextContext, english, args);
}

} // namespace fourveo
