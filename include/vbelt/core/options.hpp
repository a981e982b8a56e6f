// vbeltcore — field descriptors of the options structs (DynamicsOptions,
// LifeOptions, PipelineOptions).
//
// Each options struct has one table, declared next to the struct and defined
// next to its validate(): one FieldDescriptor per settable field, giving
//   name     the YAML key of the `settings:` block (= the field name, except
//            where the input format spells it otherwise, e.g. `losses`),
//   member   a pointer to the field (double / int / bool), or for a choice
//            the get/set pair between the field and its spelling,
//   kind     quantity (with the SI unit string its value is read in, "1" for
//            dimensionless; a temperature *difference* is flagged so that the
//            reader takes K only), integer, bool or choice (with the names),
//   range    allowed [min, max] with inclusive/exclusive ends,
//   help     one line for the docs and the Python docstrings.
// The default is not repeated: it is read from a default-constructed struct.
// validate() checks every range from the table (cross-field rules, such as
// time_step <= duration, stay written by hand), the `settings:` reader reads
// every table key (and rejects others), and the effective settings recorded
// in summary.json are written from the same table.
//
// A NEW FIELD of an options struct must be added to its table (otherwise it
// is neither read, validated nor recorded);
// tests/regression/pipeline/test_options_tables.cpp
// lists the expected names, so a forgotten entry shows up there.
//
// Why a plain C++17 table and not a macro or reflection library: C++17 has no
// reflection over data members; the libraries packaged in Debian that offer
// it either need a code generator (e.g. a separate IDL or clang-based step),
// C++20 (aggregate-member counting tricks that still lose the names), or
// macros that redeclare the struct and hide the Doxygen comments the fields
// carry. A list of descriptors with pointers to members is ordinary, type
// checked code: a misspelled member does not compile, and the table holds
// what a struct definition cannot (unit, range, help).
#pragma once

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "vbelt/core/error.hpp"

namespace vbelt {

/// Shortest text that reads back to exactly `v`.
inline std::string exact_number(double v) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

enum class FieldKind { Quantity, Integer, Bool, Choice };

/// Allowed interval of a numeric field; infinite ends mean unbounded.
struct FieldRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  bool contains(double v) const {
    if (std::isnan(v)) return false;
    const bool lo = min_inclusive ? v >= min : v > min;
    const bool hi = max_inclusive ? v <= max : v < max;
    return lo && hi;
  }
  /// "[20, 100000]", "(0, 1e-2]", "> 0", ">= 0", "< 2", "any".
  std::string str() const {
    const bool has_lo = std::isfinite(min), has_hi = std::isfinite(max);
    if (has_lo && has_hi)
      return std::string(min_inclusive ? "[" : "(") + format_number(min) + ", " + format_number(max) +
             (max_inclusive ? "]" : ")");
    if (has_lo) return std::string(min_inclusive ? ">= " : "> ") + format_number(min);
    if (has_hi) return std::string(max_inclusive ? "<= " : "< ") + format_number(max);
    return "any";
  }
};

/// [a, b], (a, b], [a, b), (a, b), >= a, > a, < b: the ranges the tables use.
inline FieldRange closed(double a, double b) { return {a, b, true, true}; }
inline FieldRange left_open(double a, double b) { return {a, b, false, true}; }
inline FieldRange right_open(double a, double b) { return {a, b, true, false}; }
inline FieldRange open(double a, double b) { return {a, b, false, false}; }
inline FieldRange at_least(double a) { return {a, std::numeric_limits<double>::infinity(), true, true}; }
inline FieldRange above(double a) { return {a, std::numeric_limits<double>::infinity(), false, true}; }
inline FieldRange below(double b) { return {-std::numeric_limits<double>::infinity(), b, true, false}; }
inline FieldRange any_value() { return {}; }

/// One settable field of the options struct S.
template <class S>
struct FieldDescriptor {
  std::string name;                     ///< YAML key (and Python attribute unless python_name is set)
  FieldKind kind = FieldKind::Quantity;
  std::string unit;                     ///< Quantity: SI unit string ("1": dimensionless)
  bool temperature_difference = false;  ///< Quantity: read as a difference (K only, no degC/degF)
  double S::*real = nullptr;            ///< Quantity
  int S::*integer = nullptr;            ///< Integer
  bool S::*flag = nullptr;              ///< Bool
  std::vector<std::string> choices;     ///< Choice: allowed spellings
  std::function<std::string(const S&)> get_choice;         ///< Choice
  std::function<void(S&, const std::string&)> set_choice;  ///< Choice (given one of `choices`)
  FieldRange range;                     ///< Quantity, Integer
  std::string help;                     ///< one line
  std::string python_name;              ///< Python attribute when it differs from `name`

  const std::string& attribute() const { return python_name.empty() ? name : python_name; }
  bool numeric() const { return kind == FieldKind::Quantity || kind == FieldKind::Integer; }
  /// Quantity / Integer / Bool value as a double.
  double number(const S& s) const {
    switch (kind) {
      case FieldKind::Quantity: return s.*real;
      case FieldKind::Integer: return s.*integer;
      case FieldKind::Bool: return (s.*flag) ? 1.0 : 0.0;
      case FieldKind::Choice: break;
    }
    return 0.0;
  }
  /// The value's spelling in the input format: "0.003 m", "200", "true", "steady".
  std::string text(const S& s) const {
    switch (kind) {
      case FieldKind::Quantity:
        return unit == "1" ? exact_number(s.*real) : exact_number(s.*real) + " " + unit;
      case FieldKind::Integer: return std::to_string(s.*integer);
      case FieldKind::Bool: return (s.*flag) ? "true" : "false";
      case FieldKind::Choice: return get_choice(s);
    }
    return "";
  }
  /// The default, from a default-constructed S.
  std::string default_text() const { return text(S{}); }
  /// Allowed values: the range with its unit, or the choices.
  std::string allowed_text() const {
    if (kind == FieldKind::Bool) return "true, false";
    if (kind == FieldKind::Choice) {
      std::string t;
      for (const auto& c : choices) t += (t.empty() ? "" : ", ") + c;
      return t;
    }
    std::string r = range.str();
    if (kind == FieldKind::Quantity && unit != "1" && r != "any") r += " " + unit;
    return r;
  }
};

template <class S>
FieldDescriptor<S> quantity_field(std::string name, double S::*m, std::string unit, FieldRange range,
                                  std::string help) {
  FieldDescriptor<S> d;
  d.name = std::move(name);
  d.kind = FieldKind::Quantity;
  d.unit = std::move(unit);
  d.real = m;
  d.range = range;
  d.help = std::move(help);
  return d;
}

/// A temperature difference [K] (read with the difference reader).
template <class S>
FieldDescriptor<S> difference_field(std::string name, double S::*m, FieldRange range, std::string help) {
  auto d = quantity_field<S>(std::move(name), m, "K", range, std::move(help));
  d.temperature_difference = true;
  return d;
}

template <class S>
FieldDescriptor<S> integer_field(std::string name, int S::*m, FieldRange range, std::string help) {
  FieldDescriptor<S> d;
  d.name = std::move(name);
  d.kind = FieldKind::Integer;
  d.integer = m;
  d.range = range;
  d.help = std::move(help);
  return d;
}

template <class S>
FieldDescriptor<S> bool_field(std::string name, bool S::*m, std::string help) {
  FieldDescriptor<S> d;
  d.name = std::move(name);
  d.kind = FieldKind::Bool;
  d.flag = m;
  d.help = std::move(help);
  return d;
}

/// A choice stored in the member `m` of type T: `spell` maps a value to its
/// name, and the names are those of `values`.
template <class S, class T>
FieldDescriptor<S> choice_field(std::string name, T S::*m, std::vector<std::pair<std::string, T>> values,
                                std::string help) {
  FieldDescriptor<S> d;
  d.name = std::move(name);
  d.kind = FieldKind::Choice;
  for (const auto& v : values) d.choices.push_back(v.first);
  d.get_choice = [m, values](const S& s) {
    for (const auto& v : values)
      if (v.second == s.*m) return v.first;
    return std::string("?");
  };
  d.set_choice = [m, values](S& s, const std::string& t) {
    for (const auto& v : values)
      if (v.first == t) {
        s.*m = v.second;
        return;
      }
    throw InvalidInput("'" + t + "' is not an allowed value");
  };
  d.help = std::move(help);
  return d;
}

/// Check every table field of `s` against its range / choices; throws
/// InvalidInput "<prefix>.<name>: got <value>, allowed <range> <unit>".
template <class S>
void validate_fields(const S& s, const std::vector<FieldDescriptor<S>>& fields, const std::string& prefix) {
  for (const auto& f : fields) {
    if (f.numeric()) {
      const double v = f.number(s);
      if (!f.range.contains(v))
        throw InvalidInput(prefix + "." + f.name + ": got " + format_number(v) + ", allowed " + f.allowed_text());
    } else if (f.kind == FieldKind::Choice) {
      const std::string v = f.get_choice(s);
      bool ok = false;
      for (const auto& c : f.choices) ok = ok || c == v;
      if (!ok) throw InvalidInput(prefix + "." + f.name + ": got '" + v + "', allowed " + f.allowed_text());
    }
  }
}

}  // namespace vbelt
