// vbeltcore — private: assembly of the section heat-conduction matrices
// (conduction K, mass M consistent or HRZ-lumped, unit-h Robin matrices R per
// tag, boundary and area weights), shared by the fixed-step and the adaptive
// (SUNDIALS) integrators.
#pragma once

#include <Eigen/SparseCore>
#include <vector>

#include "vbelt/thermal/heat_solver.hpp"
#include "vbelt/thermal/mesh.hpp"

namespace vbelt::thermal::detail {

using SpMat = Eigen::SparseMatrix<double>;  // column-major, int indices (CHOLMOD_INT)

/// Sparse list of a tag's boundary weights w_i = ∫_tag φ_i ds [m].
struct TagWeights {
  std::vector<int> node;
  std::vector<double> weight;
  double length = 0.0;
  double dot(const std::vector<double>& T) const {
    double s = 0.0;
    for (std::size_t k = 0; k < node.size(); ++k) s += weight[k] * T[node[k]];
    return s;
  }
};

struct Assembled {
  SpMat K, M, pattern;         // conduction, mass, and the common pattern (all zeros)
  std::vector<SpMat> R;        // unit-h Robin matrix per tag
  std::vector<TagWeights> tag; // per tag
  std::vector<double> area_w;  // ∫ φ_i dA [m^2]
};

Assembled assemble(const Mesh& m, MassType mass);

/// target += c A, where A's pattern is a subset of target's (InvalidInput otherwise).
void axpy_into(SpMat& target, double c, const SpMat& A);

/// The boundary terms of one tag: the Robin coefficient h + h_c [W/(m^2 K)]
/// of its matrix R and the load density q + h T_ref + h_c T_c [W/m^2] on its
/// weights.
struct TagTerm {
  int tag = 0;
  double robin = 0.0;
  double load = 0.0;
};

/// cm M + ck (K + Σ robin_t R_t) on the common pattern; the terms are added
/// in the order given, zero coefficients skipped. Units: cm [1/s] M gives
/// W/(m K), as does ck [1] times K and the Robin matrices.
SpMat system_matrix(const Assembled& a, double cm, double ck, const std::vector<TagTerm>& terms);

/// f = q_v ∫φ dA (+ extra, unless empty) + Σ load_t w_t [W/m], the terms in
/// the order given, zero loads skipped; f is resized to the node count.
void load_vector(const Assembled& a, double volumetric_source, const std::vector<double>& extra,
                 const std::vector<TagTerm>& terms, std::vector<double>& f);

/// Row sums M 1 of the mass matrix [J/(m K)] per node (the diagonal of a
/// lumped M).
std::vector<double> row_sums(const SpMat& M);

}  // namespace vbelt::thermal::detail
