// Unit parsing; see include/vbelt/core/units.hpp for the grammar.
#include "vbelt/core/units.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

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

const std::map<std::string, Symbol>& symbols() {
  static const std::map<std::string, Symbol> table = [] {
    std::map<std::string, Symbol> t;
    const Dimension L = dim(1, 0, 0), M = dim(0, 1, 0), T = dim(0, 0, 1), K = dim(0, 0, 0, 1),
                    A = dim(0, 0, 0, 0, 1), F = dim(1, 1, -2), E = dim(2, 1, -2),
                    P = dim(2, 1, -3), Pa = dim(-1, 1, -2), none = dim(0, 0, 0);
    t["m"] = {1.0, L};
    t["mm"] = {1e-3, L};
    t["cm"] = {1e-2, L};
    t["um"] = {1e-6, L};
    t["km"] = {1e3, L};
    t["kg"] = {1.0, M};
    t["g"] = {1e-3, M};
    t["t"] = {1e3, M};
    t["s"] = {1.0, T};
    t["ms"] = {1e-3, T};
    t["min"] = {60.0, T};
    t["h"] = {3600.0, T};
    t["Hz"] = {1.0, dim(0, 0, -1)};
    t["K"] = {1.0, K};
    t["rad"] = {1.0, A};
    t["deg"] = {pi / 180.0, A};
    t["rev"] = {2.0 * pi, A};
    t["rpm"] = {2.0 * pi / 60.0, dim(0, 0, -1, 0, 1)};
    t["N"] = {1.0, F};
    t["kN"] = {1e3, F};
    t["J"] = {1.0, E};
    t["kJ"] = {1e3, E};
    t["mJ"] = {1e-3, E};
    t["W"] = {1.0, P};
    t["kW"] = {1e3, P};
    t["mW"] = {1e-3, P};
    t["Pa"] = {1.0, Pa};
    t["kPa"] = {1e3, Pa};
    t["MPa"] = {1e6, Pa};
    t["GPa"] = {1e9, Pa};
    t["mol"] = {1.0, dim(0, 0, 0, 0, 0, 1)};  // activation energies: J/mol
    t["%"] = {0.01, none};
    t["1"] = {1.0, none};
    return t;
  }();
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

double to_si(const std::string& text_in, const std::string& expected_si_unit) {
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
    throw std::invalid_argument("missing unit in '" + text + "': write it with a unit of " +
                                expected_si_unit + ", e.g. '" + text + " " + expected_si_unit +
                                "'");
  }
  const Unit u = parse_unit(unit_text);
  if (u.dim != expected.dim)
    throw std::invalid_argument("unit '" + unit_text + "' has dimension " + u.dim.str() +
                                ", expected that of " + expected_si_unit + " (" +
                                expected.dim.str() + ")");
  return (value * u.scale + u.offset - expected.offset) / expected.scale;
}

double from_si(double value_si, const std::string& unit) {
  const Unit u = parse_unit(unit);
  return (value_si - u.offset) / u.scale;
}

}  // namespace vbelt::units
