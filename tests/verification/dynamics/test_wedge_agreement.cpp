// Steady solver and time stepping on a V-grooved two-pulley drive: the
// drive of the independent multibody comparison
// (tests/verification/external/drive_exudyn_two_pulley.yaml, 133.5 / 168 mm
// pulleys 700 mm apart) with 40° V-grooves, μ = 0.3 (μ' = μ/sin 20° =
// 0.877), 300 N installed, 600 rpm, 30 N m on the driven pulley.
//
// Both models discretize the same chain, with different errors: the
// steady solver's Eulerian central differences and the time stepping's
// Lagrangian contact pieces. At the time stepping's default 200 nodes
// (9.4 mm) their span tensions differ by ~4 % (slack span 240.8 N steady,
// 250.6 N transient), at 400 nodes (4.7 mm) by 0.6 %; both converge to the
// same limit (steady: 259.0 / 262.6 / 262.1 N at 400 / 625 / 1248 nodes;
// transient 250.6 / 258.0 / 260.5 N at 200 / 300 / 400 nodes; table in
// docs/dynamics.md). This test holds the agreement at equal resolution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "vbelt/core/units.hpp"
#include "vbelt/dynamics/dynamics.hpp"
#include "vbelt/io/yaml_input.hpp"

using namespace vbelt;

TEST(SteadyTransientAgreement, WedgeDriveSpanTensionsWithinOnePercentAtEqualResolution) {
  Drive d = io::load_drive(std::string(VBELT_SOURCE_DIR) + "/tests/verification/external/drive_exudyn_two_pulley.yaml");
  for (auto& p : d.pulleys) {
    p.groove = GrooveType::V;
    p.groove_angle = units::deg(40);
  }
  dynamics::OperatingPoint op;
  op.driving_speed = units::rpm(600);
  op.load_torque["driven"] = 30.0;
  op.tension = 300.0;
  op.tension_meaning = cases::TensionMeaning::Installed;

  dynamics::DynamicsOptions o;
  o.num_nodes = 400;
  o.steady.node_spacing = 0.0;  // 400 nodes in both models
  o.integrator.initial_spin = true;
  o.integrator.initial_loaded = true;
  o.integrator.min_revolutions = 3;
  o.integrator.max_revolutions = 6;
  o.integrator.record_histories = false;
  o.hysteresis.eta0 = 0.0;

  o.method = dynamics::DynamicsMethod::Steady;
  const auto steady = dynamics::run(d, op, o);
  o.method = dynamics::DynamicsMethod::Transient;
  const auto transient = dynamics::run(d, op, o);
  ASSERT_EQ(steady.average.span_tension.size(), 2u);
  ASSERT_EQ(transient.average.span_tension.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const double s = steady.average.span_tension[k], t = transient.average.span_tension[k];
    std::printf("span %zu: steady %.2f N, transient %.2f N (%+.2f %%)\n", k, s, t, 100.0 * (s / t - 1.0));
    EXPECT_NEAR(s / t, 1.0, 0.01) << "span " << k;
  }
  // The load the spans carry: (T_tight − T_slack) r = M plus what the
  // driven wrap dissipates (contact damping, bending dampers: ~1.2 % here),
  // within 2 % in both.
  for (const auto* r : {&steady, &transient}) {
    const auto& T = r->average.span_tension;
    const double carried = std::abs(T[0] - T[1]) * d.pulleys[1].radius;
    EXPECT_NEAR(carried / 30.0, 1.0, 0.02);
  }
}
