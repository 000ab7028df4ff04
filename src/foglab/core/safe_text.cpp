#include "foglab/core/safe_text.hpp"

namespace foglab {
namespace {

// The length of the well-formed UTF-8 sequence starting at s[i] (RFC 3629 table 3-7), 0 when there is none.
// U+0080..U+009F (C2 80..C2 9F) count as malformed here: they are controls.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b = byte(i);
  std::size_t n = 0;
  unsigned char lo = 0x80;
  unsigned char hi = 0xBF;
  if (b >= 0xC2 && b <= 0xDF) {
    n = 2;
    if (b == 0xC2) lo = 0xA0;
  } else if (b >= 0xE0 && b <= 0xEF) {
    n = 3;
    if (b == 0xE0) lo = 0xA0;
    if (b == 0xED) hi = 0x9F;  // no UTF-16 surrogates
  } else if (b >= 0xF0 && b <= 0xF4) {
    n = 4;
    if (b == 0xF0) lo = 0x90;
    if (b == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return n;
}

}  // namespace

std::string printable(std::string_view text, std::size_t max_bytes) {
  static constexpr char kHex[] = "0123456789abcdef";
  constexpr std::string_view kEllipsis = "...";
  std::string out;
  out.reserve(text.size() < max_bytes ? text.size() : max_bytes);
  std::size_t cut_at = 0;  // the last character boundary at which "..." still fits in max_bytes
  std::size_t i = 0;
  while (i < text.size()) {
    if (out.size() + kEllipsis.size() <= max_bytes) cut_at = out.size();
    const auto b = static_cast<unsigned char>(text[i]);
    std::size_t n = 1;
    if (b >= 0x20 && b < 0x7F) {
      out.push_back(static_cast<char>(b));
    } else if (b >= 0x80 && (n = utf8_length(text, i)) > 0) {
      out.append(text.substr(i, n));
    } else {
      n = 1;
      out.append("\\x").push_back(kHex[b >> 4]);
      out.push_back(kHex[b & 0xF]);
    }
    i += n;
    if (out.size() > max_bytes) {
      out.resize(cut_at);
      out.append(kEllipsis.substr(0, max_bytes - cut_at < kEllipsis.size() ? max_bytes - cut_at : kEllipsis.size()));
      return out;
    }
  }
  return out;
}

std::string quote_input(std::string_view text) {
  std::string out(1, '\'');
  out.append(printable(text, kQuotedFieldBytes)).push_back('\'');
  return out;
}

}  // namespace foglab
