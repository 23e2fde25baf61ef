// Names are text a person reads in messages, summaries and drawings: valid UTF-8 without control
// characters (C0, DEL, C1). Names that are not are refused where they are given (a scene's
// file:line:col, a URDF's line), and whatever text a message quotes goes through printable(),
// so that no escape sequence, newline or stray byte reaches a terminal, a JSON or an SVG raw.
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace centric {

/// The code point at text[i], advancing i past it; -1 (i past one byte) for a byte that does not
/// start a valid UTF-8 sequence (overlong forms, surrogates and beyond U+10FFFF included).
inline std::int32_t next_code_point(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  const int length = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xe ? 3 : (b >> 3) == 0x1e ? 4 : 0;
  if (length == 0 || i + static_cast<std::size_t>(length) > text.size()) return ++i, -1;
  std::int32_t c = length == 1 ? b : b & (0x7f >> length);
  for (int k = 1; k < length; ++k) {
    if ((byte(i + static_cast<std::size_t>(k)) & 0xc0) != 0x80) return ++i, -1;
    c = (c << 6) | (byte(i + static_cast<std::size_t>(k)) & 0x3f);
  }
  constexpr std::int32_t kLeast[] = {0, 0, 0x80, 0x800, 0x10000};
  if (c < kLeast[length] || (c >= 0xd800 && c <= 0xdfff) || c > 0x10ffff) return ++i, -1;
  i += static_cast<std::size_t>(length);
  return c;
}

inline bool is_control(std::int32_t c) { return c < 0x20 || (c >= 0x7f && c <= 0x9f); }

/// How a control character is written in messages: \t, \n, \r, U+0000 (NUL), \x1b for the other
/// C0 characters and DEL, U+0085 for C1 ones.
inline std::string control_text(std::int32_t c) {
  if (c == '\t') return "\\t";
  if (c == '\n') return "\\n";
  if (c == '\r') return "\\r";
  char buf[16];
  std::snprintf(buf, sizeof buf, c == 0 || c > 0x7f ? "U+%04X" : "\\x%02x", static_cast<unsigned>(c));
  return buf;
}

/// `text` as a message may show it: control characters as control_text, each byte that is not
/// UTF-8 as \xff.
inline std::string printable(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t at = i;
    const std::int32_t c = next_code_point(text, i);
    char buf[8];
    if (c < 0) {
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(text[at])));
      out += buf;
    } else if (is_control(c)) {
      out += control_text(c);
    } else {
      out.append(text.substr(at, i - at));
    }
  }
  return out;
}

/// Why `text` cannot be a name ("contains the control character \x1b at character 3", "is not
/// valid UTF-8 (byte \xff at character 2)"); nullopt when it can. With `free_text` (a
/// description) tabs and line breaks are fine.
inline std::optional<std::string> name_text_problem(std::string_view text, bool free_text = false) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t at = i;
    const std::int32_t c = next_code_point(text, i);
    ++n;
    if (c < 0)
      return "is not valid UTF-8 (byte " + printable(text.substr(at, 1)) + " at character " + std::to_string(n) + ")";
    if (is_control(c) && !(free_text && (c == '\t' || c == '\n' || c == '\r')))
      return "contains the control character " + control_text(c) + " at character " + std::to_string(n) +
             " (names are printable text)";
  }
  return std::nullopt;
}

}  // namespace centric
