// Verification of the belt-chain dynamics against closed-form references on
// two-pulley drives: conservation of energy, torque balance, energy balance,
// the capstan (Euler–Eytelwein) slip limit, elastic creep, convergence in the
// friction regularization and independence of the node count.
// Runs use reduced node counts, short ramps and few revolutions so that the
// whole file stays within a couple of minutes; each test states why the
// reduction keeps the checked physics.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <utility>

#include "two_pulley.hpp"
#include "vbelt/dynamics/dynamics.hpp"

using namespace vbelt;
using vbelt::testing::loaded_point;
using vbelt::testing::quick_options;
using vbelt::testing::two_pulley_drive;
using vbelt::testing::creep_test_drive;
using vbelt::testing::creep_theory_slip;

namespace {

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
// the integration tolerance. The speed is high (1500 rpm) so that the belt's
// kinetic energy is far above the polygonal chain's cogging energy (the
// bending energy depends on where the nodes sit relative to the tangent
// points); at 300 rpm a frictionless 30-node belt is trapped by it.
TEST(DynamicsPhysics, FreeSpinConservesEnergy) {
  Drive d = two_pulley_drive();
  d.contact.friction_coefficient = 0.0;
  d.belt.axial_damping = 0.0;
  d.belt.bending_damping = 0.0;
  d.contact.damping = 0.0;
  auto o = quick_options(30);
  o.integrator.initial_spin = true;
  o.integrator.max_revolutions = 2;
  o.integrator.min_revolutions = 1;
  const auto r = dynamics::simulate(d, loaded_point(1500, 0.0, 300.0), o);
  const auto& a = r.average;
  ASSERT_GT(a.energy_start, 0.0);
  ASSERT_GT(a.period, 0.9 * r.revolution_period) << r.report.message;
  // BDF dissipates part of the undamped high-frequency vibration the
  // polygonal chain carries: the drift shrinks with rtol (−0.6 % per
  // revolution at rtol = 1e-6 with 30 nodes).
  EXPECT_LT(std::abs(a.energy_end - a.energy_start), 0.01 * a.energy_start)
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

// Capstan (Euler–Eytelwein) limit in a V-groove: T_tight/T_slack ≤ e^(μ'θ),
// μ' = μ/sin(β/2), θ = π on equal pulleys. Below the capacity the drive runs
// with small creep; above it the driven pulley slips grossly and the tension
// ratio reaches e^(μ'θ). The capacity follows from the running span-tension
// sum S = T_t + T_s of the first run: M_cap = S r tanh(μ'θ/2).
TEST(DynamicsPhysics, CapstanLimitOfSlipOnset) {
  const double mu = 0.1, r = 0.05;
  Drive d = two_pulley_drive(r, 0.3, mu);
  d.belt.bending_damping = 1e-6;
  const double mu_eff = mu / std::sin(0.5 * units::deg(38.0));
  const double capstan = std::exp(mu_eff * units::pi);
  auto o = quick_options(40);
  o.integrator.max_revolutions = 4;
  const auto below = dynamics::simulate(d, loaded_point(300, 8.0, 300.0), o);
  const auto& a = below.average;
  const double tight = a.span_tension[1], slack = a.span_tension[0];
  const double capacity = (tight + slack) * r * std::tanh(0.5 * mu_eff * units::pi);
  ASSERT_LT(8.0, 0.6 * capacity) << "capacity " << capacity << " N m";
  EXPECT_LT(std::abs(a.pulleys[1].slip), 0.01);
  EXPECT_LT(tight / slack, capstan);

  o.integrator.max_revolutions = 3;
  const double overload = 1.5 * capacity;
  const auto above = dynamics::simulate(d, loaded_point(300, overload, 300.0), o);
  const auto& b = above.average;
  EXPECT_GT(std::abs(b.pulleys[1].slip), 0.5) << "no gross slip at " << overload << " N m";
  // Fully sliding on the driven pulley the ratio is the capstan ratio; the
  // polygonal chain (40 nodes, 0.46 rad per segment on r = 50 mm) loses part
  // of a segment's arc at entry and exit, hence the 10 % band.
  EXPECT_NEAR(b.span_tension[1] / b.span_tension[0], capstan, 0.10 * capstan)
      << "tight " << b.span_tension[1] << " N, slack " << b.span_tension[0] << " N";
}

namespace {
// Both runs settled, and each pulley's external loss (friction + contact
// damping) of the coarse run within `tol` (relative) of the fine run's.
void expect_external_losses_within(const dynamics::DynamicsResult& coarse, const dynamics::DynamicsResult& fine,
                                   double tol, const char* coarse_label, const char* fine_label) {
  ASSERT_EQ(coarse.report.status, dynamics::SteadyStatus::Settled) << coarse.report.message;
  ASSERT_EQ(fine.report.status, dynamics::SteadyStatus::Settled) << fine.report.message;
  for (std::size_t j = 0; j < fine.average.pulleys.size(); ++j) {
    const double a = coarse.average.pulleys[j].external_loss(), b = fine.average.pulleys[j].external_loss();
    ASSERT_GT(b, 0.1) << "pulley " << j;
    EXPECT_NEAR(a, b, tol * b) << "pulley " << j << ": " << a << " W with " << coarse_label << ", " << b << " W with "
                               << fine_label;
  }
}
}  // namespace

// Friction regularization convergence (bench_friction_convergence
// prints the longer sequence): halving the stiction velocity from 1 mm/s to
// 0.5 mm/s changes each pulley's external loss (friction + contact damping)
// by less than 2 %. Two-pulley drive, 40 nodes, 300 rpm, 10 N m.
TEST(DynamicsPhysics, FrictionLossesConvergeWithRegularization) {
  const Drive d = two_pulley_drive();
  auto o = quick_options(40);
  o.contact.stiction_velocity = 1e-3;
  const auto coarse = dynamics::simulate(d, loaded_point(300, 10.0, 300.0), o);
  o.contact.stiction_velocity = 5e-4;
  const auto fine = dynamics::simulate(d, loaded_point(300, 10.0, 300.0), o);
  expect_external_losses_within(coarse, fine, 0.02, "1 mm/s", "0.5 mm/s");
}

// Contact quadrature convergence: the default 6 Gauss points per contact
// piece against 5 change each pulley's external loss (friction + contact
// damping) by less than 2 % and the internal loss by less than 1 %.
// (With 2 points the external loss is 17 % / 13 % lower: 5.20 / 4.75 W
// against 6.24 / 5.45 W.) Two-pulley drive, 40 nodes, 300 rpm, 10 N m.
TEST(DynamicsPhysics, LossesConvergeWithContactQuadrature) {
  const Drive d = two_pulley_drive();
  auto o = quick_options(40);
  ASSERT_EQ(o.contact.points, 6);
  const auto fine = dynamics::simulate(d, loaded_point(300, 10.0, 300.0), o);
  o.contact.points = 5;
  const auto coarse = dynamics::simulate(d, loaded_point(300, 10.0, 300.0), o);
  expect_external_losses_within(coarse, fine, 0.02, "5 points", "6 points");
  EXPECT_NEAR(coarse.average.internal_loss(), fine.average.internal_loss(), 0.01 * fine.average.internal_loss());
}

// Elastic creep on a two-pulley drive (r = 50 mm, EA = 1e5 N, 600 rpm,
// 10 N m, 300 N installed). In the string limit (EI = 0.001 N m², so
// √(EI/T) ≈ 2 mm is below the node spacing) the driver runs with the belt
// of its adhesion arc at the tight tension, the driven pulley with that of
// the slack tension, each at its seated radius r − δ(T):
//   slip = 1 − ω2/ω1 ≈ (T_t − T_s)/EA + (δ(T_t) − δ(T_s))/r,
//   δ(T) = ((T − ρ_l V²) l/(r k_node))^(1/e),
// the seat depth of a node under its share of the wrap pressure (Hertz law,
// here 10× Table II's k_c so that δ = 14–23 µm; the seat term is 9 % of the
// creep). Model against this, v_s = 1e-4 m/s:
//   N       80       160      240      320      640
//   slip   +11.7 %   +3.4 %   −1.6 %   −3.7 %   −5.0 %
// (against (T_t − T_s)/EA alone: +21.5 / +12.4 / +7.0 / +4.7 / +3.2 %).
// At 80 nodes and below the first seated node of each wrap is still braked
// hard (it arrives faster than the rim), which raises the adhesion-arc
// tension above the incoming span's by about half the node's normal force.
// Until the contact onset had compact support, the algebraic tail of the
// smooth positive part pressed nodes still millimetres off the rim and the
// saturated friction of those phantom contacts pulled the entering span:
// +36 % at 40 and at 320 nodes (EI = 0.001, linear contact).
TEST(DynamicsPhysics, CreepSpeedLossMatchesElasticTheory) {
  const Drive d = creep_test_drive();
  auto o = quick_options(240);
  o.contact.stiction_velocity = 1e-4;
  const auto r = dynamics::simulate(d, loaded_point(600, 10.0, 300.0), o);
  ASSERT_EQ(r.report.status, dynamics::SteadyStatus::Settled) << r.report.message;
  const double expected = creep_theory_slip(d, r, 600);
  EXPECT_NEAR(r.average.pulleys[1].slip, expected, 0.05 * expected);
}

// Node-count independence of the losses, N = 100 against 200, 300 rpm,
// 10 N m, 300 N installed, on a drive the chain resolves at 100 nodes:
// r = 40 mm pulleys, 120 mm apart, a 0.49 m belt, so l0 = 4.9 / 2.5 mm.
// What "resolves" means: the contact force rises and falls over the decay
// length 1/λ of a tensioned beam on the contact foundation,
// EI λ⁴ − T λ² − k' = 0, k' = 1.5 k_c δ^(1/2)/l_ref the linearized Hertz
// foundation; here δ ≈ 0.1 mm and 1/λ ≈ 5 mm, about one l0 at N = 100. The
// wrap entries and exits are where the contact damper, which carries
// nearly all of the external loss, dissipates, so the external loss
// converges once l0 ≲ 1/λ, whatever the belt length. Per pulley (driving /
// driven), W:
//   N = 100: external 6.092 / 6.087, internal 134.73
//   N = 200: external 5.945 / 5.933, internal 133.88
// (2.5 % / 2.6 %, 0.6 %). On the r = 100 mm drive with a 1.23 m belt (l0 =
// 12.3 / 6.1 mm, 2.5 / 1.2 decay lengths) the external losses were 1.91 /
// 1.75 W at 100 against 1.68 / 1.55 W at 200 nodes (14 % / 13 %), on the
// 4LZ-6A (3.53 m, l0 = 35 mm at N = 100) no chain of 100 nodes resolves a
// wrap entry: there the steady solver at 3 mm spacing gives the converged
// losses (SteadyPhysics tests, docs/dynamics.md).
// Internal loss (bending-hysteresis model plus the belt dampers): the
// viscous bending damper acts on the turning angle with c_b/l0, the
// discrete form of c_b κ̇; with the earlier c_b/l_ref (fixed 200-node
// spacing of the 4LZ-6A) its loss fell as 1/N (6 % between 100 and 200
// nodes on the r = 100 mm drive).
namespace {
// The two runs both node-count tests compare (run once, on first use).
const std::pair<dynamics::CycleAverages, dynamics::CycleAverages>& runs_at_100_and_200_nodes() {
  static const auto runs = [] {
    const Drive d = two_pulley_drive(0.04, 0.12);
    return std::make_pair(dynamics::simulate(d, loaded_point(300, 10.0, 300.0), quick_options(100)).average,
                          dynamics::simulate(d, loaded_point(300, 10.0, 300.0), quick_options(200)).average);
  }();
  return runs;
}
}  // namespace

TEST(DynamicsPhysics, InternalLossIndependentOfNodeCount) {
  const auto& [a, b] = runs_at_100_and_200_nodes();
  EXPECT_NEAR(a.internal_loss(), b.internal_loss(), 0.03 * b.internal_loss());
}

TEST(DynamicsPhysics, ExternalLossesIndependentOfNodeCount) {
  const auto& [a, b] = runs_at_100_and_200_nodes();
  for (std::size_t j = 0; j < 2; ++j)
    EXPECT_NEAR(a.pulleys[j].external_loss(), b.pulleys[j].external_loss(), 0.03 * b.pulleys[j].external_loss());
}

// Start from the loaded running state (initial_loaded): the first sample
// already carries the torque balance (tight − slack = M/r within 5 %), and
// the steady state is that of the start from the uniform installed tension
// (span tensions within 1 %, losses within 2 %). Two-pulley drive, 40 nodes,
// 300 rpm, 10 N m.
TEST(DynamicsPhysics, LoadedStartReachesTheSameSteadyState) {
  const Drive d = two_pulley_drive();
  auto o = quick_options(40);
  o.integrator.initial_spin = true;
  const auto cold = dynamics::simulate(d, loaded_point(300, 10.0, 300.0), o);
  o.integrator.initial_loaded = true;
  o.integrator.record_histories = true;
  const auto warm = dynamics::simulate(d, loaded_point(300, 10.0, 300.0), o);
  ASSERT_EQ(cold.report.status, dynamics::SteadyStatus::Settled) << cold.report.message;
  ASSERT_EQ(warm.report.status, dynamics::SteadyStatus::Settled) << warm.report.message;
  const auto& h = warm.history;
  ASSERT_FALSE(h.time.empty());
  EXPECT_NEAR(h.span_tension[1][0] - h.span_tension[0][0], 10.0 / 0.05, 0.05 * 10.0 / 0.05);
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_NEAR(warm.average.span_tension[k], cold.average.span_tension[k], 0.01 * cold.average.span_tension[k]);
  expect_external_losses_within(warm, cold, 0.02, "loaded start", "uniform start");
  EXPECT_NEAR(warm.average.internal_loss(), cold.average.internal_loss(), 0.02 * cold.average.internal_loss());
}

// Thread safety: two simulations running at the same time in two threads
// (one SUNDIALS context each, no shared state) give bit-identical results.
TEST(DynamicsPhysics, ParallelRunsAreIndependent) {
  Drive d = two_pulley_drive();
  d.contact.friction_coefficient = 0.0;
  auto o = quick_options(30);
  o.integrator.initial_spin = true;
  o.integrator.max_revolutions = 2;
  o.integrator.min_revolutions = 1;
  const auto op = loaded_point(1500, 0.0, 300.0);
  dynamics::DynamicsResult r1, r2;
  std::thread t1([&] { r1 = dynamics::simulate(d, op, o); });
  std::thread t2([&] { r2 = dynamics::simulate(d, op, o); });
  t1.join();
  t2.join();
  EXPECT_EQ(r1.report.num_steps, r2.report.num_steps);
  EXPECT_EQ(r1.average.energy_end, r2.average.energy_end);
  EXPECT_EQ(r1.average.span_tension, r2.average.span_tension);
}
