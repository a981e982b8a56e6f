// Losses-to-loads model: heat partition from effusivities (Tables I/II give
// the paper's 6.6 %), eq. 4 polynomial, eq. 5–7 loads, the lumped steady
// balance (eq. 2) and validation.
#include <gtest/gtest.h>

#include <cmath>

#include "vbelt/core/error.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/losses/loads.hpp"

#include "../../support/table2_belt.hpp"

using namespace vbelt;
using namespace vbelt::losses;

namespace {
PowerLosses case5() {
  PowerLosses p;
  p.pulley_names = {"driving", "tensioner", "driven1", "idler", "driven2"};
  p.external = {62.14, 0.46, 2.24, 7.83, 18.99};
  p.internal = 374.85;
  return p;
}
LoadGeometry b_geometry() {
  LoadGeometry g;
  g.belt_length = 3.532;
  const double bottom = 17e-3 - 2 * 13e-3 * std::tan(20 * vbelt::units::pi / 180);
  g.section_area = 0.5 * (17e-3 + bottom) * 13e-3;
  g.flank_length = 2 * 13e-3 / std::cos(20 * vbelt::units::pi / 180);
  g.convective_perimeter = 17e-3 + bottom + g.flank_length;
  return g;
}
}  // namespace

TEST(HeatPartition, TablesIAndIIGiveSixPointSixPercent) {
  const double a = heat_partition(0.26, 1300, 1900, 36, 7800, 460);
  EXPECT_NEAR(a, 0.0659, 5e-5);
  const Belt b = vbelt::test_support::b_section_belt();
  EXPECT_DOUBLE_EQ(heat_partition(b, PulleyMaterial{}), a);
  EXPECT_NEAR(effusivity(0.26, 1300, 1900), std::sqrt(0.26 * 1300 * 1900), 1e-12);
  EXPECT_THROW(heat_partition(0.0, 1300, 1900, 36, 7800, 460), InvalidInput);
}

TEST(Convection, PolynomialOfEquation4) {
  const ConvectionPolynomial k;
  EXPECT_DOUBLE_EQ(convection_coefficient(0.0, k), 1.7);
  const double V = 3.0;
  EXPECT_NEAR(convection_coefficient(V, k), -6.93e-5 * 81 + 7.14e-3 * 27 + 0.252 * 9 + 4.3 * 3 + 1.7, 1e-12);
  EXPECT_THROW(convection_coefficient(-1.0, k), InvalidInput);
}

TEST(EquivalentLoads, PhysicalProfileAppliesAlphaAndSectionGeometry) {
  const auto g = b_geometry();
  const double alpha = heat_partition(0.26, 1300, 1900, 36, 7800, 460);
  const double V = 1100 * 2 * vbelt::units::pi / 60 * 0.06675;
  const auto l = equivalent_loads(case5(), V, LoadProfile::physical(), g, alpha);
  EXPECT_NEAR(l.external_total, 91.66, 1e-9);
  EXPECT_NEAR(l.flank_flux, alpha * 91.66 / (g.belt_length * g.flank_length), 1e-9);
  EXPECT_NEAR(l.volumetric_source, 374.85 / (g.belt_length * g.section_area), 1e-6);
  EXPECT_NEAR(l.heat_transfer_coeff, convection_coefficient(V), 1e-12);
  // the 2D lumped balance equals eq. 2 with A_br = L_b × perimeter
  const double rise = steady_lumped_rise(l, g);
  EXPECT_NEAR(rise, steady_balance_rise(alpha, 91.66, 374.85, g.belt_length * g.convective_perimeter,
                                        l.heat_transfer_coeff), 1e-9);
  EXPECT_DOUBLE_EQ(steady_lumped_temperature(l, g, 290.0), 290.0 + rise);
  EXPECT_GT(rise, 30.0);
  EXPECT_LT(rise, 50.0);
}

TEST(EquivalentLoads, PaperProfileQuirksAreFields) {
  const auto p = LoadProfile::paper();
  EXPECT_FALSE(p.apply_alpha);
  EXPECT_DOUBLE_EQ(p.section_area, 740e-6);
  EXPECT_DOUBLE_EQ(p.friction_width, 0.060);
  EXPECT_DOUBLE_EQ(p.belt_length, 3.532);
  EXPECT_NEAR(p.speed_factor, 0.5075, 1e-12);
  const auto l = equivalent_loads(case5(), 7.689, p, b_geometry(), 0.0659);
  EXPECT_DOUBLE_EQ(l.alpha_applied, 1.0);
  EXPECT_NEAR(l.convection_speed, 0.5075 * 7.689, 1e-12);
  const auto text = format_side_by_side(l, equivalent_loads(case5(), 7.689, LoadProfile::physical(), b_geometry(), 0.0659));
  EXPECT_NE(text.find("Pf_bar"), std::string::npos);
  EXPECT_NE(text.find("physical"), std::string::npos);
}

TEST(EquivalentLoads, ValidationNamesTheField) {
  LoadProfile p;
  p.speed_factor = 0;
  try {
    equivalent_loads(case5(), 1.0, p, b_geometry(), 0.0659);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("LoadProfile.speed_factor"), std::string::npos);
  }
  LoadGeometry g = b_geometry();
  g.section_area = 0;
  EXPECT_THROW(equivalent_loads(case5(), 1.0, LoadProfile::physical(), g, 0.0659), InvalidInput);
  EXPECT_THROW(equivalent_loads(case5(), 1.0, LoadProfile::physical(), b_geometry(), 1.5), InvalidInput);
}
