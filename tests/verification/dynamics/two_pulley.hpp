// Two-pulley test drives for the dynamics tests (built in code, SI units).
#pragma once

#include <cmath>
#include <string>

#include "vbelt/core/units.hpp"
#include "vbelt/dynamics/dynamics.hpp"
#include "vbelt/layout/drive.hpp"

#include "../../support/table2_belt.hpp"

namespace vbelt::testing {

/// Driving pulley at the origin, driven pulley at (C, 0), both V-grooved
/// (38°), belt counter-clockwise. Table II belt values unless changed.
inline Drive two_pulley_drive(double radius = 0.05, double centre_distance = 0.3, double mu = 0.3) {
  Drive d;
  d.name = "two-pulley test drive";
  Pulley a;
  a.name = "driving";
  a.role = PulleyRole::Driving;
  a.radius = radius;
  a.centre = {0.0, 0.0};
  a.inertia = 0.01;
  a.groove = GrooveType::V;
  a.groove_angle = units::deg(38.0);
  Pulley b = a;
  b.name = "driven";
  b.role = PulleyRole::Driven;
  b.centre = {centre_distance, 0.0};
  d.pulleys = {a, b};
  d.travel_sense = 1;
  d.belt.pitch_length = 2 * centre_distance + 2 * units::pi * radius;
  test_support::set_table2_mechanics(d.belt);
  d.belt.axial_damping = 12.0;
  d.belt.bending_damping = 1e-4;
  d.contact.stiffness = 4000.0 * std::pow(1000.0, 1.5);  // 4000 N/mm^1.5
  d.contact.exponent = 1.5;
  d.contact.damping = 5e4;
  d.contact.damping_depth = 1e-4;
  d.contact.reference_spacing = 0.01766;
  d.contact.friction_coefficient = mu;
  d.contact.stiction_velocity = 1e-3;
  return d;
}

/// A fixed-centre drive with flat pulleys and no tensioner: driving pulley
/// of 133.5 mm pitch diameter at the origin, driven one of 168 mm at
/// (700 mm, 0), μ = 0.3, Table II belt (EA 8.4e5 N, EI 0.08 N m², 0.6
/// kg/m), counter-clockwise. Its wraps: θ = π ∓ 2 asin((R − r)/C) = 3.092
/// rad on the driving pulley and 3.190 rad on the driven one.
inline Drive fixed_centre_drive() {
  Drive d = two_pulley_drive(0.5 * 0.1335, 0.7, 0.3);
  d.name = "fixed-centre flat drive";
  for (auto& p : d.pulleys) {
    p.groove = GrooveType::Flat;
    p.inertia = 0.1;
  }
  d.pulleys[1].radius = 0.5 * 0.168;
  d.belt.pitch_length = 1.874;  // the open-belt path, 2 C cos α + π (R + r) + 2 α (R − r)
  return d;
}

/// Options for short test runs (reduced N, short ramp, few revolutions).
inline dynamics::DynamicsOptions quick_options(int nodes = 40) {
  dynamics::DynamicsOptions o;
  o.num_nodes = nodes;
  o.integrator.ramp_time = 0.1;
  o.integrator.settle_time = 0.02;
  o.integrator.max_revolutions = 8;
  o.integrator.min_revolutions = 2;
  o.integrator.record_histories = false;
  return o;
}

/// Options of the steady solver at node spacing `spacing` [m] (3 mm: the
/// default; the spacing sets the number of nodes, num_nodes is only its floor).
inline dynamics::DynamicsOptions steady_options(double spacing = 3e-3) {
  dynamics::DynamicsOptions o;
  o.num_nodes = 20;
  o.steady.node_spacing = spacing;
  return o;
}

inline dynamics::OperatingPoint loaded_point(double rpm, double torque, double tension) {
  dynamics::OperatingPoint op;
  op.driving_speed = units::rpm(rpm);
  op.load_torque["driven"] = torque;
  op.tension = tension;
  op.tension_meaning = cases::TensionMeaning::Installed;
  return op;
}

/// Table IV case 7 on the 4LZ-6A (data/drive_4lz6a.yaml): 600 rpm, 30 N m
/// on driven2, 120 N slack-span tension.
inline dynamics::OperatingPoint table4_case7_point() {
  dynamics::OperatingPoint op;
  op.driving_speed = units::rpm(600.0);
  op.load_torque["driven2"] = 30.0;
  op.tension = 120.0;
  op.tension_meaning = cases::TensionMeaning::SlackSpan;
  return op;
}

/// The creep test drive: two_pulley_drive() in the string limit (EI =
/// 0.001 N m², EA = 1e5 N) with 10× Table II's contact stiffness.
inline Drive creep_test_drive() {
  Drive d = two_pulley_drive();
  d.belt.axial_stiffness = 1e5;
  d.belt.bending_stiffness = 0.001;
  d.belt.bending_damping = 1e-6;
  d.contact.stiffness = 10 * 4000.0 * std::pow(1000.0, 1.5);  // 40000 N/mm^1.5
  return d;
}

/// Driven-pulley slip of the elastic creep theory with the seat-depth term,
/// from a run's span tensions (span 0 slack, span 1 tight) at the driving
/// speed rpm: (T_t − T_s)/EA + (δ(T_t) − δ(T_s))/r, δ(T) = ((T − ρ_l V²) l
/// (1 + T/EA)/(r k_node))^(1/e), the seat depth of a node under its share
/// of the wrap pressure.
inline double creep_theory_slip(const Drive& d, const dynamics::DynamicsResult& r, double rpm) {
  const auto& a = r.average;
  const double R = d.pulleys[0].radius, EA = d.belt.axial_stiffness, e = d.contact.exponent;
  const double V = units::rpm(rpm) * R, l0 = r.node_spacing;
  const double k_node = d.contact.stiffness * l0 / d.contact.reference_spacing;
  auto seat = [&](double T) {
    const double force = (T - d.belt.linear_density * V * V) * l0 * (1.0 + T / EA) / R;
    return std::pow(force / k_node, 1.0 / e);
  };
  const double Tt = a.span_tension[1], Ts = a.span_tension[0];
  return (Tt - Ts) / EA + (seat(Tt) - seat(Ts)) / R;
}

}  // namespace vbelt::testing
