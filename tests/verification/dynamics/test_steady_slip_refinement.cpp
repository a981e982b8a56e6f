// Slip of the steady (Eulerian) belt-chain solver under refinement: the
// reported slips (extrapolated from the solve at the node spacing and a
// 1.5× finer one, see refine_slips() in src/dynamics/steady.cpp) at the
// default 3 mm spacing are within 5 % of those of a 1 mm solve (whose own
// extrapolation is within 0.2 % of the 0.75 mm and 0.5 mm values), where
// the unrefined 3 mm slips were off by 22 % (loaded pulley) to 92 % (an
// idler) on the 4LZ-6A.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "two_pulley.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/dynamics/dynamics.hpp"
#include "vbelt/io/yaml_input.hpp"

using namespace vbelt;
using namespace vbelt::testing;

// 4LZ-6A, Table IV case 7 (600 rpm, 30 N m on driven2, 120 N slack span):
// every pulley's slip at the default spacing within 5 % of the 1 mm slip
// (the driving pulley's is 0 by definition). Slips there: tensioner
// 8.0e-4, driven2 8.6e-4, idler 3.9e-4, driven1 3.8e-4.
TEST(SteadySlipRefinement, DefaultSpacingSlipsWithinFivePercentOfConverged) {
  const Drive d = io::load_drive(std::string(VBELT_SOURCE_DIR) + "/data/drive_4lz6a.yaml");
  const dynamics::OperatingPoint op = vbelt::testing::table4_case7_point();
  const dynamics::DynamicsOptions defaults;
  ASSERT_DOUBLE_EQ(defaults.steady.node_spacing, 3e-3);
  // as in data/table4.yaml: contact on the wrap arcs (the span tensioner ->
  // driven2 passes inside driven1's pitch circle in this layout)
  auto coarse_o = steady_options(defaults.steady.node_spacing), fine_o = steady_options(1e-3);
  coarse_o.contact.wraps_only = fine_o.contact.wraps_only = true;
  const auto coarse = dynamics::solve_steady(d, op, coarse_o);
  const auto fine = dynamics::solve_steady(d, op, fine_o);
  ASSERT_EQ(coarse.average.pulleys.size(), fine.average.pulleys.size());
  for (std::size_t j = 0; j < fine.average.pulleys.size(); ++j) {
    const auto& c = coarse.average.pulleys[j];
    const auto& f = fine.average.pulleys[j];
    if (c.name == "driving") {
      EXPECT_EQ(c.slip, 0.0);
      continue;
    }
    EXPECT_GT(f.slip, 1e-4) << f.name;  // a real creep, not round-off
    EXPECT_NEAR(c.slip, f.slip, 0.05 * f.slip) << c.name;
  }
}

// The creep test drive (two equal pulleys, string limit, stiff contact,
// v_s = 1e-4 m/s): the slip converges from above (2.237e-3 at 3 mm,
// 2.064e-3 at 1 mm, 2.0572e-3 at 0.5 mm unrefined); the reported 3 mm slip
// is within 3 % of the 1 mm one.
TEST(SteadySlipRefinement, CreepDriveSlipWithinThreePercentOfConverged) {
  const Drive d = creep_test_drive();
  auto coarse_o = steady_options(3e-3), fine_o = steady_options(1e-3);
  coarse_o.contact.stiction_velocity = fine_o.contact.stiction_velocity = 1e-4;
  const auto op = loaded_point(600, 10.0, 300.0);
  const double coarse = dynamics::solve_steady(d, op, coarse_o).average.pulleys[1].slip;
  const double fine = dynamics::solve_steady(d, op, fine_o).average.pulleys[1].slip;
  EXPECT_GT(fine, 1e-3);
  EXPECT_NEAR(coarse, fine, 0.03 * fine);
}
