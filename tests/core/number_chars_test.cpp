// Tests of include/gantry/core/number_chars.hpp: the strtod path of the web build reads what
// std::from_chars reads, to the same value and end, and fails where it fails.
#include "gantry/core/number_chars.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace gantry {
namespace {

TEST(StrtodFromChars, ReadsWhatFromCharsReads) {
  for (const std::string text : {"1200 mm",
                                 "-3.25e-2m",
                                 "0.3",
                                 ".5",
                                 "5.",
                                 "1e3",
                                 "1e",
                                 "1e+",
                                 "2E-3kg",
                                 "-0",
                                 "007",
                                 "1.5.2",
                                 "inf",
                                 "-inf",
                                 "infinity",
                                 "nan",
                                 "NaN",
                                 "0x10",
                                 "-0x1p3",
                                 "+1",
                                 " 1",
                                 "",
                                 "-",
                                 "e5",
                                 "abc",
                                 "1e400",
                                 "1e-400",
                                 "12kg/m^3",
                                 "3-4",
                                 "1e-3m/s^2",
                                 "123456789012345678901234567890"}) {
    double a = -7, b = -7;
    const auto ra = std::from_chars(text.data(), text.data() + text.size(), a);
    const auto rb = strtod_from_chars(text.data(), text.data() + text.size(), b);
    // a value out of range: both say so (the value then differs between libraries)
    EXPECT_EQ(ra.ec, rb.ec) << '"' << text << '"';
    if (ra.ec == std::errc{}) {
      EXPECT_EQ(ra.ptr - text.data(), rb.ptr - text.data()) << '"' << text << '"';
      if (std::isnan(a))
        EXPECT_TRUE(std::isnan(b)) << '"' << text << '"';
      else
        EXPECT_EQ(a, b) << '"' << text << '"';
    }
  }
}

}  // namespace
}  // namespace gantry
