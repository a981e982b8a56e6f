// The physical check of a solved steady state (dynamics::detail::steady_check)
// on constructed states: a running two-pulley state passes; a pulley turning
// backwards, a slipping pulley, a compressed wrap and an unbalanced power
// are refused, each by a message naming what failed, its value and limit.
#include <gtest/gtest.h>

#include <string>

#include "../../../src/dynamics/detail/steady_check.hpp"

using vbelt::dynamics::detail::steady_check;
using vbelt::dynamics::detail::SteadyCheckLimits;
using vbelt::dynamics::detail::SteadyCheckState;

namespace {

// A physical state: 600 rpm on r_d = 66.75 mm, driven r = 84 mm at 0.13 %
// creep, 883 W in, 848 W out, 35 W of losses, 0.25 W residual.
SteadyCheckState running_state() {
  SteadyCheckState s;
  s.pulleys.resize(2);
  s.pulleys[0].name = "driving";
  s.pulleys[0].omega = s.pulleys[0].kinematic_omega = 62.83;
  s.pulleys[0].min_contact_tension = 163.0;
  s.pulleys[1].name = "driven";
  s.pulleys[1].kinematic_omega = 49.93;
  s.pulleys[1].omega = 49.86;
  s.pulleys[1].slip = 1.0 - 49.86 / 49.93;
  s.pulleys[1].min_contact_tension = 166.0;
  s.input_power = 883.0;
  s.energy_residual = -0.25;
  s.output_and_losses = 883.25;
  return s;
}

bool has(const std::string& m, const std::string& part) { return m.find(part) != std::string::npos; }

}  // namespace

TEST(SteadyCheck, RunningStatePasses) { EXPECT_EQ(steady_check(running_state()), ""); }

// The root found on the fixed-centre drive at 15 N m from the loaded
// start: the driven pulley turning backwards at 1908 rpm (slip 1 − 4 = −3).
TEST(SteadyCheck, BackwardsPulleyIsRefused) {
  auto s = running_state();
  s.pulleys[1].omega = -1908.0 * 3.14159265 / 30.0;
  s.pulleys[1].slip = 1.0 - 1908.0 / 476.8;
  const std::string m = steady_check(s);
  EXPECT_TRUE(has(m, "'driven'")) << m;
  EXPECT_TRUE(has(m, "against the drive's sense")) << m;
  EXPECT_TRUE(has(m, "-1908")) << m;
}

// Forward but at 80 % of the kinematic speed: slip 0.2 against the 0.05
// gross-slip limit (and a limit passed in is the one used).
TEST(SteadyCheck, GrossSlipIsRefused) {
  auto s = running_state();
  s.pulleys[1].omega = 0.8 * s.pulleys[1].kinematic_omega;
  s.pulleys[1].slip = 0.2;
  const std::string m = steady_check(s);
  EXPECT_TRUE(has(m, "'driven'")) << m;
  EXPECT_TRUE(has(m, "slip 0.2")) << m;
  EXPECT_TRUE(has(m, "gross-slip limit ±0.05")) << m;
  SteadyCheckLimits loose;
  loose.max_slip = 0.25;
  EXPECT_EQ(steady_check(s, loose), "");
}

TEST(SteadyCheck, CompressedWrapIsRefused) {
  auto s = running_state();
  s.pulleys[0].min_contact_tension = -12.0;
  const std::string m = steady_check(s);
  EXPECT_TRUE(has(m, "'driving'")) << m;
  EXPECT_TRUE(has(m, "compression")) << m;
  EXPECT_TRUE(has(m, "-12 N")) << m;
}

// 10 % of the input missing from the balance, against the 5 % allowed.
TEST(SteadyCheck, UnbalancedPowerIsRefused) {
  auto s = running_state();
  s.energy_residual = 88.3;
  s.output_and_losses = s.input_power - s.energy_residual;
  const std::string m = steady_check(s);
  EXPECT_TRUE(has(m, "power balance")) << m;
  EXPECT_TRUE(has(m, "88.3 W")) << m;
  EXPECT_TRUE(has(m, "5 %")) << m;
}
