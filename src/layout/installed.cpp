// The rest and installed states of a drive; definitions in
// include/vbelt/layout/installed.hpp.
#include "vbelt/layout/installed.hpp"

#include <cmath>

namespace vbelt::layout {

std::vector<double> loaded_span_tensions(const Drive& drive, const std::map<std::string, double>& load_torque,
                                         double slack) {
  const std::size_t np = drive.pulleys.size();
  std::size_t d = 0;
  for (std::size_t j = 0; j < np; ++j)
    if (drive.pulleys[j].role == PulleyRole::Driving) d = j;
  std::vector<double> span(np, slack);  // span k runs from pulley k to k+1
  double t = slack;
  for (std::size_t k = 1; k < np; ++k) {
    const std::size_t j = (d + k) % np;
    auto it = load_torque.find(drive.pulleys[j].name);
    if (it != load_torque.end()) t += it->second / drive.pulleys[j].radius;
    span[j] = t;
  }
  span[d] = slack;
  return span;
}

double weighted_tension(const Layout& lay, const std::vector<double>& span) {
  const std::size_t np = span.size();
  double s = 0.0;
  for (std::size_t k = 0; k < np; ++k) {
    s += lay.path.spans[k].length * span[k];
    const std::size_t prev = (k + np - 1) % np;
    s += lay.path.wraps[k].arc_length * 0.5 * (span[prev] + span[k]);
  }
  return s / lay.path.length;
}

InstalledState installed_state(const Drive& drive, double T, cases::TensionMeaning meaning,
                               const std::map<std::string, double>& load_torque) {
  if (meaning == cases::TensionMeaning::AtRest)
    throw InvalidInput("tension meaning at_rest is solved on the belt-chain model's rest state "
                       "(dynamics::installation, cases::solve_layout), not by the layout alone");
  const bool arm = drive.tensioner.has_value();
  auto layout_at = [&](double tension) {
    if (arm) return solve_tensioner(drive, stretched_length(drive.belt, tension)).layout;
    return compute_layout(drive);
  };
  InstalledState st;
  st.rest_tension = T;
  st.rest_layout = layout_at(T);
  if (meaning == cases::TensionMeaning::HubForce) {
    if (!arm) throw InvalidInput("tension meaning hub_force needs a tensioner arm in drive '" + drive.name + "'");
    const std::size_t ja = drive.pulley_index(drive.tensioner->pulley);
    for (int it = 0; it < 30; ++it) {
      const double per_newton = norm(hub_force(st.rest_layout, ja, 1.0));
      const double next = T / per_newton;
      const bool done = std::abs(next - st.rest_tension) < 1e-9 * T;
      st.rest_tension = next;
      st.rest_layout = layout_at(next);
      if (done) break;
    }
  }
  st.rest_length = stretched_length(drive.belt, st.rest_tension);
  st.installed_tension = st.rest_tension;
  st.installed_layout = st.rest_layout;
  if (meaning == cases::TensionMeaning::SlackSpan) {
    const std::vector<double> spans = loaded_span_tensions(drive, load_torque, T);
    for (int it = 0; it < 3; ++it) {
      st.installed_tension = weighted_tension(st.installed_layout, spans);
      st.installed_layout = layout_at(st.installed_tension);
    }
  }
  return st;
}

}  // namespace vbelt::layout
