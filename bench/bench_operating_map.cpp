// bench_operating_map — an operating map of the 4LZ-6A drive through the
// whole pipeline (steady belt-chain losses warm-started along each strip,
// steady temperature field): wall time, cost per point, warm starts, and
// the same map's fastest speed cold (every point from the loaded start) for
// the gain of the warm start. Wall times depend on what else runs on the
// machine; the CPU times (per point: its thread's) do much less.
//   bench_operating_map [case_table.yaml] [jobs] [speeds start:stop:count] [torques start:stop:count]
// Defaults: data/table4.yaml, 2 jobs, 300:1500:20 rpm x 0:150:10 N m (200 points).
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "vbelt/cases/map.hpp"
#include "vbelt/core/error.hpp"
#include "vbelt/io/settings.hpp"
#include "vbelt/io/yaml_input.hpp"

int main(int argc, char** argv) {
  using namespace vbelt;
  const std::string file = argc > 1 ? argv[1] : std::string(VBELT_SOURCE_DIR) + "/data/table4.yaml";
  try {
    const auto table = io::load_case_table(file);
    const auto opts = cases::read_settings(file);
    cases::OperatingMapOptions mo;
    mo.jobs = argc > 2 ? std::atoi(argv[2]) : 2;
    mo.speeds = cases::parse_range("speeds", argc > 3 ? argv[3] : "300:1500:20", "rpm");
    mo.torques = cases::parse_range("torques", argc > 4 ? argv[4] : "0:150:10", "N m");
    const auto cpu = [] {
      rusage u{};
      getrusage(RUSAGE_SELF, &u);
      return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
             1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    };
    const double cpu0 = cpu();
    const auto map = cases::run_operating_map(table, opts, mo);
    const double map_cpu = cpu() - cpu0;
    std::size_t ok = 0, slip = 0, failed = 0, warm = 0;
    double compute = 0.0, warm_s = 0.0, point_cpu = 0.0, warm_cpu = 0.0;
    for (const auto& p : map.points) {
      ok += p.status == cases::MapStatus::Ok;
      slip += p.status == cases::MapStatus::GrossSlip;
      failed += p.status == cases::MapStatus::Failed;
      warm += p.warm_start;
      compute += p.seconds;
      point_cpu += p.cpu_seconds;
      if (p.warm_start) warm_s += p.seconds;
      if (p.warm_start) warm_cpu += p.cpu_seconds;
    }
    const double n = static_cast<double>(map.points.size());
    std::printf("bench_operating_map: %s, %zu speeds x %zu torques on '%s' = %zu points, %d jobs\n", file.c_str(),
                map.speeds.size(), map.torques.size(), map.torque_pulley.c_str(), map.points.size(), mo.jobs);
    std::printf("  points             %zu ok, %zu gross_slip, %zu failed; %zu warm-started\n", ok, slip, failed, warm);
    std::printf("  wall time          %10.2f s\n", map.wall_time);
    std::printf("  wall per point     %10.3f s\n", map.wall_time / n);
    std::printf("  process CPU time   %10.2f s (%.2f cores busy on average)\n", map_cpu, map_cpu / map.wall_time);
    std::printf("  per point          %10.3f s wall in its thread, %.3f s CPU (means)\n", compute / n, point_cpu / n);
    if (warm) std::printf("  warm-started point %10.3f s wall, %.3f s CPU (means)\n", warm_s / warm, warm_cpu / warm);
    // the fastest speed's row again, every point cold (a strip of one point each)
    cases::OperatingMapOptions one = mo;
    one.jobs = 1;
    one.speeds = {mo.speeds.back()};
    double cold = 0.0;
    std::size_t cold_ok = 0;
    for (double M : mo.torques) {
      one.torques = {M};
      const auto pts = cases::run_map_strip(table, opts, one, {0});
      cold += pts.front().cpu_seconds;
      cold_ok += pts.front().status == cases::MapStatus::Ok;
    }
    double row = 0.0;
    const std::size_t last = (mo.speeds.size() - 1) * mo.torques.size();
    for (std::size_t k = 0; k < mo.torques.size(); ++k) row += map.points[last + k].cpu_seconds;
    std::printf("  fastest speed row  %10.3f s CPU in the map, %.3f s cold (%zu ok): per point %.3f / %.3f s\n", row,
                cold, cold_ok, row / mo.torques.size(), cold / mo.torques.size());
    return failed ? 1 : 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_operating_map: %s\n", e.what());
    return 2;
  }
}
