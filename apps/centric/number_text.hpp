// Locale-independent number text for the run's outputs: std::to_chars never consults the
// C or C++ locale, unlike printf and iostreams, so a German locale cannot turn 0.5 into "0,5".
#pragma once

#include <string>

namespace centric::app {

/// `value` with `significant` digits, fixed or scientific, whichever is shorter (like %.<n>g);
/// infinities and NaN as "inf", "-inf", "nan".
void append_general(std::string& out, double value, int significant);

/// `value` with `decimals` digits after the point (like %.<n>f), never "-0".
void append_fixed(std::string& out, double value, int decimals);

}  // namespace centric::app
