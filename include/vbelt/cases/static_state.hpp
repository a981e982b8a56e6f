// vbeltcore — the drive at rest under a case's installed tension.
//
// At rest every span carries the same tension T (no load, no friction
// losses). The tensioner arm angle is solved so that the path length equals
// the belt stretched under T: L(θ) = L0 (1 + T/EA) (docs/model/layout.md). The case's
// tension value is read according to its meaning:
//   slack_span, installed:  T = value (at rest the slack span carries the
//                           installed tension the tensioner maintains);
//   hub_force:              |F_hub| = 2 T sin(θ_t/2) on the tensioner pulley,
//                           solved for T by fixed-point iteration on θ_t.
#pragma once

#include "vbelt/layout/case.hpp"
#include "vbelt/layout/layout.hpp"

namespace vbelt::cases {

struct StaticState {
  double span_tension = 0.0;  ///< uniform span tension at rest [N]
  layout::Layout layout;      ///< geometry at rest (tensioner solved, if any)
  double target_length = 0.0; ///< stretched belt length solved for [m]
};

/// Layout at rest; throws InvalidInput (naming the case) if the belt cannot
/// close within the tensioner's travel at this tension.
StaticState static_state(const Case& c);

}  // namespace vbelt::cases
