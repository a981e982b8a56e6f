// Quasi-static belt theory against torque balance, the energy balance of
// creep, the capstan limit and the paper's Table V internal losses.
#include <gtest/gtest.h>

#include <cmath>

#include "vbelt/cases/static_state.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/io/yaml_input.hpp"
#include "vbelt/losses/quasi_static.hpp"

#include "../../support/table2_belt.hpp"

using namespace vbelt;

namespace {
Drive two_pulley() {
  Drive d;
  Pulley a, b;
  a.name = "drive";
  a.role = PulleyRole::Driving;
  a.radius = 0.06;
  a.centre = {0, 0};
  b.name = "load";
  b.role = PulleyRole::Driven;
  b.radius = 0.1;
  b.centre = {0.6, 0};
  for (Pulley* p : {&a, &b}) {
    p->inertia = 0.1;
    p->groove = GrooveType::V;
    p->groove_angle = units::deg(38);
  }
  d.pulleys = {a, b};
  d.belt.pitch_length = 1.7;
  test_support::set_table2_mechanics(d.belt);
  d.contact.friction_coefficient = 0.3;
  return d;
}
}  // namespace

TEST(QuasiStatic, TorqueBalanceAndCreepEnergy) {
  const Drive d = two_pulley();
  const auto lay = layout::compute_layout(d);
  const double omega = units::rpm(1000), M = 20.0, Ts = 200.0;
  losses::QuasiStaticOptions o;
  o.centrifugal = false;
  const auto r = losses::quasi_static(d, lay, omega, Ts, {0.0, M}, o);
  EXPECT_NEAR(r.span_tension[0], Ts, 1e-12);             // drive -> load: slack
  EXPECT_NEAR(r.span_tension[1] - r.span_tension[0], M / 0.1, 1e-9);  // T1 − T2 = M/r
  EXPECT_NEAR(r.driving_torque, M * 0.06 / 0.1, 1e-9);
  // Creep: pulleys run with their entry span, V_k = V0 (1 + T_k/EA).
  const double EA = d.belt.axial_stiffness, V = r.belt_speed;
  const double V0 = V / (1 + r.span_tension[1] / EA);  // driving pulley rim = tight entry span
  const double omega_load = V0 * (1 + r.span_tension[0] / EA) / 0.1;
  const double loss = r.driving_torque * omega - M * omega_load;
  EXPECT_NEAR(loss, r.creep_loss[0] + r.creep_loss[1], 1e-3 * loss);
  EXPECT_NEAR(r.creep[1], (M / 0.1) / EA, 1e-15);
  EXPECT_FALSE(r.gross_slip);
}

TEST(QuasiStatic, CapstanLimit) {
  const Drive d = two_pulley();
  const auto lay = layout::compute_layout(d);
  losses::QuasiStaticOptions o;
  o.centrifugal = false;
  const double mu = 0.3 / std::sin(units::deg(19));
  const double theta = lay.path.wraps[0].angle;  // the smaller wrap is on the small pulley
  const double Ts = 100.0;
  const double M_limit = Ts * (std::exp(mu * theta) - 1.0) * 0.1;
  EXPECT_FALSE(losses::quasi_static(d, lay, 100.0, Ts, {0.0, 0.99 * M_limit}, o).gross_slip);
  const auto slip = losses::quasi_static(d, lay, 100.0, Ts, {0.0, 1.01 * M_limit}, o);
  EXPECT_TRUE(slip.gross_slip);
  EXPECT_NE(slip.message.find("'drive'"), std::string::npos) << slip.message;
  EXPECT_NEAR(losses::quasi_static(d, lay, 100.0, Ts, {0.0, M_limit}, o).utilisation[0], 1.0, 1e-9);
}

TEST(QuasiStatic, InternalLossesOfThePaperTableV) {
  const auto table = io::load_case_table(std::string(VBELT_SOURCE_DIR) + "/data/table4.yaml");
  // Table V: internal friction 54.93 W at 300 rpm and 374.85 W at 1100 rpm.
  for (const auto& [index, paper] : std::vector<std::pair<int, double>>{{0, 54.93}, {4, 374.85}}) {
    const auto& c = table.cases[static_cast<std::size_t>(index)];
    const auto st = cases::static_state(c);
    std::vector<double> torque(c.drive.pulleys.size(), 0.0);
    const auto r = losses::quasi_static(c.drive, st.rest_layout, c.driving_speed, c.tension, torque);
    EXPECT_NEAR(r.losses.internal, paper, 0.05 * paper) << "case " << c.id;
  }
  // The extreme case (150 N m on driven2) is within the capstan capacity only
  // because the tensioner holds the slack span.
  const auto& x = table.cases.back();
  const auto st = cases::static_state(x);
  std::vector<double> torque(x.drive.pulleys.size(), 0.0);
  torque[x.drive.pulley_index("driven2")] = 150.0;
  const auto r = losses::quasi_static(x.drive, st.rest_layout, x.driving_speed, x.tension, torque);
  EXPECT_FALSE(r.gross_slip) << r.message;
  EXPECT_NEAR(r.span_tension[x.drive.pulley_index("driven2")] - r.span_tension[x.drive.pulley_index("tensioner")],
              150.0 / 0.084, 1e-6);
}
