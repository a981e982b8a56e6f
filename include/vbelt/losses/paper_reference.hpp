// vbeltcore — the seed paper's reference data (Tables I, II, IV, V, VI,
// VIII and section III constants) read from data/paper_reference.yaml, so
// the thermal side can be run on the paper's own heat sources.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vbelt/layout/drive.hpp"
#include "vbelt/losses/loads.hpp"
#include "vbelt/losses/power_losses.hpp"

namespace vbelt::losses {

struct PaperCase {
  int id = 0;
  double driving_speed = 0.0;  ///< driving pulley speed [rad/s]
  PowerLosses losses;          ///< Tables V/VI, pulleys in the order driving, tensioner, driven1, idler, driven2 [W]
};

struct PaperTableVIIIRow {
  int id = 0;
  double flank_flux = 0.0;           ///< P̄_f [W/m^2]
  double volumetric_source = 0.0;    ///< P̄_h [W/m^3]
  double heat_transfer_coeff = 0.0;  ///< h_b [W/(m^2 K)]
};

struct PaperReference {
  std::string source_file;
  double driving_pitch_radius = 0.0;   ///< [m]
  PulleyMaterial pulley_material;
  Belt belt;                           ///< section (17 × 13 mm, 40°) and uniform λ, ρ, c; pitch_length = L_b
  double ambient_temperature = 0.0;    ///< [K]
  double printed_alpha = 0.0;          ///< [-]
  double belt_length = 0.0;            ///< L_b [m]
  double friction_width = 0.0;         ///< L_f [m]
  double section_area = 0.0;           ///< A_b [m^2]
  ConvectionPolynomial convection;
  std::vector<PaperCase> cases;
  std::vector<PaperTableVIIIRow> table_viii;
  /// Steady belt temperature of the extreme case (1480 rpm, 150 N m; Fig. 17) [K], if given.
  std::optional<double> extreme_steady_temperature;

  const PaperCase& find_case(int id) const;              ///< throws InvalidInput
  const PaperTableVIIIRow& find_table_viii(int id) const;///< throws InvalidInput
  /// Driving pulley pitch-line speed ω r [m/s] of a case.
  double pitch_line_speed(int id) const;
};

/// Read the reference file; InvalidInput with file:line for missing/bad keys.
PaperReference load_paper_reference(const std::string& path);

}  // namespace vbelt::losses
