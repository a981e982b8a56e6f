#include "yaml_reader.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "vbelt/core/units.hpp"

namespace vbelt::io::detail {

namespace {
struct ForeignScope {
  std::vector<YAML::Node> nodes;
  std::string file;
};
thread_local std::vector<ForeignScope> foreign_scopes;

void collect(const YAML::Node& n, std::vector<YAML::Node>& out) {
  out.push_back(n);
  if (n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it) {
      out.push_back(it->first);
      collect(it->second, out);
    }
  else if (n.IsSequence())
    for (std::size_t i = 0; i < n.size(); ++i) collect(n[i], out);
}
}  // namespace

ForeignNodes::ForeignNodes(const YAML::Node& tree, std::string file) {
  ForeignScope scope;
  scope.file = std::move(file);
  collect(tree, scope.nodes);
  foreign_scopes.push_back(std::move(scope));
}

ForeignNodes::~ForeignNodes() { foreign_scopes.pop_back(); }

SourceLocation location(const YAML::Node& node, const std::string& file) {
  SourceLocation loc;
  loc.file = file;
  for (const auto& scope : foreign_scopes)
    for (const auto& n : scope.nodes)
      if (n.is(node)) loc.file = scope.file;
  if (node.IsDefined()) {
    const YAML::Mark m = node.Mark();
    if (!m.is_null()) {
      loc.line = m.line + 1;
      loc.column = m.column + 1;
    }
  }
  return loc;
}

MapReader::MapReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap())
    throw InvalidInput(location(node_, file_), path_.empty() ? "<document>" : path_,
                       "expected a mapping of keys to values");
}

std::string MapReader::key_path(const std::string& key) const {
  if (path_.empty()) return key;
  if (key.empty()) return path_;
  return path_ + "." + key;
}

void MapReader::fail(const std::string& key, const std::string& what) const {
  const YAML::Node at = (!key.empty() && node_[key]) ? node_[key] : node_;
  throw InvalidInput(location(at, file_), key_path(key), what);
}

void MapReader::fail_at(const YAML::Node& at, const std::string& key, const std::string& what) const {
  throw InvalidInput(location(at, file_), key_path(key), what);
}

bool MapReader::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node MapReader::node(const std::string& key) {
  used_.insert(key);
  YAML::Node n = node_[key];
  if (!n) fail("", "missing required key '" + key_path(key) + "'");
  return n;
}

std::optional<YAML::Node> MapReader::opt_node(const std::string& key) {
  used_.insert(key);
  YAML::Node n = node_[key];
  if (!n || n.IsNull()) return std::nullopt;
  return n;
}

namespace {
double convert(const YAML::Node& n, const std::string& file, const std::string& key, const std::string& si_unit,
               bool difference) {
  if (!n.IsScalar())
    throw InvalidInput(location(n, file), key, "expected a value with a unit of " + si_unit);
  try {
    return difference ? units::difference_to_si(n.Scalar(), si_unit) : units::to_si(n.Scalar(), si_unit);
  } catch (const std::invalid_argument& e) {
    throw InvalidInput(location(n, file), key, e.what());
  }
}
}  // namespace

double quantity_of(const YAML::Node& n, const std::string& file, const std::string& key,
                   const std::string& si_unit) {
  return convert(n, file, key, si_unit, false);
}

double quantity_difference_of(const YAML::Node& n, const std::string& file, const std::string& key,
                              const std::string& si_unit) {
  return convert(n, file, key, si_unit, true);
}

double MapReader::quantity(const std::string& key, const std::string& si_unit) {
  return quantity_of(node(key), file_, key_path(key), si_unit);
}

std::optional<double> MapReader::opt_quantity(const std::string& key, const std::string& si_unit) {
  auto n = opt_node(key);
  if (!n) return std::nullopt;
  return quantity_of(*n, file_, key_path(key), si_unit);
}

double MapReader::quantity_or(const std::string& key, const std::string& si_unit, double fallback) {
  auto v = opt_quantity(key, si_unit);
  return v ? *v : fallback;
}

std::optional<double> MapReader::opt_quantity_difference(const std::string& key, const std::string& si_unit) {
  auto n = opt_node(key);
  if (!n) return std::nullopt;
  return quantity_difference_of(*n, file_, key_path(key), si_unit);
}

double MapReader::quantity_difference_or(const std::string& key, const std::string& si_unit, double fallback) {
  auto v = opt_quantity_difference(key, si_unit);
  return v ? *v : fallback;
}

std::vector<double> MapReader::quantity_list(const std::string& key, const std::string& si_unit,
                                             std::size_t size) {
  YAML::Node n = node(key);
  if (!n.IsSequence() || (size && n.size() != size))
    fail(key, "expected a list of " + (size ? std::to_string(size) + " " : std::string()) +
                  "values with units of " + si_unit);
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(quantity_of(n[i], file_, key_path(key) + "[" + std::to_string(i) + "]", si_unit));
  return out;
}

std::string MapReader::str(const std::string& key) {
  YAML::Node n = node(key);
  if (!n.IsScalar()) fail(key, "expected a text value");
  return n.Scalar();
}

std::optional<std::string> MapReader::opt_str(const std::string& key) {
  auto n = opt_node(key);
  if (!n) return std::nullopt;
  if (!n->IsScalar()) fail(key, "expected a text value");
  return n->Scalar();
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& allowed) {
  auto v = opt_choice(key, allowed);
  if (!v) fail("", "missing required key '" + key_path(key) + "'");
  return *v;
}

std::optional<std::string> MapReader::opt_choice(const std::string& key,
                                                 const std::vector<std::string>& allowed) {
  auto v = opt_str(key);
  if (!v) return std::nullopt;
  for (const auto& a : allowed)
    if (*v == a) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "value '" + *v + "' is not one of: " + list);
}

int MapReader::integer(const std::string& key) {
  auto v = opt_integer(key);
  if (!v) fail("", "missing required key '" + key_path(key) + "'");
  return *v;
}

std::optional<int> MapReader::opt_integer(const std::string& key) {
  auto n = opt_node(key);
  if (!n) return std::nullopt;
  try {
    return n->as<int>();
  } catch (const YAML::Exception&) {
    fail(key, "expected an integer, got '" + (n->IsScalar() ? n->Scalar() : std::string("<non-scalar>")) + "'");
  }
}

std::optional<bool> MapReader::opt_bool(const std::string& key) {
  auto n = opt_node(key);
  if (!n) return std::nullopt;
  try {
    return n->as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false, got '" + (n->IsScalar() ? n->Scalar() : std::string("<non-scalar>")) + "'");
  }
}

void MapReader::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (!used_.count(key)) {
      std::string known;
      for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
      throw InvalidInput(location(it->first, file_), key_path(key),
                         "unknown key '" + key + "' (allowed here: " + known + ")");
    }
  }
}

YAML::Node load_yaml_text(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    SourceLocation loc{file, e.mark.line + 1, e.mark.column + 1};
    throw InvalidInput(loc, "", "YAML syntax error: " + e.msg);
  }
}

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open '" + path + "' for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_yaml_text(ss.str(), path);
}

YAML::Node merge_overrides(const YAML::Node& base, const YAML::Node& over, const std::string& file,
                           const std::string& path) {
  if (!over.IsMap() || !base.IsDefined()) return over;
  if (base.IsSequence()) {
    YAML::Node out = YAML::Clone(base);
    for (auto it = over.begin(); it != over.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      bool found = false;
      for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i].IsMap() && out[i]["name"] && out[i]["name"].as<std::string>() == name) {
          out[i] = merge_overrides(base[i], it->second, file, path + "." + name);
          found = true;
        }
      }
      if (!found)
        throw InvalidInput(location(it->first, file), path + "." + name,
                           "override names '" + name + "', which is not an item of '" + path + "'");
    }
    return out;
  }
  if (!base.IsMap()) return over;
  YAML::Node out(YAML::NodeType::Map);
  for (auto it = base.begin(); it != base.end(); ++it) out[it->first.as<std::string>()] = it->second;
  for (auto it = over.begin(); it != over.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    const std::string sub = path.empty() ? key : path + "." + key;
    if (base[key])
      out[key] = merge_overrides(base[key], it->second, file, sub);
    else
      out[key] = it->second;  // a new key: the drive reader decides if it is allowed
  }
  return out;
}

}  // namespace vbelt::io::detail
