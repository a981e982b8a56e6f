// A calibration file's overrides; see include/vbelt/io/calibration_file.hpp.
#include "vbelt/io/calibration_file.hpp"

#include "detail/settings.hpp"
#include "detail/yaml_reader.hpp"

#include <cmath>

namespace vbelt::io {

cases::PipelineOptions apply_calibration_file(const std::string& path, cases::PipelineOptions o) {
  YAML::Node root = detail::load_yaml_file(path);
  detail::MapReader r(root, path, "");
  YAML::Node overrides = r.node("overrides");
  if (!overrides.IsMap()) r.fail("overrides", "expected a mapping of settings keys to values with units");
  YAML::Node settings(YAML::NodeType::Map);
  for (const auto& kv : overrides) {
    const std::string key = kv.first.as<std::string>();
    const cases::SettingInfo* info = cases::find_setting(key);
    if (!info)
      r.fail_at(kv.first, "overrides." + key,
                "unknown settings key (keys as belt_sim --set spells them: belt_sim --list-settings)");
    // The value node keeps its place in `path` for the reader's messages.
    if (info->section.empty())
      settings[info->name] = kv.second;
    else
      settings[info->section][info->name] = kv.second;
  }
  detail::read_settings_fields(settings, path, o);
  try {
    o.validate();
  } catch (const InvalidInput& e) {
    throw InvalidInput(r.where(), "overrides", e.what());
  }
  return o;
}

}  // namespace vbelt::io

namespace vbelt::io {

std::vector<std::vector<double>> CalibrationSummary::covariance() const {
  const std::size_t p = keys.size();
  std::vector<std::vector<double>> c(p, std::vector<double>(p, 0.0));
  for (std::size_t a = 0; a < p; ++a)
    for (std::size_t b = 0; b < p; ++b)
      c[a][b] = (a < correlation.size() && b < correlation[a].size() ? correlation[a][b] : (a == b ? 1.0 : 0.0)) *
                standard_error[a] * standard_error[b];
  return c;
}

CalibrationSummary read_calibration_summary(const std::string& path) {
  YAML::Node root = detail::load_yaml_file(path);
  detail::MapReader r(root, path, "");
  CalibrationSummary s;
  s.path = path;
  s.command = r.opt_str("command").value_or("");
  YAML::Node params = r.node("parameters");
  if (!params.IsSequence()) r.fail("parameters", "expected a list of parameters");
  for (std::size_t k = 0; k < params.size(); ++k) {
    detail::MapReader pr(params[k], path, "parameters[" + std::to_string(k) + "]");
    const std::string key = pr.str("key");
    const cases::SettingInfo* info = cases::find_setting(key);
    if (!info) pr.fail("key", "unknown settings key '" + key + "'");
    s.keys.push_back(key);
    s.value.push_back(pr.quantity("value", info->unit));
    const auto bounds = pr.quantity_list("bounds", info->unit, 2);
    s.lower.push_back(bounds[0]);
    s.upper.push_back(bounds[1]);
    const YAML::Node se = pr.node("standard_error");
    s.standard_error.push_back(se.IsScalar() && se.Scalar().rfind("nan", 0) == 0 ? std::nan("")
                                                                                  : pr.quantity("standard_error", info->unit));
  }
  if (auto c = r.opt_node("correlation"))
    for (const auto& row : *c) {
      std::vector<double> v;
      for (const auto& x : row) v.push_back(x.as<double>());
      s.correlation.push_back(v);
    }
  if (auto c = r.opt_node("consistency"))
    for (const auto& line : *c) s.consistency.push_back(line.as<std::string>());
  if (auto f = r.opt_node("flagged_cases"))
    for (const auto& e : *f) s.flagged.emplace_back(e["case"].as<std::string>(), e["reason"].as<std::string>());
  return s;
}

}  // namespace vbelt::io
