#include "centric/number_text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace centric::app {
namespace {

// Fixed notation of 1e308 needs 309 digits before the point.
constexpr int kBufferSize = 400;

void append_chars(std::string& out, double value, std::chars_format format, int precision) {
  char buffer[kBufferSize];
  const auto [end, error] = std::to_chars(buffer, buffer + kBufferSize, value, format, precision);
  if (error == std::errc()) {
    out.append(buffer, end);
    return;
  }
  // Only a fixed-notation number too long for the buffer gets here; general always fits.
  const auto [end_general, error_general] =
      std::to_chars(buffer, buffer + kBufferSize, value, std::chars_format::general, 17);
  if (error_general == std::errc()) out.append(buffer, end_general);
}

}  // namespace

void append_general(std::string& out, double value, int significant) {
  append_chars(out, value, std::chars_format::general, significant);
}

void append_fixed(std::string& out, double value, int decimals) {
  // A value that rounds to zero would print as "-0.00".
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
  append_chars(out, value, std::chars_format::fixed, decimals);
}

}  // namespace centric::app
