// The portable shortest decimal (used where std::to_chars has no floating point, as in the
// WebAssembly build) writes what std::to_chars writes.

#include "core/decimal.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace illum {
namespace {

std::string toChars(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

TEST(Decimal, HandPickedValues) {
  EXPECT_EQ(shortestDecimalPortable(1.5), "1.5");
  EXPECT_EQ(shortestDecimalPortable(-2.0), "-2");
  EXPECT_EQ(shortestDecimalPortable(1200.0), "1200");
  EXPECT_EQ(shortestDecimalPortable(1e5), "1e+05");
  EXPECT_EQ(shortestDecimalPortable(123456.0), "123456");
  EXPECT_EQ(shortestDecimalPortable(1e300), "1e+300");
  EXPECT_EQ(shortestDecimalPortable(1e-5), "1e-05");
  EXPECT_EQ(shortestDecimalPortable(0.001), "0.001");
  EXPECT_EQ(shortestDecimalPortable(0.1), "0.1");
  EXPECT_EQ(shortestDecimalPortable(-0.0), "-0");
  EXPECT_EQ(shortestDecimalPortable(std::numeric_limits<double>::infinity()), "inf");
  for (double v : {1.5,
                   -2.0,
                   1200.0,
                   1e5,
                   123456.0,
                   1e300,
                   1e-5,
                   0.001,
                   0.1,
                   -0.0,
                   5e-324,
                   std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::min(),
                   1e22,
                   1e21,
                   123456789012345680.0,
                   0.3,
                   2.0 / 3.0,
                   1e-7,
                   12345e-9})
    EXPECT_EQ(shortestDecimalPortable(v), toChars(v)) << v;
}

TEST(Decimal, RandomDoublesMatchToChars) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 20000; ++i) {
    // Numbers as scene files hold them (short decimals) and arbitrary bit patterns.
    const double shortOne =
        std::round(mantissa(rng) * 1000.0) / 1000.0 * std::pow(10.0, exponent(rng));
    std::uint64_t bits = rng();
    double any;
    std::memcpy(&any, &bits, sizeof any);
    for (double v : {shortOne, any}) {
      if (std::isnan(v)) continue;
      ASSERT_EQ(shortestDecimalPortable(v), toChars(v)) << "bits " << bits;
    }
  }
}

}  // namespace
}  // namespace illum
