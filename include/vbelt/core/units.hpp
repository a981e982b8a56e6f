// vbeltcore — physical units at the input edge.
//
// Every input value carries its unit (docs/model/README.md#conventions-and-units). This module parses
// "number unit" strings such as "133.5 mm", "0.09 kg m^2", "1 N m/deg",
// "0.26 W/(m K)", "16.2 degC" and converts them to SI. Inside the library
// everything is SI: m, kg, s, K, N, W, J, Pa; angles in rad.
//
// Grammar of a unit expression: factors separated by spaces or '*', each a
// symbol with an optional exponent ("m^2", "s^-1", "mm^1.5"); '/' puts the
// following factor (or a parenthesised group) in the denominator. Angles are
// tracked as their own dimension so that "30 mm" is rejected where an angle
// is expected. Temperatures: "K" is absolute; "degC"/"°C" (and "degF") are
// accepted only alone, for absolute temperatures. A temperature difference
// (a halving interval, a rise) is read with difference_to_si(), which takes
// K only: "10 degC" names the point 283.15 K, not an interval of 10 K.
#pragma once

#include <array>
#include <string>

namespace vbelt::units {

/// Exponents of the base dimensions: length, mass, time, temperature, angle,
/// amount of substance.
struct Dimension {
  std::array<double, 6> exponent{0, 0, 0, 0, 0, 0};  ///< may be fractional (N/m^1.5)
  bool operator==(const Dimension& o) const;
  bool operator!=(const Dimension& o) const { return !(*this == o); }
  /// Canonical SI spelling, e.g. "kg m^2", "N"-like quantities as base units.
  std::string str() const;
};

/// A parsed unit: value_si = value * scale + offset.
struct Unit {
  double scale = 1.0;   ///< multiply by this to get SI
  double offset = 0.0;  ///< added after scaling (only for degC/degF)
  Dimension dim;
};

/// Parse a unit expression ("mm", "N m/deg", "W/(m^2 K)"). Throws
/// std::invalid_argument with a message naming the bad symbol.
Unit parse_unit(const std::string& expr);

/// Parse "<number> <unit>" and convert to SI, checking that its dimension
/// equals that of `expected_si_unit` (e.g. "m", "kg m^2", "N m/rad").
/// A bare number is accepted only when the expected unit is dimensionless
/// ("1"). Throws std::invalid_argument with a user-facing message; a
/// missing unit's message lists the units of the expected dimension
/// (it never guesses the value's scale).
double to_si(const std::string& text, const std::string& expected_si_unit);

/// As to_si() for a difference of two values (ΔT [K]): converted by the
/// unit's scale alone, and units with an offset (degC, degF: points of
/// their scales) are rejected with a message giving the value in K.
double difference_to_si(const std::string& text, const std::string& expected_si_unit);

/// Convert an SI value to the unit `unit` (e.g. from K to "degC").
double from_si(double value_si, const std::string& unit);

/// Conveniences for code and tests.
constexpr double pi = 3.14159265358979323846;
inline double deg(double v) { return v * pi / 180.0; }
inline double rpm(double v) { return v * 2.0 * pi / 60.0; }
inline double mm(double v) { return v * 1e-3; }
inline double celsius(double v) { return v + 273.15; }
inline double to_celsius(double kelvin) { return kelvin - 273.15; }

}  // namespace vbelt::units
