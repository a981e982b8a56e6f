// vbeltcore — the belt's thermal model on its own: equivalent loads
// (losses/loads.hpp) applied to the section FEM (heat_solver.hpp).
//
// Boundary conditions of the section (paper Fig. 10, docs/model/thermal.md): the
// flanks carry the friction flux P̄_f; the body carries P̄_h; convection with
// h_b to air at T_a acts on the top and bottom faces and, by default, on the
// flanks too (the belt runs most of its length in free spans, and h_b is a
// length average).
#pragma once

#include <string>

#include "vbelt/losses/loads.hpp"
#include "vbelt/losses/paper_reference.hpp"
#include "vbelt/thermal/heat_solver.hpp"
#include "vbelt/thermal/section.hpp"

namespace vbelt::thermal {

/// LoadGeometry of a section: its area, flank length and full perimeter
/// (all exposed to air), with belt length `belt_length` [m].
losses::LoadGeometry load_geometry(const BeltSection& section, double belt_length);

struct BeltLoadOptions {
  bool convect_flanks = true;        ///< Robin h_b also on the flanks
  double initial_temperature = 0.0;  ///< [K]; 0 = the ambient temperature
  double flank_contact_conductance = 0.0;  ///< contact term on the flanks h_c ≥ 0 [W/(m^2 K)] (0 = none)
  double pulley_temperature = 0.0;         ///< its reference T_p [K]; 0 = the ambient temperature
};

/// HeatLoads of the section for `loads` with air at `ambient_temperature` [K].
HeatLoads make_heat_loads(const losses::EquivalentLoads& loads, double ambient_temperature,
                          const BeltLoadOptions& options = {});

/// One of the paper's cases run through the thermal model alone.
struct PaperCaseOptions {
  int case_id = 5;                   ///< case of Tables IV–VI (1..10)
  std::string profile = "paper";     ///< "paper" or "physical": loads used for the FEM
  MeshOptions mesh;                  ///< section mesh
  TransientOptions transient;        ///< duration, dt, scheme, sensor
  BeltLoadOptions boundary;          ///< boundary-condition choices
  void validate() const;
};

struct PaperCaseResult {
  losses::EquivalentLoads paper_loads;     ///< paper profile (Table VIII)
  losses::EquivalentLoads physical_loads;  ///< physical profile
  losses::EquivalentLoads used_loads;      ///< the one given to the FEM
  losses::LoadGeometry geometry;           ///< of the paper's 17 × 13 mm section
  double lumped_rise = 0.0;                ///< steady lumped T − T_a for used_loads [K]
  double ambient_temperature = 0.0;        ///< [K]
  Mesh mesh;
  TransientResult transient;
};

/// Run case `options.case_id` of `reference` (see load_paper_reference).
PaperCaseResult run_paper_case(const losses::PaperReference& reference, const PaperCaseOptions& options);

}  // namespace vbelt::thermal
