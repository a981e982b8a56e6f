// The settling test of the time stepping: each quantity's change between
// revolutions is judged against a scale of its own kind (powers against
// the power level of the drive, tensions against the tension level), with
// no absolute floor, so a drive with every loss source off settles; the
// messages say how many revolutions after the ramp, the simulated time and
// which quantity did not settle.
#include <gtest/gtest.h>

#include <string>

#include "two_pulley.hpp"
#include "vbelt/dynamics/dynamics.hpp"

using namespace vbelt;
using namespace vbelt::testing;

namespace {

// the two-pulley drive at 300 rpm, 10 N m, 300 N with the hysteresis model
// (η0 = 0) and the contact damping off: the losses are the friction
// micro-slip and the belt's weak internal dampers
dynamics::DynamicsResult lossless_run(int max_revolutions, double tolerance) {
  Drive d = two_pulley_drive();
  d.contact.damping = 0.0;
  d.belt.bending_damping = 1e-6;
  auto o = quick_options(40);
  o.hysteresis.eta0 = 0.0;
  o.integrator.max_revolutions = max_revolutions;
  o.integrator.steady_tolerance = tolerance;
  return dynamics::simulate(d, loaded_point(300, 10.0, 300.0), o);
}

}  // namespace

// Settles within the default 8 revolutions of quick_options at the default
// tolerance 0.005; the message gives the revolutions after the ramp and
// the simulated time, and the averages carry the load (torque within 1 %).
TEST(Settling, SettlesWithTheLossSourcesOff) {
  const auto r = lossless_run(8, 0.005);
  ASSERT_EQ(r.report.status, dynamics::SteadyStatus::Settled) << r.report.message;
  const std::string& m = r.report.message;
  EXPECT_NE(m.find("belt revolutions after the load ramp"), std::string::npos) << m;
  EXPECT_NE(m.find("s simulated"), std::string::npos) << m;
  EXPECT_LT(r.report.max_relative_change, 0.005) << m;
  EXPECT_NEAR(r.average.pulleys[1].torque, 10.0, 0.1) << m;
}

// With an unreachable tolerance the run stops at max_revolutions (3) and
// says so: the revolutions after the ramp, the simulated time, and the
// quantity with the largest change, its values and its scale.
TEST(Settling, NotSettledNamesTheQuantity) {
  const auto r = lossless_run(3, 1e-12);
  ASSERT_EQ(r.report.status, dynamics::SteadyStatus::NotSettled) << r.report.message;
  const std::string& m = r.report.message;
  EXPECT_NE(m.find("not settled in 3 belt revolutions after the load ramp"), std::string::npos) << m;
  EXPECT_NE(m.find("s simulated"), std::string::npos) << m;
  EXPECT_NE(m.find("> tolerance 1e-12, is in "), std::string::npos) << m;
  EXPECT_NE(m.find("against its scale"), std::string::npos) << m;
  const bool named = m.find("input power") != std::string::npos || m.find("tension of span") != std::string::npos ||
                     m.find("external loss on '") != std::string::npos || m.find("internal loss") != std::string::npos;
  EXPECT_TRUE(named) << m;
}
