// vbeltcore — thermal model alone on given losses (see belt_thermal.hpp).
#include "vbelt/thermal/belt_thermal.hpp"

#include "vbelt/core/error.hpp"

namespace vbelt::thermal {

losses::LoadGeometry load_geometry(const BeltSection& section, double belt_length) {
  const auto g = section_geometry(section);
  losses::LoadGeometry lg;
  lg.belt_length = belt_length;
  lg.section_area = g.area;
  lg.flank_length = g.flank_length;
  lg.convective_perimeter = g.perimeter;
  return lg;
}

HeatLoads make_heat_loads(const losses::EquivalentLoads& l, double Ta, const BeltLoadOptions& o) {
  HeatLoads h;
  h.volumetric_source = l.volumetric_source;
  h.initial_temperature = o.initial_temperature > 0 ? o.initial_temperature : Ta;
  h.boundaries.push_back({"flanks", l.flank_flux, o.convect_flanks ? l.heat_transfer_coeff : 0.0, Ta});
  h.boundaries.push_back({"top", 0.0, l.heat_transfer_coeff, Ta});
  h.boundaries.push_back({"bottom", 0.0, l.heat_transfer_coeff, Ta});
  return h;
}

void PaperCaseOptions::validate() const {
  if (profile != "paper" && profile != "physical")
    throw InvalidInput("PaperCaseOptions.profile: got '" + profile + "', allowed 'paper' or 'physical'");
  mesh.validate();
  transient.validate();
}

PaperCaseResult run_paper_case(const losses::PaperReference& ref, const PaperCaseOptions& o) {
  o.validate();
  const auto& pc = ref.find_case(o.case_id);
  PaperCaseResult r;
  r.ambient_temperature = ref.ambient_temperature;
  r.geometry = load_geometry(ref.belt.section, ref.belt_length);
  const double alpha = losses::heat_partition(ref.belt, ref.pulley_material);
  const double V = ref.pitch_line_speed(o.case_id);
  auto paper = losses::LoadProfile::paper();
  paper.convection = ref.convection;
  paper.belt_length = ref.belt_length;
  paper.friction_width = ref.friction_width;
  paper.section_area = ref.section_area;
  auto physical = losses::LoadProfile::physical();
  physical.convection = ref.convection;
  r.paper_loads = losses::equivalent_loads(pc.losses, V, paper, r.geometry, alpha);
  r.physical_loads = losses::equivalent_loads(pc.losses, V, physical, r.geometry, alpha);
  r.used_loads = o.profile == "paper" ? r.paper_loads : r.physical_loads;
  r.lumped_rise = losses::steady_lumped_rise(r.used_loads, r.geometry);
  r.mesh = make_section_mesh(ref.belt.section, ref.belt, o.mesh);
  TransientOptions t = o.transient;
  if (!t.sensor) t.sensor = top_midpoint(ref.belt.section);
  r.transient = run_transient(r.mesh, make_heat_loads(r.used_loads, ref.ambient_temperature, o.boundary), t);
  return r;
}

}  // namespace vbelt::thermal
