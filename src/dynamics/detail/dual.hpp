// vbeltcore — forward-mode dual numbers for exact local Jacobians.
//
// Dual<K> carries a value and its K partial derivatives with respect to the
// inputs of one element (axial, bending, contact). The element force
// functions are templates on the scalar type: evaluated with double for the
// right-hand side and with Dual<K> for the Jacobian, so both come from one
// source. Only the operations the elements use are defined. Comparisons are
// on values (branches of the force laws are taken on the value).
#pragma once

#include <array>
#include <cmath>

namespace vbelt::dynamics::detail {

template <int K>
struct Dual {
  double v = 0.0;
  std::array<double, K> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: implicit from constants on purpose
  static Dual variable(double value, int i) {
    Dual r(value);
    r.d[static_cast<std::size_t>(i)] = 1.0;
    return r;
  }
};

inline double value(double x) { return x; }
template <int K>
double value(const Dual<K>& x) { return x.v; }

template <int K>
Dual<K> operator-(const Dual<K>& a) {
  Dual<K> r;
  r.v = -a.v;
  for (int i = 0; i < K; ++i) r.d[i] = -a.d[i];
  return r;
}
template <int K>
Dual<K> operator+(const Dual<K>& a, const Dual<K>& b) {
  Dual<K> r;
  r.v = a.v + b.v;
  for (int i = 0; i < K; ++i) r.d[i] = a.d[i] + b.d[i];
  return r;
}
template <int K>
Dual<K> operator-(const Dual<K>& a, const Dual<K>& b) {
  Dual<K> r;
  r.v = a.v - b.v;
  for (int i = 0; i < K; ++i) r.d[i] = a.d[i] - b.d[i];
  return r;
}
template <int K>
Dual<K> operator*(const Dual<K>& a, const Dual<K>& b) {
  Dual<K> r;
  r.v = a.v * b.v;
  for (int i = 0; i < K; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
  return r;
}
template <int K>
Dual<K> operator/(const Dual<K>& a, const Dual<K>& b) {
  Dual<K> r;
  r.v = a.v / b.v;
  const double inv = 1.0 / b.v;
  for (int i = 0; i < K; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) * inv;
  return r;
}
template <int K> Dual<K> operator+(const Dual<K>& a, double b) { Dual<K> r = a; r.v += b; return r; }
template <int K> Dual<K> operator+(double a, const Dual<K>& b) { return b + a; }
template <int K> Dual<K> operator-(const Dual<K>& a, double b) { Dual<K> r = a; r.v -= b; return r; }
template <int K> Dual<K> operator-(double a, const Dual<K>& b) { return -(b - a); }
template <int K>
Dual<K> operator*(const Dual<K>& a, double b) {
  Dual<K> r;
  r.v = a.v * b;
  for (int i = 0; i < K; ++i) r.d[i] = a.d[i] * b;
  return r;
}
template <int K> Dual<K> operator*(double a, const Dual<K>& b) { return b * a; }
template <int K> Dual<K> operator/(const Dual<K>& a, double b) { return a * (1.0 / b); }
template <int K> Dual<K> operator/(double a, const Dual<K>& b) { return Dual<K>(a) / b; }

template <int K>
Dual<K> chain(const Dual<K>& a, double f, double df) {
  Dual<K> r;
  r.v = f;
  for (int i = 0; i < K; ++i) r.d[i] = df * a.d[i];
  return r;
}
template <int K>
Dual<K> sqrt(const Dual<K>& a) {
  const double s = std::sqrt(a.v);
  return chain(a, s, 0.5 / s);
}
template <int K>
Dual<K> pow(const Dual<K>& a, double e) {
  const double p = std::pow(a.v, e);
  return chain(a, p, a.v > 0.0 ? e * p / a.v : 0.0);
}
template <int K>
Dual<K> sin(const Dual<K>& a) { return chain(a, std::sin(a.v), std::cos(a.v)); }
template <int K>
Dual<K> cos(const Dual<K>& a) { return chain(a, std::cos(a.v), -std::sin(a.v)); }
template <int K>
Dual<K> atan2(const Dual<K>& y, const Dual<K>& x) {
  Dual<K> r;
  r.v = std::atan2(y.v, x.v);
  const double inv = 1.0 / (x.v * x.v + y.v * y.v);
  for (int i = 0; i < K; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) * inv;
  return r;
}

using std::atan2;
using std::cos;
using std::pow;
using std::sin;
using std::sqrt;

}  // namespace vbelt::dynamics::detail
