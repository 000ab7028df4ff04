// Making user-supplied text safe to quote in a one-line message on a terminal (bytes from a log, a config, a path).
// printable(text, max_bytes) keeps printable ASCII and well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates,
// nothing above U+10FFFF); every other byte -- the C0 controls (ESC, BEL, CR, LF, TAB...), DEL, the C1 controls
// U+0080..U+009F (a terminal may take U+009B as CSI) and malformed UTF-8 -- is written as the 4 characters \xHH.
// Backslashes are kept, so printable() of its own output is that output again (it may run twice on one message).
// A result longer than max_bytes is cut at a character boundary to at most max_bytes bytes, ending in "...".
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace foglab {

// A quoted field ("'...'" in messages) keeps this much of the input: enough to recognise a bad number or a name.
inline constexpr std::size_t kQuotedFieldBytes = 80;
// A whole error message: a long path plus a few quoted fields fit; a 5 MB field never makes a 5 MB "line".
inline constexpr std::size_t kMessageBytes = 2048;

std::string printable(std::string_view text, std::size_t max_bytes);

// "'" + printable(text, kQuotedFieldBytes) + "'": the one way a message quotes what the user wrote.
std::string quote_input(std::string_view text);

}  // namespace foglab
