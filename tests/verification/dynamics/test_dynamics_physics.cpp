// Verification of the belt-chain dynamics against closed-form references on
// two-pulley drives: conservation of energy, torque balance, energy balance,
// the capstan (Euler–Eytelwein) slip limit, elastic creep, convergence in the
// friction regularization and independence of the node count.
// Runs use reduced node counts, short ramps and few revolutions so that the
// whole file stays within a couple of minutes; each test states why the
// reduction keeps the checked physics.
#include <gtest/gtest.h>

#include <cmath>

#include "two_pulley.hpp"
#include "vbelt/dynamics/dynamics.hpp"

using namespace vbelt;
using vbelt::testing::loaded_point;
using vbelt::testing::quick_options;
using vbelt::testing::two_pulley_drive;

namespace {

double total_external(const dynamics::CycleAverages& a) { return a.external_loss(); }

// Loaded two-pulley drive, 300 rpm, 10 N m, 300 N installed, belt internal
// dampers weak so that the span-tension difference carries only the load
// (with the Table II dampers it also carries the belt's loss torque).
const dynamics::DynamicsResult& loaded_run() {
  static const dynamics::DynamicsResult r = [] {
    Drive d = two_pulley_drive();
    d.belt.bending_damping = 1e-6;
    auto o = quick_options(40);
    return dynamics::simulate(d, loaded_point(300, 10.0, 300.0), o);
  }();
  return r;
}

}  // namespace

// Undamped, frictionless chain started at speed (prescribed free spin): the
// mechanical energy is conserved; the drift over one revolution is bounded by
// the integration tolerance.
TEST(DynamicsPhysics, FreeSpinConservesEnergy) {
  Drive d = two_pulley_drive();
  d.contact.friction_coefficient = 0.0;
  d.belt.axial_damping = 0.0;
  d.belt.bending_damping = 0.0;
  d.contact.damping = 0.0;
  auto o = quick_options(40);
  o.initial_spin = true;
  o.max_revolutions = 2;
  o.min_revolutions = 1;
  const auto r = dynamics::simulate(d, loaded_point(300, 0.0, 300.0), o);
  const auto& a = r.average;
  ASSERT_GT(a.energy_start, 0.0);
  EXPECT_LT(std::abs(a.energy_end - a.energy_start), 1e-3 * a.energy_start)
      << "E0 = " << a.energy_start << " J, E1 = " << a.energy_end << " J";
  EXPECT_NEAR(a.input_power, 0.0, 1e-6);
}

// Torque balance at steady state: T_tight − T_slack = M / r.
TEST(DynamicsPhysics, SpanTensionsMatchTorqueBalance) {
  const auto& r = loaded_run();
  ASSERT_EQ(r.report.status, dynamics::SteadyStatus::Settled) << r.report.message;
  const auto& a = r.average;
  const double tight = a.span_tension[1], slack = a.span_tension[0];  // driven->driving is tight
  const double expected = 10.0 / 0.05;
  EXPECT_NEAR(tight - slack, expected, 0.01 * expected) << "tight " << tight << " N, slack " << slack << " N";
  // the driven pulley carries the load torque on average
  EXPECT_NEAR(a.pulleys[1].torque, 10.0, 0.01 * 10.0);
}

// Energy balance: P_in = Σ P_out + losses + dE/dt within 0.5 % of P_in.
TEST(DynamicsPhysics, EnergyBalanceCloses) {
  const auto& a = loaded_run().average;
  ASSERT_GT(a.input_power, 100.0);
  EXPECT_LT(std::abs(a.energy_residual), 0.005 * a.input_power)
      << "P_in " << a.input_power << " W, residual " << a.energy_residual << " W";
  EXPECT_GT(a.output_power(), 0.9 * a.input_power);
}
