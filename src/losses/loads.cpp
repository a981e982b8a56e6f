// vbeltcore — losses-to-loads model (equations in loads.hpp).
#include "vbelt/losses/loads.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "vbelt/core/error.hpp"
#include "vbelt/core/limits.hpp"

namespace vbelt::losses {

namespace {
void positive(double v, const char* field, const char* unit) {
  if (!(v > 0 && std::isfinite(v)))
    throw InvalidInput(std::string(field) + ": got " + format_number(v) + " " + unit + ", allowed > 0");
}
void non_negative(double v, const char* field, const char* unit) {
  if (!(v >= 0 && std::isfinite(v)))
    throw InvalidInput(std::string(field) + ": got " + format_number(v) + " " + unit + ", allowed >= 0");
}
}  // namespace

double effusivity(double conductivity, double density, double specific_heat) {
  positive(conductivity, "effusivity: conductivity", "W/(m K)");
  positive(density, "effusivity: density", "kg/m^3");
  positive(specific_heat, "effusivity: specific_heat", "J/(kg K)");
  return std::sqrt(conductivity * density * specific_heat);
}

double heat_partition(double lb, double rb, double cb, double lp, double rp, double cp) {
  const double eb = effusivity(lb, rb, cb), ep = effusivity(lp, rp, cp);
  return eb / (eb + ep);
}

double heat_partition(const Belt& belt, const PulleyMaterial& p) {
  return heat_partition(belt.conductivity, belt.density, belt.specific_heat, p.conductivity, p.density,
                        p.specific_heat);
}

double convection_coefficient(double V, const ConvectionPolynomial& k) {
  non_negative(V, "convection_coefficient: speed", "m/s");
  if (V > limits::max_convection_speed)
    throw InvalidInput("convection_coefficient: speed: got " + format_number(V) + " m/s, allowed [0, " +
                       format_number(limits::max_convection_speed) +
                       "] m/s (the range the polynomial h_b(V) of eq. 4 is used in)");
  const double h = (((k.k1 * V + k.k2) * V + k.k3) * V + k.k4) * V + k.k5;
  if (!(h > 0))
    throw InvalidInput("convection_coefficient: h_b(" + format_number(V) + " m/s) = " + format_number(h) +
                       " W/(m^2 K) is not positive; the polynomial is used outside its range");
  return h;
}

void LoadGeometry::validate() const {
  positive(belt_length, "LoadGeometry.belt_length", "m");
  positive(section_area, "LoadGeometry.section_area", "m^2");
  positive(flank_length, "LoadGeometry.flank_length", "m");
  positive(convective_perimeter, "LoadGeometry.convective_perimeter", "m");
}

void LoadProfile::validate() const {
  positive(speed_factor, "LoadProfile.speed_factor", "");
  non_negative(belt_length, "LoadProfile.belt_length", "m");
  non_negative(friction_width, "LoadProfile.friction_width", "m");
  non_negative(section_area, "LoadProfile.section_area", "m^2");
  if (!(alpha >= 0 && alpha < 1))
    throw InvalidInput("LoadProfile.alpha: got " + format_number(alpha) + ", allowed [0, 1) (0 = computed)");
}

LoadProfile LoadProfile::physical() { return LoadProfile{}; }

LoadProfile LoadProfile::paper() {
  LoadProfile p;
  p.name = "paper";
  p.apply_alpha = false;      // quirk (a): Table VIII's P̄_f has no α
  p.speed_factor = 0.5075;    // quirk (b): h_b at about half the pitch-line speed
  p.belt_length = 3.532;      // L_b of section III [m]
  p.friction_width = 0.060;   // L_f of section III [m]
  p.section_area = 740e-6;    // quirk (c): A_b = 740 mm^2 [m^2]
  return p;
}

EquivalentLoads equivalent_loads(const PowerLosses& losses, double speed, const LoadProfile& profile,
                                 const LoadGeometry& g, double alpha) {
  profile.validate();
  non_negative(speed, "equivalent_loads: speed", "m/s");
  EquivalentLoads r;
  r.profile = profile.name;
  r.alpha = profile.alpha > 0 ? profile.alpha : alpha;
  if (!(r.alpha > 0 && r.alpha < 1))
    throw InvalidInput("equivalent_loads: alpha: got " + format_number(r.alpha) + ", allowed (0, 1)");
  r.alpha_applied = profile.apply_alpha ? r.alpha : 1.0;
  r.external_total = losses.external_total();
  r.internal = losses.internal;
  non_negative(r.internal, "PowerLosses.internal", "W");
  for (double v : losses.external) non_negative(v, "PowerLosses.external", "W");
  r.belt_length = profile.belt_length > 0 ? profile.belt_length : g.belt_length;
  r.friction_width = profile.friction_width > 0 ? profile.friction_width : g.flank_length;
  r.section_area = profile.section_area > 0 ? profile.section_area : g.section_area;
  positive(r.belt_length, "belt length L_b (LoadProfile or LoadGeometry)", "m");
  positive(r.friction_width, "friction width L_f (LoadProfile or LoadGeometry.flank_length)", "m");
  positive(r.section_area, "section area A_b (LoadProfile or LoadGeometry)", "m^2");
  r.belt_speed = speed;
  r.convection_speed = profile.speed_factor * speed;
  r.heat_transfer_coeff = convection_coefficient(r.convection_speed, profile.convection);
  r.flank_flux = r.alpha_applied * r.external_total / (r.belt_length * r.friction_width);  // eq. 6
  r.volumetric_source = r.internal / (r.belt_length * r.section_area);                     // eq. 7
  return r;
}

double steady_lumped_rise(const EquivalentLoads& l, const LoadGeometry& g) {
  positive(g.section_area, "LoadGeometry.section_area", "m^2");
  positive(g.convective_perimeter, "LoadGeometry.convective_perimeter", "m");
  non_negative(g.flank_length, "LoadGeometry.flank_length", "m");
  positive(l.heat_transfer_coeff, "EquivalentLoads.heat_transfer_coeff", "W/(m^2 K)");
  return (l.flank_flux * g.flank_length + l.volumetric_source * g.section_area) /
         (l.heat_transfer_coeff * g.convective_perimeter);
}

double steady_lumped_temperature(const EquivalentLoads& l, const LoadGeometry& g, double Ta) {
  positive(Ta, "steady_lumped_temperature: ambient_temperature", "K");
  return Ta + steady_lumped_rise(l, g);
}

double steady_balance_rise(double alpha, double external_total, double internal, double A_br, double h) {
  positive(A_br, "steady_balance_rise: air_contact_area", "m^2");
  positive(h, "steady_balance_rise: heat_transfer_coeff", "W/(m^2 K)");
  return (alpha * external_total + internal) / (A_br * h);  // eq. 2
}

std::string format_side_by_side(const EquivalentLoads& a, const EquivalentLoads& b) {
  std::string s;
  char line[160];
  std::snprintf(line, sizeof line, "%-34s %14s %14s\n", "quantity", a.profile.c_str(), b.profile.c_str());
  s += line;
  auto row = [&](const char* what, double x, double y, const char* fmt) {
    char fx[32], fy[32];
    std::snprintf(fx, sizeof fx, fmt, x);
    std::snprintf(fy, sizeof fy, fmt, y);
    std::snprintf(line, sizeof line, "%-34s %14s %14s\n", what, fx, fy);
    s += line;
  };
  row("alpha (heat partition) [-]", a.alpha, b.alpha, "%.4f");
  row("alpha applied in eq. 6 [-]", a.alpha_applied, b.alpha_applied, "%.4f");
  row("P_fn external total [W]", a.external_total, b.external_total, "%.2f");
  row("P_h internal [W]", a.internal, b.internal, "%.2f");
  row("belt speed given [m/s]", a.belt_speed, b.belt_speed, "%.3f");
  row("speed for h_b [m/s]", a.convection_speed, b.convection_speed, "%.3f");
  row("L_b [mm]", a.belt_length * 1e3, b.belt_length * 1e3, "%.1f");
  row("L_f [mm]", a.friction_width * 1e3, b.friction_width * 1e3, "%.2f");
  row("A_b [mm^2]", a.section_area * 1e6, b.section_area * 1e6, "%.1f");
  row("Pf_bar flank flux [W/m^2]", a.flank_flux, b.flank_flux, "%.1f");
  row("Ph_bar body source [W/m^3]", a.volumetric_source, b.volumetric_source, "%.1f");
  row("h_b [W/(m^2 K)]", a.heat_transfer_coeff, b.heat_transfer_coeff, "%.2f");
  return s;
}

}  // namespace vbelt::losses
