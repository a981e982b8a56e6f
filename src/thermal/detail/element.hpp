// vbeltcore — private: reference shape functions and quadrature for P1/P2
// triangles and edges (see fem.hpp for the rules used).
#pragma once

#include <array>
#include <cmath>

#include "vbelt/thermal/mesh.hpp"

namespace vbelt::thermal::detail {

/// Dunavant degree-5 rule: barycentric points and weights (sum 1).
struct TriRule {
  static constexpr int n = 7;
  std::array<std::array<double, 3>, n> l;
  std::array<double, n> w;
};
inline const TriRule& tri_rule() {
  static const TriRule r = [] {
    TriRule q;
    const double a1 = 0.059715871789770, b1 = 0.470142064105115;
    const double a2 = 0.797426985353087, b2 = 0.101286507323456;
    const double w0 = 0.225, w1 = 0.132394152788506, w2 = 0.125939180544827;
    q.l = {{{1.0 / 3, 1.0 / 3, 1.0 / 3}, {a1, b1, b1}, {b1, a1, b1}, {b1, b1, a1},
            {a2, b2, b2}, {b2, a2, b2}, {b2, b2, a2}}};
    q.w = {w0, w1, w1, w1, w2, w2, w2};
    return q;
  }();
  return r;
}

/// 3-point Gauss rule on [0, 1].
struct EdgeRule {
  std::array<double, 3> s{0.5 - 0.5 * 0.7745966692414834, 0.5, 0.5 + 0.5 * 0.7745966692414834};
  std::array<double, 3> w{5.0 / 18, 8.0 / 18, 5.0 / 18};
};

/// Geometry of one (straight-sided) triangle: area and barycentric gradients.
struct TriGeom {
  double area = 0.0;
  std::array<Vec2, 3> grad_l;  // ∇λ_i [1/m]
};
inline TriGeom tri_geom(const Mesh& m, const std::array<int, 6>& t) {
  const Vec2 p[3] = {m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]]};
  TriGeom g;
  g.area = 0.5 * cross(p[1] - p[0], p[2] - p[0]);
  for (int i = 0; i < 3; ++i) {
    const Vec2 a = p[(i + 1) % 3], b = p[(i + 2) % 3];
    g.grad_l[i] = {(a.y - b.y) / (2 * g.area), (b.x - a.x) / (2 * g.area)};
  }
  return g;
}

/// Shape values at barycentric point l (order 1: 3 values, order 2: 6).
inline std::array<double, 6> shape(int order, const std::array<double, 3>& l) {
  if (order == 1) return {l[0], l[1], l[2], 0, 0, 0};
  return {l[0] * (2 * l[0] - 1), l[1] * (2 * l[1] - 1), l[2] * (2 * l[2] - 1),
          4 * l[0] * l[1],       4 * l[1] * l[2],       4 * l[2] * l[0]};
}

/// Shape gradients at barycentric point l [1/m].
inline std::array<Vec2, 6> shape_grad(int order, const std::array<double, 3>& l, const TriGeom& g) {
  const auto& G = g.grad_l;
  if (order == 1) return {G[0], G[1], G[2], Vec2{}, Vec2{}, Vec2{}};
  return {(4 * l[0] - 1) * G[0], (4 * l[1] - 1) * G[1], (4 * l[2] - 1) * G[2],
          4.0 * (l[0] * G[1] + l[1] * G[0]), 4.0 * (l[1] * G[2] + l[2] * G[1]),
          4.0 * (l[2] * G[0] + l[0] * G[2])};
}

inline Vec2 tri_point(const Mesh& m, const std::array<int, 6>& t, const std::array<double, 3>& l) {
  return l[0] * m.nodes[t[0]] + l[1] * m.nodes[t[1]] + l[2] * m.nodes[t[2]];
}

/// Edge shape values at s in [0, 1] for nodes {a, b, mid}.
inline std::array<double, 3> edge_shape(int order, double s) {
  if (order == 1) return {1 - s, s, 0};
  return {(1 - s) * (1 - 2 * s), s * (2 * s - 1), 4 * s * (1 - s)};
}

}  // namespace vbelt::thermal::detail
