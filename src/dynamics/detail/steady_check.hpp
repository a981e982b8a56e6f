// vbeltcore — physical check of a solved steady running state (private; used
// by solve_steady in steady.cpp, unit-tested on constructed states).
//
// A root of the steady equations is not necessarily the running state of
// the drive: the equations also admit states in which the belt runs
// backwards over a driven pulley, or slides over a wrap with the pulley far
// from its kinematic speed, and their power still balances. A solved state
// is accepted only if
//   1. every pulley turns in the drive's sense (σ_j ω_j > 0, σ_j the sense
//      of its wrap) and its slip 1 − |ω_j| r_j/(Ω r_d) is within ±max_slip
//      (the gross-slip limit: elastic creep of a V-belt is a few per mille
//      up to 1–2 %; 5 % of speed lost means the belt slides over the wrap);
//   2. the belt is in tension wherever it touches a pulley: the axial force
//      of every element with a node in contact is above min_wrap_tension;
//   3. the power balance closes: |P_in − (ΣP_out + losses)| is at most
//      energy_fraction × the larger of P_in and ΣP_out + losses (its
//      residual is the O(l0²) consistency of the central differences: < 0.5 %
//      at the default 3 mm spacing, ~2 % at 12 mm).
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace vbelt::dynamics::detail {

/// What the check needs of one pulley of a solved state.
struct SteadyCheckPulley {
  std::string name;
  double omega = 0.0;            ///< angular speed along the pulley's sense of the drive, σ_j ω_j [rad/s]
  double kinematic_omega = 0.0;  ///< Ω r_d / r_j, the speed without slip [rad/s] (> 0)
  double slip = 0.0;             ///< 1 − |ω_j| r_j/(Ω r_d) [-]
  /// least axial force of the elements with a node in contact with it [N]
  /// (+∞: no contact)
  double min_contact_tension = std::numeric_limits<double>::infinity();
  /// friction utilisation of the wrap |Σ F_t|/(μ' Σ F_n) over its contacts
  /// [-]: the share of the most it could pass; → 1 as the whole wrap slides
  /// (gross slip). Not checked; the continuation's diagnosis uses it.
  double friction_utilisation = 0.0;
};

/// What the check needs of a solved state.
struct SteadyCheckState {
  std::vector<SteadyCheckPulley> pulleys;
  double input_power = 0.0;      ///< driving power [W]
  double output_and_losses = 0.0;  ///< ΣP_out + the losses in the equations [W]
  double energy_residual = 0.0;  ///< P_in − (ΣP_out + losses) [W]
};

/// Limits of the check (see the header comment).
struct SteadyCheckLimits {
  double max_slip = 0.05;          ///< gross-slip limit of |slip| [-]
  double min_wrap_tension = 0.0;   ///< least axial force in contact [N]
  double energy_fraction = 0.05;   ///< allowed |energy residual| over the power throughput [-]
};

/// "" if the state passes the check, else what failed: the pulley, the
/// value and the limit (the first failure found, in the order above).
std::string steady_check(const SteadyCheckState& s, const SteadyCheckLimits& limits = {});

}  // namespace vbelt::dynamics::detail
