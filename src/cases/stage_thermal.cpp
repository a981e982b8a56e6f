// Pipeline stages: thermal loads and the cross-section temperature, with the
// lumped pulley coupling of include/vbelt/cases/pipeline.hpp.
#include <algorithm>
#include <cmath>

#include "detail/stages.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/losses/loads.hpp"
#include "vbelt/thermal/heat_solver.hpp"
#include "vbelt/thermal/mesh.hpp"
#include "vbelt/thermal/section.hpp"
#include "vbelt/thermal/vtk.hpp"

namespace vbelt::cases::detail {
namespace {

losses::LoadGeometry load_geometry(const thermal::Mesh& mesh, double belt_length) {
  losses::LoadGeometry g;
  g.belt_length = belt_length;
  g.section_area = mesh.area();
  g.flank_length = mesh.boundary_length(mesh.tag_id("flanks"));
  g.convective_perimeter = mesh.boundary_length();
  return g;
}

thermal::HeatLoads section_loads(const thermal::Mesh& mesh, const CaseResult& r, double ambient) {
  thermal::HeatLoads loads;
  loads.volumetric_source = r.Ph_bar;
  loads.initial_temperature = ambient;
  for (const auto& tag : mesh.tag_names) {
    thermal::BoundaryLoad b;
    b.tag = tag;
    b.heat_flux = tag == "flanks" ? r.Pf_bar : 0.0;
    b.heat_transfer_coeff = r.h_b;  // paper: convection on the whole perimeter
    b.reference_temperature = ambient;
    loads.boundaries.push_back(b);
  }
  return loads;
}

double to_C(double kelvin) { return units::to_celsius(kelvin); }

// First time after which `series` stays within the band of `final_value`.
double time_to_steady(const std::vector<double>& t, const std::vector<double>& series, double initial,
                      double final_value) {
  const double band = std::max(0.5, 0.01 * std::abs(final_value - initial));
  double ts = std::nan("");
  for (std::size_t i = t.size(); i-- > 0;) {
    if (std::abs(series[i] - final_value) > band) break;
    ts = t[i];
  }
  return ts;
}

struct PulleyLump {
  std::string name;
  double capacity = 0.0;   // C_j [J/K]
  double h_area = 0.0;     // h_p A_p [W/K]
  double fraction = 0.0;   // φ_j [-]
  double heat_in = 0.0;    // (1 − α) P_f,j [W]
  double T = 0.0;          // [K]
};

}  // namespace

void compute_loads(const Case& c, const StaticState& st, const PipelineOptions& o, CaseResult& r) {
  const Belt& belt = c.drive.belt;
  thermal::MeshOptions mo;
  mo.element_size = o.element_size;
  mo.order = o.element_order;
  r.mesh = std::make_shared<const thermal::Mesh>(thermal::make_section_mesh(belt.section, belt, mo));
  const auto geometry = load_geometry(*r.mesh, st.layout.length());
  const auto& driving = c.drive.pulleys[[&] {
    for (std::size_t i = 0; i < c.drive.pulleys.size(); ++i)
      if (c.drive.pulleys[i].role == PulleyRole::Driving) return i;
    return std::size_t{0};
  }()];
  r.belt_speed = c.driving_speed * driving.radius;  // pitch-line speed [m/s]
  const double alpha = losses::heat_partition(belt, c.drive.pulley_material);
  const auto profile = o.load_profile == "paper" ? losses::LoadProfile::paper() : losses::LoadProfile::physical();
  const auto eq = losses::equivalent_loads(r.losses, r.belt_speed, profile, geometry, alpha);
  r.alpha = eq.alpha;
  r.Pf_bar = eq.flank_flux;
  r.Ph_bar = eq.volumetric_source;
  r.h_b = eq.heat_transfer_coeff;
  r.T_steady_lumped_C = to_C(c.drive.ambient.temperature) + losses::steady_lumped_rise(eq, geometry);
}

void compute_temperature(const Case& c, const StaticState& st, const PipelineOptions& o, CaseResult& r) {
  const thermal::Mesh& mesh = *r.mesh;
  const double Ta = c.drive.ambient.temperature;
  const auto loads = section_loads(mesh, r, Ta);
  thermal::TransientOptions to;
  to.duration = o.duration;
  to.solver.time_step = o.time_step;
  const auto uncoupled = thermal::run_transient(mesh, loads, to);

  auto store = [&](const std::vector<double>& t, const std::vector<double>& tmax, const std::vector<double>& tmean,
                   const std::vector<double>& tsens) {
    r.time_s = t;
    r.T_max_C.clear();
    r.T_mean_C.clear();
    r.T_sensor_C.clear();
    for (double v : tmax) r.T_max_C.push_back(to_C(v));
    for (double v : tmean) r.T_mean_C.push_back(to_C(v));
    for (double v : tsens) r.T_sensor_C.push_back(to_C(v));
    r.T_max_transient_C = *std::max_element(r.T_max_C.begin(), r.T_max_C.end());
  };

  if (!o.pulley_coupling) {
    store(uncoupled.times, uncoupled.max_temperature, uncoupled.mean_temperature, uncoupled.sensor_temperature);
    r.final_field_K = uncoupled.final_field;
    r.steady_field_K = uncoupled.steady_field;
    r.T_steady_C = to_C(uncoupled.steady_sensor);
    r.t_steady_s = uncoupled.time_to_steady;
    r.coupling_dT_early_C = 0.0;
    return;
  }

  // ---- coupled: belt section + lumped pulleys, stepped together.
  const PulleyMaterial& steel = c.drive.pulley_material;
  std::vector<PulleyLump> pulleys;
  const double L = st.layout.length();
  for (std::size_t j = 0; j < c.drive.pulleys.size(); ++j) {
    const Pulley& p = c.drive.pulleys[j];
    const double w = p.face_width > 0 ? p.face_width : o.default_face_width;
    const double mass = p.mass > 0 ? p.mass : steel.density * units::pi * p.radius * p.radius * w;
    PulleyLump q;
    q.name = p.name;
    q.capacity = mass * steel.specific_heat;
    q.h_area = r.h_b * (2.0 * units::pi * p.radius * p.radius + 2.0 * units::pi * p.radius * w);
    q.fraction = st.layout.path.wraps[j].arc_length / L;
    q.heat_in = (1.0 - r.alpha) * r.losses.external[j];
    q.T = Ta;
    pulleys.push_back(q);
  }
  const double hc = o.contact_conductance;
  double phi_sum = 0.0;
  for (const auto& q : pulleys) phi_sum += q.fraction;
  const double h_flank = r.h_b + hc * phi_sum;
  auto flank_reference = [&] {
    double s = r.h_b * Ta;
    for (const auto& q : pulleys) s += hc * q.fraction * q.T;
    return s / h_flank;
  };
  auto coupled_loads = loads;
  for (auto& b : coupled_loads.boundaries)
    if (b.tag == "flanks") {
      b.heat_transfer_coeff = h_flank;
      b.reference_temperature = flank_reference();
    }
  thermal::SolverOptions so;
  so.time_step = o.time_step;
  thermal::HeatSolver solver(mesh, coupled_loads, so);
  const int flanks = mesh.tag_id("flanks");
  const double P = mesh.boundary_length(flanks);
  // ∮_flanks T ds of a nodal field (exact for P1/P2 edge interpolation).
  auto flank_integral = [&](const std::vector<double>& field) {
    double integral = 0.0;
    for (const auto& e : mesh.boundary_edges) {
      if (e.tag != flanks) continue;
      const double len = norm(mesh.nodes[e.nodes[1]] - mesh.nodes[e.nodes[0]]);
      if (e.nodes[2] < 0)
        integral += 0.5 * len * (field[e.nodes[0]] + field[e.nodes[1]]);
      else
        integral += len * (field[e.nodes[0]] + field[e.nodes[1]] + 4.0 * field[e.nodes[2]]) / 6.0;
    }
    return integral;
  };
  const Vec2 sensor = thermal::default_sensor_point(mesh);
  const auto loc = thermal::locate(mesh, sensor);
  std::vector<double> t{0.0}, tmax{solver.max_temperature()}, tmean{solver.mean_temperature()},
      tsens{thermal::evaluate(mesh, solver.temperature(), loc)};
  r.pulley_names.clear();
  r.pulley_T_C.assign(pulleys.size(), {to_C(Ta)});
  for (const auto& q : pulleys) r.pulley_names.push_back(q.name);
  const int num_steps = static_cast<int>(std::ceil(o.duration / o.time_step - 1e-9));
  const double dt = o.time_step;
  for (int n = 0; n < num_steps; ++n) {
    const double Tref = flank_reference();
    solver.set_reference_temperature("flanks", Tref);
    solver.step();
    const double belt_flank_T = flank_integral(solver.temperature());  // ∮ T ds at the new state [K m]
    for (std::size_t j = 0; j < pulleys.size(); ++j) {
      auto& q = pulleys[j];
      // Implicit Euler: C (T⁺ − T)/dt = Q_in − hA (T⁺ − Ta) − h_c φ L (P T⁺ − ∮T).
      const double a = q.capacity / dt + q.h_area + hc * q.fraction * L * P;
      const double b = q.capacity / dt * q.T + q.heat_in + q.h_area * Ta + hc * q.fraction * L * belt_flank_T;
      q.T = b / a;
      r.pulley_T_C[j].push_back(to_C(q.T));
    }
    t.push_back(solver.time());
    tmax.push_back(solver.max_temperature());
    tmean.push_back(solver.mean_temperature());
    tsens.push_back(thermal::evaluate(mesh, solver.temperature(), loc));
  }
  store(t, tmax, tmean, tsens);
  r.final_field_K = solver.temperature();

  // Coupled steady state. The belt's steady field is affine in the flank
  // reference temperature: T = A + x G with x = T_ref − T_a (two solves). Each
  // pulley's steady balance then gives T_j = c_j + d_j x, and T_ref's own
  // definition closes a scalar linear equation for x.
  solver.set_reference_temperature("flanks", Ta);
  const std::vector<double> fA = solver.solve_steady();
  solver.set_reference_temperature("flanks", Ta + 1.0);
  std::vector<double> fG = solver.solve_steady();
  for (std::size_t i = 0; i < fG.size(); ++i) fG[i] -= fA[i];
  const double IA = flank_integral(fA), IG = flank_integral(fG);
  double num = 0.0, den = h_flank;
  std::vector<double> cj(pulleys.size()), dj(pulleys.size());
  for (std::size_t j = 0; j < pulleys.size(); ++j) {
    const auto& q = pulleys[j];
    const double k = hc * q.fraction * L;
    const double denom = q.h_area + k * P;
    cj[j] = (q.heat_in + q.h_area * Ta + k * IA) / denom;
    dj[j] = k * IG / denom;
    num += hc * q.fraction * (cj[j] - Ta);
    den -= hc * q.fraction * dj[j];
  }
  const double x = num / den;
  std::vector<double> steady(fA.size());
  for (std::size_t i = 0; i < steady.size(); ++i) steady[i] = fA[i] + x * fG[i];
  r.steady_field_K = steady;
  r.T_steady_C = to_C(thermal::evaluate(mesh, steady, loc));
  r.t_steady_s = time_to_steady(r.time_s, r.T_sensor_C, to_C(Ta), r.T_steady_C);
  double d = 0.0;
  for (std::size_t i = 0; i < t.size() && i < uncoupled.times.size(); ++i)
    if (t[i] <= o.early_window + 1e-9)
      d = std::max(d, std::abs(tsens[i] - uncoupled.sensor_temperature[i]));
  r.coupling_dT_early_C = d;
}

void write_field(const std::string& path, const CaseResult& r) {
  if (!r.mesh || r.final_field_K.empty()) return;
  thermal::write_vtu(path, *r.mesh, r.final_field_K);
}

}  // namespace vbelt::cases::detail
