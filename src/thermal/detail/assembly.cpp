// vbeltcore — assembly of the section heat-conduction matrices (see assembly.hpp).
#include "thermal/detail/assembly.hpp"

#include <string>

#include "thermal/detail/element.hpp"
#include "vbelt/core/error.hpp"

namespace vbelt::thermal::detail {

Assembled assemble(const Mesh& m, MassType mass) {
  using detail::shape;
  using detail::shape_grad;
  using detail::tri_geom;
  using detail::tri_rule;
  const int n = static_cast<int>(m.num_nodes());
  const int npt = m.nodes_per_triangle();
  const auto& q = tri_rule();
  std::vector<Eigen::Triplet<double>> tk, tm;
  tk.reserve(m.triangles.size() * npt * npt);
  tm.reserve(m.triangles.size() * npt * npt);
  Assembled a;
  a.area_w.assign(n, 0.0);
  for (std::size_t e = 0; e < m.triangles.size(); ++e) {
    const auto& t = m.triangles[e];
    const auto& mat = m.materials[m.triangle_material[e]];
    const auto g = tri_geom(m, t);
    double ke[6][6] = {}, me[6][6] = {};
    for (int k = 0; k < q.n; ++k) {
      const auto N = shape(m.order, q.l[k]);
      const auto G = shape_grad(m.order, q.l[k], g);
      const double w = q.w[k] * g.area;
      for (int i = 0; i < npt; ++i) {
        a.area_w[t[i]] += w * N[i];
        for (int j = 0; j < npt; ++j) {
          ke[i][j] += w * mat.conductivity * dot(G[i], G[j]);
          me[i][j] += w * mat.density * mat.specific_heat * N[i] * N[j];
        }
      }
    }
    if (mass == MassType::Lumped) {
      // HRZ: diagonal scaled to the element's total heat capacity (equals
      // row-sum lumping for P1; keeps P2 vertex masses positive).
      double total = 0.0, diag = 0.0;
      for (int i = 0; i < npt; ++i) {
        diag += me[i][i];
        for (int j = 0; j < npt; ++j) total += me[i][j];
      }
      for (int i = 0; i < npt; ++i) {
        const double d = me[i][i] * total / diag;
        for (int j = 0; j < npt; ++j) me[i][j] = 0.0;
        me[i][i] = d;
      }
    }
    for (int i = 0; i < npt; ++i)
      for (int j = 0; j < npt; ++j) {
        tk.emplace_back(t[i], t[j], ke[i][j]);
        if (me[i][j] != 0.0) tm.emplace_back(t[i], t[j], me[i][j]);
      }
  }
  a.K.resize(n, n);
  a.K.setFromTriplets(tk.begin(), tk.end());
  a.M.resize(n, n);
  a.M.setFromTriplets(tm.begin(), tm.end());

  const std::size_t ntags = m.tag_names.size();
  a.R.assign(ntags, SpMat(n, n));
  a.tag.assign(ntags, TagWeights{});
  std::vector<std::vector<Eigen::Triplet<double>>> tr(ntags);
  std::vector<std::vector<double>> wdense(ntags);
  const detail::EdgeRule eq;
  const int nper = m.order == 1 ? 2 : 3;
  for (const auto& be : m.boundary_edges) {
    const double len = norm(m.nodes[be.nodes[1]] - m.nodes[be.nodes[0]]);
    double re[3][3] = {}, we[3] = {};
    for (int k = 0; k < 3; ++k) {
      const auto N = detail::edge_shape(m.order, eq.s[k]);
      for (int i = 0; i < nper; ++i) {
        we[i] += eq.w[k] * len * N[i];
        for (int j = 0; j < nper; ++j) re[i][j] += eq.w[k] * len * N[i] * N[j];
      }
    }
    auto& wd = wdense[be.tag];
    if (wd.empty()) wd.assign(n, 0.0);
    for (int i = 0; i < nper; ++i) {
      wd[be.nodes[i]] += we[i];
      for (int j = 0; j < nper; ++j) tr[be.tag].emplace_back(be.nodes[i], be.nodes[j], re[i][j]);
    }
    a.tag[be.tag].length += len;
  }
  for (std::size_t t = 0; t < ntags; ++t) {
    a.R[t].setFromTriplets(tr[t].begin(), tr[t].end());
    for (int i = 0; i < n && !wdense[t].empty(); ++i)
      if (wdense[t][i] != 0.0) {
        a.tag[t].node.push_back(i);
        a.tag[t].weight.push_back(wdense[t][i]);
      }
  }
  // Union pattern: K already contains the full element connectivity (every
  // mass and boundary entry couples nodes of one element), so all system
  // matrices share K's pattern; keep explicit zeros so the pattern is fixed.
  a.pattern = a.K;
  for (int k = 0; k < a.pattern.outerSize(); ++k)
    for (SpMat::InnerIterator it(a.pattern, k); it; ++it) it.valueRef() = 0.0;
  a.pattern.makeCompressed();
  return a;
}

/// target += c A, where A's pattern is a subset of target's.
void axpy_into(SpMat& target, double c, const SpMat& A) {
  for (int k = 0; k < A.outerSize(); ++k) {
    SpMat::InnerIterator it_t(target, k);
    for (SpMat::InnerIterator it(A, k); it; ++it) {
      while (it_t && it_t.row() < it.row()) ++it_t;
      if (!it_t || it_t.row() != it.row())
        throw InvalidInput("mesh: boundary edge (" + std::to_string(it.row()) + ", " + std::to_string(k) +
                           ") is not an edge of any triangle");
      it_t.valueRef() += c * it.value();
    }
  }
}
SpMat system_matrix(const Assembled& a, double cm, double ck, const std::vector<TagTerm>& terms) {
  SpMat X = a.pattern;
  if (cm != 0.0) axpy_into(X, cm, a.M);
  if (ck != 0.0) {
    axpy_into(X, ck, a.K);
    for (const auto& term : terms)
      if (term.robin != 0.0) axpy_into(X, ck * term.robin, a.R[term.tag]);
  }
  return X;
}

void load_vector(const Assembled& a, double volumetric_source, const std::vector<double>& extra,
                 const std::vector<TagTerm>& terms, std::vector<double>& f) {
  f.resize(a.area_w.size());
  for (std::size_t i = 0; i < f.size(); ++i) f[i] = volumetric_source * a.area_w[i];
  if (!extra.empty())
    for (std::size_t i = 0; i < f.size(); ++i) f[i] += extra[i];
  for (const auto& term : terms) {
    if (term.load == 0.0) continue;
    const auto& tw = a.tag[term.tag];
    for (std::size_t k = 0; k < tw.node.size(); ++k) f[tw.node[k]] += term.load * tw.weight[k];
  }
}

std::vector<double> row_sums(const SpMat& M) {
  std::vector<double> s(static_cast<std::size_t>(M.rows()), 0.0);
  for (int k = 0; k < M.outerSize(); ++k)
    for (SpMat::InnerIterator it(M, k); it; ++it) s[it.row()] += it.value();
  return s;
}

}  // namespace vbelt::thermal::detail
