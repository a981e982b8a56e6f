// vbeltcore — reader of data/paper_reference.yaml (units in every key name).
#include "vbelt/losses/paper_reference.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "vbelt/core/error.hpp"
#include "vbelt/core/units.hpp"

namespace vbelt::losses {

namespace {
struct Ctx {
  std::string file;
  SourceLocation at(const YAML::Node& n) const {
    return SourceLocation{file, n.Mark().line >= 0 ? n.Mark().line + 1 : 0,
                          n.Mark().column >= 0 ? n.Mark().column + 1 : 0};
  }
  YAML::Node child(const YAML::Node& parent, const std::string& key) const {
    if (!parent.IsMap())
      throw InvalidInput(at(parent), key, "expected a mapping holding '" + key + "', got " + kind(parent));
    YAML::Node c = parent[key];
    if (!c) throw InvalidInput(at(parent), key, "missing key");
    return c;
  }
  YAML::Node list(const YAML::Node& parent, const std::string& key) const {
    YAML::Node c = child(parent, key);
    if (!c.IsSequence()) throw InvalidInput(at(c), key, "expected a list, got " + kind(c));
    return c;
  }
  static std::string kind(const YAML::Node& n) {
    if (n.IsScalar()) return "the value '" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a mapping";
    return "nothing";
  }
  double num(const YAML::Node& parent, const std::string& key) const {
    YAML::Node c = child(parent, key);
    try {
      return c.as<double>();
    } catch (const YAML::Exception&) {
      throw InvalidInput(at(c), key, "expected a number, got '" + c.as<std::string>("") + "'");
    }
  }
};
}  // namespace

PaperReference load_paper_reference(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw IoError("cannot read paper reference file '" + path + "'");
  } catch (const YAML::ParserException& e) {
    throw InvalidInput(SourceLocation{path, e.mark.line + 1, e.mark.column + 1}, "", e.msg);
  }
  const Ctx c{path};
  PaperReference r;
  r.source_file = path;
  r.driving_pitch_radius = 0.5 * units::mm(c.num(c.child(root, "driving_pulley"), "pitch_diameter_mm"));
  const auto pm = c.child(root, "pulley_material");
  r.pulley_material = {c.num(pm, "conductivity_W_mK"), c.num(pm, "density_kg_m3"), c.num(pm, "specific_heat_J_kgK")};
  const auto b = c.child(root, "belt");
  r.belt.section.shape = SectionShape::V;
  r.belt.section.top_width = units::mm(c.num(b, "top_width_mm"));
  r.belt.section.height = units::mm(c.num(b, "height_mm"));
  r.belt.section.wedge_angle = units::deg(c.num(b, "wedge_angle_deg"));
  r.belt.conductivity = c.num(b, "conductivity_W_mK");
  r.belt.density = c.num(b, "density_kg_m3");
  r.belt.specific_heat = c.num(b, "specific_heat_J_kgK");
  r.ambient_temperature = units::celsius(c.num(root, "test_ambient_C"));
  const auto s3 = c.child(root, "section_III_constants");
  r.printed_alpha = c.num(s3, "heat_partition_alpha");
  r.belt_length = units::mm(c.num(s3, "belt_length_Lb_mm"));
  r.friction_width = units::mm(c.num(s3, "friction_width_Lf_mm"));
  r.section_area = c.num(s3, "section_area_Ab_mm2") * 1e-6;
  r.belt.pitch_length = r.belt_length;
  const auto cp = c.child(s3, "convection_polynomial");
  r.convection = {c.num(cp, "k1"), c.num(cp, "k2"), c.num(cp, "k3"), c.num(cp, "k4"), c.num(cp, "k5")};
  for (const auto& n : c.list(root, "cases")) {
    PaperCase pc;
    pc.id = static_cast<int>(c.num(n, "case"));
    pc.driving_speed = units::rpm(c.num(n, "speed_rpm"));
    pc.losses.pulley_names = {"driving", "tensioner", "driven1", "idler", "driven2"};
    for (const auto& name : pc.losses.pulley_names) pc.losses.external.push_back(c.num(n, name + "_W"));
    pc.losses.internal = c.num(n, "internal_W");
    pc.losses.source = "paper Tables V/VI (" + path + ")";
    r.cases.push_back(pc);
  }
  for (const auto& n : c.list(root, "table_VIII")) {
    r.table_viii.push_back({static_cast<int>(c.num(n, "case")), c.num(n, "Pf_bar_W_m2"), c.num(n, "Ph_bar_W_m3"),
                            c.num(n, "h_b_W_m2K")});
  }
  if (YAML::Node e = root["extreme_case"]; e && e["steady_temperature_C"])
    r.extreme_steady_temperature = units::celsius(c.num(e, "steady_temperature_C"));
  return r;
}

const PaperCase& PaperReference::find_case(int id) const {
  for (const auto& pc : cases)
    if (pc.id == id) return pc;
  throw InvalidInput("paper reference: no case " + std::to_string(id) + " (cases 1.." +
                     std::to_string(cases.size()) + ")");
}

const PaperTableVIIIRow& PaperReference::find_table_viii(int id) const {
  for (const auto& row : table_viii)
    if (row.id == id) return row;
  throw InvalidInput("paper reference: no Table VIII row for case " + std::to_string(id));
}

double PaperReference::pitch_line_speed(int id) const { return find_case(id).driving_speed * driving_pitch_radius; }

}  // namespace vbelt::losses
