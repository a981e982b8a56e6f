// libFuzzer harness: the unit parser (units::parse_unit, to_si,
// difference_to_si). The first byte picks the expected SI unit, the rest is
// the "<number> <unit>" text. The parser's contract is std::invalid_argument
// for bad text (the YAML reader turns it into InvalidInput with the place);
// any other exception, a non-finite result or a sanitizer report is a
// finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "vbelt/core/units.hpp"

namespace {
const char* const kExpected[] = {"1",       "m",     "kg",       "s",         "K",     "rad",      "rad/s",
                                 "N",       "N m",   "W",        "W/(m K)",   "kg/m^3", "J/(kg K)", "kg m^2",
                                 "N m/rad", "N s/m", "N/m^1.5",  "W/(m^2 K)", "N m^2", "N m^2 s",  "kg/m"};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string expected = kExpected[data[0] % (sizeof kExpected / sizeof kExpected[0])];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const double v = vbelt::units::to_si(text, expected);
    if (!std::isfinite(v)) std::abort();  // to_si promises a finite SI value
  } catch (const std::invalid_argument&) {
  }
  try {
    const double v = vbelt::units::difference_to_si(text, expected);
    if (!std::isfinite(v)) std::abort();
  } catch (const std::invalid_argument&) {
  }
  try {
    (void)vbelt::units::parse_unit(text);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
