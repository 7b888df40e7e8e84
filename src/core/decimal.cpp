// The shortest round-trip decimal of a double (decimal.h): std::to_chars where the standard
// library has it for floating point, the same digits found with printf and strtod otherwise
// (libc++ before 17, the emscripten of Debian 12).

#include "core/decimal.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace illum {

std::string shortestDecimal(double v) {
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
#else
  return shortestDecimalPortable(v);
#endif
}

std::string shortestDecimalPortable(double v) {
  if (std::isnan(v)) return std::signbit(v) ? "-nan" : "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  std::string sign = std::signbit(v) ? "-" : "";
  const double a = std::fabs(v);
  if (a == 0.0) return sign + "0";
  // The fewest significant digits that read back as a (printf's %e rounds correctly).
  char buf[64];
  for (int p = 0; p < 17; ++p) {
    std::snprintf(buf, sizeof buf, "%.*e", p, a);
    if (std::strtod(buf, nullptr) == a) break;
  }
  const std::string e(buf);
  const std::size_t ePos = e.find('e');
  std::string digits = e.substr(0, 1) + (ePos > 2 ? e.substr(2, ePos - 2) : "");
  const int exp10 = std::atoi(e.c_str() + ePos + 1);
  // Scientific as to_chars writes it: d[.ddd]e±XX, at least two exponent digits.
  char expBuf[16];
  std::snprintf(expBuf, sizeof expBuf, "e%c%02d", exp10 < 0 ? '-' : '+', std::abs(exp10));
  const std::string sci =
      digits.substr(0, 1) + (digits.size() > 1 ? "." + digits.substr(1) : "") + expBuf;
  // Fixed: the same digits with the point moved (zeros added as needed).
  std::string fixed;
  const int n = static_cast<int>(digits.size());
  if (exp10 >= 0) {
    if (n <= exp10 + 1) {
      // An integer: to_chars writes its exact digits (the representation closest to the value
      // among those of that length), not the shortest digits padded with zeros.
      std::snprintf(buf, sizeof buf, "%.0f", a);
      fixed = buf;
    } else {
      fixed = digits.substr(0, exp10 + 1) + "." + digits.substr(exp10 + 1);
    }
  } else {
    fixed = "0." + std::string(-exp10 - 1, '0') + digits;
  }
  return sign + (fixed.size() <= sci.size() ? fixed : sci);
}

}  // namespace illum
