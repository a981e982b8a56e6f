// vbeltcore — a calibration file as settings overrides.
//
// A calibration file (written by `belt_sim calibrate`, docs/model/calibration.md)
// holds, among its report, the mapping `overrides:` of settings keys (as
// `belt_sim --set` spells them: "dynamics.hysteresis_eta0") to values with
// units. A case table that names it (`calibration: <file>`, relative to the
// table) runs with these values on top of its own `settings:`; command-line
// settings override both.
#pragma once

#include <string>

#include "vbelt/io/settings.hpp"

namespace vbelt::io {

/// `o` with the `overrides:` of the calibration file `path` applied and
/// validated. Errors name path:line:column and the key (unknown key, bad
/// unit, value out of range); a missing `overrides:` mapping is an error.
cases::PipelineOptions apply_calibration_file(const std::string& path, cases::PipelineOptions o);

}  // namespace vbelt::io
