// Pipeline stage: power losses (dynamics to steady state, or given values).
#include "detail/stages.hpp"

namespace vbelt::cases::detail {

losses::PowerLosses compute_losses(const Case& c, const StaticState& st, const PipelineOptions& o) {
  (void)st;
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
  throw SolverError("the dynamics stage is not built into this version", 0.0, "--losses given");
}

}  // namespace vbelt::cases::detail
