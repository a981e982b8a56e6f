// The loss model's sub-models against their closed forms
// (docs/model/losses.md): creep with and without radial compliance,
// seating scaling with μ_s and k_r, flank micro-slip scaling, the section
// distortion's tension independence and 1/r² law, bending
// cycles (reverse bending without a straight span), the WLF shift factor.
#include <gtest/gtest.h>

#include <cmath>

#include "vbelt/core/error.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/losses/loss_model.hpp"

using namespace vbelt;
using namespace vbelt::losses;

namespace {

constexpr double EA = 8.4e5, EI = 0.08, rho = 0.6, V = 4.19;

// Two V-grooved pulleys r = 66.75 mm (driving) and 84 mm, 34°/38° grooves,
// spans 0.5 m; slack 200 N, tight 200 + dT; the mechanics' friction set
// to the elastic creep loss V ΔT²/(2EA).
LossState two_pulley(double dT) {
  LossState s;
  s.belt_speed = V;
  s.axial_stiffness = EA;
  s.bending_stiffness = EI;
  s.linear_density = rho;
  const double Tc = rho * V * V, Ts = 200.0 + Tc, Tt = Ts + dT;
  WrapState a;
  a.name = "driving";
  a.radius = 0.06675;
  a.wrap_angle = 3.0;
  a.groove_angle = units::deg(34.0);
  a.tension_in = Tt;
  a.tension_out = Ts;
  WrapState b = a;
  b.name = "driven";
  b.radius = 0.084;
  b.wrap_angle = 2.0 * units::pi - 3.0;
  b.groove_angle = units::deg(38.0);
  b.tension_in = Ts;
  b.tension_out = Tt;
  for (auto* w : {&a, &b}) w->friction = V * dT * dT / (2.0 * EA);
  s.wraps = {a, b};
  s.span_length = {0.5, 0.5};
  return s;
}

}  // namespace

// Creep: with k_r → ∞ the creep mechanism is the elastic creep V ΔT²/(2EA)
// (the mechanics' friction); with compliance g = 1/k_r it adds ½ V ΔT² g/r².
TEST(LossModel, CreepLimitsAndRadialComplianceTerm) {
  const double dT = 600.0;
  LossModelOptions o;
  // k_r → ∞: the excess over the elastic creep falls as 1/k_r (2 % of it
  // at the range's end 1e10 N/m² on r = 66.75 mm).
  const double elastic = V * dT * dT / (2 * EA);
  double previous = 0.0;
  for (double kr : {1e8, 1e9, 1e10}) {
    o.radial_stiffness = kr;
    const auto e = evaluate_losses(two_pulley(dT), o, o.reference_temperature);
    const double excess = e.wraps[0].creep - elastic;
    EXPECT_GT(excess, 0.0);
    if (previous > 0.0) {
      EXPECT_NEAR(excess, previous / 10.0, 1e-9 * previous);
    }
    previous = excess;
  }
  EXPECT_LT(previous, 0.02 * elastic);
  auto e = evaluate_losses(two_pulley(dT), o, o.reference_temperature);
  o.radial_stiffness = 2e7;
  e = evaluate_losses(two_pulley(dT), o, o.reference_temperature);
  const double r = 0.06675;
  EXPECT_NEAR(e.wraps[0].creep, 0.5 * V * dT * dT * (1 / EA + 1 / (2e7 * r * r)), 1e-9 * e.wraps[0].creep);
  EXPECT_NEAR(e.wraps[0].creep_radial, 0.5 * V * dT * dT / (2e7 * r * r), 1e-9);
  EXPECT_GT(e.wraps[0].creep_radial, e.wraps[1].creep_radial);  // ∝ 1/r²
}

// Seating loss ∝ μ_s / k_r and ∝ T'_in² + T'_out²; it vanishes on a flat face.
TEST(LossModel, SeatingScalesWithFrictionAndCompliance) {
  LossModelOptions o;
  const auto s = two_pulley(400.0);
  const double P = evaluate_losses(s, o, o.reference_temperature).wraps[0].seating;
  const double Tc = rho * V * V, Ti = s.wraps[0].tension_in - Tc, To = s.wraps[0].tension_out - Tc;
  const double r = s.wraps[0].radius;
  EXPECT_NEAR(P, o.seating_friction * V * (Ti * Ti + To * To) / (o.radial_stiffness * r * r * std::sin(units::deg(34.0))),
              1e-12 * P);
  LossModelOptions o2 = o;
  o2.seating_friction *= 2.0;
  EXPECT_NEAR(evaluate_losses(s, o2, o.reference_temperature).wraps[0].seating, 2.0 * P, 1e-12 * P);
  o2 = o;
  o2.radial_stiffness *= 4.0;
  EXPECT_NEAR(evaluate_losses(s, o2, o.reference_temperature).wraps[0].seating, 0.25 * P, 1e-12 * P);
  auto flat = s;
  flat.wraps[0].groove_angle = 0.0;
  const auto ef = evaluate_losses(flat, o, o.reference_temperature).wraps[0];
  EXPECT_EQ(ef.seating, 0.0);
  EXPECT_EQ(ef.flank, 0.0);
  EXPECT_EQ(ef.distortion, 0.0);
}

// Section distortion: c_d μ_s V EI / (r² sin(β/2)), independent of the
// tensions and the torque, ∝ c_d μ_s, ∝ 1/r² at the same groove, 0 for c_d = 0.
TEST(LossModel, SectionDistortionIsTensionIndependent) {
  LossModelOptions o;
  const auto s = two_pulley(400.0);
  const auto e = evaluate_losses(s, o, o.reference_temperature);
  const double r = s.wraps[0].radius;
  const double P = e.wraps[0].distortion;
  EXPECT_NEAR(P, o.distortion_coefficient * o.seating_friction * V * EI / (r * r * std::sin(units::deg(17.0))),
              1e-12 * P);
  // Other tensions and torque (0 and 900 N difference): the same loss.
  for (double dT : {0.0, 900.0}) {
    auto s2 = two_pulley(dT);
    for (auto& w : s2.wraps) w.tension_in += 300.0, w.tension_out += 300.0;
    EXPECT_NEAR(evaluate_losses(s2, o, o.reference_temperature).wraps[0].distortion, P, 1e-12 * P) << dT;
  }
  // 1/r² at the same groove angle.
  auto s3 = s;
  s3.wraps[0].radius = 2.0 * r;
  EXPECT_NEAR(evaluate_losses(s3, o, o.reference_temperature).wraps[0].distortion, 0.25 * P, 1e-12 * P);
  LossModelOptions o2 = o;
  o2.distortion_coefficient *= 3.0;
  o2.seating_friction *= 0.5;
  EXPECT_NEAR(evaluate_losses(s, o2, o.reference_temperature).wraps[0].distortion, 1.5 * P, 1e-12 * P);
  o2.distortion_coefficient = 0.0;
  EXPECT_EQ(evaluate_losses(s, o2, o.reference_temperature).wraps[0].distortion, 0.0);
  EXPECT_NEAR(e.wraps[0].total(), e.wraps[0].creep + e.wraps[0].seating + e.wraps[0].flank + P, 1e-12 * P);
}

// Flank micro-slip: linear in T'_in + T'_out, ∝ c_f h_c, ∝ k_r^(-1/4) through
// λ = (4 EI/k_r)^(1/4), and torque-independent at constant tension sum.
TEST(LossModel, FlankMicroSlipScaling) {
  LossModelOptions o;
  const auto s = two_pulley(400.0);
  const double P = evaluate_losses(s, o, o.reference_temperature).wraps[0].flank;
  const double Tc = rho * V * V, sum = s.wraps[0].tension_in + s.wraps[0].tension_out - 2 * Tc;
  const double r = s.wraps[0].radius, lambda = std::pow(4 * EI / o.radial_stiffness, 0.25);
  EXPECT_NEAR(P, o.flank_slip_coefficient * V * lambda * o.flank_height * sum / (8 * r * r * std::sin(units::deg(17.0))),
              1e-12 * P);
  LossModelOptions o2 = o;
  o2.radial_stiffness *= 16.0;
  EXPECT_NEAR(evaluate_losses(s, o2, o.reference_temperature).wraps[0].flank, 0.5 * P, 1e-12 * P);
  // Same tension sum, other torque: same loss.
  auto s2 = s;
  s2.wraps[0].tension_in += 50.0;
  s2.wraps[0].tension_out -= 50.0;
  EXPECT_NEAR(evaluate_losses(s2, o, o.reference_temperature).wraps[0].flank, P, 1e-12 * P);
}

// Shift factor: 1 at T_ref, < 1 warmer; warm rubber loses less (n > 0);
// WLF C1 = 0 switches the temperature dependence off.
TEST(LossModel, ShiftFactorAndLossFactor) {
  LossModelOptions o;
  EXPECT_DOUBLE_EQ(shift_factor(o.reference_temperature, o), 1.0);
  EXPECT_DOUBLE_EQ(loss_factor(o.reference_frequency, o.reference_temperature, o), o.loss_factor);
  const double T = o.reference_temperature + 20.0;
  EXPECT_NEAR(std::log10(shift_factor(T, o)), -o.wlf_c1 * 20.0 / (o.wlf_c2 + 20.0), 1e-12);
  EXPECT_LT(loss_factor(10.0, T, o), loss_factor(10.0, o.reference_temperature, o));
  EXPECT_GT(loss_factor(10.0, o.reference_temperature - 20.0, o), o.loss_factor);
  EXPECT_NEAR(loss_factor(20.0, o.reference_temperature, o), o.loss_factor * std::pow(2.0, o.loss_factor_exponent),
              1e-12);
  // tanδ ∝ a_T^(n_T), independent of n; n_T = n is time–temperature superposition.
  const double aT = shift_factor(T, o);
  EXPECT_NEAR(loss_factor(10.0, T, o), o.loss_factor * std::pow(aT, o.temperature_exponent), 1e-12);
  LossModelOptions tts = o;
  tts.loss_factor_exponent = 0.45;
  tts.temperature_exponent = 0.45;
  EXPECT_NEAR(loss_factor(10.0, T, tts), loss_factor(10.0 * aT, tts.reference_temperature, tts), 1e-12);
  tts.temperature_exponent = 0.0;
  EXPECT_DOUBLE_EQ(loss_factor(10.0, T, tts), tts.loss_factor);
  o.wlf_c1 = 0.0;
  EXPECT_DOUBLE_EQ(shift_factor(T, o), 1.0);
  LossModelOptions bad;
  EXPECT_THROW(shift_factor(bad.reference_temperature - bad.wlf_c2 - 1.0, bad), InvalidInput);
}

// Bending hysteresis: one cycle per pass, P = (π/4) tanδ(f) EI V / r² with f
// = V/(2 r θ); at T_ref and f_ref-independent loss factor (n = 0) the sum
// is the closed form.
TEST(LossModel, BendingHysteresisPerPass) {
  LossModelOptions o;
  o.loss_factor_exponent = 0.0;
  const auto s = two_pulley(0.0);
  const auto e = evaluate_losses(s, o, o.reference_temperature);
  ASSERT_EQ(e.cycles.size(), 2u);
  double expected = 0.0;
  for (const auto& w : s.wraps) expected += 0.25 * units::pi * o.loss_factor * EI * V / (w.radius * w.radius);
  EXPECT_NEAR(e.bending_hysteresis, expected, 1e-12 * expected);
  EXPECT_NEAR(e.cycles[0].frequency, V / (2 * s.wraps[0].radius * s.wraps[0].wrap_angle), 1e-12);
  EXPECT_EQ(e.tension_hysteresis, 0.0);  // no tension change
  // Tension half-cycles: (π/8) tanδ V ΔT²/EA per pulley.
  const auto e2 = evaluate_losses(two_pulley(500.0), o, o.reference_temperature);
  EXPECT_NEAR(e2.tension_hysteresis, 2 * 0.125 * units::pi * o.loss_factor * V * 500.0 * 500.0 / EA, 1e-12);
}

// Reverse bending on a serpentine: inner face → back side → inner face.
// With long spans every pass is its own cycle (Σ 1/r²); where a span is
// shorter than two bending lengths sqrt(EI/T') the inner and back passes
// are one reversal (1/r_a + 1/r_b)², which adds (π/2) tanδ EI V/(r_a r_b).
TEST(LossModel, ReverseBendingWithoutAStraightSpan) {
  LossModelOptions o;
  o.loss_factor_exponent = 0.0;
  LossState s = two_pulley(0.0);
  WrapState back = s.wraps[1];
  back.name = "idler";
  back.radius = 0.04;
  back.side = -1;
  back.groove_angle = 0.0;
  back.wrap_angle = 0.5;
  s.wraps.insert(s.wraps.begin() + 1, back);  // driving → idler → driven
  s.span_length = {0.3, 0.3, 0.5};
  const auto sep = evaluate_losses(s, o, o.reference_temperature);
  EXPECT_EQ(sep.cycles.size(), 3u);
  s.span_length[0] = 1e-3;  // driving → idler: no straight span
  const auto rev = evaluate_losses(s, o, o.reference_temperature);
  ASSERT_EQ(rev.cycles.size(), 2u);
  ASSERT_EQ(rev.cycles[0].pulleys.size(), 2u);
  const double ra = s.wraps[0].radius, rb = back.radius;
  EXPECT_NEAR(rev.cycles[0].range, 1 / ra + 1 / rb, 1e-12);
  EXPECT_NEAR(rev.bending_hysteresis - sep.bending_hysteresis, 0.5 * units::pi * o.loss_factor * EI * V / (ra * rb),
              1e-9 * rev.bending_hysteresis);
  // The same two passes on the same side never combine.
  s.wraps[1].side = 1;
  EXPECT_EQ(evaluate_losses(s, o, o.reference_temperature).cycles.size(), 3u);
}

TEST(LossModel, OptionsTableAndValidation) {
  EXPECT_NO_THROW(LossModelOptions{}.validate());
  for (const auto& f : loss_model_option_fields())
    if (f.numeric()) {
      EXPECT_TRUE(f.range.contains(f.number(LossModelOptions{}))) << f.name;
    }
  LossModelOptions o;
  o.radial_stiffness = 0.0;
  try {
    o.validate();
    ADD_FAILURE() << "accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("radial_stiffness"), std::string::npos) << e.what();
  }
}
