// Loss table of the belt-chain dynamics for the paper's Table IV cases
// (data/table4.yaml on the 4LZ-6A drive), printed next to the paper's Tables
// V/VI heat sources (AVL Excite TD results carried in the case file).
// Not a test: each case runs from rest to steady state.
//   bench_table4_losses [num_nodes=200] [max_revolutions=12] [case_table.yaml] [case ids...]
// Runs start with the drive at speed (IntegratorOptions::initial_spin, load
// torques ramped); set VBELT_FROM_REST=1 to start from rest instead, and
// VBELT_WRAPS_ONLY=1 to restrict contact to the wrap arcs.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "vbelt/core/units.hpp"
#include "vbelt/dynamics/dynamics.hpp"
#include "vbelt/io/yaml_input.hpp"

int main(int argc, char** argv) {
  using namespace vbelt;
  const int nodes = argc > 1 ? std::atoi(argv[1]) : 200;
  const int max_revolutions = argc > 2 ? std::atoi(argv[2]) : 12;
  const std::string file = argc > 3 ? argv[3] : std::string(VBELT_SOURCE_DIR) + "/data/table4.yaml";
  std::set<std::string> only;
  for (int i = 4; i < argc; ++i) only.insert(argv[i]);
  try {
    const auto table = io::load_case_table(file);
    dynamics::DynamicsOptions opt;
    opt.num_nodes = nodes;
    opt.integrator.record_histories = false;
    opt.integrator.max_revolutions = max_revolutions;
    opt.integrator.initial_spin = std::getenv("VBELT_FROM_REST") == nullptr;  // see IntegratorOptions::initial_spin
    opt.contact.wraps_only = std::getenv("VBELT_WRAPS_ONLY") != nullptr;
    std::printf("%s, %d nodes. External friction per pulley and internal loss [W]: "
                "dynamics (dyn) / paper Tables V-VI (ref)\n",
                table.title.c_str(), nodes);
    std::printf("%-8s %6s %6s | %15s %15s %15s %15s %15s | %17s | %s\n", "case", "rpm", "N m", "driving",
                "tensioner", "driven1", "idler", "driven2", "internal", "status");
    for (const auto& c : table.cases) {
      if (!only.empty() && !only.count(c.id)) continue;
      double torque = 0.0;
      for (const auto& [name, m] : c.load_torque) torque += m;
      std::printf("%-8s %6.0f %6.1f |", c.id.c_str(), c.driving_speed * 60 / (2 * units::pi), torque);
      std::fflush(stdout);
      try {
        const auto r = dynamics::simulate(c, opt);
        const auto pl = dynamics::to_power_losses(c.drive, r);
        for (const char* name : {"driving", "tensioner", "driven1", "idler", "driven2"}) {
          double dyn = 0.0, ref = -1.0;
          for (std::size_t j = 0; j < pl.pulley_names.size(); ++j)
            if (pl.pulley_names[j] == name) dyn = pl.external[j];
          if (c.given_losses) {
            auto it = c.given_losses->external.find(name);
            if (it != c.given_losses->external.end()) ref = it->second;
          }
          if (ref >= 0)
            std::printf(" %6.2f / %6.2f", dyn, ref);
          else
            std::printf(" %6.2f /    n/a", dyn);
        }
        if (c.given_losses)
          std::printf(" | %7.2f / %7.2f", pl.internal, c.given_losses->internal);
        else
          std::printf(" | %7.2f /     n/a", pl.internal);
        const auto& a = r.average;
        std::printf(" | %s, %d rev, %.0f s wall; P_in %.1f W, dampers %.1f W, hysteresis %.1f W, "
                    "energy residual %.2f %%, slack %.1f N, tight %.1f N\n",
                    to_string(r.report.status), r.report.revolutions, r.report.wall_time, a.input_power,
                    a.axial_damper_loss + a.bending_damper_loss,
                    a.bending_hysteresis_loss + a.tension_hysteresis_loss, 100 * a.energy_residual / a.input_power,
                    a.span_tension.front(), a.span_tension.back());
      } catch (const std::exception& e) {
        std::printf(" failed: %s\n", e.what());
      }
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_table4_losses: %s\n", e.what());
    return 1;
  }
  return 0;
}
