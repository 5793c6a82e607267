#pragma once
#include <cstddef>
#include <optional>
#include <string_view>

namespace sph {

// The longest logical input line (after continuations are joined) the interpreter accepts.
// Commands are short; a longer line is a file that is not a script, or a runaway generator.
inline constexpr size_t kMaxLineLength = 65536;

// The offset of the first byte of `line` that is not text: a control character other than
// tab, newline (triple-quoted blocks) and carriage return, DEL, or a byte that is not part of
// well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF). nullopt
// when all of it is text.
std::optional<size_t> firstNonTextByte(std::string_view line);

}  // namespace sph
