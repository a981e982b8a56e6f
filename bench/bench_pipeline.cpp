// bench_pipeline — the whole case table through the pipeline with default
// settings; prints total wall time and the share of each stage.
//   bench_pipeline [case_table.yaml] [jobs] [dynamics|given]
// Defaults: data/table4.yaml, 2 jobs, the case file's loss source.
#include <chrono>
#include <cstdio>
#include <map>
#include <string>

#include "vbelt/cases/pipeline.hpp"
#include "vbelt/io/yaml_input.hpp"

int main(int argc, char** argv) {
  using namespace vbelt;
  const std::string file = argc > 1 ? argv[1] : std::string(VBELT_SOURCE_DIR) + "/data/table4.yaml";
  const int jobs = argc > 2 ? std::atoi(argv[2]) : 2;
  try {
    const auto table = io::load_case_table(file);
    auto opts = cases::read_settings(file);
    if (argc > 3) opts.loss_source = std::string(argv[3]) == "given" ? cases::LossSource::Given : cases::LossSource::Dynamics;
    const auto t0 = std::chrono::steady_clock::now();
    const auto results = cases::run_table(table, opts, jobs);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::map<std::string, double> stage;
    double total = 0.0;
    int failed = 0;
    for (const auto& r : results) {
      failed += r.ok ? 0 : 1;
      for (const auto& t : r.timings) {
        stage[t.stage] += t.seconds;
        total += t.seconds;
      }
    }
    std::printf("bench_pipeline: %s, %zu cases (%d failed), %d jobs, losses %s\n", file.c_str(), results.size(),
                failed, jobs, opts.loss_source == cases::LossSource::Given ? "given" : "dynamics");
    std::printf("  wall time          %10.2f s\n", wall);
    std::printf("  stage CPU-seconds  %10.2f s (summed over cases)\n", total);
    for (const auto& [name, s] : stage)
      std::printf("    %-10s %10.3f s  %5.1f %%\n", name.c_str(), s, total > 0 ? 100.0 * s / total : 0.0);
    for (const auto& r : results) {
      std::printf("  case %-8s", r.id.c_str());
      for (const auto& t : r.timings) std::printf("  %s %.2f s", t.stage.c_str(), t.seconds);
      std::printf("%s\n", r.ok ? "" : ("  FAILED: " + r.error).c_str());
    }
    return failed ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_pipeline: %s\n", e.what());
    return 2;
  }
}
