// Calibration of a case table: the settings keys as parameters, the table's
// predictor, and the calibration.yaml / calibration_report.csv writers; see
// include/vbelt/cases/calibration.hpp.
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include "vbelt/cases/calibration.hpp"
#include "vbelt/cases/static_state.hpp"
#include "vbelt/core/error.hpp"
#include "vbelt/core/units.hpp"
#include "vbelt/core/version.hpp"
#include "vbelt/io/output.hpp"
#include "vbelt/losses/quasi_static.hpp"

namespace vbelt::cases {

namespace {

/// The accessor of the numeric settings key `key` inside PipelineOptions.
FieldRef<PipelineOptions, double> real_ref(const std::string& key) {
  const SettingInfo* info = find_setting(key);
  if (!info) throw InvalidInput("calibration: unknown settings key '" + key + "' (keys: belt_sim --list-settings)");
  if (info->kind != FieldKind::Quantity)
    throw InvalidInput("calibration: settings key '" + key + "' is not a numeric quantity");
  if (info->section.empty()) {
    for (const auto& f : pipeline_option_fields())
      if (f.name == info->name) return f.real;
  } else if (info->section == "dynamics") {
    for (const auto& f : dynamics::dynamics_option_fields())
      if (f.name == info->name) return f.real.within(&PipelineOptions::dynamics);
  } else if (info->section == "life") {
    for (const auto& f : life::life_option_fields())
      if (f.name == info->name) return f.real.within(&PipelineOptions::life);
  }
  throw InvalidInput("calibration: settings key '" + key + "' cannot be calibrated");
}

/// The mechanics of a case solved once (dynamics source).
LossResult solve_mechanics(const Case& c, const LayoutResult& lay, const PipelineOptions& o) {
  (void)c, (void)lay, (void)o;
  throw InvalidInput("calibration: the loss source 'dynamics' needs the re-evaluable loss model; use --losses quasi_static");
}

std::vector<double> load_torques(const Case& c) {
  std::vector<double> t;
  for (const auto& p : c.drive.pulleys) t.push_back(c.load_torque.count(p.name) ? c.load_torque.at(p.name) : 0.0);
  return t;
}

/// The table's cases solved once (layout; the mechanics for the dynamics
/// source), then predict_case_losses with the settings keys set to θ.
class SolvedTablePredictor : public LossPredictor {
 public:
  SolvedTablePredictor(const CaseTable& table, const PipelineOptions& base, const std::vector<std::string>& keys,
                       int jobs, const std::function<void(const std::string&, double)>& progress)
      : table_(table), base_(base) {
    for (const auto& k : keys) refs_.push_back(real_ref(k));
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t n = table_.cases.size();
    layouts_.resize(n);
    solved_.resize(n);
    std::vector<std::string> errors(n);
    std::mutex lock;
    std::size_t next = 0;
    auto work = [&] {
      for (;;) {
        std::size_t i;
        {
          std::lock_guard<std::mutex> g(lock);
          if (next >= n) return;
          i = next++;
        }
        try {
          solve_case(i);
        } catch (const std::exception& e) {
          errors[i] = e.what();
        }
        std::lock_guard<std::mutex> g(lock);
        if (progress) progress(table_.cases[i].id, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::max(1, jobs); ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    for (std::size_t i = 0; i < n; ++i)
      if (!errors[i].empty()) throw SolverError("calibration: case " + table_.cases[i].id + ": " + errors[i], 0.0, "");
  }
  std::size_t num_cases() const override { return table_.cases.size(); }
  CaseLosses predict(std::size_t i, const std::vector<double>& theta) const override {
    PipelineOptions o = base_;
    for (std::size_t k = 0; k < refs_.size(); ++k) refs_[k](o) = theta[k];
    return predict_case_losses(table_.cases[i], layouts_[i], solved_[i], o);
  }

 private:
  void solve_case(std::size_t i) {
    const Case& c = table_.cases[i];
    layouts_[i] = solve_layout(c, base_.dynamics);
    if (base_.loss_source == LossSource::Dynamics) solved_[i] = solve_mechanics(c, layouts_[i], base_);
  }
  CaseTable table_;
  PipelineOptions base_;
  std::vector<FieldRef<PipelineOptions, double>> refs_;
  std::vector<LayoutResult> layouts_;
  std::vector<LossResult> solved_;
};

std::string with_unit(double v, const std::string& unit) {
  return unit == "1" || unit.empty() ? exact_number(v) : exact_number(v) + " " + unit;
}

void emit_losses(YAML::Emitter& y, const char* key, const CaseLosses& l, const std::vector<std::string>& names) {
  y << YAML::Key << key << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "internal" << YAML::Value << with_unit(l.internal, "W");
  y << YAML::Key << "external_total" << YAML::Value << with_unit(l.external_total(), "W");
  y << YAML::Key << "external" << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (std::size_t j = 0; j < l.external.size() && j < names.size(); ++j)
    y << YAML::Key << names[j] << YAML::Value << with_unit(l.external[j], "W");
  y << YAML::EndMap << YAML::EndMap;
}

}  // namespace

CaseLosses predict_case_losses(const Case& c, const LayoutResult& lay, const LossResult& solved,
                               const PipelineOptions& o) {
  (void)solved;
  if (o.loss_source != LossSource::QuasiStatic)
    throw InvalidInput("calibration: the loss source 'dynamics' needs the re-evaluable loss model; use --losses quasi_static");
  losses::QuasiStaticOptions q;
  q.eta0 = o.dynamics.hysteresis.eta0;
  q.f0 = o.dynamics.hysteresis.f0;
  q.n = o.dynamics.hysteresis.n;
  const auto r = losses::quasi_static(c.drive, lay.rest_layout, c.driving_speed, lay.rest_tension, load_torques(c), q);
  if (r.gross_slip) throw SolverError("quasi-static belt theory: " + r.message, 0.0, "a higher tension");
  return {r.losses.external, r.losses.internal};
}

void set_setting_value(PipelineOptions& o, const std::string& key, double value) { real_ref(key)(o) = value; }
double setting_value(const PipelineOptions& o, const std::string& key) { return real_ref(key)(o); }

std::vector<CalibrationCase> calibration_cases(const CaseTable& table) {
  std::vector<CalibrationCase> out;
  for (const auto& c : table.cases) {
    CalibrationCase cc;
    cc.id = c.id;
    cc.speed_rpm = c.driving_speed * 60.0 / (2.0 * units::pi);
    for (const auto& [n, m] : c.load_torque) cc.load_torque += m;
    for (const auto& p : c.drive.pulleys) cc.pulley_names.push_back(p.name);
    if (c.given_losses) {
      cc.has_reference = true;
      for (const auto& p : c.drive.pulleys) {
        auto it = c.given_losses->external.find(p.name);
        cc.reference.external.push_back(it == c.given_losses->external.end() ? 0.0 : it->second);
      }
      cc.reference.internal = c.given_losses->internal;
    }
    out.push_back(std::move(cc));
  }
  return out;
}

std::unique_ptr<LossPredictor> make_table_predictor(const CaseTable& table, const PipelineOptions& base,
                                                    const std::vector<std::string>& keys, int jobs,
                                                    const std::function<void(const std::string&, double)>& progress) {
  if (base.loss_source == LossSource::Given)
    throw InvalidInput("calibration: the loss source 'given' has no parameters (use dynamics or quasi_static)");
  return std::make_unique<SolvedTablePredictor>(table, base, keys, jobs, progress);
}

CalibrationResult calibrate_table(const CaseTable& table, const PipelineOptions& base, CalibrationOptions options,
                                  int jobs, const std::function<void(const std::string&, double)>& progress) {
  CaseTable ref = table;
  ref.cases.clear();
  for (const auto& c : table.cases)
    if (c.given_losses) ref.cases.push_back(c);
  if (ref.cases.empty())
    throw InvalidInput(table.source_file + ": no case gives reference losses (`losses:`) to calibrate against");
  if (options.parameters.empty()) options.parameters = default_calibration_parameters(base.loss_source);
  std::vector<std::string> keys;
  for (auto& p : options.parameters) {
    const SettingInfo* info = find_setting(p.key);
    if (!info) throw InvalidInput("calibration: unknown settings key '" + p.key + "' (keys: belt_sim --list-settings)");
    if (p.unit.empty()) p.unit = info->unit;
    if (!info->range.contains(p.lower) || !info->range.contains(p.upper))
      throw InvalidInput("calibration parameter " + p.key + ": bounds [" + format_number(p.lower) + ", " +
                         format_number(p.upper) + "] must lie in the key's range " + info->allowed_text);
    keys.push_back(p.key);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto model = make_table_predictor(ref, base, keys, jobs, progress);
  const double prepare = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CalibrationResult r = calibrate(calibration_cases(ref), *model, options);
  r.prepare_seconds = prepare;
  return r;
}

std::vector<CalibrationParameter> default_calibration_parameters(LossSource source) {
  if (source == LossSource::QuasiStatic || source == LossSource::Dynamics)
    return {{"dynamics.hysteresis_eta0", "1", 0.179, 0.01, 1.0}, {"dynamics.hysteresis_n", "1", 0.476, 0.0, 1.5}};
  return {};
}

void write_calibration(const std::string& dir, const CaseTable& table, const CalibrationResult& r,
                       const std::string& command) {
  std::vector<std::string> names;
  if (!table.cases.empty())
    for (const auto& p : table.cases.front().drive.pulleys) names.push_back(p.name);
  YAML::Emitter y;
  y.SetDoublePrecision(8);
  y << YAML::Comment(
      "Calibrated loss parameters (docs/model/calibration.md). Regenerate with the command below;\n"
      "a case table applies `overrides` (settings keys, values with units) with `calibration: <this file>`.");
  y << YAML::BeginMap;
  y << YAML::Key << "command" << YAML::Value << command;
  y << YAML::Key << "version" << YAML::Value << version_string();
  y << YAML::Key << "case_table" << YAML::Value << table.source_file;
  y << YAML::Key << "overrides" << YAML::Value << YAML::BeginMap;
  for (std::size_t k = 0; k < r.parameters.size(); ++k)
    y << YAML::Key << r.parameters[k].key << YAML::Value << with_unit(r.value[k], r.parameters[k].unit);
  y << YAML::EndMap;
  y << YAML::Key << "parameters" << YAML::Value << YAML::BeginSeq;
  for (std::size_t k = 0; k < r.parameters.size(); ++k) {
    const auto& p = r.parameters[k];
    y << YAML::BeginMap << YAML::Key << "key" << YAML::Value << p.key;
    y << YAML::Key << "value" << YAML::Value << with_unit(r.value[k], p.unit);
    y << YAML::Key << "standard_error" << YAML::Value << with_unit(r.standard_error[k], p.unit);
    y << YAML::Key << "initial" << YAML::Value << with_unit(p.initial, p.unit);
    y << YAML::Key << "bounds" << YAML::Value << YAML::Flow << YAML::BeginSeq << with_unit(p.lower, p.unit)
      << with_unit(p.upper, p.unit) << YAML::EndSeq;
    y << YAML::Key << "at_bound" << YAML::Value << static_cast<bool>(r.at_bound[k]);
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "correlation" << YAML::Value << YAML::BeginSeq;
  for (const auto& row : r.correlation) {
    y << YAML::Flow << YAML::BeginSeq;
    for (double v : row) y << std::round(v * 1e4) / 1e4;
    y << YAML::EndSeq;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "weights" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "internal"
    << YAML::Value << r.weights.internal << YAML::Key << "external_total" << YAML::Value << r.weights.external
    << YAML::Key << "per_pulley" << YAML::Value << r.weights.pulley << YAML::EndMap;
  y << YAML::Key << "residuals" << YAML::Value << r.residuals << YAML::Key << "dof" << YAML::Value << r.dof;
  y << YAML::Key << "cost" << YAML::Value << r.cost;
  y << YAML::Key << "residual_variance" << YAML::Value << r.residual_variance;
  y << YAML::Key << "rms_relative_residual" << YAML::Value
    << (r.residuals > 0 ? std::sqrt(2.0 * r.cost / r.residuals) : std::nan(""));
  y << YAML::Key << "iterations" << YAML::Value << r.iterations << YAML::Key << "converged" << YAML::Value
    << r.converged;
  y << YAML::Key << "solver" << YAML::Value << r.solver_report;
  y << YAML::EndMap;
  y << YAML::Key << "consistency" << YAML::Value << YAML::BeginSeq;
  for (const auto& n : r.consistency) y << n;
  y << YAML::EndSeq;
  y << YAML::Key << "flagged_cases" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : r.cases)
    if (c.flagged) y << YAML::Flow << YAML::BeginMap << YAML::Key << "case" << YAML::Value << c.id << YAML::Key
                     << "reason" << YAML::Value << c.flag_reason << YAML::EndMap;
  y << YAML::EndSeq;
  y << YAML::Key << "cases" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : r.cases) {
    y << YAML::BeginMap << YAML::Key << "id" << YAML::Value << c.id;
    if (!c.has_reference) {
      y << YAML::Key << "note" << YAML::Value << "no reference losses: predicted, not fitted";
      emit_losses(y, "fit", c.fit, names);
      y << YAML::EndMap;
      continue;
    }
    emit_losses(y, "reference", c.reference, names);
    emit_losses(y, "fit", c.fit, names);
    emit_losses(y, "leave_one_out", c.loo, names);
    y << YAML::Key << "leave_one_out_error" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "internal" << YAML::Value << c.loo_internal_error << YAML::Key << "external_total" << YAML::Value
      << c.loo_external_error << YAML::EndMap;
    y << YAML::Key << "flagged" << YAML::Value << c.flagged;
    y << YAML::EndMap;
  }
  y << YAML::EndSeq;
  y << YAML::Key << "timing" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "prepare"
    << YAML::Value << with_unit(r.prepare_seconds, "s") << YAML::Key << "fit" << YAML::Value
    << with_unit(r.fit_seconds, "s") << YAML::Key << "leave_one_out" << YAML::Value << with_unit(r.loo_seconds, "s")
    << YAML::EndMap;
  y << YAML::EndMap;
  // calibration_report.csv: one row per case (W; errors relative).
  std::ostringstream csv;
  csv << "case,has_reference,P_int_ref_W,P_int_fit_W,P_int_loo_W,P_ext_ref_W,P_ext_fit_W,P_ext_loo_W,"
         "P_int_loo_rel_error,P_ext_loo_rel_error,flagged";
  for (const auto& n : names) csv << ",P_ext_" << n << "_ref_W,P_ext_" << n << "_fit_W,P_ext_" << n << "_loo_W";
  csv << ",flag_reason\n";
  auto num = [](double v) { return io::number(v); };
  for (const auto& c : r.cases) {
    const bool ref = c.has_reference;
    csv << c.id << "," << (ref ? "true" : "false") << "," << (ref ? num(c.reference.internal) : "") << ","
        << num(c.fit.internal) << "," << (ref ? num(c.loo.internal) : "") << ","
        << (ref ? num(c.reference.external_total()) : "") << "," << num(c.fit.external_total()) << ","
        << (ref ? num(c.loo.external_total()) : "") << "," << (ref ? num(c.loo_internal_error) : "") << ","
        << (ref ? num(c.loo_external_error) : "") << "," << (c.flagged ? "true" : "false");
    for (std::size_t j = 0; j < names.size(); ++j) {
      auto at = [j](const CaseLosses& l) { return j < l.external.size() ? l.external[j] : std::nan(""); };
      csv << "," << (ref ? num(at(c.reference)) : "") << "," << num(at(c.fit)) << "," << (ref ? num(at(c.loo)) : "");
    }
    std::string reason = c.flag_reason;
    for (auto& ch : reason)
      if (ch == '"') ch = '\'';
    csv << ",\"" << reason << "\"\n";
  }
  std::filesystem::create_directories(dir);
  io::write_file_atomic(dir + "/calibration_report.csv", csv.str());
  io::write_file_atomic(dir + "/calibration.yaml", std::string(y.c_str()) + "\n");
}

}  // namespace vbelt::cases
