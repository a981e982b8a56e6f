#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "vbelt/core/units.hpp"

using vbelt::units::to_si;

TEST(Units, LengthsAndCompoundUnits) {
  EXPECT_DOUBLE_EQ(to_si("133.5 mm", "m"), 0.1335);
  EXPECT_NEAR(to_si("0.09 kg m^2", "kg m^2"), 0.09, 1e-15);
  EXPECT_NEAR(to_si("1 N m/deg", "N m/rad"), 180.0 / vbelt::units::pi, 1e-12);
  EXPECT_NEAR(to_si("0.26 W/(m K)", "W/(m K)"), 0.26, 1e-15);
  EXPECT_NEAR(to_si("1.3e-9 t/mm^3", "kg/m^3"), 1300.0, 1e-9);
  // contact stiffness of paper eq. 1 with e = 1.5: N/mm^1.5 -> N/m^1.5
  EXPECT_NEAR(to_si("4000 N/mm^1.5", "N/m^1.5"), 4000.0 * std::pow(1e3, 1.5), 1e-3);
}

TEST(Units, SpeedsAnglesTemperatures) {
  EXPECT_NEAR(to_si("600 rpm", "rad/s"), 600 * 2 * vbelt::units::pi / 60, 1e-12);
  EXPECT_NEAR(to_si("30 deg", "rad"), vbelt::units::pi / 6, 1e-15);
  EXPECT_NEAR(to_si("16.2 degC", "K"), 289.35, 1e-12);
  EXPECT_NEAR(to_si("300 K", "K"), 300.0, 1e-12);
  EXPECT_NEAR(to_si("0.5", "1"), 0.5, 0);
  EXPECT_NEAR(to_si("18.4 %", "1"), 0.184, 1e-15);
}

TEST(Units, ErrorsNameTheProblem) {
  try {
    to_si("133.5", "m");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("missing unit"), std::string::npos);
  }
  try {
    to_si("133.5 furlong", "m");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown unit 'furlong'"), std::string::npos);
  }
  try {
    to_si("30 mm", "rad");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dimension"), std::string::npos);
  }
  EXPECT_THROW(to_si("nan mm", "m"), std::invalid_argument);
  EXPECT_THROW(to_si("abc", "m"), std::invalid_argument);
}

// Activation energies (settings.life.activation_energy) are per mole.
TEST(Units, AmountOfSubstance) {
  EXPECT_NEAR(to_si("80 kJ/mol", "J/mol"), 80e3, 1e-9);
  EXPECT_THROW(to_si("80 kJ", "J/mol"), std::invalid_argument);
}

// A temperature difference is a scale interval: K only. degC/degF name points
// of their scales, so "10 degC" (283.15 K) given for a difference is an error
// that gives the value in K, not a silent 283.15 K halving interval.
TEST(Units, TemperatureDifferencesTakeKelvinOnly) {
  using vbelt::units::difference_to_si;
  EXPECT_DOUBLE_EQ(difference_to_si("10 K", "K"), 10.0);
  EXPECT_DOUBLE_EQ(difference_to_si("0.26 W/(m K)", "W/(m K)"), 0.26);
  EXPECT_NEAR(to_si("40 degC", "K"), 313.15, 1e-12);  // absolute temperatures keep degC
  EXPECT_NEAR(to_si("104 degF", "K"), 313.15, 1e-12);
  try {
    difference_to_si("10 degC", "K");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("a temperature difference must be given in K"), std::string::npos) << m;
    EXPECT_NE(m.find("10 degC is an absolute temperature; write 10 K"), std::string::npos) << m;
  }
  try {
    difference_to_si("18 degF", "K");  // an 18 degF interval is 10 K
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("write 10 K"), std::string::npos) << e.what();
  }
  EXPECT_THROW(difference_to_si("10 mm", "K"), std::invalid_argument);
}

// The missing-unit message lists the units of the expected dimension and
// never a number with a guessed unit ("133.5 m" for a 133.5 mm diameter).
TEST(Units, MissingUnitListsUnitsWithoutGuessingTheScale) {
  auto message = [](const std::string& text, const std::string& unit, bool difference = false) {
    try {
      difference ? vbelt::units::difference_to_si(text, unit) : to_si(text, unit);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "no error for " << text;
    return std::string();
  };
  std::string m = message("133.5", "m");
  EXPECT_NE(m.find("missing unit in '133.5'"), std::string::npos) << m;
  EXPECT_NE(m.find("length unit (one of m, mm, cm, um, km)"), std::string::npos) << m;
  EXPECT_EQ(m.find("133.5 m"), std::string::npos) << m;
  m = message("16.2", "K");
  EXPECT_NE(m.find("one of K, degC, degF"), std::string::npos) << m;
  m = message("10", "K", true);
  EXPECT_NE(m.find("temperature difference unit (K)"), std::string::npos) << m;
  EXPECT_EQ(m.find("degC"), std::string::npos) << m;
  m = message("600", "rad/s");
  EXPECT_NE(m.find("one of rad/s, rpm"), std::string::npos) << m;
  m = message("0.09", "kg m^2");
  EXPECT_NE(m.find("a unit of kg m^2 or an equivalent"), std::string::npos) << m;
  EXPECT_EQ(m.find("0.09 kg"), std::string::npos) << m;
}
