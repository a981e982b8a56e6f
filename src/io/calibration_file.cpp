// A calibration file's overrides; see include/vbelt/io/calibration_file.hpp.
#include "vbelt/io/calibration_file.hpp"

#include "detail/settings.hpp"
#include "detail/yaml_reader.hpp"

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
