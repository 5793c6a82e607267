// Strict number parsing: the whole word, finite, in range.
#include <catch2/catch.hpp>

#include "core/parse_number.h"

using namespace sph;

TEST_CASE("real numbers are parsed strictly", "[numbers]") {
  CHECK(parseReal("1e-3") == 1e-3);
  CHECK(parseReal("1484.") == 1484.0);
  CHECK(parseReal(".5") == 0.5);
  CHECK(parseReal("+2") == 2.0);
  CHECK(parseReal("-2.5E+4") == -2.5e4);
  for (const char* bad : {"1e-3x", "nan", "NaN", "inf", "-inf", "1e400", "", "+", "-", "1..2",
                          "0x10", " 1", "1 ", "e5", "+-1", "infinity"}) {
    INFO(bad);
    CHECK_FALSE(parseReal(bad));
  }
}

TEST_CASE("integers are parsed strictly", "[numbers]") {
  CHECK(parseInteger("12") == 12);
  CHECK(parseInteger("-3") == -3);
  CHECK(parseInteger("+4") == 4);
  for (const char* bad : {"1.0", "1e3", "12a", "", "99999999999999999999", "0x1"}) {
    INFO(bad);
    CHECK_FALSE(parseInteger(bad));
  }
}
