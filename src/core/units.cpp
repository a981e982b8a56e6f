// Unit parsing; see include/vbelt/core/units.hpp for the grammar.
#include "vbelt/core/units.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace vbelt::units {
namespace {

// Base dimension order: L, M, T, Theta, angle, amount of substance.
Dimension dim(double L, double M, double T, double K = 0, double A = 0, double N = 0) {
  Dimension d;
  d.exponent = {L, M, T, K, A, N};
  return d;
}

struct Symbol {
  double scale;
  Dimension dim;
};

// The symbols in the order error messages list them.
const std::vector<std::pair<std::string, Symbol>>& symbol_list() {
  static const std::vector<std::pair<std::string, Symbol>> list = [] {
    std::vector<std::pair<std::string, Symbol>> t;
    const Dimension L = dim(1, 0, 0), M = dim(0, 1, 0), T = dim(0, 0, 1), K = dim(0, 0, 0, 1),
                    A = dim(0, 0, 0, 0, 1), F = dim(1, 1, -2), E = dim(2, 1, -2),
                    P = dim(2, 1, -3), Pa = dim(-1, 1, -2), none = dim(0, 0, 0);
    t.push_back({"m", {1.0, L}});
    t.push_back({"mm", {1e-3, L}});
    t.push_back({"cm", {1e-2, L}});
    t.push_back({"um", {1e-6, L}});
    t.push_back({"km", {1e3, L}});
    t.push_back({"kg", {1.0, M}});
    t.push_back({"g", {1e-3, M}});
    t.push_back({"t", {1e3, M}});
    t.push_back({"s", {1.0, T}});
    t.push_back({"ms", {1e-3, T}});
    t.push_back({"min", {60.0, T}});
    t.push_back({"h", {3600.0, T}});
    t.push_back({"Hz", {1.0, dim(0, 0, -1)}});
    t.push_back({"K", {1.0, K}});
    t.push_back({"rad", {1.0, A}});
    t.push_back({"deg", {pi / 180.0, A}});
    t.push_back({"rev", {2.0 * pi, A}});
    t.push_back({"rpm", {2.0 * pi / 60.0, dim(0, 0, -1, 0, 1)}});
    t.push_back({"N", {1.0, F}});
    t.push_back({"kN", {1e3, F}});
    t.push_back({"J", {1.0, E}});
    t.push_back({"kJ", {1e3, E}});
    t.push_back({"mJ", {1e-3, E}});
    t.push_back({"W", {1.0, P}});
    t.push_back({"kW", {1e3, P}});
    t.push_back({"mW", {1e-3, P}});
    t.push_back({"Pa", {1.0, Pa}});
    t.push_back({"kPa", {1e3, Pa}});
    t.push_back({"MPa", {1e6, Pa}});
    t.push_back({"GPa", {1e9, Pa}});
    t.push_back({"mol", {1.0, dim(0, 0, 0, 0, 0, 1)}});  // activation energies: J/mol
    t.push_back({"%", {0.01, none}});
    t.push_back({"1", {1.0, none}});
    return t;
  }();
  return list;
}

const std::map<std::string, Symbol>& symbols() {
  static const std::map<std::string, Symbol> table(symbol_list().begin(), symbol_list().end());
  return table;
}

Dimension scaled(const Dimension& d, double power) {
  Dimension r;
  for (std::size_t i = 0; i < r.exponent.size(); ++i) r.exponent[i] = d.exponent[i] * power;
  return r;
}

Dimension add(const Dimension& a, const Dimension& b) {
  Dimension r;
  for (std::size_t i = 0; i < r.exponent.size(); ++i) r.exponent[i] = a.exponent[i] + b.exponent[i];
  return r;
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

bool is_temperature_scale(const std::string& u, double& scale, double& offset) {
  if (u == "degC" || u == "\xC2\xB0" "C" || u == "C") {
    scale = 1.0;
    offset = 273.15;
    return true;
  }
  if (u == "degF" || u == "\xC2\xB0" "F" || u == "F") {
    scale = 5.0 / 9.0;
    offset = 273.15 - 32.0 * 5.0 / 9.0;
    return true;
  }
  return false;
}

// Recursive-descent parser over the unit expression.
class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  Unit parse_all() {
    Unit u = parse_product();
    skip_space();
    if (pos_ != s_.size())
      throw std::invalid_argument("unexpected '" + s_.substr(pos_, 1) + "' in unit '" + s_ + "'");
    return u;
  }

 private:
  Unit parse_product() {
    Unit acc;
    bool first = true;
    while (true) {
      skip_space();
      if (pos_ >= s_.size() || s_[pos_] == ')') break;
      int sign = 1;
      if (s_[pos_] == '/') {
        sign = -1;
        ++pos_;
      } else if (s_[pos_] == '*') {
        if (first) throw std::invalid_argument("unit '" + s_ + "' starts with '*'");
        ++pos_;
      }
      skip_space();
      Unit f = parse_factor();
      acc.scale *= std::pow(f.scale, sign);
      acc.dim = add(acc.dim, scaled(f.dim, sign));
      first = false;
    }
    if (first) throw std::invalid_argument("empty unit in '" + s_ + "'");
    return acc;
  }

  Unit parse_factor() {
    Unit base;
    if (pos_ < s_.size() && s_[pos_] == '(') {
      ++pos_;
      base = parse_product();
      if (pos_ >= s_.size() || s_[pos_] != ')')
        throw std::invalid_argument("missing ')' in unit '" + s_ + "'");
      ++pos_;
    } else {
      std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) ||
                                  s_[pos_] == '%' || s_[pos_] == '_'))
        ++pos_;
      std::string sym = s_.substr(start, pos_ - start);
      if (sym.empty())
        throw std::invalid_argument("expected a unit symbol at '" + s_.substr(start) + "' in '" +
                                    s_ + "'");
      auto it = symbols().find(sym);
      if (it == symbols().end())
        throw std::invalid_argument("unknown unit '" + sym + "' in '" + s_ +
                                    "' (known: m mm cm um km kg g t s ms min h Hz K rad deg rev rpm "
                                    "N kN J kJ mJ W kW mW Pa kPa MPa GPa mol %; degC alone)");
      base.scale = it->second.scale;
      base.dim = it->second.dim;
    }
    if (pos_ < s_.size() && s_[pos_] == '^') {
      ++pos_;
      std::size_t start = pos_;
      if (pos_ < s_.size() && (s_[pos_] == '-' || s_[pos_] == '+')) ++pos_;
      while (pos_ < s_.size() &&
             (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.'))
        ++pos_;
      std::string e = s_.substr(start, pos_ - start);
      char* end = nullptr;
      const double p = std::strtod(e.c_str(), &end);
      if (e.empty() || end != e.c_str() + e.size())
        throw std::invalid_argument("bad exponent in unit '" + s_ + "'");
      base.scale = std::pow(base.scale, p);
      base.dim = scaled(base.dim, p);
    }
    return base;
  }

  void skip_space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }

  const std::string& s_;
  std::size_t pos_ = 0;
};

}  // namespace

bool Dimension::operator==(const Dimension& o) const {
  for (std::size_t i = 0; i < exponent.size(); ++i)
    if (std::abs(exponent[i] - o.exponent[i]) > 1e-9) return false;
  return true;
}

std::string Dimension::str() const {
  static const char* names[6] = {"m", "kg", "s", "K", "rad", "mol"};
  std::string s;
  for (int i = 0; i < 6; ++i) {
    if (exponent[i] == 0) continue;
    if (!s.empty()) s += " ";
    s += names[i];
    if (exponent[i] != 1) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "^%g", exponent[i]);
      s += buf;
    }
  }
  return s.empty() ? "1 (dimensionless)" : s;
}

Unit parse_unit(const std::string& expr_in) {
  const std::string expr = trim(expr_in);
  Unit u;
  if (is_temperature_scale(expr, u.scale, u.offset)) {
    u.dim = dim(0, 0, 0, 1);
    return u;
  }
  return Parser(expr).parse_all();
}

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Name of a common dimension for messages ("length"), empty for the others.
std::string dimension_name(const Dimension& d) {
  static const std::vector<std::pair<Dimension, const char*>> names = {
      {dim(1, 0, 0), "length"},        {dim(0, 1, 0), "mass"},          {dim(0, 0, 1), "time"},
      {dim(0, 0, 0, 1), "temperature"}, {dim(0, 0, 0, 0, 1), "angle"},   {dim(0, 0, -1), "frequency"},
      {dim(0, 0, -1, 0, 1), "angular speed"}, {dim(1, 1, -2), "force"}, {dim(2, 1, -2), "energy"},
      {dim(2, 1, -3), "power"},         {dim(-1, 1, -2), "pressure"}};
  for (const auto& [dd, name] : names)
    if (dd == d) return name;
  return "";
}

// The hint of the missing-unit message: the units a value of this dimension
// can be written in, with no number (the value's scale is not known, so no
// "133.5 m" for what is likely 133.5 mm).
std::string unit_hint(const Dimension& d, const std::string& expected_si_unit, bool difference) {
  std::vector<std::string> names;
  for (const auto& [sym, s] : symbol_list())
    if (s.dim == d && d != Dimension{}) names.push_back(sym);
  if (d == dim(0, 0, 0, 1) && !difference) {
    names.push_back("degC");
    names.push_back("degF");
  }
  const std::string what = dimension_name(d);
  if (names.empty() || what.empty())
    return "write the value with a unit of " + expected_si_unit + " or an equivalent unit expression";
  if (std::find(names.begin(), names.end(), expected_si_unit) == names.end())
    names.insert(names.begin(), expected_si_unit);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return "write the value with a " + what + (difference ? " difference" : "") + " unit (" +
         (names.size() == 1 ? list : "one of " + list) + ")";
}

// A finite number with a finite unit scale can still overflow on
// conversion ("1e308 kN" is 1e311 N): every value handed to the models must
// be finite in SI.
double finite_si(double si, const std::string& text, const std::string& expected_si_unit) {
  if (!std::isfinite(si))
    throw std::invalid_argument("value '" + text + "' is not a finite number in " + expected_si_unit +
                                " (got " + fmt(si) + " after conversion to SI)");
  return si;
}

double convert(const std::string& text_in, const std::string& expected_si_unit, bool difference) {
  const std::string text = trim(text_in);
  const Unit expected = parse_unit(expected_si_unit);
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin)
    throw std::invalid_argument("expected '<number> <unit>' (unit of " + expected_si_unit +
                                "), got '" + text + "'");
  if (!std::isfinite(value))
    throw std::invalid_argument("value '" + text + "' is not a finite number");
  const std::string unit_text = trim(std::string(end));
  if (unit_text.empty()) {
    if (expected.dim == Dimension{} && expected.scale == 1.0) return value;
    throw std::invalid_argument("missing unit in '" + text + "': " +
                                unit_hint(expected.dim, expected_si_unit, difference));
  }
  const Unit u = parse_unit(unit_text);
  if (u.dim != expected.dim)
    throw std::invalid_argument("unit '" + unit_text + "' has dimension " + u.dim.str() +
                                ", expected that of " + expected_si_unit + " (" +
                                expected.dim.str() + ")");
  if (difference) {
    // A difference converts by the scale alone; an offset unit names a point
    // of its scale, so "10 degC" here is a user's mistake, not 10 K.
    if (u.offset != 0.0)
      throw std::invalid_argument("a temperature difference must be given in K (" + text +
                                  " is an absolute temperature; write " + fmt(value * u.scale) + " K)");
    return finite_si(value * u.scale / expected.scale, text, expected_si_unit);
  }
  return finite_si((value * u.scale + u.offset - expected.offset) / expected.scale, text, expected_si_unit);
}

}  // namespace

double to_si(const std::string& text, const std::string& expected_si_unit) {
  return convert(text, expected_si_unit, false);
}

double difference_to_si(const std::string& text, const std::string& expected_si_unit) {
  const Unit expected = parse_unit(expected_si_unit);
  if (expected.offset != 0.0)
    throw std::invalid_argument("the unit of a difference must not be an offset unit, got '" + expected_si_unit + "'");
  return convert(text, expected_si_unit, true);
}

double from_si(double value_si, const std::string& unit) {
  const Unit u = parse_unit(unit);
  return (value_si - u.offset) / u.scale;
}

}  // namespace vbelt::units
