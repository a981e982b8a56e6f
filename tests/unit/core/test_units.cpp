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
