// vbeltcore — the loss model: the belt's heat sources as per-wrap
// sub-models fed by a solved running state (docs/model/losses.md).
//
// Each mechanism is an analytical function of the solved span tensions at
// each pulley's entry and exit, the wrap angles, the belt speed and the
// pulley and belt geometry (LossState). The mechanics' solution does not
// depend on these parameters, so a LossState can be re-evaluated with other
// LossModelOptions (or another belt temperature) in microseconds, with no
// new dynamics solve: the calibration and the loss ↔ temperature fixed
// point rely on that.
//
// External, per pulley j (g = 1/k_r the radial compliance [m²/N],
// T'_in/out = T_in/out − ρ_l V² the effective tensions, β_j the included
// groove angle, r_j the pitch radius, ΔT = T_out − T_in):
//   creep    P = P_friction,j + ½ V ΔT² g / r_j²
//            (P_friction,j the chain's creep-arc friction, V ΔT²/(2EA) in
//            the elastic theory, plus the radial-compliance term)
//   seating  P = μ_s g V (T'_in² + T'_out²) / (r_j² sin β_j)        (V-groove)
//   flank    P = c_f V λ h_c (T'_in + T'_out) / (8 r_j² sin(β_j/2)),
//            λ = (4 EI g)^(1/4)                                    (V-groove)
//   distortion P = c_d μ_s V EI / (r_j² sin(β_j/2))                (V-groove)
//            (flank friction of the section's distortion in bending at entry
//            and exit: independent of the tension)
// Internal (bending and tension hysteresis, tanδ convention):
//   P_bend = Σ_cycles (π/4) tanδ(f_c, T) EI V Δκ_c²,
//   P_tens = (π/8) tanδ(f, T) V Σ_j ΔT_j² / EA,
//   tanδ(f, T) = tanδ_ref (f / f_ref)^n a_T^(n_T),
//   log10 a_T = −C1 (T − T_ref) / (C2 + T − T_ref)   (WLF);
//   n_T = n is strict time–temperature superposition; n_T is kept apart
//   because a fitted n also carries the viscous (non-shifting) part of a
//   reference's speed dependence.
// Units: SI (temperatures in K).
#pragma once

#include <string>
#include <vector>

#include "vbelt/core/options.hpp"

namespace vbelt::losses {

/// Parameters of the loss model (settings.loss_model.<key>); the field
/// table loss_model_option_fields() gives each one's unit and range.
struct LossModelOptions {
  double radial_stiffness = 5e7;          ///< k_r, radial (seating) stiffness per belt length [N/m²]
  double seating_friction = 0.3;          ///< μ_s, flank friction of the radial sliding [-]
  double flank_slip_coefficient = 0.15;   ///< c_f = μ χ₁, friction × bending-ramp fraction in contact [-]
  double flank_height = 9e-3;             ///< h_c, flank contact height [m]
  double distortion_coefficient = 0.3;    ///< c_d, section-distortion flank friction per entry + exit [-]
  double loss_factor = 0.4;               ///< tanδ_ref at f_ref and T_ref [-]
  double loss_factor_exponent = 0.1;      ///< n in tanδ ∝ f^n [-]
  double temperature_exponent = 0.1;      ///< n_T in tanδ ∝ a_T^(n_T) [-]
  double reference_frequency = 10.0;      ///< f_ref [Hz]
  double reference_temperature = 313.15;  ///< T_ref of tanδ_ref [K]
  double wlf_c1 = 6.84;                   ///< WLF C1 at T_ref [-]
  double wlf_c2 = 131.6;                  ///< WLF C2 at T_ref [K]
  double temperature_tolerance = 0.01;    ///< fixed point: stop when the belt temperature changes less [K]
  int max_temperature_iterations = 20;    ///< fixed point: at most this many steady thermal solves [-]
  /// Ranges from loss_model_option_fields(); throws InvalidInput naming
  /// the field, its value and the allowed range.
  void validate() const;
};

/// The field table of LossModelOptions (vbelt/core/options.hpp): keys of
/// `settings.loss_model`. A new field must be added here.
const std::vector<FieldDescriptor<LossModelOptions>>& loss_model_option_fields();

/// One pulley as the sub-models see it (route order).
struct WrapState {
  std::string name;
  double radius = 0.0;        ///< pitch radius r [m]
  double wrap_angle = 0.0;    ///< θ [rad]
  double groove_angle = 0.0;  ///< included groove angle β [rad]; 0: flat face (no wedge)
  int side = 1;               ///< +1 inner face (curvature +1/r), −1 back side (−1/r)
  double tension_in = 0.0;    ///< total tension of the entry span [N]
  double tension_out = 0.0;   ///< total tension of the exit span [N]
  double friction = 0.0;      ///< creep-arc friction loss of the mechanics [W]
  double contact_damping = 0.0; ///< normal contact damper loss of the mechanics [W] (diagnostic)
};

/// The solved running state the sub-models need: per pulley its wrap and
/// entry/exit tensions, per span its length (span k runs from pulley k to
/// k+1), the belt's constants and speed.
struct LossState {
  std::vector<WrapState> wraps;
  std::vector<double> span_length;  ///< [m]
  double belt_speed = 0.0;          ///< V [m/s]
  double axial_stiffness = 0.0;     ///< EA [N]
  double bending_stiffness = 0.0;   ///< EI [N m²]
  double linear_density = 0.0;      ///< ρ_l [kg/m]
  bool empty() const { return wraps.empty(); }
};

/// Per pulley, each external mechanism [W].
struct WrapLosses {
  double creep = 0.0;            ///< chain friction + radial-compliance creep
  double creep_radial = 0.0;     ///< of which the radial-compliance term
  double seating = 0.0;          ///< radial sliding at seating/unseating
  double flank = 0.0;            ///< tangential flank micro-slip at entry and exit
  double distortion = 0.0;       ///< flank friction of the section's bending distortion at entry and exit
  double total() const { return creep + seating + flank + distortion; }
};

/// One bending cycle the belt runs per revolution.
struct BendingCycle {
  std::vector<std::size_t> pulleys;  ///< the wraps it spans (2: reverse bending without a straight span)
  double range = 0.0;                ///< curvature range Δκ [1/m]
  double frequency = 0.0;            ///< strain frequency f [Hz]
  double loss_factor = 0.0;          ///< tanδ(f, T) [-]
  double power = 0.0;                ///< [W]
};

struct LossEvaluation {
  std::vector<WrapLosses> wraps;      ///< route order
  std::vector<BendingCycle> cycles;   ///< bending cycles per revolution
  double bending_hysteresis = 0.0;    ///< [W]
  double tension_hysteresis = 0.0;    ///< [W]
  double shift_factor = 1.0;          ///< a_T at the belt temperature [-]
  double belt_temperature = 0.0;      ///< [K]
  double internal() const { return bending_hysteresis + tension_hysteresis; }
};

/// WLF shift factor a_T (1 at T_ref, < 1 warmer) [-]; temperature [K].
double shift_factor(double temperature, const LossModelOptions& o);
/// tanδ at strain frequency f [Hz] and temperature [K] [-].
double loss_factor(double frequency, double temperature, const LossModelOptions& o);

/// Every mechanism of `state` with the parameters `o` at belt temperature [K].
LossEvaluation evaluate_losses(const LossState& state, const LossModelOptions& o, double belt_temperature);

}  // namespace vbelt::losses
