#pragma once
// Numbers in messages: the shortest decimal that reads back as the same double.

#include <string>

namespace illum {

/// The shortest decimal form of v that reads back as v, as std::to_chars(v) writes it: fixed or
/// scientific, whichever is shorter (fixed on a tie): "1.5", "-2", "1200", "1e+300", "1e-05";
/// "inf", "-inf", "nan" for those.
std::string shortestDecimal(double v);

/// The same digits found with printf and strtod, without std::to_chars (which shortestDecimal
/// uses where the standard library has it for floating point).
std::string shortestDecimalPortable(double v);

}  // namespace illum
