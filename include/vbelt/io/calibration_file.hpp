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
#include <utility>
#include <vector>

#include "vbelt/io/settings.hpp"

namespace vbelt::io {

/// `o` with the `overrides:` of the calibration file `path` applied and
/// validated. Errors name path:line:column and the key (unknown key, bad
/// unit, value out of range); a missing `overrides:` mapping is an error.
cases::PipelineOptions apply_calibration_file(const std::string& path, cases::PipelineOptions o);

}  // namespace vbelt::io

namespace vbelt::io {

/// The report part of a calibration file that the compare report uses.
struct CalibrationSummary {
  std::string path;
  std::vector<std::string> keys;          ///< the calibrated settings keys
  std::vector<double> value;              ///< [SI unit of each key]
  std::vector<double> standard_error;     ///< [SI unit of each key]
  std::vector<double> lower, upper;       ///< the fit's bounds [SI unit of each key]
  std::vector<std::vector<double>> correlation;  ///< [-]
  std::vector<std::string> consistency;   ///< series-check lines
  std::vector<std::pair<std::string, std::string>> flagged;  ///< (case id, reason)
  std::string command;                    ///< the command that made the file
  /// Covariance C_ab = ρ_ab σ_a σ_b [unit_a unit_b].
  std::vector<std::vector<double>> covariance() const;
};

/// Read a calibration file's parameters (values and standard errors with
/// units), correlation, consistency findings and flagged cases.
CalibrationSummary read_calibration_summary(const std::string& path);

}  // namespace vbelt::io
