// vbeltcore — quasi-static belt theory: span tensions, creep and hysteresis
// losses in milliseconds per operating point (docs/model/losses.md). A fast path for
// operating maps and an independent cross-check of the dynamics.
//
// Span tensions (travel order, span k runs from pulley k to k+1). The slack
// span — the one leaving the driving pulley — carries T_s; each driven pulley
// j with load torque M_j raises the tension by M_j / r_j (torque balance);
// idlers and the tensioner leave it unchanged (no bearing losses). The total
// tension adds the centrifugal part ρ_l V²; friction grips with the
// effective tension T − ρ_l V².
// Capstan (Euler–Eytelwein) capacity on every pulley: with μ' = μ/sin(β/2) in
// a V-groove (μ on a flat face), no gross slip while
//   (T_high − ρ_l V²)/(T_low − ρ_l V²) ≤ exp(μ' θ);   utilisation = ln(ratio)/(μ' θ).
// Creep (Grashof): the belt speed in a span is V_k = V_0 (1 + T_k/EA), the
// pulley runs with its entry span, the creep speed loss is ΔT/EA and the
// sliding loss on the creep arc is P_creep = V ΔT² / (2 EA).
// Hysteresis (docs/model/losses.md): a belt point passing pulley j runs the curvature
// cycle 0 → ±1/R_j → 0, dissipating π η EI / R_j² per unit length; a tension
// step ΔT is a strain half-cycle dissipating (π/2) η ΔT²/EA per unit length.
// With V the belt speed, P_h = η V (π EI Σ_j 1/R_j² + (π/2) Σ_j ΔT_j²/EA),
// η = η0 (f/f0)^n, f = V/L the revolution frequency. Default η0, n give
// η ≈ 0.14 at 300 rpm and ≈ 0.26 at 1100 rpm on the 4LZ-6A drive, the values
// that match the paper's Table V internal losses.
// Units: SI.
#pragma once

#include <string>
#include <vector>

#include "vbelt/layout/drive.hpp"
#include "vbelt/layout/layout.hpp"
#include "vbelt/losses/power_losses.hpp"

namespace vbelt::losses {

struct QuasiStaticOptions {
  double eta0 = 0.179;        ///< loss factor at f0 [-]
  double f0 = 1.0;            ///< reference frequency [Hz]
  double n = 0.476;           ///< frequency exponent [-]
  bool centrifugal = true;    ///< include ρ_l V² in the span tensions
  void validate() const;
};

struct QuasiStaticResult {
  double belt_speed = 0.0;                ///< V = Ω r_driving [m/s]
  double loss_factor = 0.0;               ///< η [-]
  std::vector<double> span_tension;       ///< total tension per span [N]
  std::vector<double> tension_change;     ///< T_out − T_in per pulley [N]
  std::vector<double> creep;              ///< |ΔT|/EA per pulley [-]
  std::vector<double> creep_loss;         ///< V ΔT²/(2 EA) per pulley [W]
  std::vector<double> utilisation;        ///< ln(ratio)/(μ' θ) per pulley [-] (> 1: gross slip)
  double bending_hysteresis_loss = 0.0;   ///< [W]
  double tension_hysteresis_loss = 0.0;   ///< [W]
  double driving_torque = 0.0;            ///< [N m]
  bool gross_slip = false;
  std::string message;                    ///< which pulley slips, if any
  PowerLosses losses;                     ///< external = creep, internal = hysteresis
};

/// Quasi-static state of `drive` on `layout` at driving speed Ω [rad/s],
/// slack-span tension T_s [N] and load torques per pulley [N m] (indexed like
/// drive.pulleys, 0 for non-driven pulleys).
QuasiStaticResult quasi_static(const Drive& drive, const layout::Layout& layout, double driving_speed,
                               double slack_tension, const std::vector<double>& load_torque,
                               const QuasiStaticOptions& options = {});

}  // namespace vbelt::losses
