#pragma once
// Private: where a JSON pointer's value is in a file's text, so that a content error can say
// "file:line:" as well as the pointer (docs/scene-format.md, "Errors").
#include <optional>
#include <string>
#include <string_view>

namespace fourveo::doc::detail {

/// The 1-based line on which the value at `pointer` ("/nodes/3/attributes/tx", RFC 6901) starts
/// in `text`, which must be valid JSON. When the pointer leads nowhere (a missing key), the line
/// of the deepest value on its way that exists: the object that lacks the key.
int lineOfPointer(std::string_view text, std::string_view pointer);

/// A key given twice in one object, which QJsonDocument takes silently (the last one wins):
/// the member's pointer ("/nodes/0/attributes/tx") and the line of its second key.
struct DuplicateKey {
    std::string pointer;
    int line = 0;
};

/// The first duplicate key in `text`, which must be valid JSON, in reading order.
std::optional<DuplicateKey> firstDuplicateKey(std::string_view text);

/// 1-based line of a byte offset.
int lineOfOffset(std::string_view text, std::size_t offset);

} // namespace fourveo::doc::detail
