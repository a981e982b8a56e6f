// Table VIII of the paper regenerated from its Tables V/VI with the "paper"
// load profile; reference numbers from data/paper_reference.yaml (in the repo,
// with provenance). P̄_f and P̄_h must agree to 0.1 %; h_b is printed with 3
// significant digits, so it must round to the printed value (agree within half
// a unit of the last printed digit). Also: the heat partition of Tables I/II
// equals the printed 6.6 %, and the physical profile differs as docs/model/loads.md says.
#include <gtest/gtest.h>

#include <cmath>

#include "vbelt/losses/paper_reference.hpp"
#include "vbelt/thermal/belt_thermal.hpp"

using namespace vbelt;
using namespace vbelt::losses;

namespace {
const PaperReference& ref() {
  static const PaperReference r = load_paper_reference(std::string(VBELT_SOURCE_DIR) + "/data/paper_reference.yaml");
  return r;
}
double half_unit_of_last_digit(double printed) { return printed < 10.0 ? 0.005 : 0.05; }
}  // namespace

TEST(TableVIII, PaperProfileRegeneratesAllTenCases) {
  const auto& r = ref();
  ASSERT_EQ(r.cases.size(), 10u);
  ASSERT_EQ(r.table_viii.size(), 10u);
  const auto geom = thermal::load_geometry(r.belt.section, r.belt_length);
  const double alpha = heat_partition(r.belt, r.pulley_material);
  for (const auto& pc : r.cases) {
    const auto& row = r.find_table_viii(pc.id);
    const auto l = equivalent_loads(pc.losses, r.pitch_line_speed(pc.id), LoadProfile::paper(), geom, alpha);
    EXPECT_NEAR(l.flank_flux, row.flank_flux, 1e-3 * row.flank_flux) << "case " << pc.id;
    EXPECT_NEAR(l.volumetric_source, row.volumetric_source, 1e-3 * row.volumetric_source) << "case " << pc.id;
    EXPECT_NEAR(l.heat_transfer_coeff, row.heat_transfer_coeff, half_unit_of_last_digit(row.heat_transfer_coeff))
        << "case " << pc.id << " at V = " << l.convection_speed << " m/s";
  }
}

TEST(TableVIII, HeatPartitionMatchesPrintedValue) {
  const auto& r = ref();
  EXPECT_NEAR(heat_partition(r.belt, r.pulley_material), r.printed_alpha, 5e-4);
}

TEST(TableVIII, PhysicalProfileDiffersAsDocumented) {
  const auto& r = ref();
  const auto geom = thermal::load_geometry(r.belt.section, r.belt_length);
  const double alpha = heat_partition(r.belt, r.pulley_material);
  const auto& pc = r.find_case(1);
  const double V = r.pitch_line_speed(1);
  EXPECT_NEAR(V, 2.097, 1e-3);  // 300 rpm on the 133.5 mm driving pulley
  const auto paper = equivalent_loads(pc.losses, V, LoadProfile::paper(), geom, alpha);
  const auto phys = equivalent_loads(pc.losses, V, LoadProfile::physical(), geom, alpha);
  EXPECT_NEAR(phys.volumetric_source / paper.volumetric_source, 740e-6 / geom.section_area, 1e-9);
  EXPECT_NEAR(phys.flank_flux / paper.flank_flux, alpha * 0.060 / geom.flank_length, 1e-9);
  EXPECT_GT(phys.heat_transfer_coeff, 1.5 * paper.heat_transfer_coeff);
}

// The extreme case's steady temperature (Fig. 17, 65.4 degC) is read with the
// reference data, in K, for the comparison report.
TEST(TableVIII, ExtremeCaseSteadyTemperatureRead) {
  ASSERT_TRUE(ref().extreme_steady_temperature.has_value());
  EXPECT_NEAR(*ref().extreme_steady_temperature, 65.4 + 273.15, 1e-9);
}
