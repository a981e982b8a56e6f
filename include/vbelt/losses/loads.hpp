// vbeltcore — from power losses to the 2D thermal loads of the cross-section
// model (docs/model/loads.md; paper section III, corrected).
//
// Equations (SI):
//   effusivity             e = sqrt(λ ρ c)                     [W s^½/(m^2 K)]
//   heat partition (eq. 3) α = e_b / (e_b + e_p)  (the paper prints sums
//                          where products are meant); Tables I/II give 0.0659
//   convection (eq. 4)     h_b = k1 V^4 + k2 V^3 + k3 V^2 + k4 V + k5,  V [m/s]
//   friction total (eq. 5) P_fn = Σ_pulleys P_f,j                [W]
//   flank load (eq. 6)     P̄_f = α P_fn / (L_b L_f)             [W/m^2]
//   body load (eq. 7)      P̄_h = P_h / (L_b A_b)                 [W/m^3]
//   steady balance (eq. 2) α P_fn + P_h = A_br h̄_b (T_b − T_a), A_br = L_b × perimeter
// Assumptions: the losses are smeared uniformly over the belt length (the
// section sees their cycle average); P̄_f acts on the flanks of the section
// (so L_f is the section's total flank length) and P̄_h in its whole area;
// convection acts on the whole perimeter with one h_b.
//
// Profiles: `physical` (default) applies α, evaluates h_b at the given belt
// (driving pitch-line) speed and uses the section's own flank length and
// area. `paper` reproduces the paper's Table VIII from Tables V/VI: P̄_f
// without α, h_b at 0.5075 × the driving pitch-line speed (any factor in
// [0.5070, 0.5079] reproduces every printed h_b to its printed digits),
// L_b = 3532 mm, L_f = 60 mm, A_b = 740 mm^2 (the 17 × 13 mm section has
// ≈ 160 mm^2).
#pragma once

#include <string>

#include "vbelt/layout/drive.hpp"
#include "vbelt/losses/power_losses.hpp"

namespace vbelt::losses {

/// Coefficients of eq. 4, h = k1 V^4 + k2 V^3 + k3 V^2 + k4 V + k5 (h [W/(m^2 K)], V [m/s]).
struct ConvectionPolynomial {
  double k1 = -6.93e-5;  ///< [W s^4/(m^6 K)]
  double k2 = 7.14e-3;   ///< [W s^3/(m^5 K)]
  double k3 = 0.252;     ///< [W s^2/(m^4 K)]
  double k4 = 4.3;       ///< [W s/(m^3 K)]
  double k5 = 1.7;       ///< [W/(m^2 K)]
};

/// Thermal effusivity sqrt(λ ρ c) [W s^½/(m^2 K)].
double effusivity(double conductivity, double density, double specific_heat);

/// Heat partition α = e_belt / (e_belt + e_pulley) [-] (paper eq. 3).
double heat_partition(double belt_conductivity, double belt_density, double belt_specific_heat,
                      double pulley_conductivity, double pulley_density, double pulley_specific_heat);
double heat_partition(const Belt& belt, const PulleyMaterial& pulley);

/// h_b(V) of eq. 4 [W/(m^2 K)] for a belt speed V ≥ 0 [m/s].
double convection_coefficient(double speed, const ConvectionPolynomial& poly = {});

/// Section dimensions the loads need (2D, per metre of belt).
struct LoadGeometry {
  double belt_length = 0.0;          ///< L_b [m]
  double section_area = 0.0;         ///< A [m^2]
  double flank_length = 0.0;         ///< total length of the flanks in the section [m]
  double convective_perimeter = 0.0; ///< perimeter exposed to air [m]
  void validate() const;
};

/// How Table VIII-style loads are formed; every quirk of the paper is a field.
struct LoadProfile {
  std::string name = "physical";
  bool apply_alpha = true;        ///< eq. 6 with α (paper's Table VIII: false)
  double speed_factor = 1.0;      ///< h_b evaluated at speed_factor × the given speed [-] (paper: 0.5075)
  double belt_length = 0.0;       ///< L_b override [m] (0 = LoadGeometry.belt_length; paper 3.532)
  double friction_width = 0.0;    ///< L_f override [m] (0 = section flank length; paper 0.060)
  double section_area = 0.0;      ///< A_b override [m^2] (0 = section area; paper 740e-6)
  double alpha = 0.0;             ///< α override [-] (0 = from the effusivities)
  ConvectionPolynomial convection;
  void validate() const;

  static LoadProfile physical();
  static LoadProfile paper();
};

/// The 2D loads and every number that went into them.
struct EquivalentLoads {
  std::string profile;
  double alpha = 0.0;             ///< heat partition from the materials (or override) [-]
  double alpha_applied = 0.0;     ///< factor applied in eq. 6 (α, or 1 for the paper profile) [-]
  double external_total = 0.0;    ///< P_fn [W]
  double internal = 0.0;          ///< P_h [W]
  double belt_speed = 0.0;        ///< speed given to the model [m/s]
  double convection_speed = 0.0;  ///< speed h_b was evaluated at [m/s]
  double belt_length = 0.0;       ///< L_b used [m]
  double friction_width = 0.0;    ///< L_f used [m]
  double section_area = 0.0;      ///< A_b used [m^2]
  double flank_flux = 0.0;        ///< P̄_f [W/m^2]
  double volumetric_source = 0.0; ///< P̄_h [W/m^3]
  double heat_transfer_coeff = 0.0;  ///< h_b [W/(m^2 K)]
};

/// Loads for `losses` at belt speed `speed` [m/s] (the driving pulley's
/// pitch-line speed ω r for the paper's cases), with heat partition `alpha`
/// (use heat_partition(); ignored if profile.alpha > 0).
EquivalentLoads equivalent_loads(const PowerLosses& losses, double speed, const LoadProfile& profile,
                                 const LoadGeometry& geometry, double alpha);

/// Steady lumped (Biot → 0) temperature rise of the 2D model loaded with
/// `loads` on the section `geometry`: (P̄_f · flank_length + P̄_h · area) /
/// (h_b · convective_perimeter) [K]. For the physical profile this is eq. 2.
double steady_lumped_rise(const EquivalentLoads& loads, const LoadGeometry& geometry);

/// T_a + steady_lumped_rise(loads, geometry) [K], with T_a the air temperature [K].
double steady_lumped_temperature(const EquivalentLoads& loads, const LoadGeometry& geometry,
                                 double ambient_temperature);

/// Eq. 2 solved for T_b − T_a [K]: (α P_fn + P_h) / (A_br h̄_b), A_br [m^2].
double steady_balance_rise(double alpha, double external_total, double internal,
                           double air_contact_area, double heat_transfer_coeff);

/// Two profiles side by side as a fixed-width text table (for CLIs).
std::string format_side_by_side(const EquivalentLoads& a, const EquivalentLoads& b);

}  // namespace vbelt::losses
