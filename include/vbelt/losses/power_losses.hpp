// vbeltcore — cycle-averaged power losses of a belt drive: the hand-over
// between the loss source (dynamics, or given tables such as the paper's
// Tables V/VI) and the thermal loads model (docs/model/loads.md).
#pragma once

#include <string>
#include <vector>

namespace vbelt::losses {

/// Cycle-averaged heat sources [W].
struct PowerLosses {
  std::vector<std::string> pulley_names;  ///< route order of the drive
  std::vector<double> external;           ///< external (friction) loss per pulley [W]
  double internal = 0.0;                  ///< internal (hysteresis + damping) loss of the belt [W]
  std::string source;                     ///< "dynamics", "given", ... (provenance)

  /// Σ external [W] (paper eq. 5, P_fn).
  double external_total() const {
    double s = 0.0;
    for (double v : external) s += v;
    return s;
  }
};

}  // namespace vbelt::losses
