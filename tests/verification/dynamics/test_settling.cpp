// The settling test of the time stepping: each quantity's change between
// revolutions is judged against a scale of its own kind (powers against
// the power level of the drive, tensions against the tension level), with
// no absolute floor, so a drive with every loss source off settles; the
// messages say how many revolutions after the ramp, the simulated time and
// which quantity did not settle.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "two_pulley.hpp"
#include "vbelt/dynamics/dynamics.hpp"

using namespace vbelt;
using namespace vbelt::testing;

namespace {

// the two-pulley drive at 300 rpm, `torque` (10 N m), 300 N with every
// loss source off but the friction (which carries the load): hysteresis
// model (η0 = 0), contact damping and both belt dampers zero, so the only
// loss is the friction micro-slip
dynamics::DynamicsResult lossless_run(int max_revolutions, double tolerance, double torque = 10.0) {
  Drive d = two_pulley_drive();
  d.contact.damping = 0.0;
  d.belt.bending_damping = 0.0;
  d.belt.axial_damping = 0.0;
  auto o = quick_options(40);
  o.hysteresis.eta0 = 0.0;
  o.integrator.max_revolutions = max_revolutions;
  o.integrator.steady_tolerance = tolerance;
  return dynamics::simulate(d, loaded_point(300, torque, 300.0), o);
}

// the number as the report messages print it (6 significant digits)
std::string printed(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

// Settles within the default 8 revolutions of quick_options at the default
// tolerance 0.005; the message gives the revolutions after the ramp and
// the simulated time, and the averages carry the load (torque within 1 %).
TEST(Settling, SettlesWithTheLossSourcesOff) {
  const auto r = lossless_run(8, 0.005);
  ASSERT_EQ(r.report.status, dynamics::SteadyStatus::Settled) << r.report.message;
  const std::string& m = r.report.message;
  EXPECT_NE(m.find("settled after " + std::to_string(r.report.revolutions) + " belt revolutions after the load ramp"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("(" + printed(r.report.time_reached) + " s simulated)"), std::string::npos) << m;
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
  EXPECT_EQ(r.report.revolutions, 3) << m;
  EXPECT_NE(m.find("not settled after 3 belt revolutions after the load ramp"), std::string::npos) << m;
  // the simulated time is the report's (the one a SolverError of the pipeline gives)
  EXPECT_NE(m.find("t = " + printed(r.report.time_reached) + " s simulated"), std::string::npos) << m;
  EXPECT_NE(m.find(">= tolerance 1e-12, is in "), std::string::npos) << m;
  EXPECT_NE(m.find("against its scale"), std::string::npos) << m;
  const bool named = m.find("input power") != std::string::npos || m.find("tension of span") != std::string::npos ||
                     m.find("external loss on '") != std::string::npos || m.find("internal loss") != std::string::npos;
  EXPECT_TRUE(named) << m;
}


// Settled means that two consecutive revolutions met the criterion, so the
// reported revolution meets it too. The unloaded drive with every loss
// source off (the only loss the friction of the polygon's micro-slip,
// ~3.4 W at 40 nodes) has revolution averages that wander by ~0.5–1 % of
// that power; a single revolution within the tolerance once ended such a
// run as settled with the reported one 1.1 % off (revolution 8 against 7).
TEST(Settling, SettledOnlyWhenTheReportedRevolutionMeetsTheTolerance) {
  const auto r = lossless_run(8, 0.005, 0.0);
  const std::string& m = r.report.message;
  if (r.report.status == dynamics::SteadyStatus::Settled) {
    EXPECT_LT(r.report.max_relative_change, 0.005) << m;
  } else {
    // stopped at the cap, or one revolution later when the cap's revolution
    // met the criterion and the confirming one did not
    EXPECT_TRUE(r.report.revolutions == 8 || r.report.revolutions == 9) << m;
    EXPECT_NE(m.find("not settled after " + std::to_string(r.report.revolutions) + " belt revolutions"),
              std::string::npos)
        << m;
  }
}
