// vbeltcore — model setup from a drive and an operating point (private;
// also used by the tests to check the Jacobian). See dynamics.cpp.
#pragma once

#include <string>
#include <vector>

#include "chain_model.hpp"
#include "steady_check.hpp"
#include "vbelt/dynamics/dynamics.hpp"
#include "vbelt/layout/layout.hpp"

namespace vbelt::dynamics::detail {

struct Setup {
  ChainModel model;
  std::vector<double> y0;
  layout::Layout lay;
  double installed_tension = 0.0;
  std::vector<Vec2> span_mid, span_start, span_dir;
  std::vector<double> span_len;
  std::vector<std::string> span_names;
  double belt_length = 0.0;  ///< stretched pitch path length [m]
};

/// Build the chain model and its initial state (belt at rest on the layout).
/// `installed`: the rest layout and installed tension (dynamics::installation).
void setup_drive(const Drive& drive, const OperatingPoint& op, const Installation& installed,
                 const DynamicsOptions& o, Setup& S);
/// Same, solving the installation from the operating point.
void setup_drive(const Drive& drive, const OperatingPoint& op, const DynamicsOptions& o, Setup& S);

/// solve_steady with these limits of the physical check (rest_state: at a
/// creeping speed without load the power throughput is only the dampers'
/// and the O(l0²) residual of the central differences is a large part of
/// it, so the power balance is no criterion there).
DynamicsResult solve_steady_checked(const Drive& drive, const OperatingPoint& op, const Installation& installed,
                                    const DynamicsOptions& options, const SteadyCheckLimits& limits,
                                    const SteadySeed* seed = nullptr, SteadySeed* solved = nullptr,
                                    bool refine_slips = true);

/// Throw InvalidInput unless the drive and the operating point are usable.
void check_operating_point(const Drive& drive, const OperatingPoint& op);
/// What a run without a given Installation starts with: the options
/// validated, the operating point checked, then installation(drive, op, o).
Installation checked_installation(const Drive& drive, const OperatingPoint& op, const DynamicsOptions& o);
/// Mid-span tension of span k in state y [N].
double span_tension(const Setup& S, const double* y, std::size_t k);
/// "; note: ..." when the chain is coarser than twice the contact decay length, else "".
std::string resolution_note(const DynamicsResult& r);
/// P_in − (ΣP_out + the losses in the equations + dE/dt) of averages a [W]
/// (the hysteresis model is post-processed, not a force, so it is not in it).
double energy_residual(const CycleAverages& a);
/// The belt state at time t (positions, velocities, element forces, contacts).
void fill_belt_state(ChainModel& m, double t, const double* y, BeltState& b);

}  // namespace vbelt::dynamics::detail
