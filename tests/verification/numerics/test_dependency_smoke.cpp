// Smoke tests that really call into each third-party dependency.
//  - CHOLMOD: factor and solve the 1D Laplacian (tridiag(−1, 2, −1)) with a
//    right-hand side built from a known solution; compare.
//  - CVODE (BDF, Newton with dense linear solver): y' = −k y, y(0) = 1,
//    compare y(1) with exp(−k).
//  - yaml-cpp: parse a small document and read marks (line numbers).
#include <gtest/gtest.h>

#include <cholmod.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Sparse>
#include <cmath>
#include <vector>

TEST(DependencySmoke, CholmodFactorSolveLaplacian) {
  cholmod_common c;
  cholmod_start(&c);
  const int n = 200;
  cholmod_triplet* T = cholmod_allocate_triplet(n, n, 2 * n, 1 /*upper stored*/, CHOLMOD_REAL, &c);
  auto* ti = static_cast<int*>(T->i);
  auto* tj = static_cast<int*>(T->j);
  auto* tx = static_cast<double*>(T->x);
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    ti[k] = i; tj[k] = i; tx[k] = 2.0; ++k;
    if (i + 1 < n) { ti[k] = i; tj[k] = i + 1; tx[k] = -1.0; ++k; }
  }
  T->nnz = k;
  cholmod_sparse* A = cholmod_triplet_to_sparse(T, k, &c);
  // x_exact_i = sin(i), b = A x_exact
  cholmod_dense* xe = cholmod_zeros(n, 1, CHOLMOD_REAL, &c);
  for (int i = 0; i < n; ++i) static_cast<double*>(xe->x)[i] = std::sin(i);
  cholmod_dense* b = cholmod_zeros(n, 1, CHOLMOD_REAL, &c);
  double one[2] = {1, 0}, zero[2] = {0, 0};
  cholmod_sdmult(A, 0, one, zero, xe, b, &c);
  cholmod_factor* L = cholmod_analyze(A, &c);
  ASSERT_TRUE(cholmod_factorize(A, L, &c));
  ASSERT_EQ(c.status, CHOLMOD_OK);
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, L, b, &c);
  double err = 0;
  for (int i = 0; i < n; ++i)
    err = std::max(err, std::abs(static_cast<double*>(x->x)[i] - std::sin(i)));
  EXPECT_LT(err, 1e-9);
  cholmod_free_dense(&x, &c);
  cholmod_free_dense(&b, &c);
  cholmod_free_dense(&xe, &c);
  cholmod_free_factor(&L, &c);
  cholmod_free_sparse(&A, &c);
  cholmod_free_triplet(&T, &c);
  cholmod_finish(&c);
}

namespace {
int decay_rhs(sunrealtype, N_Vector y, N_Vector ydot, void* data) {
  const double k = *static_cast<double*>(data);
  NV_Ith_S(ydot, 0) = -k * NV_Ith_S(y, 0);
  return 0;
}
}  // namespace

TEST(DependencySmoke, CvodeBdfExponentialDecay) {
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  double k = 3.0;
  N_Vector y = N_VNew_Serial(1, ctx);
  NV_Ith_S(y, 0) = 1.0;
  void* mem = CVodeCreate(CV_BDF, ctx);
  ASSERT_NE(mem, nullptr);
  ASSERT_EQ(CVodeInit(mem, decay_rhs, 0.0, y), CV_SUCCESS);
  ASSERT_EQ(CVodeSStolerances(mem, 1e-10, 1e-12), CV_SUCCESS);
  ASSERT_EQ(CVodeSetUserData(mem, &k), CV_SUCCESS);
  SUNMatrix A = SUNDenseMatrix(1, 1, ctx);
  SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
  ASSERT_EQ(CVodeSetLinearSolver(mem, LS, A), CV_SUCCESS);
  sunrealtype t = 0;
  ASSERT_EQ(CVode(mem, 1.0, y, &t, CV_NORMAL), CV_SUCCESS);
  EXPECT_NEAR(NV_Ith_S(y, 0), std::exp(-k), 1e-7);
  CVodeFree(&mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(A);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
}

TEST(DependencySmoke, YamlMarksAndEigenSparse) {
  YAML::Node n = YAML::Load("a: 1\nb:\n  c: 2 mm\n");
  EXPECT_EQ(n["b"]["c"].as<std::string>(), "2 mm");
  EXPECT_EQ(n["b"]["c"].Mark().line, 2);  // 0-based
  Eigen::SparseMatrix<double> m(3, 3);
  m.insert(0, 0) = 2.0;
  m.insert(2, 1) = 1.0;
  m.makeCompressed();
  EXPECT_EQ(m.nonZeros(), 2);
}
