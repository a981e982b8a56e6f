// thermal_run — the belt's cross-section thermal model alone, on one of the
// paper's cases (heat sources of Tables V/VI turned into 2D loads by the
// "paper" or "physical" profile). Writes into the output directory:
//   history.csv  T(t) of the maximum, the mean and the top-midpoint sensor
//                (time_s, T_max_C, T_mean_C, T_sensor_C, then the same in K:
//                belt_sim's temperature.csv names)
//   field.vtu    final temperature field (ParaView, binary VTK XML)
//   field.pvd    the transient as a ParaView time series: --snapshots + 1
//                evenly spaced snapshots field_NNNN.vtu from t = 0 to the end,
//                each timestep with the steady field field_steady.vtu as part 1
//   field.csv    final temperature field, one row per node
//   loads.txt    both load profiles side by side and a summary
//   thermal_run.json  marker, written last: the folder is a complete
//                thermal_run result (written_by, version, the options)
// The files are written into a temporary folder beside --out and renamed
// into place at the end: --out holds a complete result or nothing new. An
// --out that exists must be empty, or hold an earlier thermal_run result
// (replaced only with --overwrite); any other folder is never touched.
// Example: thermal_run --case 5 --profile paper --out results/thermal_case5
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>

#include "vbelt/core/error.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/core/version.hpp"
#include "vbelt/io/output.hpp"
#include "vbelt/losses/paper_reference.hpp"
#include "vbelt/thermal/belt_thermal.hpp"
#include "vbelt/thermal/vtk.hpp"

#ifndef VBELT_SOURCE_DIR
#define VBELT_SOURCE_DIR "."
#endif

using namespace vbelt;

namespace {

namespace fs = std::filesystem;
constexpr const char* kMarker = "thermal_run.json";

// Refuses an --out that thermal_run must not write into (IoError): an empty
// name, a file, a non-empty folder without the marker, an earlier result
// without --overwrite.
void check_out(const std::string& out, bool overwrite) {
  if (out.empty()) throw IoError("--out: the output folder name is empty");
  std::error_code ec;
  const fs::path root(out);
  if (!fs::exists(root, ec)) return;
  if (!fs::is_directory(root, ec)) throw IoError("--out '" + out + "' exists and is not a folder");
  if (fs::is_empty(root, ec)) return;
  if (!fs::is_regular_file(root / kMarker, ec))
    throw IoError("--out '" + out + "' exists and was not written by thermal_run (no " + kMarker +
                  " marker in it): move it away or choose another --out");
  if (!overwrite)
    throw IoError("--out '" + out + "' holds an earlier thermal_run result: use --overwrite to replace it, " +
                  "or another --out");
}

// Moves the complete result folder `tmp` to `out` (replacing an earlier
// result that check_out() accepted).
void move_into_place(const fs::path& tmp, const std::string& out) {
  std::error_code ec;
  if (fs::exists(out, ec)) fs::remove_all(out, ec);
  if (ec) throw IoError("cannot remove the earlier result '" + out + "': " + ec.message());
  fs::rename(tmp, out, ec);
  if (ec) throw IoError("cannot move the result into place at '" + out + "': " + ec.message());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Cross-section thermal model of the V-belt on one of the paper's cases (Tables V/VI)."};
  app.set_version_flag("--version", vbelt::version_string(), "print the version (and git revision) and exit");
  int case_id = 5;
  std::string profile = "paper";
  std::string out = "results/thermal_case5";
  std::string reference = std::string(VBELT_SOURCE_DIR) + "/data/paper_reference.yaml";
  double duration = 900.0, dt = 1.0, mesh_size_mm = 0.15;
  int order = 1;
  int snapshots = 10;
  std::string scheme = "bdf2", mass = "consistent";
  bool no_flank_convection = false;
  app.add_option("--case", case_id, "case of the paper's Tables IV-VI (1..10)")->capture_default_str();
  app.add_option("--profile", profile, "loads profile given to the FEM: paper (Table VIII) or physical")
      ->check(CLI::IsMember({"paper", "physical"}))
      ->capture_default_str();
  bool overwrite = false;
  app.add_option("--out", out, "output directory (empty, new, or an earlier result with --overwrite)")
      ->capture_default_str();
  app.add_flag("--overwrite", overwrite, "replace an earlier thermal_run result in --out");
  app.add_option("--reference", reference, "paper reference data (YAML)")->capture_default_str();
  app.add_option("--duration", duration, "simulated time [s]")->capture_default_str();
  app.add_option("--dt", dt, "time step [s]")->capture_default_str();
  app.add_option("--scheme", scheme, "time scheme")
      ->check(CLI::IsMember({"bdf2", "be", "cn"}))
      ->capture_default_str();
  app.add_option("--mass", mass, "mass matrix")->check(CLI::IsMember({"consistent", "lumped"}))->capture_default_str();
  app.add_option("--mesh-size", mesh_size_mm, "element size [mm]")->capture_default_str();
  app.add_option("--order", order, "element order (1 = P1, 2 = P2)")->check(CLI::IsMember({1, 2}))->capture_default_str();
  app.add_option("--snapshots", snapshots, "intervals between the field snapshots of field.pvd")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_flag("--no-flank-convection", no_flank_convection, "no convection on the flanks (flux only)");
  CLI11_PARSE(app, argc, argv);
  try {
    check_out(out, overwrite);
  } catch (const Error& e) {
    std::fprintf(stderr, "thermal_run: %s\n", e.what());
    return 2;
  }

  const std::string final_out = out;
  fs::path tmp;
  try {
    const auto ref = losses::load_paper_reference(reference);
    thermal::PaperCaseOptions o;
    o.case_id = case_id;
    o.profile = profile;
    o.mesh.element_size = units::mm(mesh_size_mm);
    o.mesh.order = order;
    o.transient.duration = duration;
    o.transient.solver.time_step = dt;
    o.transient.solver.scheme = scheme == "be"   ? thermal::TimeScheme::BackwardEuler
                                : scheme == "cn" ? thermal::TimeScheme::CrankNicolson
                                                 : thermal::TimeScheme::BDF2;
    o.transient.solver.mass = mass == "lumped" ? thermal::MassType::Lumped : thermal::MassType::Consistent;
    o.boundary.convect_flanks = !no_flank_convection;
    o.transient.snapshot_intervals = snapshots;
    const auto r = thermal::run_paper_case(ref, o);
    const auto& t = r.transient;

    // Everything into <out>.partial<n> beside --out, the marker last, then one rename.
    if (fs::path(final_out).has_parent_path()) fs::create_directories(fs::path(final_out).parent_path());
    tmp = fs::path(final_out + ".partial" + std::to_string(std::random_device{}()));
    fs::create_directories(tmp);
    out = tmp.string();
    thermal::write_history_csv(out + "/history.csv", t);
    thermal::write_vtu(out + "/field.vtu", r.mesh, t.final_field);
    thermal::write_field_csv(out + "/field.csv", r.mesh, t.final_field);
    thermal::write_vtu_series(out, "field", r.mesh, t.snapshot_times, t.snapshot_fields, t.steady_field);

    char buf[512];
    std::string text = "case " + std::to_string(case_id) + ", FEM loads: " + profile + " profile\n\n";
    text += losses::format_side_by_side(r.paper_loads, r.physical_loads);
    const double Ta = r.ambient_temperature;
    std::snprintf(buf, sizeof buf,
                  "\nambient %.2f degC; mesh %zu nodes, %zu P%d triangles; %zu steps of %.3g s (%s, %s mass)\n"
                  "at t = %.0f s: max %.2f degC, mean %.2f degC, sensor (top midpoint) %.2f degC\n"
                  "steady:       max %.2f degC, mean %.2f degC, sensor %.2f degC; lumped estimate %.2f degC\n",
                  units::to_celsius(Ta), r.mesh.num_nodes(), r.mesh.num_triangles(), r.mesh.order,
                  t.times.size() - 1, dt, scheme.c_str(), mass.c_str(), t.times.back(),
                  units::to_celsius(t.max_temperature.back()), units::to_celsius(t.mean_temperature.back()),
                  units::to_celsius(t.sensor_temperature.back()), units::to_celsius(t.steady_max),
                  units::to_celsius(t.steady_mean), units::to_celsius(t.steady_sensor),
                  units::to_celsius(Ta + r.lumped_rise));
    text += buf;
    if (std::isnan(t.time_to_steady))
      text += "time to steady state (sensor within max(0.5 K, 1 % of rise)): not reached\n";
    else {
      std::snprintf(buf, sizeof buf, "time to steady state (sensor within max(0.5 K, 1 %% of rise)): %.0f s\n",
                    t.time_to_steady);
      text += buf;
    }
    std::snprintf(buf, sizeof buf, "solver: %d factorizations, %.1f ms factorizing, %.1f ms stepping\n",
                  t.stats.num_factorizations, 1e3 * t.stats.factorization_seconds, 1e3 * t.stats.step_seconds);
    text += buf;
    text += "outputs: " + final_out + "/history.csv, " + final_out + "/field.vtu, " + final_out + "/field.pvd (" +
            std::to_string(t.snapshot_times.size()) + " snapshots), " + final_out + "/field.csv, " + final_out +
            "/loads.txt, " + final_out + "/" + kMarker + "\n";
    thermal::write_file_atomically(out + "/loads.txt", text);
    char marker[1024];
    std::snprintf(marker, sizeof marker,
                  "{\n  \"written_by\": \"thermal_run\",\n  \"version\": \"%s\",\n  \"case\": %d,\n"
                  "  \"profile\": \"%s\",\n  \"duration_s\": %.17g,\n  \"time_step_s\": %.17g,\n"
                  "  \"scheme\": \"%s\",\n  \"mass\": \"%s\",\n  \"element_size_m\": %.17g,\n  \"order\": %d,\n"
                  "  \"snapshots\": %d,\n  \"flank_convection\": %s\n}\n",
                  vbelt::version_string().c_str(), case_id, profile.c_str(), duration, dt, scheme.c_str(),
                  mass.c_str(), units::mm(mesh_size_mm), order, snapshots, no_flank_convection ? "false" : "true");
    io::write_file_atomic(out + "/" + kMarker, marker);
    move_into_place(tmp, final_out);
    tmp.clear();
    std::fputs(text.c_str(), stdout);
  } catch (const std::exception& e) {
    // Nothing of the run is left behind: the temporary folder goes.
    std::error_code ec;
    if (!tmp.empty()) fs::remove_all(tmp, ec);
    if (dynamic_cast<const Error*>(&e)) {
      std::fprintf(stderr, "thermal_run: %s\n", e.what());
      return 1;
    }
    std::fprintf(stderr, "thermal_run: unexpected error: %s\n", e.what());
    return 2;
  }
  return 0;
}
