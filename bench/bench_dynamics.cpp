// Benchmark of the belt-chain dynamics (not a test): the 4LZ-6A drive of the
// seed paper (data/drive_4lz6a.yaml), Table IV case 7 (600 rpm, 30 N m on
// driven2, 120 N slack-span tension), run to steady state with the settings
// of data/table4.yaml (started at speed, contact on the wrap arcs).
// Prints wall seconds per simulated second, step and Jacobian counts, the
// linear-solve share, and the cycle-averaged results.
//   bench_dynamics [num_nodes=200] [drive.yaml] [speed_rpm=600] [torque_Nm=30] [key=value ...]
// Overrides for sensitivity studies (SI units): contact_damping=<N s/m>,
// stiction_velocity=<m/s>, rtol=<->, atol_velocity=<m/s>,
// max_revolutions=<n> (e.g. 3 for a short run that reports "not settled"),
// loaded=1 (start from the loaded running state, DynamicsOptions::initial_loaded),
// steady=1 (the steady solver, dynamics::solve_steady, instead of time
// stepping; spacing=<m> its node spacing, default 3e-3; the node count
// argument is then a lower bound).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "vbelt/core/units.hpp"
#include "vbelt/dynamics/dynamics.hpp"
#include "vbelt/io/yaml_input.hpp"

int main(int argc, char** argv) {
  using namespace vbelt;
  std::vector<std::string> pos;
  std::map<std::string, double> kv;
  for (int i = 1; i < argc; ++i) {
    const char* eq = std::strchr(argv[i], '=');
    if (eq)
      kv[std::string(argv[i], static_cast<std::size_t>(eq - argv[i]))] = std::atof(eq + 1);
    else
      pos.emplace_back(argv[i]);
  }
  const int nodes = pos.size() > 0 ? std::atoi(pos[0].c_str()) : 200;
  const std::string file = pos.size() > 1 ? pos[1] : std::string(VBELT_SOURCE_DIR) + "/data/drive_4lz6a.yaml";
  const double rpm = pos.size() > 2 ? std::atof(pos[2].c_str()) : 600.0;
  const double torque = pos.size() > 3 ? std::atof(pos[3].c_str()) : 30.0;
  const std::string known[] = {"contact_damping", "stiction_velocity", "rtol", "atol_velocity", "max_revolutions",
                               "loaded", "steady", "spacing"};
  for (const auto& [k, v] : kv) {
    if (std::find(std::begin(known), std::end(known), k) != std::end(known)) continue;
    std::string list;
    for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
    std::fprintf(stderr, "bench_dynamics: unknown override '%s' (known: %s)\n", k.c_str(), list.c_str());
    return 2;
  }
  try {
    Drive drive = io::load_drive(file);
    if (kv.count("contact_damping")) drive.contact.damping = kv["contact_damping"];
    dynamics::OperatingPoint op;
    op.driving_speed = units::rpm(rpm);
    op.load_torque["driven2"] = torque;
    op.tension = 120.0;
    op.tension_meaning = cases::TensionMeaning::SlackSpan;
    dynamics::DynamicsOptions opt;
    opt.num_nodes = nodes;
    opt.record_histories = false;
    opt.initial_spin = true;
    opt.contact_on_wraps_only = true;
    if (kv.count("stiction_velocity")) opt.stiction_velocity = kv["stiction_velocity"];
    if (kv.count("rtol")) opt.rtol = kv["rtol"];
    if (kv.count("loaded")) opt.initial_loaded = kv["loaded"] != 0.0;
    if (kv.count("atol_velocity")) opt.atol_velocity = kv["atol_velocity"];
    if (kv.count("max_revolutions")) {
      opt.max_revolutions = static_cast<int>(kv["max_revolutions"]);
      opt.min_revolutions = std::min(opt.min_revolutions, opt.max_revolutions - 1);
    }
    const bool steady = kv.count("steady") && kv["steady"] != 0.0;
    if (steady) {
      opt.method = dynamics::DynamicsMethod::Steady;
      if (kv.count("spacing")) opt.steady_node_spacing = kv["spacing"];
    }
    const auto r = dynamics::run(drive, op, opt);
    const auto& rep = r.report;
    const auto& a = r.average;
    std::printf("4LZ-6A, %d nodes, %.0f rpm, %.1f N m on driven2, 120 N slack span, c_p %.3g N s/m, v_s %.3g m/s\n",
                nodes, rpm, torque, drive.contact.damping,
                opt.stiction_velocity > 0 ? opt.stiction_velocity : drive.contact.stiction_velocity);
    std::printf("status: %s (%s)\n", to_string(rep.status), rep.message.c_str());
    if (steady) {
      std::printf("steady solver: %zu nodes, %.3f s wall, %ld Newton iterations (%d pseudo-transient steps), "
                  "%ld residuals, %ld Jacobians\n",
                  r.final_state.x.size(), rep.wall_time, rep.num_newton_iterations, rep.num_ptc_steps,
                  rep.num_residual_evals, rep.num_jac_evals);
    } else {
      std::printf("simulated %.3f s in %.2f s wall: %.3f s wall per simulated second\n", rep.time_reached,
                  rep.wall_time, rep.wall_time / rep.time_reached);
      std::printf("steps %ld, rhs evals %ld, Jacobian evals %ld, linear setups %ld, Newton iters %ld, "
                  "conv fails %ld, err-test fails %ld\n",
                  rep.num_steps, rep.num_rhs_evals, rep.num_jac_evals, rep.num_lin_setups, rep.num_nonlin_iters,
                  rep.num_nonlin_conv_fails, rep.num_err_test_fails);
      std::printf("time shares: rhs %.1f %%, Jacobian %.1f %%, linear solve (KLU) %.1f %%\n",
                  100 * rep.rhs_time / rep.wall_time, 100 * rep.jacobian_time / rep.wall_time,
                  100 * rep.linear_solve_time / rep.wall_time);
    }
    std::printf("belt speed %.3f m/s, revolution %.3f s, installed tension %.1f N, l0 %.2f mm\n", r.belt_speed,
                r.revolution_period, r.installed_tension, 1e3 * r.node_spacing);
    for (std::size_t k = 0; k < a.span_tension.size(); ++k)
      std::printf("  span %-22s %8.1f N\n", r.span_names[k].c_str(), a.span_tension[k]);
    std::printf("  %-10s %9s %9s %9s %9s %9s %9s\n", "pulley", "speed", "slip", "torque", "P_out", "fric", "c_damp");
    for (const auto& p : a.pulleys)
      std::printf("  %-10s %9.3f %9.5f %9.3f %9.2f %9.3f %9.3f\n", p.name.c_str(), p.speed, p.slip, p.torque,
                  p.output_power, p.friction_loss, p.contact_damping_loss);
    std::printf("input %.2f W; dampers axial %.2f W bending %.2f W; hysteresis bending %.2f W tension %.2f W; "
                "arm %.3f W; dE/dt %.3f W; residual %.3f W (%.3f %% of input)\n",
                a.input_power, a.axial_damper_loss, a.bending_damper_loss, a.bending_hysteresis_loss,
                a.tension_hysteresis_loss, a.arm_loss, a.energy_rate, a.energy_residual,
                100 * a.energy_residual / a.input_power);
    std::printf("tensioner angle %.3f deg, force %.1f N\n", a.tensioner_angle * 180 / units::pi, a.tensioner_force);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dynamics: %s\n", e.what());
    return 1;
  }
  return 0;
}
