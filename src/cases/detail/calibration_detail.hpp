// Private: what the calibration's table predictors share (calibration_table.cpp,
// calibration_temperature.cpp).
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "vbelt/cases/calibration.hpp"

namespace vbelt::cases::detail {

/// A case prepared for the calibration: its layout and, for the dynamics
/// source, the losses stage's result on the solved mechanics (solved once).
struct PreparedCase {
  LayoutResult layout;
  LossResult solved;
  /// The steady mean belt temperature is affine in the heat sources (the
  /// steady section and pulley balances are linear, the loads proportional
  /// to the losses): T = T_a + c_int P_int + Σ_j c_j P_j, the coefficients
  /// [K/W] from unit-loss steady solves. The loss-temperature fixed point
  /// of any parameter set is then a scalar iteration without FEM solves.
  double ambient = 0.0;
  double c_int = 0.0;
  std::vector<double> c_ext;
  /// Losses of the loss model for `o` at its own loss-temperature fixed
  /// point (temperature_fixed_point on the affine map, to 1e-7 K); `T`
  /// gets the temperature [K].
  LossResult at_fixed_point(const Case& c, const PipelineOptions& o, double* T = nullptr) const;
};
PreparedCase prepare_case(const Case& c, const PipelineOptions& base);

/// prepare_case for every case of `cases` on `jobs` threads (errors name the case).
std::vector<PreparedCase> prepare_cases(const std::vector<Case>& cases, const PipelineOptions& base, int jobs,
                                        const std::function<void(const std::string&, double)>& progress = {});

/// Accessor of the numeric settings key `key` (InvalidInput when unknown or not a quantity).
FieldRef<PipelineOptions, double> setting_ref(const std::string& key);

/// The parameters with their units filled from the settings table and
/// bounds checked against the keys' ranges.
void complete_parameters(std::vector<CalibrationParameter>& parameters);

/// `v` with its unit ("1" and "": the bare number), exactly round-tripping.
std::string with_unit(double v, const std::string& unit);

/// What both calibration files begin with: the comment, then (opening the
/// top-level map) command, version, case table, `target` (when not empty),
/// overrides, parameters with standard errors and bounds, correlation.
void emit_calibration_head(YAML::Emitter& y, const std::string& comment, const std::string& command,
                           const CaseTable& table, const std::string& target, const CalibrationResult& r);
/// What both end with: the timing, then the top-level map closes.
void emit_calibration_tail(YAML::Emitter& y, const CalibrationResult& r);

}  // namespace vbelt::cases::detail
