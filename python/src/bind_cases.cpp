// Bindings of vbelt/cases: operating cases and case tables (paper Table IV).
#include <pybind11/functional.h>
#include <pybind11/stl/filesystem.h>
#include <pybind11/stl_bind.h>

#include <filesystem>
#include <memory>

#include "bindings.hpp"
#include "vbelt/cases/compare.hpp"
#include "vbelt/cases/pipeline.hpp"
#include "vbelt/cases/report.hpp"
#include "vbelt/cases/static_state.hpp"
#include "vbelt/layout/case.hpp"
#include "vbelt/thermal/mesh.hpp"

namespace vbelt::python {
namespace {

/// A progress callback from Python that never lets an exception cross the
/// library's worker threads: the first exception is kept and re-raised after
/// the run, and later calls are skipped.
class SafeProgress {
 public:
  explicit SafeProgress(std::optional<py::function> f, std::optional<py::function> stage = std::nullopt)
      : f_(std::move(f)), stage_(std::move(stage)) {}
  cases::StageProgress get_stage() {
    if (!stage_) return {};
    return [this](const std::string& id, const ProgressInfo& info, double t) {
      py::gil_scoped_acquire gil;
      if (error_) return;
      try {
        (*stage_)(id, info, t);
      } catch (...) {
        error_ = std::current_exception();
      }
    };
  }
  cases::Progress get() {
    if (!f_) return {};
    return [this](const std::string& id, const std::string& stage, double t) {
      py::gil_scoped_acquire gil;
      if (error_) return;
      try {
        (*f_)(id, stage, t);
      } catch (...) {
        error_ = std::current_exception();
      }
    };
  }
  void rethrow() {
    if (error_) std::rethrow_exception(error_);
  }
  ~SafeProgress() {
    if (f_ || stage_) {
      py::gil_scoped_acquire gil;
      f_.reset();
      stage_.reset();
    }
  }

 private:
  std::optional<py::function> f_, stage_;
  std::exception_ptr error_;
};

/// Case.settings / CaseTable.settings as an optional copy.
template <class T>
std::optional<cases::PipelineOptions> settings_get(const T& self) {
  if (!self.settings) return std::nullopt;
  return *self.settings;
}
template <class T>
void settings_set(T& self, std::optional<cases::PipelineOptions> o) {
  self.settings = o ? std::make_shared<const cases::PipelineOptions>(*o) : nullptr;
}

void bind_pipeline(py::module_& m) {
  using namespace vbelt::cases;
  using namespace pybind11::literals;
  using release = py::call_guard<py::gil_scoped_release>;

  py::native_enum<LossSource>(m, "LossSource", "enum.Enum", "Where the pipeline takes the power losses from.")
      .value("DYNAMICS", LossSource::Dynamics, "Belt-chain dynamics to steady state.")
      .value("GIVEN", LossSource::Given, "The loss values given in the case file.")
      .value("QUASI_STATIC", LossSource::QuasiStatic, "The quasi-static belt theory (milliseconds per case).")
      .finalize();

  py::class_<PipelineOptions> options_cls(m, "PipelineOptions",
                                "Options of the whole study (the `settings:` of a case table; belt_sim's options).");
  def_kwargs_init<PipelineOptions>(options_cls);
  def_option_fields(options_cls, vbelt::cases::pipeline_option_fields());
  options_cls.def_readwrite("loss_source", &PipelineOptions::loss_source, "LossSource.")
      .def_readwrite("load_profile", &PipelineOptions::load_profile, "'physical' or 'paper' (docs/model/loads.md).")
      .def_readwrite("dynamics", &PipelineOptions::dynamics, "DynamicsOptions of the belt-chain model.")
      .def_readwrite("life", &PipelineOptions::life, "LifeOptions.")
      .def("validate", &PipelineOptions::validate, "InvalidInputError naming the field, value and range.")
      .def("copy", [](const PipelineOptions& x) { return PipelineOptions(x); });

  m.def("read_settings",
        [](const std::filesystem::path& p, const PipelineOptions& base) { return read_settings(p.string(), base); },
        "case_file"_a, py::arg_v("base", PipelineOptions{}, "PipelineOptions()"), release(),
        "PipelineOptions from the `settings:` of a case-table file; fields not given keep `base`'s values.");

  py::class_<ProgressInfo>(m, "ProgressInfo", "One progress report from inside a long stage (dynamics, thermal).")
      .def_readonly("stage", &ProgressInfo::stage, "'dynamics' or 'thermal'.")
      .def_readonly("current", &ProgressInfo::current, "Amount done, in `unit`.")
      .def_readonly("target", &ProgressInfo::target, "Amount expected at most, in `unit` (0 if unknown).")
      .def_readonly("unit", &ProgressInfo::unit, "'s' (simulated time) or 'iterations'.")
      .def_readonly("text", &ProgressInfo::text, "Short human-readable line.")
      .def_property_readonly("fraction", &ProgressInfo::fraction, "current/target in [0, 1]; -1 if unknown.")
      .def("__repr__", [](const ProgressInfo& i) { return "ProgressInfo('" + i.stage + "', '" + i.text + "')"; });

  py::class_<StageTiming>(m, "StageTiming", "Wall time of one pipeline stage.")
      .def_readonly("stage", &StageTiming::stage)
      .def_readonly("seconds", &StageTiming::seconds, "[s].")
      .def("__repr__", [](const StageTiming& t) { return "StageTiming('" + t.stage + "', " + std::to_string(t.seconds) + " s)"; });

  auto arr = [](std::vector<double> CaseResult::*f) {
    return [f](const CaseResult& r) { return to_array(r.*f); };
  };
  py::class_<CaseResult>(m, "CaseResult",
                         "Result of one case (the numbers of summary.csv; temperatures in degC where named _C).")
      .def_readonly("id", &CaseResult::id)
      .def_readonly("ok", &CaseResult::ok, "False if a stage failed (see error, failed_stage).")
      .def_readonly("error", &CaseResult::error, "Message when not ok (stage named).")
      .def_readonly("failed_stage", &CaseResult::failed_stage)
      .def_readonly("options", &CaseResult::options, "The settings the case ran with (PipelineOptions).")
      .def_readonly("speed_rpm", &CaseResult::speed_rpm, "Driving speed [rpm].")
      .def_readonly("torque_Nm", &CaseResult::torque_Nm, "Load torque per driven pulley [N m].")
      .def_readonly("tension_N", &CaseResult::tension_N, "[N].")
      .def_readonly("tensioner_angle_deg", &CaseResult::tensioner_angle_deg, "[deg].")
      .def_readonly("losses", &CaseResult::losses, "PowerLosses [W].")
      .def_readonly("alpha", &CaseResult::alpha, "Heat partition [-].")
      .def_readonly("Pf_bar", &CaseResult::Pf_bar, "Flank heat flux [W/m^2].")
      .def_readonly("Ph_bar", &CaseResult::Ph_bar, "Volumetric source [W/m^3].")
      .def_readonly("h_b", &CaseResult::h_b, "Convection coefficient [W/(m^2 K)].")
      .def_readonly("belt_speed", &CaseResult::belt_speed, "Pitch-line speed [m/s].")
      .def_readonly("T_steady_C", &CaseResult::T_steady_C,
                    "Steady temperature at the sensor point (top-surface midpoint) [degC].")
      .def_readonly("T_hotspot_C", &CaseResult::T_hotspot_C, "Steady hot spot: hottest node of the section [degC].")
      .def_readonly("T_mean_steady_C", &CaseResult::T_mean_steady_C, "Steady area-mean temperature [degC].")
      .def_readonly("t_steady_s", &CaseResult::t_steady_s, "Time to steady state [s].")
      .def_readonly("T_max_transient_C", &CaseResult::T_max_transient_C, "[degC].")
      .def_readonly("T_steady_lumped_C", &CaseResult::T_steady_lumped_C, "Steady lumped balance, eq. 2 [degC].")
      .def_readonly("coupling_dT_early_C", &CaseResult::coupling_dT_early_C,
                    "max |T_coupled - T_uncoupled| over the early window [K].")
      .def_property_readonly("time_s", arr(&CaseResult::time_s), "float64 (k,) [s].")
      .def_property_readonly("T_max_C", arr(&CaseResult::T_max_C), "float64 (k,) [degC].")
      .def_property_readonly("T_mean_C", arr(&CaseResult::T_mean_C), "float64 (k,) [degC].")
      .def_property_readonly("T_sensor_C", arr(&CaseResult::T_sensor_C), "float64 (k,) [degC].")
      .def_readonly("pulley_names", &CaseResult::pulley_names)
      .def_property_readonly(
          "pulley_T_C",
          [](const CaseResult& r) {
            const auto n = static_cast<py::ssize_t>(r.pulley_T_C.size());
            const py::ssize_t k = n ? static_cast<py::ssize_t>(r.pulley_T_C[0].size()) : 0;
            py::array_t<double> a({n, k});
            for (py::ssize_t i = 0; i < n; ++i) std::copy(r.pulley_T_C[i].begin(), r.pulley_T_C[i].end(), a.mutable_data(i, 0));
            return a;
          },
          "Pulley temperatures, float64 (num_pulleys, k) [degC] (empty when uncoupled).")
      .def_property_readonly("final_field_K", arr(&CaseResult::final_field_K), "Field at the end, float64 (n,) [K].")
      .def_property_readonly("steady_field_K", arr(&CaseResult::steady_field_K), "Steady field, float64 (n,) [K].")
      .def_property_readonly("snapshot_time_s", arr(&CaseResult::snapshot_time_s),
                             "Times of the field snapshots written to field.pvd, float64 (s,) [s].")
      .def_property_readonly(
          "mesh", [](const CaseResult& r) { return std::const_pointer_cast<thermal::Mesh>(r.mesh); },
          "The section Mesh the fields live on (None if the thermal stage did not run).")
      .def_readonly("life_temperature", &CaseResult::life_temperature,
                    "Which temperature the life rates: 'hot_spot', 'sensor' or 'mean'.")
      .def_readonly("T_life_C", &CaseResult::T_life_C, "The steady temperature the life rates (see life_temperature) [degC].")
      .def_readonly("life_factor", &CaseResult::life_factor, "L(T_life)/L_ref [-].")
      .def_readonly("consumed_life_transient", &CaseResult::consumed_life_transient,
                    "Miner damage of the transient history of the same temperature [-].")
      .def_readonly("timings", &CaseResult::timings, "List of StageTiming.")
      .def_readonly("belt_state", &CaseResult::belt_state, "The belt at the end of the dynamics run (BeltState; empty otherwise).")
      .def_readonly("belt_state_pulleys", &CaseResult::belt_state_pulleys, "Pulley names belt_state.contact_pulley indexes.")
      .def_readonly("dynamics_report", &CaseResult::dynamics_report,
                    "Status, revolutions, steps and energy residual of the dynamics (dynamics loss source).")
      .def("__repr__", [](const CaseResult& r) {
        return "CaseResult(id='" + r.id + "', ok=" + (r.ok ? "True" : "False") +
               ", T_steady_C=" + std::to_string(r.T_steady_C) + ")";
      });

  m.def("run_case",
        [](const Case& c, std::optional<PipelineOptions> o, std::optional<py::function> progress,
           std::optional<py::function> stage_progress) {
          SafeProgress p(std::move(progress), std::move(stage_progress));
          CaseResult r;
          {
            py::gil_scoped_release unlock;
            r = run_case(c, o ? *o : c.settings ? *c.settings : PipelineOptions{}, p.get(), p.get_stage());
          }
          p.rethrow();
          return r;
        },
        "case"_a, "options"_a = py::none(), "progress"_a = py::none(), "stage_progress"_a = py::none(),
        "Run one case: layout, losses, loads, transient + steady FEM, life. Without `options` the `settings:` "
        "of the case table the case was loaded from are used (Case.settings; defaults if it has none), as "
        "belt_sim does. Case failures are reported in the result (ok, error); invalid options raise "
        "InvalidInputError. progress(case_id, stage, seconds) at each stage's end; stage_progress(case_id, "
        "ProgressInfo, seconds) inside the dynamics and thermal stages (at most once per "
        "options.progress_interval).");
  m.def("run_table",
        [](const CaseTable& t, std::optional<PipelineOptions> o, int jobs, std::optional<py::function> progress,
           std::optional<py::function> stage_progress) {
          SafeProgress p(std::move(progress), std::move(stage_progress));
          std::vector<CaseResult> results;
          {
            py::gil_scoped_release unlock;
            const PipelineOptions opts = o ? *o : t.settings ? *t.settings : PipelineOptions{};
            results = run_table(t, opts, jobs, p.get(), p.get_stage());
          }
          p.rethrow();
          return results;
        },
        "table"_a, "options"_a = py::none(), "jobs"_a = 1, "progress"_a = py::none(), "stage_progress"_a = py::none(),
        "Run all cases with `jobs` threads (results in table order, identical to a serial run). Without "
        "`options` the table's `settings:` (CaseTable.settings, parsed when it was loaded; defaults if it has "
        "none) are used, as belt_sim does. Callbacks as for run_case (never called concurrently).");
  m.def("summary_header", &summary_header, "table"_a, "Column names of summary.csv.");
  m.def("summary_row", &summary_row, "table"_a, "result"_a, "One summary.csv row as strings (as belt_sim writes it).");
  m.def("summary_values", &summary_values, "table"_a, "result"_a,
        "One case's summary as (column, value) pairs in summary.csv's column order: numbers as float (in the "
        "unit the column names), text as str, empty as None; summary.json holds the same numbers.");
  m.def("write_results",
        [](const std::filesystem::path& dir, const CaseTable& t, const std::vector<CaseResult>& r) {
          write_results(dir.string(), t, r);
        },
        "dir"_a, "table"_a, "results"_a, release(),
        "Write summary.csv, summary.json and case_<id>/{temperature.csv, losses.csv, belt_state.csv, field.vtu, "
        "field_steady.vtu, field_NNNN.vtu, field.pvd} (each atomically).");
  m.def("compare_report",
        [](const std::filesystem::path& ref, const CaseTable& t, const std::vector<CaseResult>& r) {
          return compare_report(ref.string(), t, r);
        },
        "reference_file"_a, "table"_a, "results"_a, release(),
        "Text report of our losses, loads and temperatures next to the paper's (data/paper_reference.yaml).");
}

}  // namespace

void init_cases(py::module_& m) {
  using namespace vbelt::cases;
  using namespace pybind11::literals;

  py::native_enum<TensionMeaning>(m, "TensionMeaning", "enum.Enum",
                                  "What a case's tension means (docs/model/layout.md#what-a-cases-tension-means).")
      .value("SLACK_SPAN", TensionMeaning::SlackSpan,
             "Tension of the span leaving the driving pulley, held by the tensioner.")
      .value("INSTALLED", TensionMeaning::Installed, "Uniform static span tension at rest.")
      .value("HUB_FORCE", TensionMeaning::HubForce, "Belt force on the tensioner pulley at rest.")
      .finalize();

  py::class_<GivenLosses> given(m, "GivenLosses", "Loss values given in the case file [W].");
  def_kwargs_init<GivenLosses>(given);
  given.def_readwrite("external", &GivenLosses::external, "Friction loss per pulley name [W] (dict, copied).")
      .def_readwrite("internal", &GivenLosses::internal, "Internal (hysteresis) loss [W].");

  py::class_<Case> c(m, "Case", "One operating point: driving speed, load torques, belt tension, drive.");
  def_kwargs_init<Case>(c);
  c.def_readwrite("id", &Case::id, "Case id, e.g. '1' or 'extreme'.")
      .def_readwrite("driving_speed", &Case::driving_speed, "Driving pulley speed [rad/s].")
      .def_readwrite("load_torque", &Case::load_torque,
                     "Load torque per driven pulley name [N m] (dict, copied: assign a new dict to change it).")
      .def_readwrite("tension", &Case::tension, "Belt tension [N]; meaning given by tension_meaning.")
      .def_readwrite("tension_meaning", &Case::tension_meaning, "TensionMeaning.")
      .def_readwrite("duration", &Case::duration, "Duration in a duty cycle [s] (0 = not given).")
      .def_readwrite("given_losses", &Case::given_losses, "GivenLosses or None (copied).")
      .def_readwrite("drive", &Case::drive, "The drive with this case's overrides applied (by reference).")
      .def_readwrite("where", &Case::where, "Where the case is defined.")
      .def("copy", [](const Case& self) { return Case(self); }, "A deep copy.")
      .def("__copy__", [](const Case& self) { return Case(self); })
      .def("__deepcopy__", [](const Case& self, py::dict) { return Case(self); }, "memo"_a);

  py::bind_vector<std::vector<Case>>(m, "CaseList", "List of cases (by reference).");
  py::implicitly_convertible<py::list, std::vector<Case>>();
  py::implicitly_convertible<py::tuple, std::vector<Case>>();

  py::class_<CaseTable> t(m, "CaseTable", "A table of operating cases on one drive.");
  def_kwargs_init<CaseTable>(t);
  t.def_readwrite("source_file", &CaseTable::source_file, "The case table file.")
      .def_readwrite("drive_file", &CaseTable::drive_file, "The drive file it references (resolved path).")
      .def_readwrite("title", &CaseTable::title, "Title.")
      .def_readwrite("cases", &CaseTable::cases, "Cases (CaseList, by reference).")
      .def("__len__", [](const CaseTable& self) { return self.cases.size(); })
      .def("case", [](CaseTable& self, const std::string& id) -> Case& {
             for (auto& cs : self.cases)
               if (cs.id == id) return cs;
             throw py::key_error("no case with id '" + id + "'");
           },
           "id"_a, py::return_value_policy::reference_internal, "The case with this id (by reference).")
      .def("copy", [](const CaseTable& self) { return CaseTable(self); }, "A deep copy.")
      .def("__copy__", [](const CaseTable& self) { return CaseTable(self); })
      .def("__deepcopy__", [](const CaseTable& self, py::dict) { return CaseTable(self); }, "memo"_a);

  py::class_<StaticState>(m, "StaticState", "The drive at rest under a case's installed tension.")
      .def_readonly("span_tension", &StaticState::span_tension, "Uniform span tension at rest [N].")
      .def_readonly("layout", &StaticState::layout, "Layout at rest (tensioner solved, if any).")
      .def_readonly("target_length", &StaticState::target_length, "Stretched belt length solved for [m].");
  m.def("static_state", &static_state, "case"_a, py::call_guard<py::gil_scoped_release>(),
        "Layout at rest of a case (tensioner solved for the stretched length); raises "
        "InvalidInputError naming the case if the belt cannot close within the travel.");
  m.def("layout_report", &layout_report, "case"_a, "state"_a,
        "Text table of a case at rest: span lengths, wrap angles and sides, total length, tensioner angle.");

  bind_pipeline(m);
  // After bind_pipeline, so that the signatures name PipelineOptions.
  c.def_property("settings", &settings_get<Case>, &settings_set<Case>,
                    "PipelineOptions of the case table's `settings:` (a copy; None if it has none), the "
                    "default options of run_case.");
  t.def_property("settings", &settings_get<CaseTable>, &settings_set<CaseTable>,
                    "PipelineOptions of the table's `settings:` (a copy; None if it has none), the default "
                    "options of run_table. Each case keeps its own Case.settings.");
}

}  // namespace vbelt::python
