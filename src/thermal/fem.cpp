// vbeltcore — load vectors, integrals and L2 errors on P1/P2 meshes.
#include "vbelt/thermal/fem.hpp"

#include <cmath>

#include "thermal/detail/element.hpp"
#include "vbelt/core/error.hpp"

namespace vbelt::thermal {

using detail::edge_shape;
using detail::shape;
using detail::tri_geom;
using detail::tri_point;
using detail::tri_rule;

std::vector<double> assemble_source_load(const Mesh& mesh, const ScalarField& f) {
  std::vector<double> b(mesh.num_nodes(), 0.0);
  const auto& q = tri_rule();
  const int npt = mesh.nodes_per_triangle();
  for (const auto& t : mesh.triangles) {
    const auto g = tri_geom(mesh, t);
    for (int k = 0; k < q.n; ++k) {
      const double fw = f(tri_point(mesh, t, q.l[k])) * q.w[k] * g.area;
      const auto N = shape(mesh.order, q.l[k]);
      for (int i = 0; i < npt; ++i) b[t[i]] += fw * N[i];
    }
  }
  return b;
}

std::vector<double> assemble_boundary_load(const Mesh& mesh, int tag, const ScalarField& g) {
  if (tag < 0 || tag >= static_cast<int>(mesh.tag_names.size()))
    throw InvalidInput("assemble_boundary_load: tag " + std::to_string(tag) + " outside [0, " +
                       std::to_string(mesh.tag_names.size()) + ")");
  std::vector<double> b(mesh.num_nodes(), 0.0);
  const detail::EdgeRule q;
  const int nper = mesh.order == 1 ? 2 : 3;
  for (const auto& e : mesh.boundary_edges) {
    if (e.tag != tag) continue;
    const Vec2 a = mesh.nodes[e.nodes[0]], c = mesh.nodes[e.nodes[1]];
    const double len = norm(c - a);
    for (int k = 0; k < 3; ++k) {
      const Vec2 p = a + q.s[k] * (c - a);
      const double gw = g(p) * q.w[k] * len;
      const auto N = edge_shape(mesh.order, q.s[k]);
      for (int i = 0; i < nper; ++i) b[e.nodes[i]] += gw * N[i];
    }
  }
  return b;
}

namespace {

// Σ over the triangles' quadrature points of f(u_h(p), p) w |T|: the one
// loop integrate() and l2_error() share.
template <class F>
double quadrature_sum(const Mesh& mesh, const std::vector<double>& u, F f) {
  const auto& q = tri_rule();
  const int npt = mesh.nodes_per_triangle();
  double s = 0.0;
  for (const auto& t : mesh.triangles) {
    const auto g = tri_geom(mesh, t);
    for (int k = 0; k < q.n; ++k) {
      const auto N = shape(mesh.order, q.l[k]);
      double v = 0.0;
      for (int i = 0; i < npt; ++i) v += N[i] * u[t[i]];
      s += f(v, t, q.l[k]) * q.w[k] * g.area;
    }
  }
  return s;
}

}  // namespace

double integrate(const Mesh& mesh, const std::vector<double>& u) {
  return quadrature_sum(mesh, u, [](double v, const auto&, const auto&) { return v; });
}

double l2_error(const Mesh& mesh, const std::vector<double>& u, const ScalarField& exact) {
  return std::sqrt(quadrature_sum(mesh, u, [&](double v, const auto& t, const auto& l) {
    const double d = v - exact(tri_point(mesh, t, l));
    return d * d;
  }));
}

}  // namespace vbelt::thermal
