// Convergence study of the friction regularization (docs/model/dynamics.md): the
// two-pulley drive of the verification tests (r = 50 mm, C = 300 mm, 38°
// grooves, Table II belt, 40 nodes) at 300 rpm, 10 N m, 300 N installed,
// run to steady state for a sequence of stiction velocities v_s halving each
// time. Prints per-pulley external loss (friction + contact damping), the
// friction part alone, slip and internal loss, and the relative change of
// each pulley's external loss from the previous v_s. Not a test (each run
// takes tens of seconds at the smallest v_s).
//   bench_friction_convergence [num_nodes=40] [v_s,max=2e-3] [levels=4]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "vbelt/core/units.hpp"
#include "vbelt/dynamics/dynamics.hpp"
#include "../tests/verification/dynamics/two_pulley.hpp"

int main(int argc, char** argv) {
  using namespace vbelt;
  const int nodes = argc > 1 ? std::atoi(argv[1]) : 40;
  double vs = argc > 2 ? std::atof(argv[2]) : 2e-3;
  const int levels = argc > 3 ? std::atoi(argv[3]) : 4;
  const Drive d = testing::two_pulley_drive();
  std::printf("v_s [m/s]  ext_driving [W]  ext_driven [W]  (change)         fric_dr fric_dn  slip_dn    internal  steps\n");
  std::vector<double> prev;
  try {
    for (int k = 0; k < levels; ++k, vs *= 0.5) {
      auto o = testing::quick_options(nodes);
      o.contact.stiction_velocity = vs;
      const auto r = dynamics::simulate(d, testing::loaded_point(300, 10.0, 300.0), o);
      const auto& a = r.average;
      const double e0 = a.pulleys[0].external_loss(), e1 = a.pulleys[1].external_loss();
      std::printf("%9.2e  %15.4f  %14.4f", vs, e0, e1);
      if (!prev.empty())
        std::printf("  (%+6.2f %%, %+6.2f %%)", 100 * (e0 - prev[0]) / prev[0], 100 * (e1 - prev[1]) / prev[1]);
      else
        std::printf("  %20s", "");
      std::printf("  %7.4f %7.4f  %8.6f  %9.3f  %ld  %s\n", a.pulleys[0].friction_loss, a.pulleys[1].friction_loss,
                  a.pulleys[1].slip, a.internal_loss(), r.report.num_steps, to_string(r.report.status));
      prev = {e0, e1};
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_friction_convergence: %s\n", e.what());
    return 1;
  }
  return 0;
}
