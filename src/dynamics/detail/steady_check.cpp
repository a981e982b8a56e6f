// vbeltcore — physical check of a solved steady running state (see steady_check.hpp).
#include "steady_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "vbelt/core/units.hpp"

namespace vbelt::dynamics::detail {

std::string steady_check(const SteadyCheckState& s, const SteadyCheckLimits& limits) {
  std::ostringstream os;
  os.precision(4);
  // 1. sense and speed
  for (const auto& p : s.pulleys) {
    if (!(p.omega > 0.0)) {
      os << "pulley '" << p.name << "' turns against the drive's sense (" << p.omega * 30.0 / units::pi
         << " rpm along it, kinematic " << p.kinematic_omega * 30.0 / units::pi << " rpm)";
      return os.str();
    }
    if (!(std::abs(p.slip) <= limits.max_slip)) {
      os << "pulley '" << p.name << "' runs at " << p.omega * 30.0 / units::pi << " rpm against its kinematic "
         << p.kinematic_omega * 30.0 / units::pi << " rpm: slip " << p.slip << " beyond the gross-slip limit ±"
         << limits.max_slip;
      return os.str();
    }
  }
  // 2. tension in contact
  for (const auto& p : s.pulleys)
    if (!(p.min_contact_tension > limits.min_wrap_tension)) {
      os << "the belt is in compression on the wrap of '" << p.name << "': axial force " << p.min_contact_tension
         << " N, needs > " << limits.min_wrap_tension << " N";
      return os.str();
    }
  // 3. power balance
  const double throughput = std::max(std::abs(s.input_power), std::abs(s.output_and_losses));
  if (!(std::abs(s.energy_residual) <= limits.energy_fraction * throughput)) {
    os << "the power balance does not close: input " << s.input_power << " W, outputs and losses "
       << s.output_and_losses << " W, residual " << s.energy_residual << " W beyond "
       << limits.energy_fraction * 100.0 << " % of " << throughput << " W";
    return os.str();
  }
  return "";
}

}  // namespace vbelt::dynamics::detail
