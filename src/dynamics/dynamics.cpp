// vbeltcore — belt-chain dynamics driver: setup from the drive and the
// operating point, CVODE (BDF + Newton + KLU with the exact sparse Jacobian)
// in one-step mode with contact-candidate refresh between internal steps,
// sampling, the hysteresis cycle counters (docs/model/losses.md), revolution averages
// and the steady-state test. Model equations: include/vbelt/dynamics/dynamics.hpp.
//
// Initial state: the static layout under the installed tension T_inst,
// belt at rest. T_inst by the case's tension meaning:
//   Installed   T_inst = T;
//   HubForce    T_inst such that |F_hub| on the tensioner pulley equals T;
//   SlackSpan   T_inst = length-weighted mean of the loaded span tensions
//               (slack span T, rising by M_j/r_j across each driven pulley j
//               in the direction of travel), i.e. the rest state whose loop
//               length equals that of the loaded running belt. The
//               tensioner spring is preloaded to balance the loaded hub
//               force of the effective tensions (slack span T, what loads
//               the pulleys), so in steady running the slack span carries
//               T + ρ_l V² in total (the centrifugal part comes out of the
//               belt's inertia), as in the quasi-static theory.
// Without a tensioner arm the centre distance is taken as set so that the
// belt carries T_inst (belt.pitch_length is not used then).
// Discretization: nodes equally spaced along the pitch path, radially seated
// on the wraps by the static contact deflection; the rest length l0 follows
// from the polygon length: N l0 (1 + T_inst/EA) = Σ chords.
#include "vbelt/dynamics/dynamics.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "dynamics/detail/chain_model.hpp"
#include "dynamics/detail/cycle_counter.hpp"
#include "dynamics/detail/reduced_newton.hpp"
#include "dynamics/detail/setup.hpp"
#include "dynamics/detail/wrms_norm.hpp"
#include "numerics/sundials.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/layout/layout.hpp"

namespace vbelt::dynamics {

namespace sun = numerics::sundials;

const char* to_string(SteadyStatus s) { return s == SteadyStatus::Settled ? "settled" : "not_settled"; }
const char* to_string(DynamicsMethod m) { return m == DynamicsMethod::Steady ? "steady" : "transient"; }
DynamicsMethod parse_dynamics_method(const std::string& s) {
  if (s == "transient") return DynamicsMethod::Transient;
  if (s == "steady") return DynamicsMethod::Steady;
  throw InvalidInput("dynamics method: got '" + s + "', allowed transient, steady");
}

namespace {

void check_range(bool ok, const std::string& field, double v, const std::string& range) {
  if (!ok) throw InvalidInput("DynamicsOptions." + field + ": got " + format_number(v) + ", allowed " + range);
}

}  // namespace

void DynamicsOptions::validate() const {
  check_range(num_nodes >= 20 && num_nodes <= 100000, "num_nodes", num_nodes, "[20, 100000]");
  check_range(rtol > 0 && rtol <= 1e-2, "rtol", rtol, "(0, 1e-2]");
  check_range(atol_position > 0 && atol_position <= 1e-3, "atol_position", atol_position, "(0, 1e-3] m");
  check_range(atol_velocity > 0 && atol_velocity <= 1.0, "atol_velocity", atol_velocity, "(0, 1] m/s");
  check_range(max_step > 0 && max_step <= 0.1, "max_step", max_step, "(0, 0.1] s");
  check_range(output_interval > 0 && output_interval <= 0.05, "output_interval", output_interval, "(0, 0.05] s");
  check_range(max_order >= 1 && max_order <= 5, "max_order", max_order, "[1, 5]");
  check_range(max_nonlin_iters >= 1 && max_nonlin_iters <= 50, "max_nonlin_iters", max_nonlin_iters, "[1, 50]");
  check_range(nonlin_conv_coef > 0 && nonlin_conv_coef <= 1, "nonlin_conv_coef", nonlin_conv_coef, "(0, 1]");
  check_range(lsetup_frequency >= 1, "lsetup_frequency", lsetup_frequency, ">= 1");
  check_range(jac_eval_frequency >= lsetup_frequency, "jac_eval_frequency", jac_eval_frequency, ">= lsetup_frequency");
  check_range(ramp_time > 0 && ramp_time <= 100, "ramp_time", ramp_time, "(0, 100] s");
  if (initial_loaded && !initial_spin)
    throw InvalidInput("dynamics options: initial_loaded = true needs initial_spin = true (the loaded "
                       "tension distribution is that of the running belt)");
  check_range(settle_time >= 0 && settle_time <= 10, "settle_time", settle_time, "[0, 10] s");
  check_range(max_revolutions >= 2 && max_revolutions <= 10000, "max_revolutions", max_revolutions,
              "[2, 10000]");
  check_range(min_revolutions >= 1 && min_revolutions < max_revolutions, "min_revolutions", min_revolutions,
              "[1, max_revolutions)");
  check_range(steady_tolerance > 0 && steady_tolerance < 1, "steady_tolerance", steady_tolerance, "(0, 1)");
  check_range(stiction_velocity <= 0 || stiction_velocity < 1.0, "stiction_velocity", stiction_velocity,
              "<= 0 (use the drive's) or (0, 1) m/s");
  check_range(arm_stiction_rate > 0 && arm_stiction_rate < 10, "arm_stiction_rate", arm_stiction_rate,
              "(0, 10) rad/s");
  check_range(contact_points >= 1 && contact_points <= 6, "contact_points", contact_points, "[1, 6]");
  check_range(contact_margin > 0 && contact_margin < 0.1, "contact_margin", contact_margin, "(0, 0.1) m");
  check_range(stop_stiffness > 0, "stop_stiffness", stop_stiffness, "> 0 N m/rad");
  check_range(stop_damping >= 0, "stop_damping", stop_damping, ">= 0 N m s/rad");
  check_range(wrap_margin_angle >= 0 && wrap_margin_angle < 3.14159, "wrap_margin_angle", wrap_margin_angle,
              "[0, pi) rad");
  check_range(reference_spacing >= 0, "reference_spacing", reference_spacing, ">= 0 m");
  check_range(hysteresis_eta0 >= 0 && hysteresis_eta0 < 2, "hysteresis_eta0", hysteresis_eta0, "[0, 2)");
  check_range(hysteresis_f0 > 0, "hysteresis_f0", hysteresis_f0, "> 0 Hz");
  check_range(std::abs(hysteresis_n) < 3, "hysteresis_n", hysteresis_n, "(-3, 3)");
  check_range(hysteresis_tension_eta < 2, "hysteresis_tension_eta", hysteresis_tension_eta, "< 2");
  check_range(curvature_threshold > 0, "curvature_threshold", curvature_threshold, "> 0 1/m");
  check_range(strain_threshold > 0, "strain_threshold", strain_threshold, "> 0");
  check_range(steady_max_iterations >= 1 && steady_max_iterations <= 100000, "steady_max_iterations",
              steady_max_iterations, "[1, 100000]");
  check_range(progress_interval >= 0, "progress_interval", progress_interval, ">= 0 s");
  check_range(steady_node_spacing == 0 || (steady_node_spacing >= 1e-4 && steady_node_spacing <= 0.1),
              "steady_node_spacing", steady_node_spacing, "0 (use num_nodes) or [1e-4, 0.1] m");
}

double hysteresis_loss_factor(const DynamicsOptions& o, double belt_speed, double belt_length) {
  const double f = std::abs(belt_speed) / belt_length;
  if (o.hysteresis_eta0 <= 0.0 || f <= 0.0) return 0.0;
  return o.hysteresis_eta0 * std::pow(f / o.hysteresis_f0, o.hysteresis_n);
}

OperatingPoint operating_point(const cases::Case& c) {
  OperatingPoint op;
  op.driving_speed = c.driving_speed;
  op.load_torque = c.load_torque;
  op.tension = c.tension;
  op.tension_meaning = c.tension_meaning;
  return op;
}

DynamicsResult simulate(const cases::Case& c, const DynamicsOptions& options) {
  return simulate(c.drive, operating_point(c), options);
}

double contact_decay_length(const Drive& drive, double T) {
  const auto& c = drive.contact;
  const double EI = drive.belt.bending_stiffness, e = c.exponent;
  const double l_ref = c.reference_spacing > 0 ? c.reference_spacing : drive.belt.pitch_length / 200.0;
  if (!(T > 0) || !(EI > 0) || !(c.stiffness > 0) || !(l_ref > 0)) return 0.0;
  const double k = c.stiffness / l_ref;  // per unit length [N/m^(1+e)]
  double shortest = std::numeric_limits<double>::max();
  for (const auto& p : drive.pulleys) {
    const double delta = std::pow(T / p.radius / k, 1.0 / e);
    const double kf = e * k * std::pow(delta, e - 1.0);  // foundation modulus [N/m²]
    const double lambda2 = (T + std::sqrt(T * T + 4.0 * EI * kf)) / (2.0 * EI);
    shortest = std::min(shortest, 1.0 / std::sqrt(lambda2));
  }
  return shortest;
}

namespace detail {
std::string resolution_note(const DynamicsResult& r) {
  if (!(r.contact_decay_length > 0) || r.node_spacing <= 2.0 * r.contact_decay_length) return "";
  std::ostringstream os;
  os.precision(3);
  os << "; note: the node spacing " << 1e3 * r.node_spacing << " mm exceeds twice the contact decay length "
     << 1e3 * r.contact_decay_length
     << " mm, so the wrap entries and exits are under-resolved and the external losses depend on N (more "
        "nodes, or method steady at a spacing of about the decay length)";
  return os.str();
}
}  // namespace detail

DynamicsResult run(const Drive& drive, const OperatingPoint& op, const DynamicsOptions& options) {
  return options.method == DynamicsMethod::Steady ? solve_steady(drive, op, options) : simulate(drive, op, options);
}
DynamicsResult run(const cases::Case& c, const DynamicsOptions& options) {
  return run(c.drive, operating_point(c), options);
}

losses::PowerLosses to_power_losses(const Drive& drive, const DynamicsResult& r) {
  losses::PowerLosses pl;
  pl.source = "dynamics";
  for (std::size_t j = 0; j < drive.pulleys.size(); ++j) {
    pl.pulley_names.push_back(drive.pulleys[j].name);
    pl.external.push_back(j < r.average.pulleys.size() ? r.average.pulleys[j].external_loss() : 0.0);
  }
  pl.internal = r.average.internal_loss();
  return pl;
}

namespace {

using detail::ChainModel;

// ---------------------------------------------------------------------------
// Setup

// Span tensions of the loaded running belt: slack span (leaving the driving
// pulley) at T, + M_j/r_j across each driven pulley in the travel direction.
std::vector<double> loaded_span_tensions(const Drive& drive, const OperatingPoint& op, double T) {
  const std::size_t np = drive.pulleys.size();
  std::size_t d = 0;
  for (std::size_t j = 0; j < np; ++j)
    if (drive.pulleys[j].role == PulleyRole::Driving) d = j;
  std::vector<double> span(np, T);  // span k runs from pulley k to k+1
  double t = T;
  for (std::size_t k = 1; k < np; ++k) {
    const std::size_t j = (d + k) % np;
    auto it = op.load_torque.find(drive.pulleys[j].name);
    if (it != op.load_torque.end()) t += it->second / drive.pulleys[j].radius;
    span[j] = t;
  }
  span[d] = T;
  return span;
}

double weighted_tension(const layout::Layout& lay, const std::vector<double>& span) {
  const std::size_t np = span.size();
  double s = 0.0;
  for (std::size_t k = 0; k < np; ++k) {
    s += lay.path.spans[k].length * span[k];
    const std::size_t prev = (k + np - 1) % np;
    s += lay.path.wraps[k].arc_length * 0.5 * (span[prev] + span[k]);
  }
  return s / lay.path.length;
}

Vec2 span_dir(const layout::Layout& lay, std::size_t k) { return lay.path.spans[k].direction; }

}  // namespace

namespace detail {
void setup_drive(const Drive& drive, const OperatingPoint& op, const DynamicsOptions& o, Setup& S) {
  const std::size_t np = drive.pulleys.size();
  const Belt& belt = drive.belt;
  std::size_t d = 0;
  for (std::size_t j = 0; j < np; ++j)
    if (drive.pulleys[j].role == PulleyRole::Driving) d = j;
  const double T = op.tension;
  const auto spans_loaded = loaded_span_tensions(drive, op, T);
  const bool arm = drive.tensioner.has_value();
  const std::size_t ja = arm ? drive.pulley_index(drive.tensioner->pulley) : 0;

  // 1. installed tension and the rest layout
  double T_inst = T;
  auto layout_at = [&](double tension) {
    if (arm) return layout::solve_tensioner(drive, layout::stretched_length(belt, tension)).layout;
    return layout::compute_layout(drive);
  };
  layout::Layout lay = layout_at(T);
  if (op.tension_meaning == cases::TensionMeaning::SlackSpan) {
    for (int it = 0; it < 3; ++it) {
      T_inst = weighted_tension(lay, spans_loaded);
      lay = layout_at(T_inst);
    }
  } else if (op.tension_meaning == cases::TensionMeaning::HubForce) {
    if (!arm) throw InvalidInput("tension meaning hub_force needs a tensioner arm in drive '" + drive.name + "'");
    for (int it = 0; it < 30; ++it) {
      const double per_newton = norm(layout::hub_force(lay, ja, 1.0));
      const double next = T / per_newton;
      const bool done = std::abs(next - T_inst) < 1e-9 * T;
      T_inst = next;
      lay = layout_at(T_inst);
      if (done) break;
    }
  }
  S.lay = lay;
  S.installed_tension = T_inst;
  S.belt_length = lay.path.length;

  // 2. model parameters
  ChainModel& m = S.model;
  const int N = o.num_nodes;
  m.num_nodes = N;
  m.axial_stiffness = belt.axial_stiffness;
  m.axial_damping = belt.axial_damping;
  const double l_ref = o.reference_spacing > 0 ? o.reference_spacing
                       : drive.contact.reference_spacing > 0 ? drive.contact.reference_spacing
                                                             : belt.pitch_length / 200.0;
  m.contact_exponent = drive.contact.exponent;
  m.damping_depth = drive.contact.damping_depth > 0 ? drive.contact.damping_depth : 1e-4;
  m.stiction_velocity = o.stiction_velocity > 0 ? o.stiction_velocity : drive.contact.stiction_velocity;
  require(m.stiction_velocity > 0, "stiction velocity must be > 0: got " + format_number(m.stiction_velocity) + " m/s");
  m.driving = static_cast<int>(d);
  m.driving_speed = op.driving_speed;
  m.settle_time = o.settle_time;
  m.ramp_time = o.ramp_time;
  const double V = op.driving_speed * drive.pulleys[d].radius;
  double r_min = std::numeric_limits<double>::max();
  for (std::size_t j = 0; j < np; ++j) {
    const Pulley& p = drive.pulleys[j];
    detail::PulleyModel pm;
    pm.name = p.name;
    pm.radius = p.radius;
    pm.inertia = p.inertia;
    pm.friction = p.groove == GrooveType::V ? drive.contact.friction_coefficient / std::sin(0.5 * p.groove_angle)
                                            : drive.contact.friction_coefficient;
    pm.sense = lay.path.wraps[j].sense;
    auto it = op.load_torque.find(p.name);
    pm.load_torque = it != op.load_torque.end() ? it->second : 0.0;
    pm.on_arm = arm && j == ja;
    pm.centre = lay.centres[j];
    pm.wrap_entry = lay.path.wraps[j].entry_polar_angle;
    pm.wrap_angle = lay.path.wraps[j].angle;
    m.pulleys.push_back(pm);
    r_min = std::min(r_min, p.radius);
  }
  m.set_contact_points(o.contact_points);
  m.wrap_margin = o.contact_on_wraps_only ? o.wrap_margin_angle : -1.0;
  m.contact_margin = std::max(o.contact_margin, std::pow(2.0 * V * o.max_step, 2) / (2.0 * r_min));

  // 3. nodes on the path. On a wrap the segments are tangent to the seated
  // circle (radius R − seat), so the nodes lie at (R − seat)/cos(φ/2),
  // φ = 2 atan(l/(2(R − seat))). Nodes are marched along the path at equal
  // chord length l (uniform strain, the static state), with l chosen so that
  // the N-th node closes the loop.
  const double L = lay.path.length;
  const double guess = L / N;
  {
    const double scale = guess / (1.0 + T_inst / belt.axial_stiffness) / l_ref;
    m.contact_stiffness = drive.contact.stiffness * scale;
    m.contact_damping = drive.contact.damping * scale;
  }
  // Seated radius ρ = R − seat of a piece of chord l on a pulley of radius R
  // under its share T l / R of the wrap pressure. Running at speed V the
  // belt's centripetal load ρ_l V² is carried by its tension, so the seat is
  // that of T − ρ_l V² (without it the belt would start too deep in the
  // grooves: ~10 µm on every wrap, i.e. +60 N of span tension on the
  // 4LZ-6A, which the heavily damped tensioner arm takes seconds to shed).
  auto seat_tension = [&](double T_local) {
    return o.initial_spin ? std::max(T_local - belt.linear_density * V * V, 0.05 * T_local) : T_local;
  };
  // Tension of the initial state at path position s: T_inst everywhere, or
  // with initial_loaded the loaded span tensions of the torque balance and,
  // on each wrap, the creep-theory profile: the incoming span's tension over
  // the adhesion arc, then a capstan change e^(μ'θ) over the slip arc
  // θ_s = ln(T_out/T_in)/μ' before the exit.
  const bool loaded = o.initial_spin && o.initial_loaded;
  double offset = 0.0;  // shifts the profile so that its mean is T_inst (the belt's length)
  // On a drive without tensioner the shift can make the slack span's start
  // tension negative under a large load (T_inst − ΔT/2 < 0; the running belt
  // is then held taut by its bending lift-off at the tangent points, which
  // the start does not know): the start tension is kept at ≥ 5 % of T_inst.
  auto profile = [&](const layout::PathPoint& pt) {  // the loaded profile before the shift
    if (!pt.on_pulley) return spans_loaded[pt.index];
    const std::size_t j = pt.index;
    const double Tin = spans_loaded[(j + np - 1) % np], Tout = spans_loaded[j];
    if (Tin == Tout) return Tin;
    const auto& w = lay.path.wraps[j];
    const Vec2 r = pt.position - lay.centres[j];
    const double two_pi = 2.0 * units::pi;
    double a = w.sense * (std::atan2(r.y, r.x) - w.entry_polar_angle);
    a -= two_pi * std::floor(a / two_pi);
    const double slip = std::min(w.angle, std::abs(std::log(Tout / Tin)) / m.pulleys[j].friction);
    const double start = w.angle - slip;
    if (a <= start) return Tin;
    return Tin * std::pow(Tout / Tin, std::min(1.0, (a - start) / slip));
  };
  auto tension_at = [&](const layout::PathPoint& pt) {
    return loaded ? std::max(profile(pt) + offset, 0.05 * T_inst) : T_inst;
  };
  if (loaded) {
    // The installed tension fixes the belt's length: the profile's mean over
    // the path must be T_inst (for a slack-span tension T_inst is already the
    // mean of the loaded spans, up to the wraps' creep profiles).
    const int samples = 4000;
    double mean = 0.0;
    for (int k = 0; k < samples; ++k) mean += tension_at(layout::point_at(lay, (k + 0.5) * lay.path.length / samples));
    offset = T_inst - mean / samples;
  }
  // chord under the local tension T for the chord l of the installed tension
  auto chord_for = [&](double T_local, double l) {
    return l * (1.0 + T_local / belt.axial_stiffness) / (1.0 + T_inst / belt.axial_stiffness);
  };
  auto seated_radius = [&](double R, double l, double T_local) {
    return R - std::pow(seat_tension(T_local) * l / R / m.contact_stiffness, 1.0 / m.contact_exponent);
  };
  // A node at path coordinate s and its chord to the previous node (for the
  // chord l of the installed tension); on a wrap the node sits at the vertex
  // of the seated polygon.
  struct NodeAt {
    Vec2 position;
    double chord;
  };
  auto node_at = [&](double s, double l) {
    const auto pt = layout::point_at(lay, s);
    const double T_local = tension_at(pt);
    const double lc = chord_for(T_local, l);
    if (!pt.on_pulley) return NodeAt{pt.position, lc};
    const std::size_t j = pt.index;
    const Vec2 c = lay.centres[j];
    const double R = drive.pulleys[j].radius;
    const double rho = seated_radius(R, lc, T_local);
    const double half = std::atan(0.5 * lc / rho);
    return NodeAt{c + (rho / std::cos(half) / R) * (pt.position - c), lc};
  };
  std::vector<double> arc(static_cast<std::size_t>(N) + 1);
  auto march = [&](double l) {
    arc[0] = 0.5 * guess;
    for (int i = 1; i <= N; ++i) {
      const double s0 = arc[static_cast<std::size_t>(i) - 1];
      const Vec2 x0 = node_at(s0, l).position;
      double lo = s0, hi = s0 + 2.0 * l;
      for (int it = 0; it < 50; ++it) {
        const double mid = 0.5 * (lo + hi);
        const NodeAt nd = node_at(mid, l);
        (norm(nd.position - x0) < nd.chord ? lo : hi) = mid;
      }
      arc[static_cast<std::size_t>(i)] = 0.5 * (lo + hi);
    }
    return arc[static_cast<std::size_t>(N)] - arc[0] - L;  // > 0: chord too long
  };
  double lo_l = 0.8 * guess, hi_l = 1.05 * guess;
  for (int it = 0; it < 50; ++it) {
    const double mid = 0.5 * (lo_l + hi_l);
    (march(mid) > 0 ? hi_l : lo_l) = mid;
  }
  const double chord = 0.5 * (lo_l + hi_l);
  const double gap = march(chord);
  std::vector<Vec2> pos(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i) pos[static_cast<std::size_t>(i)] = node_at(arc[static_cast<std::size_t>(i)], chord).position;
  // the N-th node must close the loop on the first one
  if (!(std::abs(gap) < 0.05 * chord))
    throw SolverError("initial placement: " + std::to_string(N) + " nodes do not close the loop of the belt path (gap " +
                          format_number(gap) + " m against a chord of " + format_number(chord) + " m)",
                      0.0, "check the tension and the load torques of the case, or start without initial_loaded");
  std::vector<layout::PathPoint> path_at(static_cast<std::size_t>(N));  // path point of each node
  for (int i = 0; i < N; ++i) path_at[static_cast<std::size_t>(i)] = layout::point_at(lay, arc[static_cast<std::size_t>(i)]);
  double l0 = chord / (1.0 + T_inst / belt.axial_stiffness);
  {
    const double scale = l0 / l_ref;
    m.contact_stiffness = drive.contact.stiffness * scale;
    m.contact_damping = drive.contact.damping * scale;
  }
  m.rest_length = l0;
  m.node_mass = belt.linear_density * l0;
  m.bending_stiffness = belt.bending_stiffness / l0;
  m.bending_damping = belt.bending_damping / l0;

  // 4. tensioner arm
  if (arm) {
    const Tensioner& t = *drive.tensioner;
    m.has_arm = true;
    m.arm_pulley = static_cast<int>(ja);
    m.pivot = t.pivot;
    m.arm_length = t.arm_length;
    m.arm_inertia = std::max(t.mass, 1e-3) * t.arm_length * t.arm_length;
    m.arm_stiffness = t.torsional_stiffness;
    m.arm_friction = o.tensioner_friction_torque >= 0 ? o.tensioner_friction_torque : t.friction_torque;
    m.arm_stiction_rate = o.arm_stiction_rate;
    m.arm_min = t.angle_min;
    m.arm_max = t.angle_max;
    m.stop_stiffness = o.stop_stiffness;
    m.stop_damping = o.stop_damping;
    m.arm_reference = *lay.tensioner_angle;
    // belt moment on the arm at the target state
    const std::size_t in = (ja + np - 1) % np;
    double T_in = T_inst, T_out = T_inst;
    if (op.tension_meaning == cases::TensionMeaning::SlackSpan) {
      // the spring holds the hub force of the effective (pulley-loading)
      // tensions T − ρ_l V²: the slack span's effective tension is T, its
      // running total T + ρ_l V² (as in the quasi-static theory)
      T_in = spans_loaded[in];
      T_out = spans_loaded[ja];
    }
    const Vec2 F = T_out * span_dir(lay, ja) - T_in * span_dir(lay, in);
    const double moment = cross(lay.centres[ja] - t.pivot, F);
    m.arm_preload = -moment;
  }
  m.finalize();

  // 5. initial state
  S.y0.assign(static_cast<std::size_t>(m.size()), 0.0);
  for (int i = 0; i < N; ++i) {
    S.y0[static_cast<std::size_t>(m.iq(i))] = pos[static_cast<std::size_t>(i)].x;
    S.y0[static_cast<std::size_t>(m.iq(i) + 1)] = pos[static_cast<std::size_t>(i)].y;
  }
  if (arm) S.y0[static_cast<std::size_t>(m.itheta())] = *lay.tensioner_angle;
  if (o.initial_spin) {
    // Belt already running, pulleys at the matching speeds; only the load
    // torques ramp. The polygon runs as it would in steady rolling without
    // creep: one node passes per angular pitch φ_j = 2 atan(l/(2ρ_j)) of
    // each pulley (ρ_j the seated radius), ν = Ω/φ_d nodes per second, so
    // ω_j = ν φ_j, span nodes move at ν l along the path and nodes on a
    // wrap rotate rigidly with their pulley. (Nodes moving at the
    // pitch-line speed instead slide on the wraps by ≈ V φ²/8 and launch
    // tension waves of ~100 N on the stiff belt.)
    // With initial_loaded each pulley runs with the belt of its adhesion
    // arc (the incoming span's chord), span nodes at ν times their chord,
    // and the load torques act from t = 0.
    m.settle_time = 0.0;
    m.spin_start = true;
    if (loaded) m.ramp_time = 0.0;
    std::vector<double> pitch(np);
    for (std::size_t j = 0; j < np; ++j) {
      const double T_in = loaded ? spans_loaded[(j + np - 1) % np] : T_inst;
      const double l_in = chord_for(T_in, chord);
      pitch[j] = 2.0 * std::atan(0.5 * l_in / seated_radius(drive.pulleys[j].radius, l_in, T_in));
    }
    const double nu = op.driving_speed / pitch[d];
    for (int i = 0; i < N; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const auto& pt = path_at[k];
      Vec2 v = (nu * chord_for(tension_at(pt), chord)) * pt.tangent;
      if (pt.on_pulley) {
        const double w = m.pulleys[pt.index].sense * nu * pitch[pt.index];
        const Vec2 r = pos[k] - lay.centres[pt.index];
        v = Vec2{-w * r.y, w * r.x};
      }
      S.y0[static_cast<std::size_t>(m.iu(i))] = v.x;
      S.y0[static_cast<std::size_t>(m.iu(i) + 1)] = v.y;
    }
    for (std::size_t j = 0; j < np; ++j) {
      const auto& pm = m.pulleys[j];
      if (pm.state >= 0) S.y0[static_cast<std::size_t>(pm.state)] = pm.sense * nu * pitch[j];
    }
  }

  // spans for the tension histories
  for (std::size_t k = 0; k < np; ++k) {
    const auto& sp = lay.path.spans[k];
    S.span_mid.push_back(0.5 * (sp.start + sp.end));
    S.span_start.push_back(sp.start);
    S.span_dir.push_back(sp.direction);
    S.span_len.push_back(sp.length);
    S.span_names.push_back(drive.pulleys[k].name + "->" + drive.pulleys[(k + 1) % np].name);
  }
}

}  // namespace detail

namespace {
using detail::CycleCounter;
using detail::Setup;

// ---------------------------------------------------------------------------
// CVODE callbacks: never let an exception cross the C frames (the guard
// keeps it; it is rethrown after CVode returns).
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct CallbackData {
  ChainModel* model = nullptr;
  double rhs_time = 0.0, jac_time = 0.0;
  std::vector<double> jac;        ///< last ∂f/∂y, in the model's CSC pattern
  detail::ReducedNewton* reduced = nullptr;
  double* s_values = nullptr;     ///< values of the reduced Newton matrix S
  long num_jac_evals = 0;
  sun::CallbackGuard guard;       ///< keeps what the callbacks throw
};

int rhs_cb(realtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* cb = static_cast<CallbackData*>(user);
  const auto t0 = Clock::now();
  const int r = cb->guard([&] {
    const double* yv = N_VGetArrayPointer(y);
    const int n = cb->model->dynamic_size();
    for (int k = 0; k < n; ++k)
      if (!std::isfinite(yv[k])) return 1;  // recoverable: CVODE cuts the step
    cb->model->rhs(t, yv, N_VGetArrayPointer(ydot));
    return 0;
  });
  if (r == 0) cb->rhs_time += seconds_since(t0);
  return r;
}

// Linear-system callback (CVodeSetLinSysFn): re-evaluates the Jacobian only
// when CVODE asks for it (jok false) and assembles the Newton matrix reduced
// to the velocities, S = I − γ C − γ² K E (reduced_newton.hpp), in one pass
// over the saved Jacobian. CVODE's own matrix A is not used: the linear
// solver below works on S. (CVODE's default would zero A, copy the saved
// Jacobian into it and add the identity on every setup, and factor the full
// system.)
int linsys_cb(realtype t, N_Vector y, N_Vector, SUNMatrix, booleantype jok, booleantype* jcur, realtype gamma,
              void* user, N_Vector, N_Vector, N_Vector) {
  auto* cb = static_cast<CallbackData*>(user);
  return cb->guard([&] {
    const ChainModel& m = *cb->model;
    if (cb->jac.empty()) {
      cb->jac.assign(static_cast<std::size_t>(m.nnz()), 0.0);
      jok = SUNFALSE;
    }
    if (!jok) {
      const auto t0 = Clock::now();
      m.jacobian(t, N_VGetArrayPointer(y), cb->jac.data());
      cb->jac_time += seconds_since(t0);
      ++cb->num_jac_evals;
      *jcur = SUNTRUE;
    } else {
      *jcur = SUNFALSE;
    }
    cb->reduced->assemble(gamma, cb->jac.data(), cb->s_values);
  });
}

// The linear solver CVODE sees: solves M x = b through the reduced system
// S x_U = b_U + γ K b_P with KLU (S assembled by linsys_cb), and measures
// its setup (factorization) and solve time.
struct ReducedSolverContent {
  SUNLinearSolver klu = nullptr;  ///< KLU on S
  SUNMatrix S = nullptr;
  N_Vector xr = nullptr, br = nullptr;  ///< reduced solution and right-hand side
  detail::ReducedNewton* reduced = nullptr;
  double time = 0.0;
};
ReducedSolverContent* content(SUNLinearSolver LS) { return static_cast<ReducedSolverContent*>(LS->content); }
SUNLinearSolver_Type reduced_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID reduced_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int reduced_init(SUNLinearSolver LS) { return SUNLinSolInitialize(content(LS)->klu); }
int reduced_setup(SUNLinearSolver LS, SUNMatrix) {
  auto* c = content(LS);
  const auto t0 = Clock::now();
  const int r = SUNLinSolSetup(c->klu, c->S);
  c->time += seconds_since(t0);
  return r;
}
int reduced_solve(SUNLinearSolver LS, SUNMatrix, N_Vector x, N_Vector b, realtype tol) {
  auto* c = content(LS);
  const auto t0 = Clock::now();
  const double* bv = N_VGetArrayPointer(b);
  c->reduced->reduce(bv, N_VGetArrayPointer(c->br));
  const int r = SUNLinSolSolve(c->klu, c->S, c->xr, c->br, tol);
  if (r == 0) c->reduced->expand(bv, N_VGetArrayPointer(c->xr), N_VGetArrayPointer(x));
  c->time += seconds_since(t0);
  return r;
}
sunindextype reduced_lastflag(SUNLinearSolver LS) { return SUNLinSolLastFlag(content(LS)->klu); }
int reduced_free(SUNLinearSolver LS) {
  if (!LS) return 0;
  LS->content = nullptr;  // owned by the caller
  SUNLinSolFreeEmpty(LS);
  return 0;
}

struct RevolutionSums {
  std::vector<double> tension, speed, slip;
  double arm_angle = 0.0, arm_force = 0.0;
  int samples = 0;
  void reset(std::size_t ns, std::size_t np) {
    tension.assign(ns, 0.0);
    speed.assign(np, 0.0);
    slip.assign(np, 0.0);
    arm_angle = arm_force = 0.0;
    samples = 0;
  }
};

struct Snapshot {
  double t = 0.0;
  std::vector<double> quad;
  double energy = 0.0;
  double w_bend = 0.0, w_tension = 0.0;
};

double rel_change(double a, double b, double floor) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), floor});
}

}  // namespace

namespace detail {
void check_operating_point(const Drive& drive, const OperatingPoint& op) {
  drive.validate();
  require(op.driving_speed > 0 && std::isfinite(op.driving_speed),
          "driving speed must be > 0: got " + format_number(op.driving_speed) + " rad/s");
  require(op.tension > 0 && std::isfinite(op.tension), "tension must be > 0: got " + format_number(op.tension) + " N");
  for (const auto& [name, torque] : op.load_torque) {
    const auto& p = drive.pulleys[drive.pulley_index(name)];
    require(std::isfinite(torque) && torque >= 0,
            "load torque on '" + name + "' must be >= 0: got " + format_number(torque) + " N m");
    require(torque == 0 || p.role == PulleyRole::Driven,
            "load torque on '" + name + "': only driven pulleys carry a load (role " + to_string(p.role) + ")");
  }
}

// span tension: mean axial force of the elements that lie along the middle
// half of the span (midpoint within 5 mm of its line, direction within 10°
// of its direction: a span that passes close to another, as tensioner →
// driven2 past driven1 → driving on the 4LZ-6A, must not mix in the other's
// elements), else the element nearest to its middle
double span_tension(const Setup& S, const double* yv, std::size_t k) {
  const ChainModel& m = S.model;
  const int N = m.num_nodes;
  const Vec2 a0 = S.span_start[k], dir = S.span_dir[k];
  const double len = S.span_len[k];
  double sum = 0.0;
  int cnt = 0;
  int best = 0;
  double bd = std::numeric_limits<double>::max();
  for (int i = 0; i < N; ++i) {
    const int b = (i + 1) % N;
    const Vec2 mid{0.5 * (yv[m.iq(i)] + yv[m.iq(b)]), 0.5 * (yv[m.iq(i) + 1] + yv[m.iq(b) + 1])};
    const Vec2 rel = mid - a0;
    const double along = dot(rel, dir), off = std::abs(cross(dir, rel));
    const Vec2 d{yv[m.iq(b)] - yv[m.iq(i)], yv[m.iq(b) + 1] - yv[m.iq(i) + 1]};
    const bool aligned = dot(d, dir) > 0.985 * norm(d);  // cos 10°
    if (aligned && off < 5e-3 && along > 0.25 * len && along < 0.75 * len) {
      sum += m.element_tension(yv, i);
      ++cnt;
    }
    const double dd = std::abs(along - 0.5 * len) + off;
    if (dd < bd) {
      bd = dd;
      best = i;
    }
  }
  return cnt > 0 ? sum / cnt : m.element_tension(yv, best);
}

double energy_residual(const CycleAverages& a) {
  double mech = a.output_power() + a.axial_damper_loss + a.bending_damper_loss + a.arm_loss + a.energy_rate;
  for (const auto& p : a.pulleys) mech += p.external_loss();
  return a.input_power - mech;
}

void fill_belt_state(ChainModel& m, double t, const double* ys, BeltState& b) {
  const int N = m.num_nodes;
  b = BeltState{};
  b.time = t;
  for (int i = 0; i < N; ++i) {
    b.x.push_back(ys[m.iq(i)]);
    b.y.push_back(ys[m.iq(i) + 1]);
    b.vx.push_back(ys[m.iu(i)]);
    b.vy.push_back(ys[m.iu(i) + 1]);
    b.tension.push_back(m.element_tension(ys, i));
    b.curvature.push_back(m.node_curvature(ys, i));
  }
  m.update_candidates(ys);
  m.contact_state(t, ys, b.contact_pulley, b.normal_force, b.friction_force, b.slip_velocity);
  for (std::size_t j = 0; j < m.pulleys.size(); ++j)
    b.pulley_speed.push_back(std::abs(m.omega(static_cast<int>(j), t, ys)));
  if (m.has_arm) b.tensioner_angle = ys[m.itheta()];
}
}  // namespace detail

// ---------------------------------------------------------------------------
DynamicsResult simulate(const Drive& drive, const OperatingPoint& op, const DynamicsOptions& o) {
  const auto wall0 = Clock::now();
  o.validate();
  detail::check_operating_point(drive, op);

  Setup S;
  detail::setup_drive(drive, op, o, S);
  ChainModel& m = S.model;
  const std::size_t np = m.pulleys.size();
  const std::size_t ns = S.span_mid.size();
  const int N = m.num_nodes;
  const int n = m.size();

  DynamicsResult res;
  res.span_names = S.span_names;
  res.installed_tension = S.installed_tension;
  res.node_spacing = m.rest_length;
  res.contact_decay_length = contact_decay_length(drive, S.installed_tension);
  const double r_d = m.pulleys[static_cast<std::size_t>(m.driving)].radius;
  res.belt_speed = op.driving_speed * r_d;
  res.revolution_period = S.belt_length / res.belt_speed;
  const double eta = hysteresis_loss_factor(o, res.belt_speed, S.belt_length);
  const double eta_t = o.hysteresis_tension_eta >= 0 ? o.hysteresis_tension_eta : eta;

  // ---- SUNDIALS objects (RAII; context declared first, freed last) --------
  auto ctx = sun::make_context();
  sun::VectorPtr y(N_VNew_Serial(n, *ctx));
  sun::VectorPtr atol(N_VNew_Serial(n, *ctx));
  sun::VectorPtr ysample(N_VNew_Serial(n, *ctx));
  if (!y || !atol || !ysample) throw SolverError("N_VNew_Serial failed", 0.0, "out of memory?");
  // CVODE's clones of y inherit this norm (N_VClone copies the operations).
  y->ops->nvwrmsnorm = detail::wrms_norm;
  std::copy(S.y0.begin(), S.y0.end(), N_VGetArrayPointer(y.get()));
  double* av = N_VGetArrayPointer(atol.get());
  for (int k = 0; k < n; ++k) av[k] = o.atol_velocity;
  for (int k = 0; k < 2 * N; ++k) av[k] = o.atol_position;
  if (m.has_arm) av[m.itheta()] = o.atol_position / m.arm_length;
  for (int k = m.iquad(); k < n; ++k) av[k] = 1e12;  // energy integrals: no error control
  m.update_candidates(S.y0.data());

  CallbackData cb;
  cb.model = &m;
  // CVODE's matrix (required by its direct-solver interface, not filled:
  // the solver works on the reduced matrix S)
  sun::MatrixPtr A(SUNSparseMatrix(n, n, m.nnz(), CSC_MAT, *ctx));
  detail::ReducedNewton reduced(m);
  const int nu = reduced.size();
  sun::MatrixPtr Smat(SUNSparseMatrix(nu, nu, static_cast<sunindextype>(reduced.row_idx.size()), CSC_MAT, *ctx));
  sun::VectorPtr xr(N_VNew_Serial(nu, *ctx)), br(N_VNew_Serial(nu, *ctx));
  if (!A || !Smat || !xr || !br) throw SolverError("SUNSparseMatrix/N_VNew_Serial failed", 0.0, "out of memory?");
  {
    sunindextype* colptr = SUNSparseMatrix_IndexPointers(Smat.get());
    sunindextype* rowval = SUNSparseMatrix_IndexValues(Smat.get());
    for (std::size_t k = 0; k < reduced.col_ptr.size(); ++k) colptr[k] = static_cast<sunindextype>(reduced.col_ptr[k]);
    for (std::size_t k = 0; k < reduced.row_idx.size(); ++k) rowval[k] = static_cast<sunindextype>(reduced.row_idx[k]);
  }
  cb.reduced = &reduced;
  cb.s_values = SUNSparseMatrix_Data(Smat.get());
  sun::SolverPtr klu(SUNLinSol_KLU(xr.get(), Smat.get(), *ctx));
  if (!klu) throw SolverError("SUNLinSol_KLU failed", 0.0, "out of memory?");
  // AMD ordering (SUNDIALS defaults to COLAMD): on the 40-node test chain
  // COLAMD's factors have 2.6× the fill and need 10× the flops of AMD's; at
  // 200 nodes the two are equal (5.8 k non-zeros in L, 1.5e5 flops).
  if (SUNLinSol_KLUSetOrdering(klu.get(), 0) != 0)
    throw SolverError("SUNLinSol_KLUSetOrdering failed", 0.0, "check the SUNDIALS KLU installation");
  ReducedSolverContent solver;
  solver.klu = klu.get();
  solver.S = Smat.get();
  solver.xr = xr.get();
  solver.br = br.get();
  solver.reduced = &reduced;
  sun::SolverPtr LS(SUNLinSolNewEmpty(*ctx));
  if (!LS) throw SolverError("SUNLinSolNewEmpty failed", 0.0, "out of memory?");
  LS->content = &solver;
  LS->ops->gettype = reduced_type;
  LS->ops->getid = reduced_id;
  LS->ops->initialize = reduced_init;
  LS->ops->setup = reduced_setup;
  LS->ops->solve = reduced_solve;
  LS->ops->lastflag = reduced_lastflag;
  LS->ops->free = reduced_free;
  // CVODE memory is declared after the matrix and the solvers, so it is
  // freed before them.
  sun::CvodePtr cvode(CVodeCreate(CV_BDF, *ctx));
  if (!cvode) throw SolverError("CVodeCreate failed", 0.0, "out of memory?");
  void* mem = cvode.get();
  sun::check(sun::Solver::Cvode, CVodeInit(mem, rhs_cb, 0.0, y.get()), "CVodeInit", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSVtolerances(mem, o.rtol, atol.get()), "CVodeSVtolerances", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetUserData(mem, &cb), "CVodeSetUserData", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetLinearSolver(mem, LS.get(), A.get()), "CVodeSetLinearSolver", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetLinSysFn(mem, linsys_cb), "CVodeSetLinSysFn", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetMaxStep(mem, o.max_step), "CVodeSetMaxStep", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetMaxNumSteps(mem, 100000), "CVodeSetMaxNumSteps", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetStabLimDet(mem, SUNTRUE), "CVodeSetStabLimDet", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetInitStep(mem, 1e-6), "CVodeSetInitStep", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetMaxNonlinIters(mem, o.max_nonlin_iters), "CVodeSetMaxNonlinIters", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetNonlinConvCoef(mem, o.nonlin_conv_coef), "CVodeSetNonlinConvCoef", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetMaxOrd(mem, o.max_order), "CVodeSetMaxOrd", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetLSetupFrequency(mem, o.lsetup_frequency), "CVodeSetLSetupFrequency", 0.0);
  sun::check(sun::Solver::Cvode, CVodeSetJacEvalFrequency(mem, o.jac_eval_frequency), "CVodeSetJacEvalFrequency", 0.0);

  // ---- sampling grid aligned to whole revolutions -------------------------
  const double T_rev = res.revolution_period;
  const int per_rev = std::max(4, static_cast<int>(std::ceil(T_rev / o.output_interval)));
  const double dt = T_rev / per_rev;
  const double t_ramped = m.settle_time + m.ramp_time;  // (the setup zeroes what the start skips)
  const long i0 = static_cast<long>(std::ceil(t_ramped / dt - 1e-9));
  // generous end: the belt's actual speed differs from the nominal one
  const long i_end = i0 + static_cast<long>(1.5 * (o.max_revolutions + 1)) * per_rev;
  const double t_end = i_end * dt;
  sun::check(sun::Solver::Cvode, CVodeSetStopTime(mem, t_end), "CVodeSetStopTime", 0.0);

  CycleCounter curv, strain;
  curv.init(static_cast<std::size_t>(N), o.curvature_threshold);
  strain.init(static_cast<std::size_t>(N), o.strain_threshold);
  double w_bend = 0.0, w_tension = 0.0;  // accumulated hysteresis energy [J]
  const double EI = drive.belt.bending_stiffness, EA = drive.belt.axial_stiffness;

  auto nearest_element = [&](const double* yv, std::size_t k) {
    int best = 0;
    double bd = std::numeric_limits<double>::max();
    for (int i = 0; i < N; ++i) {
      const int b = (i + 1) % N;
      const double mx = 0.5 * (yv[m.iq(i)] + yv[m.iq(b)]) - S.span_mid[k].x;
      const double my = 0.5 * (yv[m.iq(i) + 1] + yv[m.iq(b) + 1]) - S.span_mid[k].y;
      const double dd = mx * mx + my * my;
      if (dd < bd) {
        bd = dd;
        best = i;
      }
    }
    return best;
  };
  TimeHistory& H = res.history;
  if (o.record_histories) {
    H.span_tension.assign(ns, {});
    H.pulley_speed.assign(np, {});
    H.slip.assign(np, {});
  }
  RevolutionSums sums;
  sums.reset(ns, np);
  std::vector<Snapshot> marks;  // revolution boundaries
  std::vector<CycleAverages> revs;
  DynamicsReport& rep = res.report;
  int settled_at = -1;
  double settle_change = 0.0;
  bool finished = false;

  auto make_average = [&](const Snapshot& s0, const Snapshot& s1, const RevolutionSums& rs) {
    CycleAverages a;
    const double T = s1.t - s0.t;
    a.period = T;
    auto q = [&](int k) { return (s1.quad[static_cast<std::size_t>(k)] - s0.quad[static_cast<std::size_t>(k)]) / T; };
    a.input_power = q(0);
    a.pulleys.resize(np);
    for (std::size_t j = 0; j < np; ++j) {
      auto& p = a.pulleys[j];
      p.name = m.pulleys[j].name;
      p.friction_loss = q(1 + static_cast<int>(j));
      p.contact_damping_loss = q(1 + static_cast<int>(np + j));
      p.output_power = q(1 + static_cast<int>(2 * np + j));
      p.torque = q(1 + static_cast<int>(3 * np + j));
      p.speed = rs.speed[j] / rs.samples;
      p.slip = rs.slip[j] / rs.samples;
    }
    a.axial_damper_loss = q(1 + static_cast<int>(4 * np));
    a.bending_damper_loss = q(2 + static_cast<int>(4 * np));
    a.arm_loss = q(3 + static_cast<int>(4 * np));
    a.bending_hysteresis_loss = (s1.w_bend - s0.w_bend) / T;
    a.tension_hysteresis_loss = (s1.w_tension - s0.w_tension) / T;
    a.energy_rate = (s1.energy - s0.energy) / T;
    a.energy_start = s0.energy;
    a.energy_end = s1.energy;
    a.span_tension.resize(ns);
    for (std::size_t k = 0; k < ns; ++k) a.span_tension[k] = rs.tension[k] / rs.samples;
    a.tensioner_angle = rs.arm_angle / rs.samples;
    a.tensioner_force = rs.arm_force / rs.samples;
    a.loss_factor = eta;
    a.energy_residual = detail::energy_residual(a);
    return a;
  };
  auto change = [&](const CycleAverages& a, const CycleAverages& b) {
    const double loss_scale = std::max(1.0, a.external_loss() + a.internal_loss());
    double c = rel_change(a.input_power, b.input_power, loss_scale);
    for (std::size_t k = 0; k < ns; ++k)
      c = std::max(c, rel_change(a.span_tension[k], b.span_tension[k], S.installed_tension));
    for (std::size_t j = 0; j < np; ++j)
      c = std::max(c, rel_change(a.pulleys[j].external_loss(), b.pulleys[j].external_loss(), 0.02 * loss_scale));
    c = std::max(c, rel_change(a.internal_loss(), b.internal_loss(), 0.02 * loss_scale));
    return c;
  };

  long passages = 0, passages_at_mark = 0;
  std::vector<double> last_sample;
  double last_sample_time = 0.0;
  int prev_ref = -1;
  auto process_sample = [&](long i, const double* yv) {
    const double t = i * dt;
    // hysteresis counters
    const double sb = curv.update(static_cast<std::size_t>(N), [&](std::size_t k) {
      return m.node_curvature(yv, static_cast<int>(k));
    });
    const double st = strain.update(static_cast<std::size_t>(N), [&](std::size_t k) {
      return m.element_strain(yv, static_cast<int>(k));
    });
    w_bend += 0.5 * units::pi * eta * EI * m.rest_length * sb;
    w_tension += 0.5 * units::pi * eta_t * EA * m.rest_length * st;
    // sampled quantities
    const double wd = std::abs(m.driving_omega(t));
    std::vector<double> tens(ns), speed(np), slip(np);
    for (std::size_t k = 0; k < ns; ++k) tens[k] = detail::span_tension(S, yv, k);
    for (std::size_t j = 0; j < np; ++j) {
      speed[j] = std::abs(m.omega(static_cast<int>(j), t, yv));
      slip[j] = wd > 0 ? 1.0 - speed[j] * m.pulleys[j].radius / (wd * r_d) : 0.0;
    }
    const int ref = nearest_element(yv, 0);  // element at mid-span of span 0
    double arm_angle = 0.0, arm_force = 0.0;
    if (m.has_arm) {
      arm_angle = yv[m.itheta()];
      arm_force = norm(m.pulley_force(yv, m.arm_pulley, t));
    }
    if (o.record_histories) {
      H.time.push_back(t);
      for (std::size_t k = 0; k < ns; ++k) H.span_tension[k].push_back(tens[k]);
      for (std::size_t j = 0; j < np; ++j) {
        H.pulley_speed[j].push_back(speed[j]);
        H.slip[j].push_back(slip[j]);
      }
      if (m.has_arm) {
        H.tensioner_angle.push_back(arm_angle);
        H.tensioner_force.push_back(arm_force);
      }
      detail::PowerTerms pw;
      m.powers(t, yv, pw);
      H.input_power.push_back(pw.input);
      H.belt_speed.push_back(dot(Vec2{yv[m.iu(ref)], yv[m.iu(ref) + 1]}, S.span_dir[0]));
    }
    if (i > i0) {
      for (std::size_t k = 0; k < ns; ++k) sums.tension[k] += tens[k];
      for (std::size_t j = 0; j < np; ++j) {
        sums.speed[j] += speed[j];
        sums.slip[j] += slip[j];
      }
      sums.arm_angle += arm_angle;
      sums.arm_force += arm_force;
      ++sums.samples;
    }
    // Whole belt revolutions are counted by node passages at a reference
    // point (mid-span of span 0): N passages bring the node pattern back to
    // where it was, so cycle averages carry no beat with the node passing.
    {
      if (prev_ref >= 0 && ref != prev_ref) {
        const int back = ((prev_ref - ref) % N + N) % N;  // elements passed in the travel direction
        passages += back <= N / 2 ? back : back - N;
      }
      prev_ref = ref;
    }
    last_sample.assign(yv, yv + n);
    last_sample_time = t;
    const bool boundary = i >= i0 && (marks.empty() || passages - passages_at_mark >= N);
    if (boundary) {
      passages_at_mark = marks.empty() ? passages : passages_at_mark + N;
      Snapshot s;
      s.t = t;
      s.quad.assign(yv + m.iquad(), yv + n);
      s.energy = m.energy(t, yv);
      s.w_bend = w_bend;
      s.w_tension = w_tension;
      marks.push_back(s);
      if (marks.size() >= 2) {
        revs.push_back(make_average(marks[marks.size() - 2], marks.back(), sums));
        sums.reset(ns, np);
        const int r = static_cast<int>(revs.size());
        rep.revolutions = r;
        if (r >= 2) rep.max_relative_change = change(revs[revs.size() - 1], revs[revs.size() - 2]);
        if (settled_at < 0 && r >= std::max(2, o.min_revolutions) && rep.max_relative_change < o.steady_tolerance) {
          settled_at = r;
          settle_change = rep.max_relative_change;
        }
        if (settled_at >= 0 && r >= settled_at + 1) finished = true;
        // settled at the cap: still average over one more revolution
        if (r >= o.max_revolutions && settled_at < 0) finished = true;
      }
    }
  };

  // ---- integration loop ---------------------------------------------------
  double t = 0.0;
  long next = 0;
  double* ys = N_VGetArrayPointer(ysample.get());
  process_sample(next++, S.y0.data());
  const std::string hint =
      "try a smaller max_step, a larger stiction_velocity, looser rtol/atol, or fewer nodes";
  // progress: simulated time against that of max_revolutions at the nominal speed
  ProgressThrottle throttle(o.progress, o.progress_interval);
  const double t_nominal_end = t_ramped + (o.max_revolutions + 1) * T_rev;
  while (!finished) {
    const int flag = CVode(mem, t_end, y.get(), &t, CV_ONE_STEP);
    cb.guard.rethrow(flag);
    if (flag < 0)
      throw sun::make_error(sun::Solver::Cvode, "CVode", flag, t, hint,
                            " after " + std::to_string(rep.revolutions) + " revolutions");
    m.refresh_candidates(N_VGetArrayPointer(y.get()));
    if (throttle.due()) {
      ProgressInfo info;
      info.stage = "dynamics";
      info.current = t;
      info.target = t_nominal_end;
      info.unit = "s";
      char buf[160];
      if (rep.revolutions >= 2)
        std::snprintf(buf, sizeof buf, "t = %.3f s simulated (at most %.3f s), %d revolutions of at most %d, change %.3g",
                      t, t_nominal_end, rep.revolutions, o.max_revolutions, rep.max_relative_change);
      else
        std::snprintf(buf, sizeof buf, "t = %.3f s simulated (at most %.3f s), %d revolutions of at most %d", t,
                      t_nominal_end, rep.revolutions, o.max_revolutions);
      info.text = buf;
      throttle.report(info);
    }
    while (!finished && next <= i_end && next * dt <= t + 1e-12) {
      sun::check(sun::Solver::Cvode, CVodeGetDky(mem, next * dt, 0, ysample.get()), "CVodeGetDky", t, hint);
      process_sample(next, ys);
      ++next;
    }
    if (flag == CV_TSTOP_RETURN || next > i_end) break;
  }

  // ---- report --------------------------------------------------------------
  sun::check(sun::Solver::Cvode, CVodeGetNumSteps(mem, &rep.num_steps), "CVodeGetNumSteps", t);
  sun::check(sun::Solver::Cvode, CVodeGetNumRhsEvals(mem, &rep.num_rhs_evals), "CVodeGetNumRhsEvals", t);
  rep.num_jac_evals = cb.num_jac_evals;
  sun::check(sun::Solver::Cvode, CVodeGetNumLinSolvSetups(mem, &rep.num_lin_setups), "CVodeGetNumLinSolvSetups", t);
  sun::check(sun::Solver::Cvode, CVodeGetNumNonlinSolvIters(mem, &rep.num_nonlin_iters), "CVodeGetNumNonlinSolvIters", t);
  sun::check(sun::Solver::Cvode, CVodeGetNumNonlinSolvConvFails(mem, &rep.num_nonlin_conv_fails),
                      "CVodeGetNumNonlinSolvConvFails", t);
  sun::check(sun::Solver::Cvode, CVodeGetNumErrTestFails(mem, &rep.num_err_test_fails), "CVodeGetNumErrTestFails", t);
  rep.time_reached = t;
  rep.rhs_time = cb.rhs_time;
  rep.jacobian_time = cb.jac_time;
  rep.linear_solve_time = solver.time;
  bool partial = false;
  if (revs.empty()) {
    // Not even one whole revolution (belt stalled by gross slip, or a
    // revolution longer than the time allowed): average what was reached.
    if (marks.empty() || !(last_sample_time > marks.front().t) || sums.samples == 0)
      throw SolverError("dynamics ended before the averaging started", t, "raise max_revolutions");
    Snapshot s;
    s.t = last_sample_time;
    s.quad.assign(last_sample.begin() + m.iquad(), last_sample.end());
    s.energy = m.energy(s.t, last_sample.data());
    s.w_bend = w_bend;
    s.w_tension = w_tension;
    revs.push_back(make_average(marks.front(), s, sums));
    partial = true;
  }
  res.average = revs.back();
  if (!last_sample.empty()) {
    detail::fill_belt_state(m, last_sample_time, last_sample.data(), res.final_state);
  }
  std::ostringstream msg;
  if (partial) {
    rep.status = SteadyStatus::NotSettled;
    msg << "no whole belt revolution after the ramp: " << (passages - passages_at_mark) << " of " << N
        << " node passages at the reference point in " << (last_sample_time - marks.front().t)
        << " s (gross slip or stalled belt?); averages are over that time";
  } else if (settled_at >= 0) {
    rep.status = SteadyStatus::Settled;
    msg << "settled after " << settled_at << " revolutions (change " << settle_change
        << "); reported averages are those of revolution " << rep.revolutions << " (change "
        << rep.max_relative_change << ")";
  } else {
    rep.status = SteadyStatus::NotSettled;
    msg << "not settled after " << rep.revolutions << " revolutions: last change between revolutions "
        << rep.max_relative_change << " > tolerance " << o.steady_tolerance
        << "; averages are those of the last revolution";
  }
  if (!partial && marks.size() >= 2) {
    // a revolution much longer than the nominal one means the belt does
    // not follow the driving pulley: gross slip
    const double period = (marks.back().t - marks.front().t) / static_cast<double>(marks.size() - 1);
    if (period > 1.2 * T_rev)
      msg << "; a belt revolution takes " << period << " s against the nominal " << T_rev
          << " s: the belt slips grossly on the driving pulley (load above the friction capacity)";
  }
  rep.message = msg.str() + detail::resolution_note(res);
  rep.wall_time = seconds_since(wall0);
  return res;
}

}  // namespace vbelt::dynamics
