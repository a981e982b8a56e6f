// vbeltcore — private: CHOLMOD Cholesky of a symmetric positive definite
// Eigen sparse matrix (upper triangle read), with the symbolic analysis kept
// across numeric refactorizations of the same pattern and solve workspaces
// kept across solves (cholmod_solve2), so a time step allocates nothing.
#pragma once

#include <cholmod.h>

#include <Eigen/SparseCore>

#include "vbelt/thermal/heat_solver.hpp"

namespace vbelt::thermal::detail {

class CholmodLLT {
 public:
  explicit CholmodLLT(const SolverOptions& options);
  ~CholmodLLT();
  CholmodLLT(const CholmodLLT&) = delete;
  CholmodLLT& operator=(const CholmodLLT&) = delete;

  /// Symbolic analysis (ordering) of A's pattern; `what` names the matrix in errors.
  void analyze(const Eigen::SparseMatrix<double>& A, const char* what);
  /// Numeric factorization of A (same pattern as analysed). Throws FactorizationError.
  void factorize(const Eigen::SparseMatrix<double>& A, const char* what);
  /// x = A^{-1} b (n doubles each; may alias).
  void solve(const double* b, double* x);
  bool analyzed() const { return L_ != nullptr; }
  long factor_nonzeros() const;
  bool supernodal() const;

 private:
  cholmod_common c_;
  cholmod_factor* L_ = nullptr;
  cholmod_dense* X_ = nullptr;
  cholmod_dense* Y_ = nullptr;
  cholmod_dense* E_ = nullptr;
  int n_ = 0;
};

}  // namespace vbelt::thermal::detail
