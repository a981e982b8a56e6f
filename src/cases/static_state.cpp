#include "vbelt/cases/static_state.hpp"

#include <cmath>

namespace vbelt::cases {

namespace {
layout::Layout layout_for(const Drive& d, double length) {
  if (d.tensioner) return layout::solve_tensioner(d, length).layout;
  return layout::compute_layout(d);
}
}  // namespace

StaticState static_state(const Case& c) {
  const Drive& d = c.drive;
  StaticState st;
  try {
    st.span_tension = c.tension;
    if (c.tension_meaning == TensionMeaning::HubForce) {
      if (!d.tensioner)
        throw InvalidInput(c.where, "tension_meaning",
                           "hub_force needs a tensioner arm in the drive");
      const std::size_t it = d.pulley_index(d.tensioner->pulley);
      for (int k = 0; k < 50; ++k) {
        st.layout = layout_for(d, layout::stretched_length(d.belt, st.span_tension));
        const double wrap = st.layout.path.wraps[it].angle;
        const double next = c.tension / (2.0 * std::sin(0.5 * wrap));
        if (std::abs(next - st.span_tension) < 1e-9 * next) break;
        st.span_tension = next;
      }
    }
    st.target_length = layout::stretched_length(d.belt, st.span_tension);
    st.layout = layout_for(d, st.target_length);
  } catch (const InvalidInput& e) {
    throw InvalidInput(c.where, "tension",
                       "case '" + c.id + "' (tension " + std::to_string(c.tension) + " N): " + e.what());
  }
  return st;
}

}  // namespace vbelt::cases
