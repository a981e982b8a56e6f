// Pipeline stage: power losses (dynamics to steady state, or given values).
#include <cstdio>

#include "detail/stages.hpp"
#include "vbelt/losses/quasi_static.hpp"

namespace vbelt::cases::detail {

losses::PowerLosses compute_losses(const Case& c, const StaticState& st, const PipelineOptions& o,
                                   std::string& report, dynamics::BeltState* state,
                                   const ProgressCallback& progress) {
  if (o.loss_source == LossSource::Given) {
    if (!c.given_losses)
      throw InvalidInput(c.where, "losses",
                         "case '" + c.id + "' gives no 'losses' but the loss source is 'given' "
                         "(add losses: {external: {...}, internal: ...} or use --losses dynamics)");
    losses::PowerLosses l;
    l.source = "given";
    for (const auto& p : c.drive.pulleys) {
      l.pulley_names.push_back(p.name);
      auto it = c.given_losses->external.find(p.name);
      l.external.push_back(it == c.given_losses->external.end() ? 0.0 : it->second);
    }
    l.internal = c.given_losses->internal;
    return l;
  }
  if (o.loss_source == LossSource::QuasiStatic) {
    std::vector<double> torque;
    for (const auto& p : c.drive.pulleys) torque.push_back(c.load_torque.count(p.name) ? c.load_torque.at(p.name) : 0.0);
    const auto q = losses::quasi_static(c.drive, st.layout, c.driving_speed, st.span_tension, torque);
    if (q.gross_slip) throw SolverError("quasi-static belt theory: " + q.message, 0.0, "a higher tension");
    return q.losses;
  }
  dynamics::DynamicsOptions dyn = o.dynamics;
  if (progress) {
    dyn.progress = progress;
    dyn.progress_interval = o.progress_interval;
  }
  const auto result = dynamics::run(c, dyn);
  const auto& rep = result.report;
  char buf[400];
  if (o.dynamics.method == dynamics::DynamicsMethod::Steady)
    std::snprintf(buf, sizeof buf, "%s; %ld Jacobians, %.2f s wall; energy residual %.3g W of %.3g W input",
                  rep.message.c_str(), rep.num_jac_evals, rep.wall_time, result.average.energy_residual,
                  result.average.input_power);
  else
    std::snprintf(buf, sizeof buf,
                  "%s after %d revolutions (t = %.3f s, last change %.3g); %ld steps, %ld Jacobians, %.1f s wall; "
                  "energy residual %.3g W of %.3g W input",
                  dynamics::to_string(rep.status), rep.revolutions, rep.time_reached, rep.max_relative_change,
                  rep.num_steps, rep.num_jac_evals, rep.wall_time, result.average.energy_residual,
                  result.average.input_power);
  report = buf;
  if (state) *state = result.final_state;
  if (result.report.status != dynamics::SteadyStatus::Settled)
    throw SolverError("the belt-chain dynamics did not settle: " + result.report.message, result.report.time_reached,
                      "more settings.dynamics.max_revolutions, or --losses quasi_static for an estimate");
  return dynamics::to_power_losses(c.drive, result);
}

}  // namespace vbelt::cases::detail
