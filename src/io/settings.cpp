// The settings of a case-table run; see include/vbelt/io/settings.hpp.
#include "vbelt/io/settings.hpp"

#include <yaml-cpp/yaml.h>

#include "detail/settings.hpp"
#include "detail/yaml_reader.hpp"
#include "vbelt/core/error.hpp"

namespace vbelt::cases {

const char* to_string(LossSource s) {
  switch (s) {
    case LossSource::Dynamics: return "dynamics";
    case LossSource::Given: return "given";
    case LossSource::QuasiStatic: return "quasi_static";
  }
  return "?";
}

void PipelineOptions::validate() const {
  require(load_profile == "physical" || load_profile == "paper",
          "settings.load_profile must be 'physical' or 'paper', got '" + load_profile + "'");
  dynamics.validate();
  require(duration > 0 && duration <= 1e6, "settings.duration must be in (0, 1e6] s, got " + std::to_string(duration));
  require(time_step > 0 && time_step <= duration,
          "settings.time_step must be in (0, duration] s, got " + std::to_string(time_step));
  require(element_size >= 1e-5 && element_size <= 5e-3,
          "settings.element_size must be in [0.01, 5] mm, got " + std::to_string(element_size * 1e3) + " mm");
  require(element_order == 1 || element_order == 2,
          "settings.element_order must be 1 or 2, got " + std::to_string(element_order));
  require(contact_conductance >= 0 && contact_conductance < 1e6,
          "settings.contact_conductance must be in [0, 1e6) W/(m^2 K)");
  require(default_face_width > 0, "settings.default_face_width must be > 0");
  require(early_window > 0, "settings.early_window must be > 0 s");
  require(progress_interval >= 0, "settings.progress_interval must be >= 0 s");
  require(max_duration >= duration && max_duration <= 1e7,
          "settings.max_duration must be in [duration, 1e7] s, got " + std::to_string(max_duration));
  require(snapshot_intervals >= 1 && snapshot_intervals <= 1000,
          "snapshot_intervals must be in [1, 1000], got " + std::to_string(snapshot_intervals));
  life.validate();
}

PipelineOptions read_settings(const std::string& case_file, PipelineOptions o) {
  YAML::Node root = io::detail::load_yaml_file(case_file);
  if (!root.IsMap() || !root["settings"]) return o;
  return io::detail::read_settings_node(root["settings"], case_file, std::move(o));
}

}  // namespace vbelt::cases

namespace vbelt::io::detail {

using cases::LossSource;
using cases::PipelineOptions;

PipelineOptions read_settings_node(const YAML::Node& settings, const std::string& case_file, PipelineOptions o) {
  MapReader r(settings, case_file, "settings");
  if (auto v = r.opt_choice("losses", {"dynamics", "given", "quasi_static"}))
    o.loss_source = *v == "given" ? LossSource::Given : *v == "quasi_static" ? LossSource::QuasiStatic : LossSource::Dynamics;
  if (auto v = r.opt_choice("load_profile", {"physical", "paper"})) o.load_profile = *v;
  if (auto dn = r.opt_node("dynamics")) {
    MapReader dr(*dn, case_file, "settings.dynamics");
    auto& d = o.dynamics;
    if (auto v = dr.opt_integer("num_nodes")) d.num_nodes = *v;
    if (auto v = dr.opt_choice("method", {"transient", "steady"})) d.method = dynamics::parse_dynamics_method(*v);
    d.steady_node_spacing = dr.quantity_or("steady_node_spacing", "m", d.steady_node_spacing);
    if (auto v = dr.opt_integer("steady_max_iterations")) d.steady_max_iterations = *v;
    d.rtol = dr.quantity_or("rtol", "1", d.rtol);
    d.max_step = dr.quantity_or("max_step", "s", d.max_step);
    d.output_interval = dr.quantity_or("output_interval", "s", d.output_interval);
    d.ramp_time = dr.quantity_or("ramp_time", "s", d.ramp_time);
    if (auto v = dr.opt_integer("max_revolutions")) d.max_revolutions = *v;
    if (auto v = dr.opt_integer("min_revolutions")) d.min_revolutions = *v;
    d.steady_tolerance = dr.quantity_or("steady_tolerance", "1", d.steady_tolerance);
    d.stiction_velocity = dr.quantity_or("stiction_velocity", "m/s", d.stiction_velocity);
    d.hysteresis_eta0 = dr.quantity_or("hysteresis_eta0", "1", d.hysteresis_eta0);
    d.hysteresis_f0 = dr.quantity_or("hysteresis_f0", "Hz", d.hysteresis_f0);
    d.hysteresis_n = dr.quantity_or("hysteresis_n", "1", d.hysteresis_n);
    if (auto v = dr.opt_bool("initial_spin")) d.initial_spin = *v;
    if (auto v = dr.opt_bool("initial_loaded")) d.initial_loaded = *v;
    if (auto v = dr.opt_bool("contact_on_wraps_only")) d.contact_on_wraps_only = *v;
    d.wrap_margin_angle = dr.quantity_or("wrap_margin_angle", "rad", d.wrap_margin_angle);
    if (auto v = dr.opt_integer("contact_points")) d.contact_points = *v;
    if (auto v = dr.opt_integer("max_order")) d.max_order = *v;
    d.atol_velocity = dr.quantity_or("atol_velocity", "m/s", d.atol_velocity);
    d.arm_stiction_rate = dr.quantity_or("arm_stiction_rate", "rad/s", d.arm_stiction_rate);
    dr.finish();
  }
  o.duration = r.quantity_or("duration", "s", o.duration);
  o.time_step = r.quantity_or("time_step", "s", o.time_step);
  if (auto v = r.opt_bool("settle")) o.settle = *v;
  o.max_duration = r.quantity_or("max_duration", "s", o.max_duration);
  o.element_size = r.quantity_or("element_size", "m", o.element_size);
  if (auto v = r.opt_integer("element_order")) o.element_order = *v;
  if (auto v = r.opt_bool("pulley_coupling")) o.pulley_coupling = *v;
  o.contact_conductance = r.quantity_or("contact_conductance", "W/(m^2 K)", o.contact_conductance);
  o.default_face_width = r.quantity_or("default_face_width", "m", o.default_face_width);
  o.early_window = r.quantity_or("early_window", "s", o.early_window);
  if (auto l = r.opt_node("life")) {
    MapReader lr(*l, case_file, "settings.life");
    if (auto m = lr.opt_choice("model", {"halving_rule", "arrhenius"}))
      o.life.model = *m == "arrhenius" ? life::LifeModel::Arrhenius : life::LifeModel::HalvingRule;
    o.life.reference_temperature = lr.quantity_or("reference_temperature", "K", o.life.reference_temperature);
    o.life.reference_life = lr.quantity_or("reference_life", "s", o.life.reference_life);
    o.life.halving_interval = lr.quantity_difference_or("halving_interval", "K", o.life.halving_interval);
    o.life.activation_energy = lr.quantity_or("activation_energy", "J/mol", o.life.activation_energy);
    if (auto t = lr.opt_choice("temperature", {"hot_spot", "sensor", "mean"}))
      o.life.temperature = *t == "sensor" ? life::LifeTemperature::Sensor
                           : *t == "mean" ? life::LifeTemperature::Mean
                                          : life::LifeTemperature::HotSpot;
    lr.finish();
  }
  r.finish();
  try {
    o.validate();
  } catch (const InvalidInput& e) {
    throw InvalidInput(r.where(), "settings", e.what());
  }
  return o;
}

}  // namespace vbelt::io::detail
