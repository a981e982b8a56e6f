// vbeltcore — result assembly shared by simulate and solve_steady (see result.hpp).
#include "result.hpp"

namespace vbelt::dynamics::detail {

DynamicsResult begin_result(const Drive& drive, const OperatingPoint& op, const Setup& S) {
  const ChainModel& m = S.model;
  DynamicsResult res;
  res.span_names = S.span_names;
  res.installed_tension = S.installed_tension;
  res.node_spacing = m.rest_length;
  res.contact_decay_length = contact_decay_length(drive, S.installed_tension);
  const double r_d = m.pulleys[static_cast<std::size_t>(m.driving)].radius;
  res.belt_speed = op.driving_speed * r_d;
  res.revolution_period = S.belt_length / res.belt_speed;
  return res;
}

HysteresisFactors hysteresis_factors(const DynamicsOptions& o, const DynamicsResult& res, const Setup& S) {
  HysteresisFactors h;
  h.bending = hysteresis_loss_factor(o, res.belt_speed, S.belt_length);
  h.tension = o.hysteresis.tension_eta >= 0 ? o.hysteresis.tension_eta : h.bending;
  return h;
}

CycleAverages cycle_averages(const ChainModel& m, const MeanTerms& t, double loss_factor) {
  CycleAverages a;
  a.period = t.period;
  a.input_power = t.power.input;
  const std::size_t np = m.pulleys.size();
  a.pulleys.resize(np);
  for (std::size_t j = 0; j < np; ++j) {
    auto& p = a.pulleys[j];
    p.name = m.pulleys[j].name;
    p.friction_loss = t.power.friction[j];
    p.contact_damping_loss = t.power.contact_damping[j];
    p.output_power = t.power.output[j];
    p.torque = t.power.belt_torque[j];
    p.speed = t.speed[j];
    p.slip = t.slip[j];
  }
  a.axial_damper_loss = t.power.axial_damper;
  a.bending_damper_loss = t.power.bending_damper;
  a.arm_loss = t.power.arm;
  a.bending_hysteresis_loss = t.bending_hysteresis;
  a.tension_hysteresis_loss = t.tension_hysteresis;
  a.energy_rate = t.energy_rate;
  a.energy_start = t.energy_start;
  a.energy_end = t.energy_end;
  a.span_tension = t.span_tension;
  a.tensioner_angle = t.tensioner_angle;
  a.tensioner_force = t.tensioner_force;
  a.loss_factor = loss_factor;
  a.energy_residual = energy_residual(a);
  return a;
}

void finish_result(DynamicsResult& res, ChainModel& m, double t, const double* y, const std::string& message,
                   std::chrono::steady_clock::time_point wall0) {
  if (y) fill_belt_state(m, t, y, res.final_state);
  res.report.message = message + resolution_note(res);
  res.report.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

}  // namespace vbelt::dynamics::detail
